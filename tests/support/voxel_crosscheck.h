// Meshes of a voxel puzzle analysed by the polyhedral contact analysis,
// against the voxel analysis of the same puzzle: identical regular rows, and
// identical decisions for translations and for rigid motions under both
// bounds (the rigid bounds are compared bound by bound).
#pragma once

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "interlock/blocking/partition.h"
#include "interlock/contact/polyhedral_contacts.h"
#include "interlock/contact/voxel_contacts.h"
#include "support/decisions.h"

namespace interlock::testing {

struct CrosscheckTally {
  std::size_t decisions = 0;
  std::size_t interlocked = 0;
  std::size_t unions = 0;
};

// `groups_for_run()` gives the glued groups of each engine run (may vary).
inline void expect_mesh_matches_voxel(const std::vector<PartMesh>& meshes, const VoxelGrid& grid,
                                      const std::function<std::vector<std::vector<std::size_t>>()>& groups_for_run,
                                      const std::string& trace, CrosscheckTally& tally) {
  for (const ContactBound bound : {ContactBound::outer, ContactBound::inner}) {
    PolyhedralContactOptions options;
    options.bound = bound;
    const ContactAnalysis mesh = polyhedral_contacts(meshes, options);
    const ContactSet voxel = voxel_assembly(grid, bound);
    ASSERT_EQ(rows_of(mesh.assembly), rows_of(voxel)) << trace;
    tally.unions += mesh.assembly.union_contacts.size();
    for (const MotionKind motion : {MotionKind::translation, MotionKind::rigid}) {
      if (motion == MotionKind::translation && bound == ContactBound::inner) continue;
      PartitionOptions p;
      p.motion = motion;
      p.groups = groups_for_run();
      const bool separable = partition(mesh.assembly, p).separable;
      ASSERT_EQ(separable, partition(voxel, p).separable) << trace << ", motion " << to_string(motion);
      tally.interlocked += !separable;
      ++tally.decisions;
    }
  }
}

}  // namespace interlock::testing

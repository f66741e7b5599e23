// Property test: random voxel puzzles, meshed as unit squares (many coplanar
// faces, non-manifold edges where a part's cubes meet diagonally), analysed
// by the general polyhedral contact analysis, against the voxel analysis
// (cube-pair adjacency, an independent and much simpler method). The
// regular rows must be the same sets and the decisions must agree, for
// translations and for rigid motions under both bounds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <random>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "interlock/blocking/partition.h"
#include "interlock/contact/polyhedral_contacts.h"
#include "interlock/contact/voxel_contacts.h"
#include "support/meshes.h"

namespace interlock {
namespace {

using Row = std::tuple<std::size_t, std::size_t, std::vector<std::string>>;

std::set<Row> rows_of(const Assembly& assembly) {
  std::set<Row> rows;
  for (const Contact& c : assembly.contacts) {
    Vector n = c.normal;
    make_primitive(n);
    std::vector<std::string> text;
    for (const Rational& x : c.point) text.push_back(x.to_string());
    for (const Rational& x : n) text.push_back(x.to_string());
    rows.insert({c.moving, c.fixed, text});
  }
  return rows;
}

VoxelGrid random_grid(std::mt19937& rng, std::size_t parts) {
  VoxelGrid grid;
  grid.nx = 2 + rng() % 3;
  grid.ny = 2 + rng() % 2;
  grid.nz = 1 + rng() % 3;
  for (std::size_t k = 1; k <= parts; ++k) grid.ids.push_back("P" + std::to_string(k));
  grid.cells.resize(grid.nx * grid.ny * grid.nz);
  for (std::size_t& cell : grid.cells) cell = rng() % 4 == 0 ? 0 : 1 + rng() % parts;
  return grid;
}

std::vector<PartMesh> meshes_of(const VoxelGrid& grid) {
  std::vector<PartMesh> parts;
  for (std::size_t id = 1; id <= grid.ids.size(); ++id) parts.push_back(test::voxel_part_mesh(grid, id));
  return parts;
}

TEST(MeshVsVoxel, RandomPuzzlesAgree) {
  std::mt19937 rng(20261213);
  std::size_t compared = 0, interlocked = 0, unions = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const VoxelGrid grid = random_grid(rng, 2 + trial % 3);
    // Every part must exist for both analyses to name the same parts.
    std::vector<bool> present(grid.ids.size() + 1, false);
    for (std::size_t c : grid.cells) present[c] = true;
    if (std::count(present.begin() + 1, present.end(), true) != static_cast<long>(grid.ids.size())) continue;
    const std::vector<PartMesh> parts = meshes_of(grid);
    for (const ContactBound bound : {ContactBound::outer, ContactBound::inner}) {
      PolyhedralContactOptions options;
      options.bound = bound;
      const ContactAnalysis mesh = polyhedral_contacts(parts, options);
      const Assembly voxel = voxel_assembly(grid, bound);
      ASSERT_EQ(rows_of(mesh.assembly), rows_of(voxel)) << "trial " << trial;
      unions += mesh.assembly.union_contacts.size();
      for (const MotionKind motion : {MotionKind::translation, MotionKind::rigid}) {
        if (motion == MotionKind::translation && bound == ContactBound::inner) continue;
        PartitionOptions p;
        p.motion = motion;
        const bool mesh_separable = partition(mesh.assembly, p).separable;
        const bool voxel_separable = partition(voxel, p).separable;
        ASSERT_EQ(mesh_separable, voxel_separable) << "trial " << trial << " motion " << int(motion);
        interlocked += !mesh_separable;
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 75u);
  EXPECT_GT(interlocked, 5u);  // both answers occur
  EXPECT_GT(unions, 20u);  // the degenerate contacts were exercised
  std::printf("compared %zu decisions, %zu interlocked, %zu union contacts\n", compared, interlocked, unions);
}

}  // namespace
}  // namespace interlock

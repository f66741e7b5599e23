// From an assembly file to the answer: contact analysis, then partitioning.
//
// Under rigid motion, contacts along a degenerate segment (voxels sharing an
// edge) have no exact polyhedral form; the engine is run on the inner bound
// (one separating plane for the whole segment: fewer motions allowed) and,
// if that is interlocked, on the outer bound (the union at each endpoint:
// more allowed). Inner separable means separable; outer interlocked means
// interlocked; otherwise the answer is undecided, with the responsible
// contacts named. Translation needs no bounds: the velocity is the same at
// every point of a segment.
#pragma once

#include <string>
#include <vector>

#include "interlock/blocking/partition.h"
#include "interlock/contact/voxel_contacts.h"

namespace interlock {

enum class Answer { separable, interlocked, undecided };

const char* to_string(Answer answer);

struct SolveResult {
  Answer answer = Answer::interlocked;
  Assembly assembly;         // the contacts the deciding run used
  PartitionResult partition; // the deciding run (the outer bound's when undecided)
  std::string bound;         // "exact", "inner" or "outer": which contacts decided
  std::vector<std::string> reasons;  // undecided: the segment contacts between different bodies
  VoxelContactStats contact_stats;
};

SolveResult solve_voxels(const VoxelGrid& grid, const PartitionOptions& options);

std::string solve_text(const SolveResult& result, MotionKind motion);
std::string solve_json(const SolveResult& result, MotionKind motion);

}  // namespace interlock

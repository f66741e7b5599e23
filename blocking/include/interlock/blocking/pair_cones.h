// From contacts to the admissible cones of pairs of bodies.
//
// Parts glued together (--group, --fixed) form one body. For each unordered
// pair {i, j} of bodies in contact, i < j, C_ij is the set of twists X of
// body i relative to body j allowed by all their contacts. With regular
// contacts only it is one convex cone { X : g . X >= 0 for every row g };
// union contacts make it a finite union of such cones, one per choice of an
// alternative in each union (choices implied by the regular rows are
// dropped, so a union that one alternative already satisfies costs
// nothing). The reverse pair needs nothing new: C_ji = -C_ij.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "interlock/kernel/motion.h"
#include "interlock/model/contact_set.h"

namespace interlock {

struct Bodies {
  std::vector<std::vector<std::size_t>> members;  // parts of each body, sorted
  std::vector<std::size_t> body_of_part;
};

// Each group (part indices) becomes one body; groups that share a part merge.
// Remaining parts are bodies of their own, in order of their first part.
Bodies glue(std::size_t part_count, const std::vector<std::vector<std::size_t>>& groups);

struct PairCone {
  std::size_t first = 0;   // body i
  std::size_t second = 0;  // body j > i
  // C_ij = union of the pieces; each piece lists rows g (primitive,
  // deduplicated, sorted) with g . X >= 0 for X of i relative to j. No piece
  // contains another.
  std::vector<Matrix> pieces;
  std::size_t distinct_rows = 0;  // over all pieces: the pair's share of the paper's N
};

// The rows every piece of the cone has (sorted): they hold on all of C_ij,
// so { g . X >= 0 } over them is the smallest single-piece cone bound that
// needs no union.
Matrix shared_rows(const PairCone& cone);

// Throws std::invalid_argument if a pair's unions expand to more than
// kMaxPiecesPerPair convex pieces.
std::vector<PairCone> pair_cones(const ContactSet& assembly, const MotionSpace& space, const Bodies& bodies);

inline constexpr std::size_t kMaxPiecesPerPair = 4096;

// The directional blocking graph at a twist X (body i moving with X while
// body j stays): arc i -> j when no piece of C_ij contains X (for j moving,
// when none contains -X). Sorted.
std::vector<std::pair<std::size_t, std::size_t>> blocking_arcs(const std::vector<PairCone>& cones, const Vector& twist);

// Connected components of the contact graph of bodies (component id per body).
std::vector<std::size_t> contact_components(std::size_t body_count, const std::vector<PairCone>& cones);

}  // namespace interlock

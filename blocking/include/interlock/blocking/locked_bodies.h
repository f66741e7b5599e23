// Bodies that cannot move relative to each other at all (internal to the
// partitioner, public for tests).
//
// Keep, for every pair of bodies in contact, only the rows that all its
// convex pieces share: they hold on the pair's whole admissible set (unions
// included). If those rows allow no relative twist but zero (the cone
// { g . X >= 0 } is {0}), the two bodies move identically in every motion of
// the assembly, multi-handed ones included (each body its own twist, every
// pair's rows satisfied) -- in particular in every two-handed motion, where
// a subset moves with one twist and the rest stays. So they can be glued
// without changing the answer. Glued bodies pool their rows with each third
// body, which may lock further pairs; this repeats until nothing changes.
// One body at the end proves INTERLOCKED without any search.
//
// A cone { g . X >= 0 } in R^D is {0} iff the rows have rank D and
// { G X >= 0, (sum g) . X = 1 } is infeasible: exact rank, and an exact LP
// whose Farkas certificate is checked.
#pragma once

#include <cstddef>
#include <vector>

#include "interlock/blocking/pair_cones.h"
#include "interlock/kernel/motion.h"

namespace interlock {

struct LockedBodies {
  // Groups of bodies (indices into the input bodies) that move as one;
  // every body is in exactly one, in order of their smallest body.
  std::vector<std::vector<std::size_t>> groups;
  std::size_t lps = 0;  // pair tests that needed an LP
};

LockedBodies locked_bodies(const std::vector<PairCone>& cones, std::size_t body_count, const MotionSpace& space);

}  // namespace interlock

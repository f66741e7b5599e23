// Broad phase (internal): which boxes overlap, by CGAL's box_intersection_d
// on double boxes rounded outward, so that every pair of exactly
// overlapping (closed) boxes is reported; exact tests follow.
#pragma once

#include <array>
#include <cstddef>
#include <utility>
#include <vector>

#include "exact3.h"

namespace interlock {

struct OuterBox {
  std::array<double, 3> lo, hi;
};

// A double box containing the exact box [lo, hi].
OuterBox outer_box(const Vec3& lo, const Vec3& hi);

// Pairs (i, j) with boxes a[i] and b[j] overlapping, sorted.
std::vector<std::pair<std::size_t, std::size_t>> overlapping_pairs(const std::vector<OuterBox>& a,
                                                                   const std::vector<OuterBox>& b);
// Pairs (i, j), i < j, of overlapping boxes in one set, sorted.
std::vector<std::pair<std::size_t, std::size_t>> overlapping_pairs(const std::vector<OuterBox>& boxes);

}  // namespace interlock

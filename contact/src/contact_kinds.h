// The kinds of contact in one pair's contact set (internal); see
// ContactKinds in contact_analysis.h.
#pragma once

#include <cstddef>
#include <vector>

#include "boundary_intersection.h"
#include "interlock/model/contact_analysis.h"
#include "solid.h"

namespace interlock {

// `faces_a[q]`, `faces_b[q]`: the faces of a and b containing query q, where
// the queries are set.points, then the midpoints of set.segments.
ContactKinds contact_kinds(const Solid& a, const Solid& b, const BoundaryIntersection& set,
                           const std::vector<std::vector<std::size_t>>& faces_a,
                           const std::vector<std::vector<std::size_t>>& faces_b);

}  // namespace interlock

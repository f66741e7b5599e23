// Where the boundaries of two solids meet, on edges (internal).
//
// Every point of bd(A) /\ bd(B) lies on an edge of A or of B (then it is
// found by intersecting that edge with the other solid's faces), or inside a
// face of each (then, the faces being coplanar, it lies in an area region
// whose vertices are found the first way; a first-order constraint that
// holds at those vertices holds on the region). The result is split into
// points and open segments on which both solids' local cones are constant:
// every endpoint of a segment, and every isolated meeting point, is a point.
#pragma once

#include <array>
#include <vector>

#include "exact3.h"
#include "solid.h"

namespace interlock {

struct BoundaryIntersection {
  std::vector<Vec3> points;                   // distinct, sorted
  std::vector<std::array<Vec3, 2>> segments;  // distinct, no point inside any
};

BoundaryIntersection boundary_intersection(const Solid& a, const Solid& b);

}  // namespace interlock

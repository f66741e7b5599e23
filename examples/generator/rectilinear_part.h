// Non-convex parts made of axis-aligned boxes, with exact vertices.
//
// The part is the union of `solids` minus the union of `holes`. Its
// boundary is written on the rectilinear grid of all box coordinates, one
// quadrilateral per exposed grid cell face, so neighbouring faces always
// share whole edges (no T-junctions) and every coordinate is one of the
// boxes' own.
#pragma once

#include <string>
#include <vector>

#include "interlock/model/mesh.h"

namespace interlock::examples {

// The closed box [lo, hi] (size-3 points, lo < hi in every coordinate).
struct Box {
  Vector lo;
  Vector hi;
};

// Throws std::invalid_argument if the result is empty or not a manifold
// solid along some grid edge (two cells meeting only along that edge).
PartMesh rectilinear_part(const std::string& name, const std::vector<Box>& solids, const std::vector<Box>& holes = {});

}  // namespace interlock::examples

// Polygonal solids of revolution about the z axis, with exact vertices.
//
// Curved surfaces become polygons: a profile point (r, z) is placed at
// r * d + (0, 0, z) for each direction d of a fixed set of exact rational
// unit vectors. Every part built on the same directions and radii has
// exactly the same facet planes, so coaxial parts meant to touch do.
#pragma once

#include <string>
#include <vector>

#include "interlock/model/mesh.h"

namespace interlock::examples {

// Directions around the z axis, counter-clockwise: the points of the unit
// circle ((1 - t^2) / (1 + t^2), 2t / (1 + t^2)) for the given t = tan(angle
// / 2) in [0, 1) (increasing, starting at 0), then the same turned by 90,
// 180 and 270 degrees. All are exactly on the unit circle.
std::vector<Vector> circle_directions(const std::vector<Rational>& first_quadrant_tangents);

// The profile revolved about the z axis. `profile` is a simple polygon of
// (r, z) points (size 2, r >= 0), counter-clockwise with r to the right and
// z up; points with r = 0 lie on the axis. `directions` are ordered
// counter-clockwise; if `closed`, the solid goes all the way round,
// otherwise it is the sector from the first to the last direction, closed
// by the profile itself at both ends.
PartMesh revolved_part(const std::string& name, const std::vector<Vector>& profile,
                       const std::vector<Vector>& directions, bool closed = true);

}  // namespace interlock::examples

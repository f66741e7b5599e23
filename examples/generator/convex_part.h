// Convex parts defined by their planes, with exact vertices.
//
// Choosing the (rational) planes first and intersecting them keeps every
// contact exact: two parts meant to touch along a face share that plane
// exactly, whatever the vertices come out as.
#pragma once

#include <string>
#include <vector>

#include "interlock/model/mesh.h"

namespace interlock::examples {

// { x : normal . x <= offset }; normal points out of the part.
struct Plane {
  Vector normal;  // size 3, nonzero
  Rational offset;
};

// The plane through `point` with outward `normal`.
Plane plane_through(const Vector& point, const Vector& normal);

// The bounded intersection of the halfspaces as a mesh: one face per plane
// that meets the part in a polygon (counter-clockwise seen from outside),
// redundant planes dropped. Throws std::invalid_argument if the
// intersection is empty, unbounded or not full-dimensional.
PartMesh convex_part(const std::string& name, const std::vector<Plane>& planes);

// An axis-aligned box [lo, hi].
PartMesh box_part(const std::string& name, const Vector& lo, const Vector& hi);

// The prism over a convex polygon in the xy-plane (counter-clockwise,
// size-2 points) from z = z0 to z = z1 > z0.
PartMesh prism_part(const std::string& name, const std::vector<Vector>& polygon, const Rational& z0,
                    const Rational& z1);

// The prism over a simple polygon (convex or not; counter-clockwise,
// size-2 points) from z = z0 to z = z1 > z0.
PartMesh extruded_part(const std::string& name, const std::vector<Vector>& polygon, const Rational& z0,
                       const Rational& z1);

// Moves every vertex by `offset` (size 3).
PartMesh translated(PartMesh mesh, const Vector& offset);

// Maps every vertex x to `linear` x (a 3x3 rational matrix, e.g. a rotation
// by quarter turns or by a Pythagorean angle). Throws std::invalid_argument
// unless the determinant is positive, which keeps the faces' orientation.
PartMesh transformed(PartMesh mesh, const Matrix& linear);

}  // namespace interlock::examples

// The face-face contact areas of two solids, as convex pieces (internal).
//
// Where a face of one solid lies on a face of the other (same plane,
// opposite normals) and they overlap in area, the overlap is a union of
// convex polygons: the intersections of the faces' convex parts (a convex
// face is its own part; others are triangulated). contact_kinds joins the
// pieces that meet, so that an area with a hole is one region, not one per
// boundary loop.
#pragma once

#include <vector>

#include "exact3.h"
#include "solid.h"

namespace interlock {

// A convex polygon with positive area in one contact plane, counter-clockwise
// in the view that drops coordinate `drop_axis`; its vertices are 3-D points
// of the plane.
struct AreaPiece {
  int drop_axis = 2;
  std::vector<Vec3> corners;
};

// The pieces of the overlaps of a's faces on the plane { normal . x = offset }
// (normal outward from a) with b's faces on the same plane facing the other way.
std::vector<AreaPiece> contact_area_pieces(const Solid& a, const Solid& b, const Vec3& normal, const Rational& offset);

// The closed pieces share a point.
bool pieces_meet(const AreaPiece& p, const AreaPiece& q);

// The closed piece contains x, a point of its plane.
bool piece_contains(const AreaPiece& p, const Vec3& x);

}  // namespace interlock

// The local geometry of two touching solids at a point, and the first-order
// constraint it puts on their relative motion (internal).
//
// The local cone K(p) of a solid at a boundary point p is the set of
// directions x with p + e x in the solid for small e > 0. It is a union of
// cells of the arrangement of the planes (through p) of the faces that
// contain p; each cell lies wholly inside or outside. A cell is classified
// by the signed number of face sectors crossed by a path from it in a fixed
// generic direction: inside cells have exactly one more than outside cells
// (a winding number), which also checks the surface near p.
//
// For the moving solid A and the fixed solid B, moving A by t u overlaps
// int(B) near p iff u lies in the open cone int(K_B) - K_A, the union over
// pairs of convex cells (a, b) of int(K_B,b - K_A,a). The complement of one
// such open convex cone is the union of the closed halfspaces beyond its
// facets, so the allowed set at p is an intersection of unions of
// halfspaces: one halfspace when the cone is an open halfspace (a regular
// contact), several when p is on edges or vertices of both solids touching
// only along a line or at a point (a degenerate contact). If some cone is
// all of space the interiors overlap.
#pragma once

#include <optional>
#include <vector>

#include "exact3.h"
#include "solid.h"

namespace interlock {

struct LocalCone {
  // Closed convex cells { x : m . x >= 0 for every m } whose union is K(p),
  // with their generators (extreme rays and both directions of lines).
  struct Cell {
    std::vector<Vec3> inward;
    std::vector<Vec3> generators;
  };
  std::vector<Cell> cells;
  // K(p) is the halfspace { normal . x <= 0 }, normal outward: p lies inside
  // one face (or coplanar faces) of the solid.
  std::optional<Vec3> halfspace_normal;
};

// How the cells of the planes' arrangement are found: `shortcut` lists the
// sign patterns of up to three independent planes directly (the common
// edges and corners), `split` always splits plane by plane with emptiness
// tests (the general method, which the tests compare with the shortcut).
enum class CellSearch { shortcut, split };

// `faces` are the indices of the solid's faces that contain p.
// Throws MeshError if the faces around p do not bound a solid there.
LocalCone local_cone(const Solid& solid, const Vec3& p, const std::vector<std::size_t>& faces,
                     CellSearch search = CellSearch::shortcut);

// The allowed first-order velocities of the moving solid at p:
// every `regular` n gives n . u >= 0; each of `unions` gives "n . u >= 0 for
// some n in it". Normals point from the fixed solid into the moving one.
struct LocalConstraint {
  std::vector<Vec3> regular;
  std::vector<std::vector<Vec3>> unions;
  std::optional<Vec3> overlap;  // the interiors overlap: a direction into both
};

LocalConstraint local_constraint(const LocalCone& moving, const LocalCone& fixed);

}  // namespace interlock

// Exact first-order contact constraints of a voxel puzzle.
//
// Every part is a union of closed unit cubes (voxel_grid.h). For two parts A
// and B (A the one with the smaller index, always the MOVING part; B fixed)
// this module emits point-plane constraints `n . velocity(p) >= 0`, n pointing
// from B into A, whose conjunction is the set of first-order motions of A
// relative to B that do not make A penetrate B.
//
// 1. Cube pairs. Let a (of A) and b (of B) be cubes in cells c_a, c_b with
//    D = c_b - c_a. If some |D_k| >= 2 they are disjoint and stay so under
//    small motions. Otherwise D is in {-1,0,1}^3 \ {0} and, moving a by t u
//    (small t > 0), per axis k the interval [a_k + t u_k, a_k + 1 + t u_k]
//    meets the open interval (b_k, b_k + 1)
//      always          if D_k = 0,
//      iff u_k > 0     if D_k = +1 (b_k = a_k + 1),
//      iff u_k < 0     if D_k = -1,
//    i.e. iff u_k D_k > 0. A box meets an open box iff it does on every axis,
//    so the translated cube overlaps int(b) iff u_k D_k > 0 for EVERY axis with
//    D_k != 0, and the allowed set of the cube pair is the UNION over the
//    axes with D_k != 0 of the halfspaces u_k D_k <= 0, written
//    n_k . u >= 0 with n_k = -D_k e_k. One halfspace for face neighbours
//    (one nonzero D_k), a union of two for edge neighbours, of three for
//    vertex neighbours.
// 2. Parts. A + t u overlaps int(B) iff int(A + t u) meets int(B) (A is the
//    closure of its interior and int(B) is open), iff some cube pair's
//    interiors meet (the cube interiors fill int(A), int(B) up to a null
//    set). So the allowed set of the part pair is the intersection of the
//    allowed sets of its touching cube pairs: the cube-pair analysis is exact.
//    Under a rigid motion the first-order model applies the same reasoning at
//    every contact point p to the point velocity v + w x p (local cones of A
//    and B at p are unions of the cubes' cones), so the allowed set is the
//    intersection, over touching cube pairs and points p of their common
//    face / edge / vertex, of "some n_k . velocity(p) >= 0".
// 3. Face neighbours (regular contacts). The constraint n . velocity(p) >= 0
//    is affine in p, so it holds on a set iff it holds on the vertices of the
//    set's convex hull. Per (pair, normal n, plane x_k = const) the common
//    squares of all face-neighbour cube pairs are gathered and only the
//    vertices of the 2-D convex hull of their corners are emitted (exact
//    integer coordinates, collinear points removed) -- the same constraint
//    for translations and rigid motions, with far fewer rows. Disconnected
//    regions on one plane give one hull.
// 4. Degenerate neighbours (union contacts).
//    - Vertex neighbours, common point p: one UnionContact with the
//      alternatives {n_k at p} for the three axes. Exact for translations and
//      (first order) rigid motions: there is only one point.
//    - Edge neighbours, common segment pq: the exact rigid-motion set
//      "for all s in [0,1] some n_k . velocity(p + s (q - p)) >= 0" is not
//      polyhedral, so it is bounded:
//        ContactBound::outer -> two UnionContacts, {n_k at p} and {n_k at q}
//          (required only at the endpoints: a SUPERSET of the allowed set);
//        ContactBound::inner -> one UnionContact with the alternatives
//          {n_k at p AND n_k at q} (one plane for the whole segment: a
//          SUBSET).
//      Under translation the velocity is the same at every point, so both
//      bounds equal the exact allowed set.
// 5. Dropping, only with proof. An alternative (a conjunction of point-plane
//    constraints) is implied by the regular contacts of the same pair when
//    every one of its point-planes (p, n) is: the pair has regular contacts
//    with exactly that normal on the plane through p perpendicular to n, and
//    p lies in the (closed) convex hull of their points. Then p is a convex
//    combination of those points and n . velocity(p) >= 0 follows for every
//    rigid motion (velocity is affine in the point), a fortiori for every
//    translation. A union contact with an implied alternative is implied and
//    dropped (this is stronger than needed for translations, where any
//    regular contact with the same normal would do; using the rigid rule for
//    both keeps one output valid for both motions). Example: an L-shaped A
//    touching B along a face and diagonally along an edge of that face.
//    Further, alternatives of a union that contain another alternative are
//    removed (X or (X and Y) = X), identical union contacts of a pair are
//    merged, and a union contact U2 is dropped when another union contact
//    U1 of the same pair implies it syntactically (every alternative of U1
//    contains some alternative of U2 as a subset of its point-planes).
// 6. Parts that share no face, edge or vertex get no constraints; cubes of
//    the same part never produce any. Output is deterministic: regular
//    contacts by (moving, fixed, normal axis, normal sign, plane), each hull
//    counter-clockwise from its lexicographically smallest vertex (in the
//    plane's two other coordinates, in axis order); union contacts sorted by
//    (moving, fixed, alternatives).
// All coordinates are integers (cell corners), exact as Rationals.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "interlock/model/contact_analysis.h"
#include "interlock/model/contact_set.h"
#include "interlock/model/voxel_grid.h"

namespace interlock {

using GridPoint = std::array<long long, 3>;

enum class DegenerateKind { vertex, edge };

// One degenerate cube pair behind a union contact.
struct DegenerateSource {
  DegenerateKind kind = DegenerateKind::vertex;
  GridPoint moving_cell{};  // the cube of the moving part (cell coordinates)
  GridPoint fixed_cell{};   // the cube of the fixed part
  GridPoint p{};            // the common vertex, or the first end of the common edge
  GridPoint q{};            // the second end of the edge (== p for a vertex)
  // The points the union contact's constraints sit at: {p} for a vertex,
  // the one endpoint for an edge under the outer bound, {p, q} for an edge
  // under the inner bound.
  std::vector<GridPoint> union_points;
};

struct UnionContactInfo {
  // Every degenerate cube pair whose (bounded) constraint is exactly this
  // union contact (several when identical ones were merged).
  std::vector<DegenerateSource> sources;
  // Some source is an edge: under rigid motion this union contact is part
  // of a bound (outer or inner), not of the exact allowed set.
  bool from_segment = false;
};

struct VoxelContactStats {
  std::size_t face_pairs = 0;        // face-neighbour cube pairs of different parts
  std::size_t edge_pairs = 0;        // edge-neighbour cube pairs
  std::size_t vertex_pairs = 0;      // vertex-neighbour cube pairs
  std::size_t implied_unions = 0;    // union contacts dropped: implied by the pair's regular contacts
  std::size_t merged_unions = 0;     // union contacts merged into an identical one
  std::size_t dominated_unions = 0;  // union contacts dropped: implied by another union contact
};

struct VoxelContacts {
  ContactSet assembly;                       // ambient 3, parts = grid.ids
  std::vector<UnionContactInfo> union_info;  // parallel to assembly.union_contacts
  VoxelContactStats stats;
};

// Throws std::invalid_argument if the grid is inconsistent (cells.size() !=
// nx * ny * nz, or a cell value > ids.size()).
VoxelContacts voxel_contacts(const VoxelGrid& grid, ContactBound bound);

// The assembly alone.
ContactSet voxel_assembly(const VoxelGrid& grid, ContactBound bound);

// The same as a ContactAnalysis (for `interlock solve` and `contacts`); its
// union notes have one place per source, the cells included.
ContactAnalysis voxel_analysis(const VoxelGrid& grid, ContactBound bound);

}  // namespace interlock

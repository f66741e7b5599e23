// Exact first-order contact constraints between polyhedral parts.
//
// Each part is a closed polygon mesh (mesh.h) with exact coordinates; parts
// may be non-convex, touch along several regions, and have T-junctions,
// repeated vertices or collinear face vertices. For parts A (moving, the
// smaller index) and B (fixed), every point p of bd(A) /\ bd(B) restricts the
// point velocity u(p) of A relative to B to the complement of the open cone
// int(K_B(p)) - K_A(p) (K = local cones). The analysis
//   1. finds bd(A) /\ bd(B) on edges: edges of each part against faces of the
//      other (a broad phase on boxes, then exact intersections), splits it
//      into points and open segments with constant local cones;
//   2. computes the local cones as unions of convex cells of the planes
//      through p, and the allowed set as an intersection of unions of
//      halfspaces (regular: one halfspace; degenerate: a union), exactly;
//   3. emits regular rows, per contact plane, only at the vertices of the
//      2-D convex hull of their points (the constraint is affine in p, and a
//      face-face area region is the hull of its vertices), and union
//      contacts at points; for a segment with a union, the outer bound
//      (union at each endpoint) or the inner bound (one plane for the whole
//      segment), which agree for translations;
//   4. drops a union contact only when one of its alternatives is implied by
//      the regular rows (each of its point-planes lies in the hull of rows
//      with the same normal on the same plane).
// Parts whose interiors overlap raise ContactError naming both and a point
// inside both; so do meshes that do not bound a solid.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "interlock/model/contact_analysis.h"
#include "interlock/model/mesh.h"

namespace interlock {

// Input that cannot be analysed: overlapping parts, a mesh that is not a
// closed, consistently oriented, planar-faced surface. what() is one line;
// point() is the exact point it names (a point inside both parts, where a
// face crosses itself), empty if none.
class ContactError : public std::runtime_error {
 public:
  explicit ContactError(const std::string& what, Vector point = {})
      : std::runtime_error(what), point_(std::move(point)) {}
  const Vector& point() const { return point_; }

 private:
  Vector point_;
};

struct PolyhedralContactOptions {
  ContactBound bound = ContactBound::outer;
  // Called after each pair of parts whose boxes overlap: (done, total).
  std::function<void(std::size_t, std::size_t)> progress;
};

ContactAnalysis polyhedral_contacts(const std::vector<PartMesh>& parts, const PolyhedralContactOptions& options);

}  // namespace interlock

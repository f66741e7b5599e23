#include "boundary_intersection.h"

#include <algorithm>
#include <set>

#include "broad_phase.h"
#include "plane_view.h"

namespace interlock {
namespace {

using PointSet = std::set<Vec3, Vec3Less>;

struct Pieces {
  PointSet points;
  std::vector<std::array<Vec3, 2>> segments;
};

// The boxes of the segments [a, b] and [u, w] meet (comparisons only).
bool boxes_meet(const Vec3& a, const Vec3& b, const Vec3& u, const Vec3& w) {
  for (int k = 0; k < 3; ++k) {
    const Rational& lo1 = a[k] < b[k] ? a[k] : b[k];
    const Rational& hi1 = a[k] < b[k] ? b[k] : a[k];
    const Rational& lo2 = u[k] < w[k] ? u[k] : w[k];
    const Rational& hi2 = u[k] < w[k] ? w[k] : u[k];
    if (hi1 < lo2 || hi2 < lo1) return false;
  }
  return true;
}

// The edge [a, b] lies in face f's plane: its parts inside the closed face.
// The cuts are kept as points, ordered along the edge by a coordinate that
// varies on it: the usual cuts are face vertices on the edge's line, found
// without any arithmetic.
void clip_coplanar(const Solid& solid, const SolidFace& f, const Solid& edges_of, std::size_t ia, std::size_t ib,
                   Pieces& out) {
  const Vec3& a = edges_of.vertices[ia];
  const Vec3& b = edges_of.vertices[ib];
  int axis = 0;
  while (a[axis] == b[axis]) ++axis;
  const bool increasing = a[axis] < b[axis];
  const auto ahead_of = [&](const Vec3& x, const Vec3& y) {
    return increasing ? y[axis] < x[axis] : x[axis] < y[axis];
  };
  const auto strictly_inside = [&](const Vec3& x) { return ahead_of(x, a) && ahead_of(b, x); };
  const Point2 pa = project(a, edges_of.approx_vertices[ia], edges_of.exact_vertices[ia], f.drop_axis);
  const Point2 pb = project(b, edges_of.approx_vertices[ib], edges_of.exact_vertices[ib], f.drop_axis);
  std::vector<Vec3> cuts{a, b};
  for (std::size_t i = 0; i < f.loop.size(); ++i) {
    const std::size_t iu = f.loop[i], iw = f.loop[(i + 1) % f.loop.size()];
    const Vec3& u = solid.vertices[iu];
    const Vec3& w = solid.vertices[iw];
    if (!boxes_meet(a, b, u, w)) continue;
    const Point2 pu = project(u, solid.approx_vertices[iu], solid.exact_vertices[iu], f.drop_axis);
    const Point2 pw = project(w, solid.approx_vertices[iw], solid.exact_vertices[iw], f.drop_axis);
    const int side_u = turn_sign(pa, pb, pu), side_w = turn_sign(pa, pb, pw);
    if (side_u == 0 && side_w == 0) {  // collinear: the edge's ends cut [a, b]
      for (const Vec3* end : {&u, &w})
        if (strictly_inside(*end)) cuts.push_back(*end);
      continue;
    }
    if (side_u * side_w > 0 || turn_sign(pu, pw, pa) * turn_sign(pu, pw, pb) > 0) continue;
    // The segments cross (or touch) at one point: a + (t / length) d on the
    // face edge, inside [a, b] iff 0 < t < length.
    const Vec3 d = b - a, e = w - u;
    const Vec3 n = cross(d, e);
    const Rational t = dot(cross(u - a, e), n), length = dot(n, n);
    if (t.sign() > 0 && t < length) cuts.push_back(a + (t / length) * d);
  }
  std::sort(cuts.begin(), cuts.end(), [&](const Vec3& x, const Vec3& y) { return ahead_of(y, x); });
  cuts.erase(std::unique(cuts.begin(), cuts.end(), [&](const Vec3& x, const Vec3& y) { return x[axis] == y[axis]; }),
             cuts.end());
  std::vector<bool> piece_inside(cuts.size() - 1);
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k)
    piece_inside[k] = face_contains(solid, f, Rational(1, 2) * (cuts[k] + cuts[k + 1]));
  for (std::size_t k = 0; k < cuts.size(); ++k) {
    const bool before = k > 0 && piece_inside[k - 1], after = k + 1 < cuts.size() && piece_inside[k];
    // The first and last cuts are a and b, whose views are at hand.
    const bool on_face = before || after ||
                         (k == 0                 ? face_contains(solid, f, a, pa)
                          : k + 1 == cuts.size() ? face_contains(solid, f, b, pb)
                                                 : face_contains(solid, f, cuts[k]));
    if (on_face) out.points.insert(cuts[k]);
    if (after) out.segments.push_back({cuts[k], cuts[k + 1]});
  }
}

// Edges of `edges_of` against faces of `faces_of`.
void edges_against_faces(const Solid& edges_of, const Solid& faces_of, Pieces& out) {
  for (const auto& [e, fi] : overlapping_pairs(edges_of.edge_boxes, faces_of.face_boxes)) {
    const Vec3& a = edges_of.vertices[edges_of.edges[e][0]];
    const Vec3& b = edges_of.vertices[edges_of.edges[e][1]];
    const SolidFace& f = faces_of.faces[fi];
    const int side_a = plane_side(f, edges_of, edges_of.edges[e][0]);
    const int side_b = plane_side(f, edges_of, edges_of.edges[e][1]);
    if (side_a * side_b > 0) continue;
    if (side_a == 0 && side_b == 0) {
      clip_coplanar(faces_of, f, edges_of, edges_of.edges[e][0], edges_of.edges[e][1], out);
      continue;
    }
    // An end on the plane is the meeting point (common: edges ending on a
    // face); else the crossing strictly between the ends.
    if (side_a == 0 || side_b == 0) {
      const Vec3& end = side_a == 0 ? a : b;
      if (face_contains(faces_of, f, end)) out.points.insert(end);
      continue;
    }
    const Rational da = dot(f.normal, a) - f.offset, db = dot(f.normal, b) - f.offset;
    const Vec3 p = a + (da / (da - db)) * (b - a);
    if (face_contains(faces_of, f, p)) out.points.insert(p);
  }
}

}  // namespace

BoundaryIntersection boundary_intersection(const Solid& a, const Solid& b) {
  Pieces pieces;
  edges_against_faces(a, b, pieces);
  edges_against_faces(b, a, pieces);
  BoundaryIntersection out;
  out.points.assign(pieces.points.begin(), pieces.points.end());
  // Split the segments at every point on them, so that the local cones are
  // constant inside each piece.
  std::set<std::array<Vec3, 2>, bool (*)(const std::array<Vec3, 2>&, const std::array<Vec3, 2>&)> segments(
      [](const std::array<Vec3, 2>& x, const std::array<Vec3, 2>& y) {
        if (lex_less(x[0], y[0])) return true;
        if (lex_less(y[0], x[0])) return false;
        return lex_less(x[1], y[1]);
      });
  for (std::array<Vec3, 2> s : pieces.segments) {
    if (lex_less(s[1], s[0])) std::swap(s[0], s[1]);
    const Vec3 d = s[1] - s[0];
    // Points inside the segment lie strictly between its ends in
    // lexicographic order, which is monotone along a line: the ones on its
    // line come in order along it.
    const Vec3* from = &s[0];
    for (auto it = pieces.points.upper_bound(s[0]); it != pieces.points.end() && lex_less(*it, s[1]); ++it) {
      if (!is_zero(cross(*it - s[0], d))) continue;
      segments.insert({*from, *it});
      from = &*it;
    }
    segments.insert({*from, s[1]});
  }
  out.segments.assign(segments.begin(), segments.end());
  return out;
}

}  // namespace interlock

#include "contact_areas.h"

#include <algorithm>

#include "interlock/contact/polyhedral_contacts.h"
#include "plane_view.h"
#include "triangulate.h"

namespace interlock {
namespace {

int turn_in_view(const Vec3& o, const Vec3& a, const Vec3& b, int drop_axis) {
  return turn_sign(project(o, drop_axis), project(a, drop_axis), project(b, drop_axis));
}

Rational turn_value(const Vec3& o, const Vec3& a, const Vec3& b, int drop_axis) {
  const int u = (drop_axis + 1) % 3, v = (drop_axis + 2) % 3;
  return (a[u] - o[u]) * (b[v] - o[v]) - (a[v] - o[v]) * (b[u] - o[u]);
}

int area_sign(const std::vector<Vec3>& polygon, int drop_axis) {
  Rational twice_area;
  for (std::size_t i = 1; i + 1 < polygon.size(); ++i)
    twice_area += turn_value(polygon[0], polygon[i], polygon[i + 1], drop_axis);
  return twice_area.sign();
}

bool is_convex(const std::vector<Vec3>& polygon, int drop_axis) {
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i)
    if (turn_in_view(polygon[i], polygon[(i + 1) % n], polygon[(i + 2) % n], drop_axis) < 0) return false;
  return true;
}

// The face as convex polygons, counter-clockwise in the view.
std::vector<std::vector<Vec3>> convex_parts(const Solid& solid, const SolidFace& face, int drop_axis) {
  std::vector<Vec3> loop;
  for (std::size_t v : face.loop) loop.push_back(solid.vertices[v]);
  if (area_sign(loop, drop_axis) < 0) std::reverse(loop.begin(), loop.end());
  if (is_convex(loop, drop_axis)) return {loop};
  std::vector<std::vector<Vec3>> parts;
  const std::optional<std::vector<std::array<std::size_t, 3>>> triangles = triangulate_face(solid.vertices, face.loop);
  if (!triangles)
    throw ContactError("part \"" + solid.name + "\" (" + solid.source + "): a face is not a simple polygon");
  for (const std::array<std::size_t, 3>& t : *triangles) {
    std::vector<Vec3> triangle{solid.vertices[t[0]], solid.vertices[t[1]], solid.vertices[t[2]]};
    if (area_sign(triangle, drop_axis) < 0) std::swap(triangle[1], triangle[2]);
    parts.push_back(std::move(triangle));
  }
  return parts;
}

// Sutherland-Hodgman with closed half-planes: the convex polygon `subject`
// intersected with the convex polygon `clipper` (both counter-clockwise).
std::vector<Vec3> clip(std::vector<Vec3> subject, const std::vector<Vec3>& clipper, int drop_axis) {
  for (std::size_t e = 0; e < clipper.size() && !subject.empty(); ++e) {
    const Vec3& a = clipper[e];
    const Vec3& b = clipper[(e + 1) % clipper.size()];
    std::vector<Vec3> kept;
    for (std::size_t i = 0; i < subject.size(); ++i) {
      const Vec3& p = subject[i];
      const Vec3& q = subject[(i + 1) % subject.size()];
      const int sp = turn_in_view(a, b, p, drop_axis), sq = turn_in_view(a, b, q, drop_axis);
      if (sp >= 0) kept.push_back(p);
      if (sp * sq < 0) {
        const Rational tp = turn_value(a, b, p, drop_axis), tq = turn_value(a, b, q, drop_axis);
        kept.push_back(p + (tp / (tp - tq)) * (q - p));
      }
    }
    subject = std::move(kept);
  }
  return subject;
}

// Some edge line of p has all of q strictly outside.
bool separated_by_an_edge_of(const AreaPiece& p, const AreaPiece& q) {
  const std::size_t n = p.corners.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& a = p.corners[i];
    const Vec3& b = p.corners[(i + 1) % n];
    if (a == b) continue;
    if (std::all_of(q.corners.begin(), q.corners.end(),
                    [&](const Vec3& x) { return turn_in_view(a, b, x, p.drop_axis) < 0; }))
      return true;
  }
  return false;
}

bool boxes_overlap(const SolidFace& f, const SolidFace& g) {
  for (int k = 0; k < 3; ++k)
    if (f.box_hi[k] < g.box_lo[k] || g.box_hi[k] < f.box_lo[k]) return false;
  return true;
}

}  // namespace

std::vector<AreaPiece> contact_area_pieces(const Solid& a, const Solid& b, const Vec3& normal, const Rational& offset) {
  int drop_axis = 0;
  for (int k = 1; k < 3; ++k)
    if (normal[k].abs() > normal[drop_axis].abs()) drop_axis = k;
  const Vec3 opposite = -normal;
  const Rational opposite_offset = -offset;
  std::vector<AreaPiece> pieces;
  for (const SolidFace& f : a.faces) {
    if (f.normal != normal || f.offset != offset) continue;
    for (const SolidFace& g : b.faces) {
      if (g.normal != opposite || g.offset != opposite_offset || !boxes_overlap(f, g)) continue;
      for (const std::vector<Vec3>& part_f : convex_parts(a, f, drop_axis))
        for (const std::vector<Vec3>& part_g : convex_parts(b, g, drop_axis)) {
          std::vector<Vec3> overlap = clip(part_f, part_g, drop_axis);
          if (overlap.size() >= 3 && area_sign(overlap, drop_axis) > 0)
            pieces.push_back({drop_axis, std::move(overlap)});
        }
    }
  }
  return pieces;
}

// Convex polygons are disjoint iff an edge line of one separates them.
bool pieces_meet(const AreaPiece& p, const AreaPiece& q) {
  return !separated_by_an_edge_of(p, q) && !separated_by_an_edge_of(q, p);
}

bool piece_contains(const AreaPiece& p, const Vec3& x) {
  const std::size_t n = p.corners.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& a = p.corners[i];
    const Vec3& b = p.corners[(i + 1) % n];
    if (a != b && turn_in_view(a, b, x, p.drop_axis) < 0) return false;
  }
  return true;
}

}  // namespace interlock

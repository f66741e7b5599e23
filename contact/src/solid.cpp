#include "solid.h"

#include "plane_view.h"

#include <cmath>

#include <algorithm>
#include <map>
#include <set>

namespace interlock {
namespace {

bool between(const Rational& x, const Rational& a, const Rational& b) {
  return a <= b ? a <= x && x <= b : b <= x && x <= a;
}

// p on the closed segment [a, b] (2-D): in its box and on its line.
bool on_segment(const Point2& p, const Point2& a, const Point2& b) {
  return between(p.u, a.u, b.u) && between(p.v, a.v, b.v) && turn_sign(a, b, p) == 0;
}

// The 2-D view of f's i-th loop vertex (cyclically).
Point2 loop_point(const Solid& solid, const SolidFace& f, std::size_t i) {
  const std::size_t v = f.loop[i % f.loop.size()];
  return project(solid.vertices[v], solid.approx_vertices[v], solid.exact_vertices[v], f.drop_axis);
}

bool on_face_boundary(const Solid& solid, const SolidFace& f, const Vec3& p) {
  const Point2 q = project(p, f.drop_axis);
  for (std::size_t i = 0; i < f.loop.size(); ++i)
    if (on_segment(q, loop_point(solid, f, i), loop_point(solid, f, i + 1))) return true;
  return false;
}

bool in_box(const SolidFace& f, const Vec3& p) {
  for (int k = 0; k < 3; ++k)
    if (p[k] < f.box_lo[k] || p[k] > f.box_hi[k]) return false;
  return true;
}

// q, in f's plane's view, lies in the closed polygon f.
bool polygon_contains(const Solid& solid, const SolidFace& f, const Point2& q) {
  bool inside = false;
  for (std::size_t i = 0; i < f.loop.size(); ++i) {
    const Point2 a = loop_point(solid, f, i), b = loop_point(solid, f, i + 1);
    if (on_segment(q, a, b)) return true;
    // Half-open rule on v: a vertex on the ray's line is counted once.
    if ((a.v > q.v) != (b.v > q.v)) {
      const int side = turn_sign(a, b, q);  // > 0: q left of a->b
      if ((side > 0) == (b.v > a.v)) inside = !inside;
    }
  }
  return inside;
}

std::string face_name(const std::string& part, const std::string& source, std::size_t f) {
  return "part \"" + part + "\" (" + source + "): face " + std::to_string(f + 1);
}

std::string face_name(const Solid& solid, std::size_t f) { return face_name(solid.name, solid.source, f); }

// Twice the signed area of the triangle o, a, b in a 2-D view.
Rational area2(const Point2& o, const Point2& a, const Point2& b) {
  return (a.u - o.u) * (b.v - o.v) - (a.v - o.v) * (b.u - o.u);
}

// Two edges of a face loop that cross at a point inside both (a bowtie).
struct Crossing {
  std::size_t first, second;  // edge i runs from loop[i] to the next vertex
  Vec3 at;
};

// The first crossing of non-adjacent edges of a planar loop, viewed along
// drop_axis (not parallel to its plane). Edges that only touch or overlap
// along a line are no crossing: a loop around a hole through a bridge edge
// (traversed once each way) is a valid face.
std::optional<Crossing> first_crossing(const std::vector<Vec3>& points, const std::vector<std::size_t>& loop,
                                       int drop_axis) {
  const std::size_t m = loop.size();
  const auto at = [&](std::size_t i) { return project(points[loop[i % m]], drop_axis); };
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = i + 2; j < m; ++j) {
      if (i == 0 && j == m - 1) continue;  // adjacent through vertex 0
      const Point2 a = at(i), b = at(i + 1), c = at(j), d = at(j + 1);
      if (turn_sign(a, b, c) * turn_sign(a, b, d) >= 0 || turn_sign(c, d, a) * turn_sign(c, d, b) >= 0) continue;
      const Rational cda = area2(c, d, a), t = cda / (cda - area2(c, d, b));  // where ab meets cd's line
      const Vec3& from = points[loop[i]];
      return Crossing{i, j, from + t * (points[loop[(i + 1) % m]] - from)};
    }
  return std::nullopt;
}

[[noreturn]] void throw_crossing(const std::string& face, const Crossing& c) {
  throw MeshError(face + " intersects itself (its edges " + std::to_string(c.first + 1) + " and " +
                      std::to_string(c.second + 1) + " cross at " + to_decimal_text(c.at) + ")",
                  c.at);
}

// A loop of zero area is left out unless it is a bowtie in a plane: two
// triangles of opposite orientation and equal area, which no export means.
void check_zero_area_loop(const PartMesh& mesh, std::size_t f, const std::vector<Vec3>& points,
                          const std::vector<std::size_t>& loop) {
  for (std::size_t k = 2; k < loop.size(); ++k) {
    const Vec3 normal = cross(points[loop[1]] - points[loop[0]], points[loop[k]] - points[loop[0]]);
    if (is_zero(normal)) continue;
    for (const std::size_t v : loop)
      if (dot(normal, points[v] - points[loop[0]]) != 0) return;  // not planar: reported as such elsewhere
    int axis = 0;
    for (int i = 1; i < 3; ++i)
      if (normal[i].abs() > normal[axis].abs()) axis = i;
    if (const std::optional<Crossing> c = first_crossing(points, loop, axis))
      throw_crossing(face_name(mesh.name, mesh.source, f), *c);
    return;
  }
}

// Along every line the directed edges must cancel: a closed, consistently
// oriented surface crosses each edge once in each direction, however its
// edges are split (T-junctions).
// Returns the real edges: face edges (as vertex pairs) along which the
// surface bends somewhere. An edge whose every piece lies only on faces of
// one plane and orientation (a triangulation's diagonal, a split of a flat
// face) is inside the solid's flat boundary: its points have a halfspace as
// local cone, so contacts on it are found through the real edges around.
std::vector<std::array<std::size_t, 2>> check_closed(const Solid& solid) {
  struct Directed {
    Rational from, to;  // positions along the line
    std::size_t face;
    std::array<std::size_t, 2> vertices;  // smaller index first
  };
  std::map<std::pair<Vec3, Vec3>, std::vector<Directed>,
           bool (*)(const std::pair<Vec3, Vec3>&, const std::pair<Vec3, Vec3>&)>
      lines([](const std::pair<Vec3, Vec3>& a, const std::pair<Vec3, Vec3>& b) {
        if (lex_less(a.first, b.first)) return true;
        if (lex_less(b.first, a.first)) return false;
        return lex_less(a.second, b.second);
      });
  for (std::size_t f = 0; f < solid.faces.size(); ++f) {
    const std::vector<std::size_t>& loop = solid.faces[f].loop;
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const Vec3& a = solid.vertices[loop[i]];
      const Vec3& b = solid.vertices[loop[(i + 1) % loop.size()]];
      Vec3 dir = primitive(b - a);
      for (int k = 0; k < 3; ++k)
        if (!dir[k].is_zero()) {
          if (dir[k].sign() < 0) dir = -dir;
          break;
        }
      // The line's point closest to the origin identifies it.
      const Rational t = dot(a, dir) / dot(dir, dir);
      const Vec3 foot = a - t * dir;
      const std::size_t u = loop[i], w = loop[(i + 1) % loop.size()];
      lines[{dir, foot}].push_back({dot(a, dir), dot(b, dir), f, {std::min(u, w), std::max(u, w)}});
    }
  }
  std::set<std::array<std::size_t, 2>> real;
  for (const auto& [line, edges] : lines) {
    std::map<Rational, int, bool (*)(const Rational&, const Rational&)> change(
        [](const Rational& a, const Rational& b) { return a < b; });
    for (const Directed& e : edges) {
      const int s = e.from < e.to ? 1 : -1;
      change[std::min(e.from, e.to)] += s;
      change[std::max(e.from, e.to)] -= s;
    }
    int coverage = 0;
    for (const auto& [position, delta] : change) {
      coverage += delta;
      if (coverage != 0) {
        const Directed* culprit = &edges.front();
        for (const Directed& e : edges)
          if (std::min(e.from, e.to) <= position && position < std::max(e.from, e.to)) culprit = &e;
        const Vec3 at = line.second + (position / dot(line.first, line.first)) * line.first;
        throw MeshError(face_name(solid, culprit->face) +
                        ": the surface is not closed and consistently oriented: the edge through " + to_text(at) +
                        " along " + to_text(line.first) + " is not matched by an opposite edge of a neighbouring face");
      }
    }
    // Between consecutive positions, the faces whose edges cover the piece.
    std::vector<Rational> cuts;
    for (const auto& [position, delta] : change) cuts.push_back(position);
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
      std::vector<const Directed*> covering;
      for (const Directed& e : edges)
        if (std::min(e.from, e.to) <= cuts[k] && cuts[k + 1] <= std::max(e.from, e.to)) covering.push_back(&e);
      const bool flat = std::all_of(covering.begin(), covering.end(), [&](const Directed* e) {
        return solid.faces[e->face].normal == solid.faces[covering.front()->face].normal;
      });
      if (!flat)
        for (const Directed* e : covering) real.insert(e->vertices);
    }
  }
  return {real.begin(), real.end()};
}

// Sign of f.normal . x - f.offset for exact doubles when every double
// operation is exact, which certifies zero too (a vertex on the plane).
// Inputs are zero or within [2^-200, 2^200], so no step over- or
// underflows (lowest bits at 2^-504 or above, magnitudes below 2^403).
std::optional<int> error_free_plane_side(const SolidFace& f, const std::array<double, 3>& x) {
  const auto in_range = [](double y) { return y == 0 || (std::fabs(y) >= 0x1p-200 && std::fabs(y) <= 0x1p200); };
  if (!in_range(f.approx_offset)) return std::nullopt;
  double value = -f.approx_offset;
  for (int k = 0; k < 3; ++k) {
    double product;
    if (!in_range(f.approx_normal[k]) || !in_range(x[k]) || !exact_product(f.approx_normal[k], x[k], product) ||
        !exact_difference(value, -product, value))
      return std::nullopt;
  }
  return (value > 0) - (value < 0);
}

}  // namespace

MergedMesh merge_equal_vertices(const PartMesh& mesh) {
  const std::string part = "part \"" + mesh.name + "\" (" + mesh.source + ")";
  MergedMesh out;
  std::map<Vec3, std::size_t, Vec3Less> index_of;
  std::vector<std::size_t> merged(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Vec3& p = mesh.vertices[i];
    const auto [it, added] = index_of.emplace(p, out.points.size());
    if (added) {
      out.points.push_back(p);
      out.input_vertex.push_back(i);
    }
    merged[i] = it->second;
  }
  out.merged_vertices = mesh.vertices.size() - out.points.size();
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    std::vector<std::size_t> loop;
    for (const std::size_t v : mesh.faces[f]) {
      if (v >= merged.size()) throw MeshError(part + ": face " + std::to_string(f + 1) + ": vertex index out of range");
      if (loop.empty() || loop.back() != merged[v]) loop.push_back(merged[v]);
    }
    while (loop.size() > 1 && loop.front() == loop.back()) loop.pop_back();
    if (loop.size() < 3 || is_zero(newell_normal(out.points, loop))) {
      check_zero_area_loop(mesh, f, out.points, loop);
      ++out.dropped_faces;
      continue;
    }
    out.loops.push_back(std::move(loop));
    out.input_face.push_back(f);
  }
  return out;
}

Vec3 newell_normal(const std::vector<Vec3>& points, const std::vector<std::size_t>& loop) {
  Vec3 normal{Rational(0), Rational(0), Rational(0)};
  for (std::size_t i = 0; i < loop.size(); ++i)
    normal = normal + cross(points[loop[i]], points[loop[(i + 1) % loop.size()]]);
  return normal;
}

namespace {

void grow(Vec3& lo, Vec3& hi, const Vec3& p) {
  for (int k = 0; k < 3; ++k) {
    if (p[k] < lo[k]) lo[k] = p[k];
    if (p[k] > hi[k]) hi[k] = p[k];
  }
}

// The merged mesh's faces, each checked planar, with its plane and view.
void add_faces(Solid& solid, MergedMesh merged) {
  for (std::size_t i = 0; i < merged.loops.size(); ++i) {
    std::vector<std::size_t>& loop = merged.loops[i];
    SolidFace face;
    face.normal = primitive(newell_normal(solid.vertices, loop));
    face.offset = dot(face.normal, solid.vertices[loop[0]]);
    for (const std::size_t v : loop)
      if (dot(face.normal, solid.vertices[v]) != face.offset)
        throw MeshError(face_name(solid, merged.input_face[i]) + ": not planar (vertex " + to_text(solid.vertices[v]) +
                        " is off the plane of the others)");
    face.drop_axis = 0;
    for (int k = 1; k < 3; ++k)
      if (face.normal[k].abs() > face.normal[face.drop_axis].abs()) face.drop_axis = k;
    if (const std::optional<Crossing> c = first_crossing(solid.vertices, loop, face.drop_axis))
      throw_crossing(face_name(solid, merged.input_face[i]), *c);
    face.loop = std::move(loop);
    solid.faces.push_back(std::move(face));
  }
}

// Outward normals: a surface enclosing negative volume is flipped.
void orient_outward(Solid& solid) {
  Rational volume6;
  for (const SolidFace& face : solid.faces)
    for (std::size_t i = 1; i + 1 < face.loop.size(); ++i)
      volume6 +=
          dot(solid.vertices[face.loop[0]], cross(solid.vertices[face.loop[i]], solid.vertices[face.loop[i + 1]]));
  if (volume6.is_zero()) throw MeshError("part \"" + solid.name + "\" (" + solid.source + "): encloses no volume");
  if (volume6.sign() > 0) return;
  for (SolidFace& face : solid.faces) {
    std::reverse(face.loop.begin(), face.loop.end());
    face.normal = -face.normal;
    face.offset = -face.offset;
  }
  solid.notes.push_back(Note::on_part(Note::Kind::flipped_faces, solid.name));
}

// Boxes (exact and outward-rounded doubles) and the double filters.
void add_boxes_and_doubles(Solid& solid) {
  for (SolidFace& face : solid.faces) {
    face.box_lo = face.box_hi = solid.vertices[face.loop[0]];
    for (const std::size_t v : face.loop) grow(face.box_lo, face.box_hi, solid.vertices[v]);
    solid.face_boxes.push_back(outer_box(face.box_lo, face.box_hi));
    for (int k = 0; k < 3; ++k) face.approx_normal[k] = face.normal[k].to_double();
    face.approx_offset = face.offset.to_double();
    face.exact_doubles = doubles_of(face.normal).exact && std::isfinite(face.approx_offset) &&
                         Rational::from_double(face.approx_offset) == face.offset;
  }
  for (const Vec3& p : solid.vertices) {
    const Doubles3 doubles = doubles_of(p);
    solid.approx_vertices.push_back(doubles.approx);
    solid.exact_vertices.push_back(doubles.exact);
  }
  for (const auto& [i, j] : solid.edges) {
    Vec3 lo = solid.vertices[i], hi = solid.vertices[i];
    grow(lo, hi, solid.vertices[j]);
    solid.edge_boxes.push_back(outer_box(lo, hi));
  }
  solid.box_lo = solid.faces[0].box_lo;
  solid.box_hi = solid.faces[0].box_hi;
  for (const SolidFace& face : solid.faces) {
    grow(solid.box_lo, solid.box_hi, face.box_lo);
    grow(solid.box_lo, solid.box_hi, face.box_hi);
  }
}

}  // namespace

Solid make_solid(const PartMesh& mesh) {
  Solid solid;
  solid.name = mesh.name;
  solid.source = mesh.source;
  MergedMesh merged = merge_equal_vertices(mesh);
  solid.vertices = merged.points;
  // Exported polygon soups repeat vertices; merging them is what makes the
  // faces share edges, but it changes the mesh, so say so.
  if (merged.merged_vertices > 0)
    solid.notes.push_back(Note::on_part(Note::Kind::merged_vertices, mesh.name, merged.merged_vertices));
  const std::size_t dropped = merged.dropped_faces;
  add_faces(solid, std::move(merged));
  if (solid.faces.empty())
    throw MeshError("part \"" + mesh.name + "\" (" + mesh.source + "): no face of positive area");
  if (dropped > 0) solid.notes.push_back(Note::on_part(Note::Kind::zero_area_faces, mesh.name, dropped));
  solid.edges = check_closed(solid);
  orient_outward(solid);
  add_boxes_and_doubles(solid);
  return solid;
}

bool face_contains(const Solid& solid, const SolidFace& f, const Vec3& p) {
  return in_box(f, p) && polygon_contains(solid, f, project(p, f.drop_axis));
}

bool face_contains(const Solid& solid, const SolidFace& f, const Vec3& p, const Point2& q) {
  return in_box(f, p) && polygon_contains(solid, f, q);
}

std::optional<bool> face_interior_along(const Solid& solid, const SolidFace& f, const Vec3& p, const Vec3& x) {
  return face_interior_along(solid, f, p, project(p, f.drop_axis), x);
}

std::optional<bool> face_interior_along(const Solid& solid, const SolidFace& f, const Vec3& p, const Point2& q,
                                        const Vec3& x) {
  const Vec3 ahead_point = p + x;  // q + d in the 2-D view
  const Point2 ahead = project(ahead_point, f.drop_axis);
  bool inside = false;
  for (std::size_t i = 0; i < f.loop.size(); ++i) {
    const Point2 a = loop_point(solid, f, i), b = loop_point(solid, f, i + 1);
    if (on_segment(q, a, b)) {
      // An edge through p: q + e d runs along it unless d leaves its line or
      // points away from an edge that ends at p.
      if (turn_sign(a, b, ahead) != 0) continue;
      const bool at_a = a.u == q.u && a.v == q.v, at_b = b.u == q.u && b.v == q.v;
      if (at_a || at_b) {
        // d points along the edge's line: into the edge iff toward its other end.
        const Point2& other = at_a ? b : a;
        const Rational toward = (other.u - q.u) * (ahead.u - q.u) + (other.v - q.v) * (ahead.v - q.v);
        if (toward.sign() < 0) continue;
      }
      return std::nullopt;
    }
    // Crossings of the ray q + t d, t > 0, counted with the half-open rule
    // on the side of the ray's line.
    const int side_a = turn_sign(q, ahead, a), side_b = turn_sign(q, ahead, b);
    if ((side_a > 0) == (side_b > 0)) continue;
    // q + t d meets the edge's line at t = ((a - q) x (b - a)) / (d x (b - a)),
    // and d x (b - a) has the sign of side_b - side_a (q + d against a, b).
    if (turn_sign(q, a, b) * (side_b - side_a) > 0) inside = !inside;
  }
  return inside;
}

int plane_side(const SolidFace& f, const Solid& solid, std::size_t v) {
  const std::array<double, 3>& x = solid.approx_vertices[v];
  // Each double is within 2^-52 relative of its exact value (to_double is
  // faithful); three products and three sums add a few units more, so
  // 2^-46 times the magnitude sum bounds the error. Values that may have
  // lost their relative accuracy (zero or tiny but not exactly zero, huge)
  // go to the exact evaluation.
  double value = -f.approx_offset, magnitude = std::fabs(f.approx_offset);
  bool safe = std::fabs(f.approx_offset) < 0x1p500;
  for (int k = 0; k < 3; ++k) {
    value += f.approx_normal[k] * x[k];
    magnitude += std::fabs(f.approx_normal[k] * x[k]);
    safe = safe && std::fabs(x[k]) < 0x1p500 && std::fabs(f.approx_normal[k]) < 0x1p500 &&
           (x[k] == 0 ? solid.vertices[v][k].is_zero() : std::fabs(x[k]) > 0x1p-500) &&
           (f.approx_normal[k] == 0 ? f.normal[k].is_zero() : std::fabs(f.approx_normal[k]) > 0x1p-500);
  }
  safe = safe && (f.approx_offset == 0 ? f.offset.is_zero() : std::fabs(f.approx_offset) > 0x1p-500);
  if (safe) {
    const double bound = 0x1p-46 * magnitude;
    if (value > bound) return 1;
    if (value < -bound) return -1;
  }
  if (solid.exact_vertices[v] && f.exact_doubles)
    if (const std::optional<int> sign = error_free_plane_side(f, x)) return *sign;
  return (dot(f.normal, solid.vertices[v]) - f.offset).sign();
}

Location locate(const Solid& solid, const Vec3& q) {
  for (const SolidFace& f : solid.faces)
    if (dot(f.normal, q) == f.offset && face_contains(solid, f, q)) return Location::boundary;
  // Fixed, unremarkable directions; a ray that grazes an edge or lies in a
  // face plane is replaced by the next one (finitely many are bad).
  static const long directions[][3] = {{1, 2, 3},    {7, -3, 5},   {-2, 9, 4},  {11, 5, -13},  {3, -17, 8},
                                       {-19, 6, 23}, {29, 31, -7}, {5, 37, 41}, {-43, -11, 3}, {53, -29, 61}};
  for (const auto& dir : directions) {
    const Vec3 r{Rational(dir[0]), Rational(dir[1]), Rational(dir[2])};
    bool inside = false, grazes = false;
    for (const SolidFace& f : solid.faces) {
      const Rational along = dot(f.normal, r);
      const Rational gap = f.offset - dot(f.normal, q);
      if (along.is_zero()) {
        if (gap.is_zero()) grazes = true;  // the ray lies in the face's plane
        continue;
      }
      const Rational t = gap / along;
      if (t.sign() <= 0) continue;
      const Vec3 hit = q + t * r;
      if (!face_contains(solid, f, hit)) continue;
      if (on_face_boundary(solid, f, hit)) {  // the ray touches an edge: ambiguous
        grazes = true;
        break;
      }
      inside = !inside;
    }
    if (!grazes) return inside ? Location::inside : Location::outside;
  }
  throw std::logic_error("locate: every fixed ray direction grazed the mesh of part \"" + solid.name + "\"");
}

}  // namespace interlock

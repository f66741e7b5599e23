#include "interlock/contact/tolerance.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <stdexcept>
#include <tuple>

#include "broad_phase.h"
#include "exact3.h"
#include "solid.h"
#include "triangulate.h"

namespace interlock {
namespace {

// Floating point is used only for the tolerance decisions and the report.
using Double3 = std::array<double, 3>;

Double3 approx(const Vec3& p) { return {p[0].to_double(), p[1].to_double(), p[2].to_double()}; }
Double3 operator+(const Double3& a, const Double3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Double3 operator-(const Double3& a, const Double3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Double3 operator*(double s, const Double3& a) { return {s * a[0], s * a[1], s * a[2]}; }
double dot(const Double3& a, const Double3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Double3 cross(const Double3& a, const Double3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double norm(const Double3& a) { return std::sqrt(dot(a, a)); }

std::string number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", x);
  return text;
}
std::string point_text(const Double3& p) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.10g, %.10g, %.10g)", p[0], p[1], p[2]);
  return text;
}
std::string part_text(const PartMesh& mesh) { return "part \"" + mesh.name + "\" (" + mesh.source + ")"; }

// A double box around the points, grown by eps: the broad phase of a tolerance test.
template <typename Indices>
OuterBox grown_box(const std::vector<Vec3>& points, const Indices& indices, double eps) {
  OuterBox box = outer_box(points[*indices.begin()], points[*indices.begin()]);
  for (const std::size_t v : indices) {
    const OuterBox corner = outer_box(points[v], points[v]);
    for (int k = 0; k < 3; ++k) {
      box.lo[k] = std::min(box.lo[k], corner.lo[k]);
      box.hi[k] = std::max(box.hi[k], corner.hi[k]);
    }
  }
  for (int k = 0; k < 3; ++k) {
    box.lo[k] -= eps;
    box.hi[k] += eps;
  }
  return box;
}

bool exactly_planar(const std::vector<Vec3>& points, const std::vector<std::size_t>& loop) {
  const Vec3 normal = newell_normal(points, loop);
  if (is_zero(normal)) return false;
  const Rational offset = dot(normal, points[loop[0]]);
  for (const std::size_t v : loop)
    if (dot(normal, points[v]) != offset) return false;
  return true;
}

// Steps 1 and 2: one part's faces over its distinct points, triangulated.
struct PreparedFace {
  std::size_t input_index = 0;
  std::vector<std::size_t> loop;
  std::vector<std::array<std::size_t, 3>> triangles;
};

struct PreparedPart {
  std::vector<Vec3> points;
  std::vector<Double3> approx_points;
  std::vector<std::size_t> input_vertex;  // an input index of each point, for messages
  std::vector<PreparedFace> faces;
  std::size_t dropped_faces = 0;
  std::size_t inserted_vertices = 0;
};

// A T-junction leaves the long edge without a reverse edge, and the vertex
// splitting it on edges without reverses too. Such a vertex within eps of
// the open edge is inserted into it, so that the faces on both sides share it.
void close_t_junctions(PreparedPart& part, double eps) {
  std::set<std::pair<std::size_t, std::size_t>> directed;
  for (const PreparedFace& face : part.faces)
    for (std::size_t i = 0; i < face.loop.size(); ++i)
      directed.insert({face.loop[i], face.loop[(i + 1) % face.loop.size()]});
  std::vector<std::pair<std::size_t, std::size_t>> open_edges;  // (face, position of the edge's start)
  std::vector<OuterBox> edge_boxes;
  std::vector<bool> on_open_edge(part.points.size(), false);
  for (std::size_t f = 0; f < part.faces.size(); ++f) {
    const std::vector<std::size_t>& loop = part.faces[f].loop;
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const std::size_t a = loop[i], b = loop[(i + 1) % loop.size()];
      if (directed.count({b, a})) continue;
      on_open_edge[a] = on_open_edge[b] = true;
      open_edges.push_back({f, i});
      edge_boxes.push_back(grown_box(part.points, std::array<std::size_t, 2>{a, b}, eps));
    }
  }
  if (open_edges.empty()) return;
  std::vector<std::size_t> candidates;
  std::vector<OuterBox> point_boxes;
  for (std::size_t v = 0; v < part.points.size(); ++v)
    if (on_open_edge[v]) {
      candidates.push_back(v);
      point_boxes.push_back(outer_box(part.points[v], part.points[v]));
    }
  std::map<std::pair<std::size_t, std::size_t>, std::vector<std::pair<double, std::size_t>>> inserts;
  for (const auto& [e, c] : overlapping_pairs(edge_boxes, point_boxes)) {
    const auto [f, i] = open_edges[e];
    const std::vector<std::size_t>& loop = part.faces[f].loop;
    const std::size_t m = candidates[c];
    if (std::find(loop.begin(), loop.end(), m) != loop.end()) continue;
    const Double3& a = part.approx_points[loop[i]];
    const Double3 along = part.approx_points[loop[(i + 1) % loop.size()]] - a;
    const Double3 offset = part.approx_points[m] - a;
    const double t = dot(offset, along) / dot(along, along);
    if (!(t > 0 && t < 1) || norm(offset - t * along) > eps) continue;
    inserts[{f, i}].push_back({t, m});
  }
  for (auto& [edge, points] : inserts) {
    std::sort(points.begin(), points.end());
    part.inserted_vertices += points.size();
  }
  for (std::size_t f = 0; f < part.faces.size(); ++f) {
    std::vector<std::size_t> loop;
    for (std::size_t i = 0; i < part.faces[f].loop.size(); ++i) {
      loop.push_back(part.faces[f].loop[i]);
      const auto found = inserts.find({f, i});
      if (found != inserts.end())
        for (const auto& [t, m] : found->second) loop.push_back(m);
    }
    part.faces[f].loop = std::move(loop);
  }
}

PreparedPart prepare(const PartMesh& mesh, double eps) {
  PreparedPart part;
  MergedMesh merged;
  try {
    merged = merge_equal_vertices(mesh);
  } catch (const MeshError& e) {
    throw std::invalid_argument(e.what());
  }
  part.points = std::move(merged.points);
  part.input_vertex = std::move(merged.input_vertex);
  for (const Vec3& p : part.points) part.approx_points.push_back(approx(p));
  for (std::size_t f = 0; f < merged.loops.size(); ++f) {
    PreparedFace face;
    face.input_index = merged.input_face[f];
    face.loop = std::move(merged.loops[f]);
    part.faces.push_back(std::move(face));
  }
  part.dropped_faces = merged.dropped_faces;
  close_t_junctions(part, eps);
  for (PreparedFace& face : part.faces) {
    std::optional<std::vector<std::array<std::size_t, 3>>> triangles = triangulate_face(part.points, face.loop);
    if (!triangles)
      throw std::invalid_argument(part_text(mesh) + ": face " + std::to_string(face.input_index + 1) +
                                  " cannot be triangulated: its projection is not a simple polygon");
    face.triangles = std::move(*triangles);
  }
  return part;
}

// Step 3: triangles as the tolerance decisions see them.
struct Triangle {
  std::size_t part = 0, face = 0;  // face: index into PreparedPart::faces
  std::array<std::size_t, 3> vertices{};
  Double3 normal{};   // unit, outward
  double offset = 0;  // normal . x on the triangle's plane
  double area = 0;
  Double3 centroid{};
};

std::vector<Triangle> collect_triangles(const std::vector<PreparedPart>& parts) {
  std::vector<Triangle> triangles;
  for (std::size_t p = 0; p < parts.size(); ++p)
    for (std::size_t f = 0; f < parts[p].faces.size(); ++f)
      for (const std::array<std::size_t, 3>& corners : parts[p].faces[f].triangles) {
        const Double3 &a = parts[p].approx_points[corners[0]], &b = parts[p].approx_points[corners[1]],
                      &c = parts[p].approx_points[corners[2]];
        const Double3 area_vector = cross(b - a, c - a);
        const double length = norm(area_vector);
        if (!(length > 0)) continue;  // degenerate in floating point: never touches with positive area
        Triangle t;
        t.part = p;
        t.face = f;
        t.vertices = corners;
        t.normal = (1 / length) * area_vector;
        t.offset = dot(t.normal, a);
        t.area = length / 2;
        t.centroid = (1.0 / 3) * (a + b + c);
        triangles.push_back(t);
      }
  return triangles;
}

class ToleranceTests {
 public:
  ToleranceTests(const std::vector<PreparedPart>& parts, double eps, double max_angle)
      : parts_(parts), eps_(eps), cos_max_angle_(std::cos(max_angle)) {}

  // Every vertex of s within eps of t's plane.
  bool near_plane(const Triangle& t, const Triangle& s) const {
    for (const std::size_t v : s.vertices)
      if (std::abs(dot(t.normal, parts_[s.part].approx_points[v]) - t.offset) > eps_) return false;
    return true;
  }

  bool nearly_coplanar_same_side(const Triangle& t, const Triangle& s) const {
    return dot(t.normal, s.normal) >= cos_max_angle_ && near_plane(t, s) && near_plane(s, t);
  }

  // For touching t, s: the lowest and highest position of s's plane along
  // t's normal over their overlap (positive: a gap).
  std::optional<std::pair<double, double>> touching(const Triangle& t, const Triangle& s) const {
    if (dot(t.normal, s.normal) > -cos_max_angle_) return std::nullopt;
    // An orthonormal (u, w) in t's plane with u x w = t.normal: t projects counter-clockwise.
    int least = 0;
    for (int k = 1; k < 3; ++k)
      if (std::abs(t.normal[k]) < std::abs(t.normal[least])) least = k;
    Double3 axis{0, 0, 0};
    axis[least] = 1;
    Double3 u = cross(t.normal, axis);
    u = (1 / norm(u)) * u;
    const Double3 w = cross(t.normal, u);
    using Point2 = std::array<double, 2>;
    const auto project = [&](const Double3& p) { return Point2{dot(p, u), dot(p, w)}; };
    std::vector<Point2> overlap;
    for (const std::size_t v : s.vertices) overlap.push_back(project(parts_[s.part].approx_points[v]));
    // Sutherland-Hodgman: clip s's projection by each edge of t's.
    for (int e = 0; e < 3 && !overlap.empty(); ++e) {
      const Point2 a = project(parts_[t.part].approx_points[t.vertices[e]]);
      const Point2 b = project(parts_[t.part].approx_points[t.vertices[(e + 1) % 3]]);
      const auto side = [&](const Point2& p) { return (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]); };
      std::vector<Point2> kept;
      for (std::size_t i = 0; i < overlap.size(); ++i) {
        const Point2& previous = overlap[(i + overlap.size() - 1) % overlap.size()];
        const Point2& current = overlap[i];
        const double side_previous = side(previous), side_current = side(current);
        if ((side_previous >= 0) != (side_current >= 0)) {
          const double f = side_previous / (side_previous - side_current);
          kept.push_back({previous[0] + f * (current[0] - previous[0]), previous[1] + f * (current[1] - previous[1])});
        }
        if (side_current >= 0) kept.push_back(current);
      }
      overlap = std::move(kept);
    }
    double twice_area = 0;
    for (std::size_t i = 0; i < overlap.size(); ++i) {
      const Point2& a = overlap[i];
      const Point2& b = overlap[(i + 1) % overlap.size()];
      twice_area += a[0] * b[1] - a[1] * b[0];
    }
    if (!(std::abs(twice_area) > 0)) return std::nullopt;
    const Double3 origin = t.offset * t.normal;
    const double slope = dot(s.normal, t.normal);
    double lowest = INFINITY, highest = -INFINITY;
    for (const Point2& p : overlap) {
      const Double3 on_t = origin + p[0] * u + p[1] * w;
      const double height = (s.offset - dot(s.normal, on_t)) / slope;
      lowest = std::min(lowest, height);
      highest = std::max(highest, height);
    }
    if (lowest < -eps_ || highest > eps_) return std::nullopt;
    return std::make_pair(lowest, highest);
  }

 private:
  const std::vector<PreparedPart>& parts_;
  double eps_;
  double cos_max_angle_;
};

class UnionFind {
 public:
  explicit UnionFind(std::size_t n) : parent_(n) {
    for (std::size_t i = 0; i < n; ++i) parent_[i] = i;
  }
  std::size_t find(std::size_t i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  void join(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);  // the smallest member is the root
  }

 private:
  std::vector<std::size_t> parent_;
};

// A pair of input faces of different parts (part_a < part_b) found touching.
struct FacePair {
  std::size_t part_a, face_a, part_b, face_b;  // faces: input indices
  bool operator<(const FacePair& o) const {
    return std::tie(part_a, face_a, part_b, face_b) < std::tie(o.part_a, o.face_a, o.part_b, o.face_b);
  }
};
struct FacePairGap {
  double lowest = INFINITY, highest = -INFINITY;  // of b's face along a's normal over the overlap
  std::size_t triangle = 0;                       // a triangle of a's face in the pair
};

// Step 2: touching triangles of different parts, by boxes grown by eps first.
struct Touching {
  std::vector<bool> touches;                               // per triangle
  std::vector<std::pair<std::size_t, std::size_t>> pairs;  // of triangles
  std::map<FacePair, FacePairGap> face_pairs;
};

Touching find_touching(const std::vector<PreparedPart>& parts, const std::vector<Triangle>& triangles,
                       const ToleranceTests& tests, double eps) {
  Touching out;
  out.touches.assign(triangles.size(), false);
  std::vector<OuterBox> boxes;
  for (const Triangle& t : triangles) boxes.push_back(grown_box(parts[t.part].points, t.vertices, eps));
  for (auto [i, j] : overlapping_pairs(boxes)) {
    if (triangles[i].part == triangles[j].part) continue;
    if (triangles[i].part > triangles[j].part) std::swap(i, j);
    const std::optional<std::pair<double, double>> heights = tests.touching(triangles[i], triangles[j]);
    if (!heights) continue;
    out.touches[i] = out.touches[j] = true;
    out.pairs.emplace_back(i, j);
    const FacePair key{triangles[i].part, parts[triangles[i].part].faces[triangles[i].face].input_index,
                       triangles[j].part, parts[triangles[j].part].faces[triangles[j].face].input_index};
    FacePairGap& gap = out.face_pairs[key];
    gap.lowest = std::min(gap.lowest, heights->first);
    gap.highest = std::max(gap.highest, heights->second);
    gap.triangle = i;
  }
  return out;
}

// Step 2: a flat region of one part, as triangles.
struct Facet {
  std::size_t part = 0;
  std::vector<std::size_t> triangles;
  std::set<std::size_t> points;
  bool contact = false;
  double area = 0;
  Double3 normal{};  // unit, area-weighted, in the current frame
  Double3 centroid{};
  double radius = 0;  // largest distance of a vertex from the centroid
};

std::vector<Facet> make_facets(const std::vector<PreparedPart>& parts, const std::vector<Triangle>& triangles,
                               const std::vector<bool>& touches, const ToleranceTests& tests,
                               std::vector<std::size_t>& facet_of) {
  std::vector<std::vector<std::vector<std::size_t>>> around(parts.size());  // triangles at each point
  for (std::size_t p = 0; p < parts.size(); ++p) around[p].resize(parts[p].points.size());
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (const std::size_t v : triangles[t].vertices) around[triangles[t].part][v].push_back(t);
  UnionFind joined(triangles.size());
  for (const auto& part_around : around)
    for (const std::vector<std::size_t>& at_vertex : part_around)
      for (std::size_t a = 0; a < at_vertex.size(); ++a)
        for (std::size_t b = a + 1; b < at_vertex.size(); ++b)
          if (tests.nearly_coplanar_same_side(triangles[at_vertex[a]], triangles[at_vertex[b]]))
            joined.join(at_vertex[a], at_vertex[b]);
  std::vector<Facet> facets;
  std::map<std::size_t, std::size_t> facet_of_root;
  facet_of.assign(triangles.size(), 0);
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const auto [it, added] = facet_of_root.emplace(joined.find(t), facets.size());
    if (added) facets.emplace_back();
    Facet& facet = facets[it->second];
    facet.part = triangles[t].part;
    facet.triangles.push_back(t);
    facet.points.insert(triangles[t].vertices.begin(), triangles[t].vertices.end());
    facet.contact = facet.contact || touches[t];
    facet_of[t] = it->second;
  }
  return facets;
}

void measure(Facet& facet, const std::vector<Triangle>& triangles, const std::vector<PreparedPart>& parts) {
  Double3 normal_sum{0, 0, 0}, centroid{0, 0, 0};
  double area = 0;
  const Double3& first = triangles[facet.triangles.front()].normal;
  for (const std::size_t t : facet.triangles) {
    const Triangle& tri = triangles[t];
    normal_sum = normal_sum + ((dot(tri.normal, first) >= 0 ? 1 : -1) * tri.area) * tri.normal;
    centroid = centroid + tri.area * tri.centroid;
    area += tri.area;
  }
  facet.area = area;
  facet.normal = (1 / norm(normal_sum)) * normal_sum;
  facet.centroid = (1 / area) * centroid;
  facet.radius = 0;
  for (const std::size_t v : facet.points)
    facet.radius = std::max(facet.radius, norm(parts[facet.part].approx_points[v] - facet.centroid));
}

// Step 3: facets whose normals lie along one line within max_angle.
struct DirectionCluster {
  std::vector<std::size_t> facets;
  std::vector<double> sides;  // per member: its normal is about side * mean
  Double3 mean{};             // unit, in the current frame
  double radius = 0;
  double area = 0;
  std::optional<Vec3> given;  // the one exact direction of all its triangles (the model's frame only)
  Vec3 normal;                // exact, in the snapping frame
};

// Each facet, largest first, joins the first cluster whose first facet's
// normal line is within max_angle of its own, or starts one. The first
// facets are hashed on a grid of max_angle over the unit vectors (under
// both orientations), so only the 27 cells around a normal are searched.
std::vector<DirectionCluster> cluster_directions(const std::vector<Facet>& facets, double max_angle,
                                                 std::vector<std::size_t>& cluster_of) {
  std::vector<std::size_t> order(facets.size());
  for (std::size_t f = 0; f < facets.size(); ++f) order[f] = f;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return facets[a].area > facets[b].area; });
  using Cell = std::array<long, 3>;
  const auto cell_of = [&](const Double3& n) {
    return Cell{static_cast<long>(std::floor(n[0] / max_angle)), static_cast<long>(std::floor(n[1] / max_angle)),
                static_cast<long>(std::floor(n[2] / max_angle))};
  };
  std::map<Cell, std::vector<std::size_t>> seeds;
  const double cos_max_angle = std::cos(max_angle);
  std::vector<DirectionCluster> clusters;
  cluster_of.assign(facets.size(), 0);
  for (const std::size_t f : order) {
    const Double3& n = facets[f].normal;
    std::size_t c = clusters.size();
    const Cell at = cell_of(n);
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dz = -1; dz <= 1; ++dz) {
          const auto found = seeds.find({at[0] + dx, at[1] + dy, at[2] + dz});
          if (found == seeds.end()) continue;
          for (const std::size_t candidate : found->second)
            if (candidate < c && std::abs(dot(facets[clusters[candidate].facets.front()].normal, n)) >= cos_max_angle)
              c = candidate;
        }
    if (c == clusters.size()) {
      clusters.emplace_back();
      seeds[at].push_back(c);
      seeds[cell_of(-1.0 * n)].push_back(c);
    }
    clusters[c].facets.push_back(f);
    clusters[c].sides.push_back(dot(facets[clusters[c].facets.front()].normal, n) >= 0 ? 1 : -1);
    cluster_of[f] = c;
  }
  return clusters;
}

void measure(DirectionCluster& cluster, const std::vector<Facet>& facets) {
  Double3 sum{0, 0, 0};
  cluster.radius = cluster.area = 0;
  for (std::size_t i = 0; i < cluster.facets.size(); ++i) {
    const Facet& facet = facets[cluster.facets[i]];
    sum = sum + (cluster.sides[i] * facet.area) * facet.normal;
    cluster.radius = std::max(cluster.radius, facet.radius);
    cluster.area += facet.area;
  }
  cluster.mean = (1 / norm(sum)) * sum;
}

// The exact direction shared by every triangle of the cluster (up to
// orientation), if there is one: such a cluster keeps it.
std::optional<Vec3> given_direction(const DirectionCluster& cluster, const std::vector<Facet>& facets,
                                    const std::vector<Triangle>& triangles, const std::vector<PreparedPart>& parts) {
  std::optional<Vec3> direction;
  for (const std::size_t f : cluster.facets)
    for (const std::size_t t : facets[f].triangles) {
      const std::vector<Vec3>& points = parts[triangles[t].part].points;
      const std::array<std::size_t, 3>& c = triangles[t].vertices;
      const Vec3 normal = primitive(cross(points[c[1]] - points[c[0]], points[c[2]] - points[c[0]]));
      if (!direction) direction = normal;
      if (normal != *direction && normal != -*direction) return std::nullopt;
    }
  return direction;
}

// How far snapping may shift a plane or the origin and turn a normal, in
// units of eps: little, since where three or more planes meet at small
// angles their common point moves many times as far.
constexpr double kOffsetWindow = 1.0 / 8, kOriginWindow = 1.0 / 16, kTiltWindow = 1.0 / 8;

// How far a cluster's normal may turn: min(max_angle, kTiltWindow eps / r).
double tilt_bound(const DirectionCluster& cluster, double eps, double max_angle) {
  return std::min(max_angle, kTiltWindow * eps / std::max(cluster.radius, eps));
}

// The integer vector with the smallest largest entry (at most `limit`) whose
// direction is within `angle` of the unit vector m.
std::optional<Vec3> integer_direction(const Double3& m, double angle, double limit) {
  int k = 0;
  for (int j = 1; j < 3; ++j)
    if (std::abs(m[j]) > std::abs(m[k])) k = j;
  for (double n = 1; n <= limit; n = n < 4096 ? n + 1 : 2 * n) {
    Double3 v{};
    for (int j = 0; j < 3; ++j) v[j] = j == k ? std::copysign(n, m[k]) : std::nearbyint(n * m[j] / std::abs(m[k]));
    if (norm(cross(v, m)) <= angle * norm(v))
      return primitive({Rational::from_double(v[0]), Rational::from_double(v[1]), Rational::from_double(v[2])});
  }
  return std::nullopt;
}

constexpr double kSmallEntry = 8;  // a "small" integer direction: entries of at most this
constexpr double kLargestEntry = 0x1p40;

std::size_t small_directions(const std::vector<DirectionCluster>& clusters, double eps, double max_angle) {
  std::size_t small = 0;
  for (const DirectionCluster& cluster : clusters)
    if (cluster.given || integer_direction(cluster.mean, tilt_bound(cluster, eps, max_angle), kSmallEntry)) ++small;
  return small;
}

// Step 3: the frame the snapping happens in, x = rotation p + origin exactly.
struct Frame {
  bool rotated = false;
  std::array<Vec3, 3> rotation;  // rows; exactly orthogonal
  std::array<Double3, 3> approx_rotation;
  Vec3 origin;
  Double3 approx_origin{};

  Double3 to_frame(const Double3& x) const {  // rotation^T (x - origin)
    const Double3 d = x - approx_origin;
    Double3 p{0, 0, 0};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) p[j] += approx_rotation[i][j] * d[i];
    return p;
  }
  Vec3 rotate(const Vec3& p) const {
    if (!rotated) return p;
    return {dot(rotation[0], p), dot(rotation[1], p), dot(rotation[2], p)};
  }
  Vec3 to_world(const Vec3& p) const { return rotate(p) + origin; }
};

Frame identity_frame(const Vec3& origin) {
  Frame frame;
  for (int i = 0; i < 3; ++i) {
    frame.rotation[i] = {Rational(0), Rational(0), Rational(0)};
    frame.rotation[i][i] = Rational(1);
    frame.approx_rotation[i] = {0, 0, 0};
    frame.approx_rotation[i][i] = 1;
  }
  frame.origin = origin;
  frame.approx_origin = approx(origin);
  return frame;
}

// The exact rotation of the integer quaternion nearest to `scale` times the
// rotation with columns e (an orthonormal frame): exactly orthogonal.
Frame rational_rotation(const std::array<Double3, 3>& e, double scale, const Vec3& origin) {
  // The unit quaternion (w, x, y, z) of R with R[i][j] = e[j][i] (Shepperd's method).
  const auto r = [&](int i, int j) { return e[j][i]; };
  std::array<double, 4> q{};
  const double trace = r(0, 0) + r(1, 1) + r(2, 2);
  if (trace > 0) {
    const double s = 2 * std::sqrt(1 + trace);
    q = {s / 4, (r(2, 1) - r(1, 2)) / s, (r(0, 2) - r(2, 0)) / s, (r(1, 0) - r(0, 1)) / s};
  } else {
    int i = 0;
    if (r(1, 1) > r(i, i)) i = 1;
    if (r(2, 2) > r(i, i)) i = 2;
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    const double s = 2 * std::sqrt(1 + r(i, i) - r(j, j) - r(k, k));
    q[0] = (r(k, j) - r(j, k)) / s;
    q[1 + i] = s / 4;
    q[1 + j] = (r(j, i) + r(i, j)) / s;
    q[1 + k] = (r(k, i) + r(i, k)) / s;
  }
  std::array<Rational, 4> n;
  for (int c = 0; c < 4; ++c) n[c] = Rational::from_double(std::nearbyint(scale * q[c]));
  const Rational &w = n[0], &x = n[1], &y = n[2], &z = n[3];
  const Rational length = w * w + x * x + y * y + z * z;
  Frame frame = identity_frame(origin);
  frame.rotated = true;
  frame.rotation = {Vec3{w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y)},
                    Vec3{2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x)},
                    Vec3{2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z}};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) frame.rotation[i][j] /= length;
    frame.approx_rotation[i] = approx(frame.rotation[i]);
  }
  return frame;
}

// The frame spanned by the first cluster and the first one perpendicular to
// it within max_angle, if there is one.
std::optional<std::array<Double3, 3>> perpendicular_frame(const std::vector<DirectionCluster>& clusters,
                                                          double max_angle) {
  if (clusters.empty()) return std::nullopt;
  const Double3& a = clusters.front().mean;
  for (const DirectionCluster& cluster : clusters) {
    const double along = dot(a, cluster.mean);
    if (std::abs(along) > std::sin(max_angle)) continue;
    Double3 b = cluster.mean - along * a;
    b = (1 / norm(b)) * b;
    return std::array<Double3, 3>{a, b, cross(a, b)};
  }
  return std::nullopt;
}

// The primitive integer vectors with entries of at most kSmallEntry, as
// unit vectors, the smallest largest entry first.
std::vector<Double3> small_unit_directions() {
  std::vector<std::pair<int, Double3>> found;
  const int n = static_cast<int>(kSmallEntry);
  for (int x = -n; x <= n; ++x)
    for (int y = -n; y <= n; ++y)
      for (int z = -n; z <= n; ++z) {
        if (std::gcd(std::gcd(x, y), z) != 1) continue;
        const Double3 v{double(x), double(y), double(z)};
        found.push_back({std::max({std::abs(x), std::abs(y), std::abs(z)}), (1 / norm(v)) * v});
      }
  std::stable_sort(found.begin(), found.end(), [](const auto& l, const auto& r) { return l.first < r.first; });
  std::vector<Double3> out;
  for (const auto& [entry, unit] : found) out.push_back(unit);
  return out;
}

// The orthonormal frame (e1, e2, e3) of a and the part of b across it.
std::array<Double3, 3> frame_of(const Double3& a, const Double3& b) {
  Double3 across = b - dot(a, b) * a;
  across = (1 / norm(across)) * across;
  return {a, across, cross(a, across)};
}

// For a design without perpendicular clusters (a wedge, tetrahedra): the
// frame in which the first cluster and the first one not parallel to it are
// small integer vectors u and v, the simplest pair (smallest largest entry)
// whose angle matches theirs within both tilt bounds; the frame maps u and v
// onto the clusters' means.
std::optional<std::array<Double3, 3>> matched_frame(const std::vector<DirectionCluster>& clusters, double eps,
                                                    double max_angle) {
  if (clusters.empty()) return std::nullopt;
  const DirectionCluster& a = clusters.front();
  const auto b = std::find_if(clusters.begin(), clusters.end(), [&](const DirectionCluster& c) {
    return std::abs(dot(a.mean, c.mean)) < std::cos(max_angle);
  });
  if (b == clusters.end()) return std::nullopt;
  const double cosine = dot(a.mean, b->mean), sine = norm(cross(a.mean, b->mean));
  const double slack = (tilt_bound(a, eps, max_angle) + tilt_bound(*b, eps, max_angle)) * sine;
  static const std::vector<Double3> units = small_unit_directions();
  for (std::size_t k = 0; k < units.size(); ++k)
    for (std::size_t i = 0; i <= k; ++i)
      for (const auto& [u, v] : {std::pair{units[i], units[k]}, std::pair{units[k], units[i]}}) {
        if (std::abs(dot(u, v) - cosine) > slack) continue;
        const std::array<Double3, 3> design = frame_of(u, v), world = frame_of(a.mean, b->mean);
        std::array<Double3, 3> axes{};  // the world images of the design's axes
        for (int j = 0; j < 3; ++j)
          for (int m = 0; m < 3; ++m) axes[j] = axes[j] + design[m][j] * world[m];
        return axes;
      }
  return std::nullopt;
}

// Step 4: one plane, normal . p = offset in the snapping frame.
struct PlaneGroup {
  std::size_t cluster = 0;
  std::vector<std::size_t> facets;
  Vec3 normal;  // the cluster's exact normal
  Rational offset;
  bool given = false;
  bool touching = false;
  std::vector<double> facet_offsets;  // along the unit normal, per member
  std::size_t moved = 0;
};

// The rational with the smallest denominator in [lo, hi], by continued fractions.
Rational simplest_between(double lo, double hi) {
  if (lo <= 0 && hi >= 0) return Rational(0);
  if (hi < 0) return -simplest_between(-hi, -lo);
  std::vector<double> terms;
  for (int depth = 0; depth < 40; ++depth) {
    const double above = std::ceil(lo);
    if (above <= hi) {
      terms.push_back(above);
      Rational value = Rational::from_double(terms.back());
      for (std::size_t i = terms.size() - 1; i-- > 0;) value = Rational::from_double(terms[i]) + Rational(1) / value;
      return value;
    }
    const double whole = above - 1;
    terms.push_back(whole);
    const double next_lo = 1 / (hi - whole), next_hi = 1 / (lo - whole);
    lo = next_lo;
    hi = next_hi;
  }
  return Rational::from_double(lo);  // not reached for intervals wider than 1e-16 relative
}

// A facet's offset along the unit approximation of an exact normal.
double facet_offset(const Facet& facet, const Vec3& normal) {
  const Double3 n = approx(normal);
  return dot((1 / norm(n)) * n, facet.centroid);
}

// Facets that share a plane: offsets in chains within eps, touching
// facets, and one part's surface bent by rounded vertices (facets sharing a
// vertex whose offsets differ by at most max_move).
UnionFind join_offsets(const std::vector<Facet>& facets, const std::vector<DirectionCluster>& clusters,
                       const std::vector<std::size_t>& cluster_of, const std::vector<double>& offset,
                       const std::vector<std::pair<std::size_t, std::size_t>>& touching_facets, double eps,
                       double max_move) {
  UnionFind joined(facets.size());
  for (const DirectionCluster& cluster : clusters) {
    std::vector<std::size_t> sorted = cluster.facets;
    std::sort(sorted.begin(), sorted.end(), [&](std::size_t a, std::size_t b) { return offset[a] < offset[b]; });
    for (std::size_t i = 1; i < sorted.size(); ++i)
      if (offset[sorted[i]] - offset[sorted[i - 1]] <= eps) joined.join(sorted[i], sorted[i - 1]);
  }
  for (const auto& [a, b] : touching_facets)
    if (cluster_of[a] == cluster_of[b]) joined.join(a, b);
  std::map<std::pair<std::size_t, std::size_t>, std::vector<std::size_t>> facets_at;
  for (std::size_t f = 0; f < facets.size(); ++f)
    for (const std::size_t v : facets[f].points) facets_at[{facets[f].part, v}].push_back(f);
  for (const auto& [point, at] : facets_at)
    for (std::size_t i = 0; i < at.size(); ++i)
      for (std::size_t j = i + 1; j < at.size(); ++j)
        if (cluster_of[at[i]] == cluster_of[at[j]] && std::abs(offset[at[i]] - offset[at[j]]) <= max_move)
          joined.join(at[i], at[j]);
  return joined;
}

// A group's offset: the exact one if all its vertices lie on one plane with
// its normal already (the model's frame only), else the simplest rational
// near the area-weighted mean.
void snap_offset(PlaneGroup& group, const std::vector<Facet>& facets, const std::vector<PreparedPart>& parts,
                 const Frame& frame, double eps) {
  double weighted = 0, area = 0;
  for (std::size_t i = 0; i < group.facets.size(); ++i) {
    weighted += facets[group.facets[i]].area * group.facet_offsets[i];
    area += facets[group.facets[i]].area;
  }
  const double length = norm(approx(group.normal));
  group.offset = simplest_between(length * (weighted / area - kOffsetWindow * eps),
                                  length * (weighted / area + kOffsetWindow * eps));
  if (frame.rotated) return;
  std::optional<Rational> exact;
  for (const std::size_t f : group.facets)
    for (const std::size_t v : facets[f].points) {
      const Rational value = dot(group.normal, parts[facets[f].part].points[v] - frame.origin);
      if (!exact) exact = value;
      if (value != *exact) return;
    }
  group.offset = *exact;
  group.given = true;
}

std::vector<PlaneGroup> group_offsets(const std::vector<Facet>& facets, const std::vector<DirectionCluster>& clusters,
                                      const std::vector<std::size_t>& cluster_of,
                                      const std::vector<std::pair<std::size_t, std::size_t>>& touching_facets,
                                      const std::vector<PreparedPart>& parts, const Frame& frame, double eps,
                                      double max_move) {
  std::vector<double> offset(facets.size());
  for (std::size_t f = 0; f < facets.size(); ++f) offset[f] = facet_offset(facets[f], clusters[cluster_of[f]].normal);
  UnionFind joined = join_offsets(facets, clusters, cluster_of, offset, touching_facets, eps, max_move);
  std::vector<PlaneGroup> groups;
  std::map<std::size_t, std::size_t> group_of_root;
  for (std::size_t f = 0; f < facets.size(); ++f) {
    const auto [it, added] = group_of_root.emplace(joined.find(f), groups.size());
    if (added) {
      groups.emplace_back();
      groups.back().cluster = cluster_of[f];
      groups.back().normal = clusters[cluster_of[f]].normal;
    }
    groups[it->second].facets.push_back(f);
    groups[it->second].facet_offsets.push_back(offset[f]);
  }
  for (const auto& [a, b] : touching_facets)
    if (joined.find(a) == joined.find(b)) groups[group_of_root[joined.find(a)]].touching = true;
  for (PlaneGroup& group : groups) snap_offset(group, facets, parts, frame, eps);
  return groups;
}

// Step 5 for one vertex: the nearest point of the intersection of the
// planes, exactly; nullopt if they have no common point.
std::optional<Vec3> project_onto(const Vec3& x, const std::vector<const PlaneGroup*>& planes) {
  Matrix independent;
  std::vector<const PlaneGroup*> chosen;
  for (const PlaneGroup* plane : planes) {
    Matrix rows = independent;
    rows.push_back(to_vector(plane->normal));
    if (rank(rows) == rows.size()) {
      independent = std::move(rows);
      chosen.push_back(plane);
    }
  }
  // x' = x - A^T (A A^T)^-1 (A x - c) for the independent rows A x = c.
  Matrix gram(chosen.size(), Vector(chosen.size()));
  Vector residual(chosen.size());
  for (std::size_t i = 0; i < chosen.size(); ++i) {
    residual[i] = dot(chosen[i]->normal, x) - chosen[i]->offset;
    for (std::size_t j = 0; j < chosen.size(); ++j) gram[i][j] = dot(chosen[i]->normal, chosen[j]->normal);
  }
  const std::optional<Vector> multipliers = solve(gram, residual);
  Vec3 moved = x;
  for (std::size_t i = 0; i < chosen.size(); ++i) moved = moved - (*multipliers)[i] * chosen[i]->normal;
  for (const PlaneGroup* plane : planes)
    if (dot(plane->normal, moved) != plane->offset) return std::nullopt;
  return moved;
}

// Step 5's input for one vertex: the planes of its facets, of its contact
// facets, and of other parts' facets it lies near (line and point contacts).
struct NearPlane {
  std::size_t part = 0, face = 0;  // an input face of another part on the plane
  double distance = 0;
};
struct VertexPlanes {
  std::set<std::size_t> all, contact;  // plane groups
  std::map<std::size_t, NearPlane> near;
  std::size_t own_face = 0;  // an input face of its own, for the report
};

// Is p within eps of the facet, seen along its normal?
bool over_facet(const Facet& facet, const Double3& p, const std::vector<Triangle>& triangles,
                const std::vector<PreparedPart>& parts, double eps) {
  for (const std::size_t t : facet.triangles) {
    const Triangle& tri = triangles[t];
    bool inside = true;
    for (int e = 0; e < 3 && inside; ++e) {
      const Double3& a = parts[tri.part].approx_points[tri.vertices[e]];
      const Double3& b = parts[tri.part].approx_points[tri.vertices[(e + 1) % 3]];
      Double3 out = cross(b - a, tri.normal);
      out = (1 / norm(out)) * out;
      inside = dot(out, p - a) <= eps;
    }
    if (inside) return true;
  }
  return false;
}

// Vertices within eps of a plane of another part, over its facet, whose own
// facets are not parallel to it: candidates for contacts along lines and points.
void add_near_planes(std::vector<std::vector<VertexPlanes>>& planes_at, const std::vector<PreparedPart>& parts,
                     const std::vector<Facet>& facets, const std::vector<Triangle>& triangles,
                     const std::vector<PlaneGroup>& groups, const std::vector<std::size_t>& group_of_facet,
                     double eps) {
  std::vector<OuterBox> facet_boxes, point_boxes;
  for (const Facet& facet : facets) facet_boxes.push_back(grown_box(parts[facet.part].points, facet.points, eps));
  std::vector<std::pair<std::size_t, std::size_t>> points;
  for (std::size_t p = 0; p < parts.size(); ++p)
    for (std::size_t v = 0; v < parts[p].points.size(); ++v) {
      points.emplace_back(p, v);
      point_boxes.push_back(outer_box(parts[p].points[v], parts[p].points[v]));
    }
  for (const auto& [f, i] : overlapping_pairs(facet_boxes, point_boxes)) {
    const auto [p, v] = points[i];
    if (facets[f].part == p || planes_at[p][v].all.empty()) continue;
    const std::size_t g = group_of_facet[f];
    bool parallel = false;
    for (const std::size_t own : planes_at[p][v].all) parallel = parallel || groups[own].cluster == groups[g].cluster;
    if (parallel) continue;
    const Double3 n = approx(groups[g].normal);
    const double length = norm(n);
    const Double3& x = parts[p].approx_points[v];
    const double distance = (dot(n, x) - groups[g].offset.to_double()) / length;
    if (std::abs(distance) > eps || !over_facet(facets[f], x - (distance / length) * n, triangles, parts, eps))
      continue;
    const std::size_t face = parts[facets[f].part].faces[triangles[facets[f].triangles.front()].face].input_index;
    planes_at[p][v].near.emplace(g, NearPlane{facets[f].part, face, distance});
  }
}

struct VertexMoves {
  std::vector<std::vector<Vec3>> points;  // per part, world frame, after the moves
  std::size_t moved = 0;
  double largest = 0;
  std::vector<ToleranceRelation> onto_faces;  // moved_onto_face entries
};

// Where one vertex goes: the planes used, or why none fit.
struct VertexPlacement {
  std::optional<Vec3> world;
  std::set<std::size_t> used;
  std::string why;
};

// Touching another part's face matters more than keeping a face of its own
// planar (that face is then triangulated), and its contact planes more than
// its other planes.
VertexPlacement place_vertex(const Vec3& start, const Vec3& original, const VertexPlanes& at,
                             const std::vector<PlaneGroup>& groups, const Frame& frame, double max_move) {
  VertexPlacement out;
  std::set<std::size_t> near;
  for (const auto& [g, where] : at.near) near.insert(g);
  for (const bool with_near : {true, false})
    for (const std::set<std::size_t>* base : {&at.all, &at.contact}) {
      if (out.world || (with_near && near.empty())) continue;
      std::set<std::size_t> ids = *base;
      if (with_near) ids.insert(near.begin(), near.end());
      if (ids.empty()) continue;
      std::vector<const PlaneGroup*> on;
      for (const std::size_t id : ids) on.push_back(&groups[id]);
      const std::optional<Vec3> moved = project_onto(start, on);
      if (!moved) {
        out.why = "lies on " + std::to_string(on.size()) + " contact planes without a common point";
        continue;
      }
      const Vec3 world = frame.to_world(*moved);
      const double distance = norm(approx(world - original));
      if (distance > max_move) {
        out.why = "would move by " + number(distance) + " onto the common point of its " + std::to_string(on.size()) +
                  " contact planes";
        continue;
      }
      out.world = world;
      out.used = ids;
    }
  return out;
}

VertexMoves move_vertices(const std::vector<PreparedPart>& parts,
                          const std::vector<std::vector<VertexPlanes>>& planes_at, std::vector<PlaneGroup>& groups,
                          const Frame& frame, const std::vector<PartMesh>& input, double eps, double max_move) {
  VertexMoves moves;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    std::vector<Vec3> points = parts[p].points;
    for (std::size_t v = 0; v < points.size(); ++v) {
      const VertexPlanes& at = planes_at[p][v];
      if (at.all.empty()) continue;
      // In the model's frame the exact vertex, otherwise its rounded image.
      const Double3& x = parts[p].approx_points[v];
      const Vec3 start =
          frame.rotated ? Vec3{Rational::from_double(x[0]), Rational::from_double(x[1]), Rational::from_double(x[2])}
                        : points[v] - frame.origin;
      const VertexPlacement placed = place_vertex(start, points[v], at, groups, frame, max_move);
      if (!placed.world && !at.contact.empty())
        throw std::invalid_argument(part_text(input[p]) + ": vertex " + std::to_string(parts[p].input_vertex[v] + 1) +
                                    " " + point_text(approx(points[v])) + " " + placed.why + " (tolerance " +
                                    number(eps) + ", at most " + number(max_move) + " allowed)");
      if (!placed.world || *placed.world == points[v]) continue;
      const double distance = norm(approx(*placed.world - points[v]));
      points[v] = *placed.world;
      ++moves.moved;
      moves.largest = std::max(moves.largest, distance);
      for (const std::size_t id : placed.used) ++groups[id].moved;
      for (const auto& [g, near] : at.near)
        if (placed.used.count(g))
          moves.onto_faces.push_back(
              {ToleranceChange::moved_onto_face, near.part, near.face, p, at.own_face, std::abs(near.distance)});
    }
    moves.points.push_back(std::move(points));
  }
  return moves;
}

double line_angle(const Double3& a, const Double3& b) { return std::atan2(norm(cross(a, b)), std::abs(dot(a, b))); }

void check_options(const ToleranceOptions& options) {
  if (options.distance.sign() <= 0) throw std::invalid_argument("tolerance: the distance must be positive");
  if (!(options.max_angle > 0 && options.max_angle < std::acos(0.0)))
    throw std::invalid_argument("tolerance: the angle bound must lie strictly between 0 and pi/2 radians");
  if (!(options.max_move_factor >= 1)) throw std::invalid_argument("tolerance: the move factor must be at least 1");
}

// The origin of the snapping frame: the simplest point within eps / 4 of
// the first vertex, so that offsets measured from it are the design's own
// (whatever the export's translation) and a simple origin stays simple.
Vec3 frame_origin(const std::vector<PreparedPart>& parts, double eps) {
  const PreparedPart& first =
      *std::find_if(parts.begin(), parts.end(), [](const PreparedPart& part) { return !part.points.empty(); });
  Vec3 origin;
  for (int k = 0; k < 3; ++k)
    origin[k] = first.points.front()[k].is_integer()
                    ? first.points.front()[k]
                    : simplest_between(first.approx_points.front()[k] - kOriginWindow * eps,
                                       first.approx_points.front()[k] + kOriginWindow * eps);
  return origin;
}

// Step 3: the frame.
Frame choose_frame(const std::vector<PreparedPart>& parts, const std::vector<DirectionCluster>& clusters, double eps,
                   double max_angle) {
  Frame frame = identity_frame(frame_origin(parts, eps));
  const std::size_t small_here = small_directions(clusters, eps, max_angle);
  if (small_here == clusters.size()) return frame;
  std::optional<std::array<Double3, 3>> axes = perpendicular_frame(clusters, max_angle);
  if (!axes) axes = matched_frame(clusters, eps, max_angle);
  if (!axes) return frame;
  double extent = eps;
  for (const PreparedPart& part : parts)
    for (const Double3& x : part.approx_points) extent = std::max(extent, norm(x - frame.approx_origin));
  // Fine enough that rounding the rotation moves no vertex by more than eps / 16.
  const double scale = std::exp2(std::ceil(std::log2(32 * extent / eps)));
  const Frame rotated = rational_rotation(*axes, scale, frame.origin);
  std::vector<DirectionCluster> turned = clusters;
  for (DirectionCluster& cluster : turned) {
    cluster.mean = rotated.to_frame(cluster.mean + rotated.approx_origin);
    cluster.given.reset();
  }
  return small_directions(turned, eps, max_angle) > small_here ? rotated : frame;
}

// Every float point, triangle, facet and cluster measured in the frame.
void move_to_frame(const Frame& frame, std::vector<PreparedPart>& parts, std::vector<Triangle>& triangles,
                   std::vector<Facet>& facets, std::vector<DirectionCluster>& clusters) {
  for (PreparedPart& part : parts)
    for (Double3& x : part.approx_points) x = frame.to_frame(x);
  triangles = collect_triangles(parts);
  for (Facet& facet : facets) measure(facet, triangles, parts);
  for (DirectionCluster& cluster : clusters) {
    measure(cluster, facets);
    if (frame.rotated) cluster.given.reset();
  }
}

void snap_directions(std::vector<DirectionCluster>& clusters, double eps, double max_angle) {
  for (DirectionCluster& cluster : clusters) {
    if (cluster.given) {
      cluster.normal = *cluster.given;
      if (dot(approx(cluster.normal), cluster.mean) < 0) cluster.normal = -cluster.normal;
      continue;
    }
    // Beyond kLargestEntry (a tilt bound below double precision), the
    // finest rounding of the mean.
    const std::optional<Vec3> direction =
        integer_direction(cluster.mean, tilt_bound(cluster, eps, max_angle), kLargestEntry);
    cluster.normal = direction ? *direction
                               : primitive({Rational::from_double(std::nearbyint(kLargestEntry * cluster.mean[0])),
                                            Rational::from_double(std::nearbyint(kLargestEntry * cluster.mean[1])),
                                            Rational::from_double(std::nearbyint(kLargestEntry * cluster.mean[2]))});
  }
}

// Steps 2 to 5 as they went, for the output and the report.
struct Snapping {
  std::vector<PreparedPart> parts;
  std::vector<Triangle> triangles;
  Touching touching;
  std::vector<std::size_t> facet_of;  // per triangle
  std::vector<Facet> facets;
  std::vector<std::size_t> cluster_of;  // per facet
  std::vector<DirectionCluster> clusters;
  Frame frame;
  std::vector<PlaneGroup> groups;
  std::vector<std::size_t> group_of_facet;

  std::size_t input_face(std::size_t facet) const {
    return parts[facets[facet].part].faces[triangles[facets[facet].triangles.front()].face].input_index;
  }
  std::size_t faces_in(std::size_t facet) const {
    std::set<std::size_t> faces;
    for (const std::size_t t : facets[facet].triangles) faces.insert(triangles[t].face);
    return faces.size();
  }
};

// Step 1 for every part, with what it repaired.
std::vector<PreparedPart> prepare_parts(const std::vector<PartMesh>& input, double eps, ToleranceReport& report) {
  std::vector<PreparedPart> parts;
  for (std::size_t p = 0; p < input.size(); ++p) {
    parts.push_back(prepare(input[p], eps));
    const PartRepairs repairs{p, input[p].vertices.size() - parts.back().points.size(), parts.back().inserted_vertices,
                              parts.back().dropped_faces};
    report.t_junction_vertices += repairs.inserted_vertices;
    if (repairs.merged_vertices + repairs.inserted_vertices + repairs.dropped_faces > 0)
      report.repairs.push_back(repairs);
  }
  return parts;
}

// Steps 2 to 4: facets, directions, the frame and the planes.
void find_planes(Snapping& s, double eps, double max_angle, double max_move) {
  s.triangles = collect_triangles(s.parts);
  const ToleranceTests tests(s.parts, eps, max_angle);
  s.touching = find_touching(s.parts, s.triangles, tests, eps);
  s.facets = make_facets(s.parts, s.triangles, s.touching.touches, tests, s.facet_of);
  for (Facet& facet : s.facets) measure(facet, s.triangles, s.parts);
  s.clusters = cluster_directions(s.facets, max_angle, s.cluster_of);
  for (DirectionCluster& cluster : s.clusters) {
    measure(cluster, s.facets);
    cluster.given = given_direction(cluster, s.facets, s.triangles, s.parts);
  }
  s.frame = choose_frame(s.parts, s.clusters, eps, max_angle);
  move_to_frame(s.frame, s.parts, s.triangles, s.facets, s.clusters);
  snap_directions(s.clusters, eps, max_angle);
  std::vector<std::pair<std::size_t, std::size_t>> touching_facets;
  for (const auto& [a, b] : s.touching.pairs) touching_facets.emplace_back(s.facet_of[a], s.facet_of[b]);
  s.groups = group_offsets(s.facets, s.clusters, s.cluster_of, touching_facets, s.parts, s.frame, eps, max_move);
  s.group_of_facet.assign(s.facets.size(), 0);
  for (std::size_t g = 0; g < s.groups.size(); ++g)
    for (const std::size_t f : s.groups[g].facets) s.group_of_facet[f] = g;
}

// Step 5's planes at every vertex.
std::vector<std::vector<VertexPlanes>> vertex_planes(const Snapping& s, double eps) {
  std::vector<std::vector<VertexPlanes>> planes_at(s.parts.size());
  for (std::size_t p = 0; p < s.parts.size(); ++p) planes_at[p].resize(s.parts[p].points.size());
  for (std::size_t f = 0; f < s.facets.size(); ++f)
    for (const std::size_t v : s.facets[f].points) {
      planes_at[s.facets[f].part][v].all.insert(s.group_of_facet[f]);
      planes_at[s.facets[f].part][v].own_face = s.input_face(f);
      if (s.facets[f].contact) planes_at[s.facets[f].part][v].contact.insert(s.group_of_facet[f]);
    }
  add_near_planes(planes_at, s.parts, s.facets, s.triangles, s.groups, s.group_of_facet, eps);
  return planes_at;
}

// Step 6 for one part: faces that stayed planar as they were, the others as triangles.
PartMesh output_mesh(const PartMesh& input, const PreparedPart& part, const std::vector<Vec3>& points,
                     ToleranceReport& report) {
  PartMesh mesh;
  mesh.name = input.name;
  mesh.source = input.source;
  mesh.vertices = points;
  for (const PreparedFace& face : part.faces) {
    if (exactly_planar(points, face.loop)) {
      mesh.faces.push_back(face.loop);
      continue;
    }
    if (face.loop.size() > 3) ++report.triangulated_faces;
    for (const std::array<std::size_t, 3>& corners : face.triangles) {
      // A triangle collinear after the moves adds nothing: its edges cancel.
      if (is_zero(cross(points[corners[1]] - points[corners[0]], points[corners[2]] - points[corners[0]]))) continue;
      mesh.faces.push_back({corners[0], corners[1], corners[2]});
    }
  }
  return mesh;
}

void report_clusters(const Snapping& s, ToleranceReport& report) {
  report.rotated_frame = s.frame.rotated;
  if (s.frame.rotated) {
    for (const Vec3& row : s.frame.rotation) report.frame_rotation.push_back(to_vector(row));
    report.frame_origin = to_vector(s.frame.origin);
  }
  for (const DirectionCluster& cluster : s.clusters) {
    NormalCluster out;
    out.normal = to_vector(primitive(s.frame.rotate(cluster.normal)));
    out.given = cluster.given.has_value() && !s.frame.rotated;
    const Double3 n = approx(cluster.normal);
    for (const std::size_t f : cluster.facets) {
      out.faces += s.faces_in(f);
      out.largest_angle_change = std::max(out.largest_angle_change, line_angle(s.facets[f].normal, n));
    }
    report.largest_angle_change = std::max(report.largest_angle_change, out.largest_angle_change);
    report.normal_clusters.push_back(out);
  }
}

TolerancePlane plane_entry(const Snapping& s, const PlaneGroup& group) {
  TolerancePlane out;
  out.cluster = group.cluster;
  // normal . x = offset in the world, with the primitive integer normal.
  const Vec3 world = s.frame.rotate(group.normal);
  const Vec3 normal = primitive(world);
  int k = 0;
  while (world[k].is_zero()) ++k;
  out.normal = to_vector(normal);
  out.offset = normal[k] / world[k] * (group.offset + dot(world, s.frame.origin));
  std::set<std::size_t> parts_on;
  for (const std::size_t f : group.facets) parts_on.insert(s.facets[f].part);
  out.parts.assign(parts_on.begin(), parts_on.end());
  out.touching = group.touching;
  out.given = group.given;
  out.moved_vertices = group.moved;
  const double length = norm(approx(group.normal));
  for (std::size_t i = 0; i < group.facets.size(); ++i) {
    out.faces += s.faces_in(group.facets[i]);
    if (!group.given)
      out.largest_offset_change =
          std::max(out.largest_offset_change, std::abs(group.facet_offsets[i] - group.offset.to_double() / length));
  }
  return out;
}

// The planes, and the faces each made coplanar with its plane's first and
// parallel with its cluster's first plane.
void report_planes(const Snapping& s, ToleranceReport& report) {
  std::vector<std::size_t> first_group_of_cluster(s.clusters.size(), s.groups.size());
  for (std::size_t g = 0; g < s.groups.size(); ++g) {
    const PlaneGroup& group = s.groups[g];
    report.planes.push_back(plane_entry(s, group));
    report.largest_offset_change = std::max(report.largest_offset_change, report.planes.back().largest_offset_change);
    if (group.touching) ++report.contact_planes;
    ++report.normal_clusters[group.cluster].planes;
    const std::size_t first = group.facets.front();
    for (std::size_t i = 1; i < group.facets.size() && !group.given; ++i)
      report.changes.push_back({ToleranceChange::made_coplanar, s.facets[first].part, s.input_face(first),
                                s.facets[group.facets[i]].part, s.input_face(group.facets[i]),
                                std::abs(group.facet_offsets[i] - group.facet_offsets[0])});
    if (first_group_of_cluster[group.cluster] == s.groups.size()) {
      first_group_of_cluster[group.cluster] = g;
      continue;
    }
    DirectionCluster pair;
    pair.facets = {s.groups[first_group_of_cluster[group.cluster]].facets.front(), first};
    const std::size_t a = pair.facets[0];
    if (!given_direction(pair, s.facets, s.triangles, s.parts))  // not exactly parallel before
      report.changes.push_back({ToleranceChange::made_parallel, s.facets[a].part, s.input_face(a), s.facets[first].part,
                                s.input_face(first), line_angle(s.facets[a].normal, s.facets[first].normal)});
  }
}

void report_touching(const Snapping& s, ToleranceReport& report) {
  for (const auto& [key, gap] : s.touching.face_pairs) {
    // On a plane given exactly, the floating-point heights are rounding noise.
    if (s.groups[s.group_of_facet[s.facet_of[gap.triangle]]].given) continue;
    if (gap.highest > 0) {
      report.changes.push_back(
          {ToleranceChange::gap_closed, key.part_a, key.face_a, key.part_b, key.face_b, gap.highest});
      report.largest_gap = std::max(report.largest_gap, gap.highest);
    }
    if (gap.lowest < 0) {
      report.changes.push_back(
          {ToleranceChange::overlap_removed, key.part_a, key.face_a, key.part_b, key.face_b, -gap.lowest});
      report.largest_overlap = std::max(report.largest_overlap, -gap.lowest);
    }
  }
  report.snapped_face_pairs = s.touching.face_pairs.size();
}

}  // namespace

std::vector<PartMesh> snap_to_tolerance(const std::vector<PartMesh>& input, const ToleranceOptions& options,
                                        ToleranceReport& report) {
  check_options(options);
  const double eps = options.distance.to_double();
  const double max_move = options.max_move_factor * eps;
  report = ToleranceReport{};
  report.distance = options.distance;
  report.max_angle = options.max_angle;
  Snapping s;
  s.parts = prepare_parts(input, eps, report);
  if (std::all_of(s.parts.begin(), s.parts.end(), [](const PreparedPart& part) { return part.points.empty(); }))
    return input;  // nothing to snap
  find_planes(s, eps, options.max_angle, max_move);
  VertexMoves moves = move_vertices(s.parts, vertex_planes(s, eps), s.groups, s.frame, input, eps, max_move);
  report.moved_vertices = moves.moved;
  report.largest_move = moves.largest;
  std::vector<PartMesh> output;
  for (std::size_t p = 0; p < s.parts.size(); ++p)
    output.push_back(output_mesh(input[p], s.parts[p], moves.points[p], report));
  report_clusters(s, report);
  report_planes(s, report);
  report_touching(s, report);
  report.changes.insert(report.changes.end(), moves.onto_faces.begin(), moves.onto_faces.end());
  return output;
}

}  // namespace interlock

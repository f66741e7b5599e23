#include "contact_kinds.h"

#include <algorithm>
#include <numeric>
#include <optional>
#include <set>
#include <utility>

#include "contact_areas.h"

namespace interlock {
namespace {

// Where a point lies on a solid, from the faces that contain it: the number
// of independent directions among their normals.
enum class Feature { none = 0, face = 1, edge = 2, vertex = 3 };

Feature feature_at(const Solid& solid, const std::vector<std::size_t>& faces) {
  if (faces.empty()) return Feature::none;
  const Vec3& first = solid.faces[faces.front()].normal;
  for (std::size_t f : faces) {
    const Vec3 line = cross(first, solid.faces[f].normal);
    if (is_zero(line)) continue;
    // Two planes meet in `line`: an edge unless a third plane crosses it.
    for (std::size_t g : faces)
      if (!dot(solid.faces[g].normal, line).is_zero()) return Feature::vertex;
    return Feature::edge;
  }
  return Feature::face;  // one plane (coplanar faces, a flat diagonal)
}

// Coplanar faces of a and b with opposite normals both continue on one side
// of the segment through m along d: the segment bounds an area of contact,
// and a's face there names its plane.
std::optional<std::size_t> area_beside(const Solid& a, const Solid& b, const Vec3& m, const Vec3& d,
                                       const std::vector<std::size_t>& faces_a,
                                       const std::vector<std::size_t>& faces_b) {
  for (std::size_t f : faces_a)
    for (std::size_t g : faces_b) {
      const SolidFace& face_a = a.faces[f];
      const SolidFace& face_b = b.faces[g];
      if (!same_direction(face_a.normal, -face_b.normal)) continue;
      const Vec3 across = cross(face_a.normal, d);
      for (const Vec3& x : {across, -across})
        if (face_interior_along(a, face_a, m, x).value_or(false) &&
            face_interior_along(b, face_b, m, x).value_or(false))
          return f;
    }
  return std::nullopt;
}

struct PlaneLess {
  bool operator()(const std::pair<Vec3, Rational>& x, const std::pair<Vec3, Rational>& y) const {
    if (lex_less(x.first, y.first)) return true;
    if (lex_less(y.first, x.first)) return false;
    return x.second < y.second;
  }
};

struct DisjointSets {
  std::vector<std::size_t> parent;
  explicit DisjointSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  std::size_t find(std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(std::size_t x, std::size_t y) { parent[find(x)] = find(y); }
};

std::pair<Feature, Feature> sorted(Feature x, Feature y) { return x < y ? std::pair{x, y} : std::pair{y, x}; }

enum class SegmentKind { edge_face, collinear_edge_edge, other };

SegmentKind segment_kind(Feature on_a, Feature on_b) {
  const auto features = sorted(on_a, on_b);
  if (features == std::pair{Feature::face, Feature::edge}) return SegmentKind::edge_face;
  if (features == std::pair{Feature::edge, Feature::edge}) return SegmentKind::collinear_edge_edge;
  return SegmentKind::other;
}

void count_isolated_point(Feature on_a, Feature on_b, ContactKinds& out) {
  const auto features = sorted(on_a, on_b);
  if (features == std::pair{Feature::face, Feature::vertex}) {
    ++out.vertex_face;
  } else if (features == std::pair{Feature::edge, Feature::edge}) {
    ++out.crossing_edge_edge;  // parallel edges would touch along a segment
  } else if (features == std::pair{Feature::edge, Feature::vertex}) {
    ++out.vertex_edge;
  } else if (features == std::pair{Feature::vertex, Feature::vertex}) {
    ++out.vertex_vertex;
  } else {
    ++out.other;
  }
}

struct Segment {
  std::size_t ends[2];
  Vec3 direction;
  bool area = false;
  SegmentKind kind = SegmentKind::other;
};

// The contact set's segments between its points, with the planes of the
// face-face areas beside them.
struct ContactGraph {
  std::vector<Segment> segments;
  std::vector<std::vector<std::size_t>> incident;  // segments at each point
  std::set<std::pair<Vec3, Rational>, PlaneLess> area_planes;
};

ContactGraph contact_graph(const Solid& a, const Solid& b, const BoundaryIntersection& set,
                           const std::vector<std::vector<std::size_t>>& faces_a,
                           const std::vector<std::vector<std::size_t>>& faces_b, ContactKinds& out) {
  const std::size_t point_count = set.points.size();
  const auto point_index = [&](const Vec3& p) {
    return static_cast<std::size_t>(std::lower_bound(set.points.begin(), set.points.end(), p, Vec3Less{}) -
                                    set.points.begin());
  };
  // Segment ends are always among the points (boundary_intersection.h); a
  // segment without them could not be placed in a region.
  const auto is_point = [&](const Vec3& p) {
    const std::size_t i = point_index(p);
    return i < point_count && !lex_less(p, set.points[i]);
  };
  ContactGraph graph;
  graph.incident.resize(point_count);
  for (std::size_t k = 0; k < set.segments.size(); ++k) {
    const std::array<Vec3, 2>& s = set.segments[k];
    if (!is_point(s[0]) || !is_point(s[1])) {
      ++out.other;
      continue;
    }
    const std::size_t q = point_count + k;
    Segment segment{{point_index(s[0]), point_index(s[1])}, s[1] - s[0]};
    const Vec3 middle = Rational(1, 2) * (s[0] + s[1]);
    if (const std::optional<std::size_t> f = area_beside(a, b, middle, segment.direction, faces_a[q], faces_b[q])) {
      segment.area = true;
      graph.area_planes.insert({a.faces[*f].normal, a.faces[*f].offset});
    }
    segment.kind = segment_kind(feature_at(a, faces_a[q]), feature_at(b, faces_b[q]));
    for (std::size_t end : segment.ends) graph.incident[end].push_back(graph.segments.size());
    graph.segments.push_back(segment);
  }
  return graph;
}

// Joins the points of each convex piece of the area on `plane` in
// `regions`, and the pieces that meet (an area's outer boundary to its
// holes'); returns one point of each piece.
std::vector<std::size_t> join_area(const Solid& a, const Solid& b, const BoundaryIntersection& set,
                                   const std::pair<Vec3, Rational>& plane, DisjointSets& regions) {
  const auto& [normal, offset] = plane;
  const std::vector<AreaPiece> pieces = contact_area_pieces(a, b, normal, offset);
  std::vector<std::size_t> in_plane;
  for (std::size_t p = 0; p < set.points.size(); ++p)
    if (dot(normal, set.points[p]) == offset) in_plane.push_back(p);
  // Each piece as the first of the points it contains (the area's
  // boundary is among the points, so every piece contains some).
  std::vector<std::optional<std::size_t>> representative(pieces.size());
  for (std::size_t i = 0; i < pieces.size(); ++i)
    for (std::size_t p : in_plane)
      if (piece_contains(pieces[i], set.points[p])) {
        if (representative[i]) regions.unite(*representative[i], p);
        representative[i] = p;
      }
  for (std::size_t i = 0; i < pieces.size(); ++i)
    for (std::size_t j = i + 1; j < pieces.size(); ++j)
      if (representative[i] && representative[j] &&
          regions.find(*representative[i]) != regions.find(*representative[j]) && pieces_meet(pieces[i], pieces[j]))
        regions.unite(*representative[i], *representative[j]);
  std::vector<std::size_t> out;
  for (const std::optional<std::size_t>& r : representative)
    if (r) out.push_back(*r);
  return out;
}

// Regions: the points, joined by the segments and by the convex pieces of
// the areas; those with an area are face-face polygons.
void count_regions(const Solid& a, const Solid& b, const BoundaryIntersection& set, const ContactGraph& graph,
                   ContactKinds& out) {
  const std::size_t point_count = set.points.size();
  DisjointSets regions(point_count);
  for (const Segment& segment : graph.segments) regions.unite(segment.ends[0], segment.ends[1]);
  std::set<std::size_t> area_roots;
  for (const auto& plane : graph.area_planes)
    for (std::size_t r : join_area(a, b, set, plane, regions)) area_roots.insert(r);
  std::set<std::size_t> roots, polygon_roots;
  for (std::size_t p = 0; p < point_count; ++p) roots.insert(regions.find(p));
  for (std::size_t r : area_roots) polygon_roots.insert(regions.find(r));
  out.regions = roots.size();
  out.face_face_polygons = polygon_roots.size();
}

// A polygon's corners: where its boundary (the segments beside the area)
// turns. Runs: other segments of one kind meeting in a straight line are
// one contact, also when they hang on a polygon. Isolated points by kind.
void count_corners_runs_and_points(const Solid& a, const Solid& b, const ContactGraph& graph,
                                   const std::vector<std::vector<std::size_t>>& faces_a,
                                   const std::vector<std::vector<std::size_t>>& faces_b, ContactKinds& out) {
  const std::vector<Segment>& segments = graph.segments;
  DisjointSets runs(segments.size());
  for (std::size_t p = 0; p < graph.incident.size(); ++p) {
    std::vector<std::size_t> boundary, others;
    for (std::size_t k : graph.incident[p]) (segments[k].area ? boundary : others).push_back(k);
    if (!boundary.empty()) {
      const bool straight_through =
          boundary.size() == 2 && is_zero(cross(segments[boundary[0]].direction, segments[boundary[1]].direction));
      if (!straight_through) ++out.face_face_vertices;
    }
    if (graph.incident[p].empty()) count_isolated_point(feature_at(a, faces_a[p]), feature_at(b, faces_b[p]), out);
    for (std::size_t i = 0; i < others.size(); ++i)
      for (std::size_t j = i + 1; j < others.size(); ++j)
        if (segments[others[i]].kind == segments[others[j]].kind &&
            is_zero(cross(segments[others[i]].direction, segments[others[j]].direction)))
          runs.unite(others[i], others[j]);
  }
  for (std::size_t k = 0; k < segments.size(); ++k) {
    if (segments[k].area || runs.find(k) != k) continue;
    switch (segments[k].kind) {
      case SegmentKind::edge_face:
        ++out.edge_face;
        break;
      case SegmentKind::collinear_edge_edge:
        ++out.collinear_edge_edge;
        break;
      case SegmentKind::other:
        ++out.other;
        break;
    }
  }
}

}  // namespace

ContactKinds contact_kinds(const Solid& a, const Solid& b, const BoundaryIntersection& set,
                           const std::vector<std::vector<std::size_t>>& faces_a,
                           const std::vector<std::vector<std::size_t>>& faces_b) {
  ContactKinds out;
  const ContactGraph graph = contact_graph(a, b, set, faces_a, faces_b, out);
  count_regions(a, b, set, graph, out);
  count_corners_runs_and_points(a, b, graph, faces_a, faces_b, out);
  return out;
}

}  // namespace interlock

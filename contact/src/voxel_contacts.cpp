#include "interlock/contact/voxel_contacts.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace interlock {
namespace {

using Point2 = std::array<long long, 2>;

// A point-plane constraint with an axis normal: normal = sign * e_axis.
struct AxisPointPlane {
  GridPoint point{};
  int axis = 0;
  int sign = 1;
  friend bool operator<(const AxisPointPlane& a, const AxisPointPlane& b) {
    return std::tie(a.point, a.axis, a.sign) < std::tie(b.point, b.axis, b.sign);
  }
  friend bool operator==(const AxisPointPlane& a, const AxisPointPlane& b) {
    return a.point == b.point && a.axis == b.axis && a.sign == b.sign;
  }
};

using Alternative = std::vector<AxisPointPlane>;  // sorted, unique

struct UnionKey {
  std::size_t moving = 0;
  std::size_t fixed = 0;
  std::vector<Alternative> alternatives;  // sorted, an antichain under inclusion
  friend bool operator<(const UnionKey& a, const UnionKey& b) {
    return std::tie(a.moving, a.fixed, a.alternatives) < std::tie(b.moving, b.fixed, b.alternatives);
  }
};

// (moving, fixed, normal axis, normal sign, plane coordinate).
using FaceKey = std::tuple<std::size_t, std::size_t, int, int, long long>;

// The two coordinates of a plane perpendicular to `axis`, in axis order.
std::array<int, 2> plane_axes(int axis) {
  if (axis == 0) return {1, 2};
  if (axis == 1) return {0, 2};
  return {0, 1};
}

long long cross(const Point2& o, const Point2& a, const Point2& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

// Vertices of the convex hull, counter-clockwise from the smallest point,
// collinear points removed (Andrew's monotone chain). Coordinates are at most
// about 10^8 in magnitude, so the products fit in 64 bits.
std::vector<Point2> convex_hull(std::vector<Point2> points) {
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  std::vector<Point2> hull(2 * points.size());
  std::size_t k = 0;
  for (const Point2& p : points) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    const Point2& p = points[i];
    while (k >= lower && cross(hull[k - 2], hull[k - 1], p) <= 0) --k;
    hull[k++] = p;
  }
  hull.resize(k - 1);
  return hull;
}

// p in the closed convex polygon `hull` (counter-clockwise, >= 3 vertices).
bool in_hull(const std::vector<Point2>& hull, const Point2& p) {
  if (hull.size() < 3) return false;
  for (std::size_t i = 0; i < hull.size(); ++i)
    if (cross(hull[i], hull[(i + 1) % hull.size()], p) < 0) return false;
  return true;
}

Vector to_vector(const GridPoint& p) { return {Rational(p[0]), Rational(p[1]), Rational(p[2])}; }

Vector axis_normal(int axis, int sign) {
  Vector n(3, Rational(0));
  n[static_cast<std::size_t>(axis)] = Rational(sign);
  return n;
}

// Removes alternatives that contain another one (X or (X and Y) is X).
void make_antichain(std::vector<Alternative>& alternatives) {
  for (Alternative& a : alternatives) {
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
  }
  std::sort(alternatives.begin(), alternatives.end());
  alternatives.erase(std::unique(alternatives.begin(), alternatives.end()), alternatives.end());
  std::vector<Alternative> kept;
  for (std::size_t i = 0; i < alternatives.size(); ++i) {
    bool redundant = false;
    for (std::size_t j = 0; j < alternatives.size() && !redundant; ++j)
      redundant =
          j != i && alternatives[j].size() < alternatives[i].size() &&
          std::includes(alternatives[i].begin(), alternatives[i].end(), alternatives[j].begin(), alternatives[j].end());
    if (!redundant) kept.push_back(alternatives[i]);
  }
  alternatives = std::move(kept);
}

// u1 implies u2: every alternative of u1 contains an alternative of u2.
bool implies(const UnionKey& u1, const UnionKey& u2) {
  for (const Alternative& a1 : u1.alternatives) {
    bool found = false;
    for (const Alternative& a2 : u2.alternatives)
      if (std::includes(a1.begin(), a1.end(), a2.begin(), a2.end())) {
        found = true;
        break;
      }
    if (!found) return false;
  }
  return true;
}

void check_grid(const VoxelGrid& grid) {
  std::size_t total = grid.nx;
  for (const std::size_t n : {grid.ny, grid.nz}) {
    if (n != 0 && total > std::numeric_limits<std::size_t>::max() / n)
      throw std::invalid_argument("voxel grid: dimensions too large");
    total *= n;
  }
  if (total != grid.cells.size())
    throw std::invalid_argument("voxel grid: " + std::to_string(grid.cells.size()) + " cells for dimensions " +
                                std::to_string(grid.nx) + " x " + std::to_string(grid.ny) + " x " +
                                std::to_string(grid.nz));
  for (const std::size_t v : grid.cells)
    if (v > grid.ids.size())
      throw std::invalid_argument("voxel grid: cell value " + std::to_string(v) + " but only " +
                                  std::to_string(grid.ids.size()) + " part ids");
}

// Two neighbouring cubes of different parts, oriented: the part with the
// smaller index moves, D = fixed_cell - moving_cell.
struct CubePair {
  std::size_t moving = 0;
  std::size_t fixed = 0;
  GridPoint moving_cell{};
  GridPoint fixed_cell{};

  GridPoint offset() const {
    return {fixed_cell[0] - moving_cell[0], fixed_cell[1] - moving_cell[1], fixed_cell[2] - moving_cell[2]};
  }
  // The common corner coordinates: max(moving_k, fixed_k) on the axes with D_k != 0.
  GridPoint common_corner() const {
    GridPoint p = moving_cell;
    for (int k = 0; k < 3; ++k) p[k] = std::max(moving_cell[k], fixed_cell[k]);
    return p;
  }
};

int nonzero_axes(const GridPoint& d) {
  return static_cast<int>(std::count_if(d.begin(), d.end(), [](long long c) { return c != 0; }));
}

struct NeighbourPairs {
  std::map<FaceKey, std::vector<Point2>> faces;  // corners of the common squares
  std::vector<CubePair> degenerate;              // edge and vertex neighbours, in scan order
};

// Every unordered pair of neighbouring cells of different parts, once: the
// 13 offsets whose first nonzero component is positive.
NeighbourPairs neighbour_pairs(const VoxelGrid& grid, VoxelContactStats& stats) {
  const long long n[3] = {static_cast<long long>(grid.nx), static_cast<long long>(grid.ny),
                          static_cast<long long>(grid.nz)};
  std::vector<GridPoint> offsets;
  for (long long dx = -1; dx <= 1; ++dx)
    for (long long dy = -1; dy <= 1; ++dy)
      for (long long dz = -1; dz <= 1; ++dz) {
        const GridPoint d{dx, dy, dz};
        const auto first = std::find_if(d.begin(), d.end(), [](long long c) { return c != 0; });
        if (first != d.end() && *first > 0) offsets.push_back(d);
      }
  const auto value = [&](const GridPoint& c) {
    return grid.at(static_cast<std::size_t>(c[0]), static_cast<std::size_t>(c[1]), static_cast<std::size_t>(c[2]));
  };
  NeighbourPairs out;
  for (long long z = 0; z < n[2]; ++z)
    for (long long y = 0; y < n[1]; ++y)
      for (long long x = 0; x < n[0]; ++x) {
        const GridPoint c{x, y, z};
        const std::size_t v = value(c);
        if (v == 0) continue;
        for (const GridPoint& d : offsets) {
          const GridPoint e{x + d[0], y + d[1], z + d[2]};
          if (e[0] < 0 || e[1] < 0 || e[2] < 0 || e[0] >= n[0] || e[1] >= n[1] || e[2] >= n[2]) continue;
          const std::size_t w = value(e);
          if (w == 0 || w == v) continue;
          const CubePair pair = v < w ? CubePair{v - 1, w - 1, c, e} : CubePair{w - 1, v - 1, e, c};
          const int nonzero = nonzero_axes(d);
          if (nonzero == 1) {
            ++stats.face_pairs;
            const int k = d[0] != 0 ? 0 : d[1] != 0 ? 1 : 2;
            const auto [i, j] = plane_axes(k);
            const GridPoint& ca = pair.moving_cell;
            std::vector<Point2>& corners = out.faces[FaceKey{
                pair.moving, pair.fixed, k, static_cast<int>(-pair.offset()[k]), pair.common_corner()[k]}];
            for (long long di = 0; di <= 1; ++di)
              for (long long dj = 0; dj <= 1; ++dj) corners.push_back(Point2{ca[i] + di, ca[j] + dj});
            continue;
          }
          ++(nonzero == 3 ? stats.vertex_pairs : stats.edge_pairs);
          out.degenerate.push_back(pair);
        }
      }
  return out;
}

// Regular contacts: the hull vertices per (pair, normal, plane), appended
// to `contacts`; returns the hulls.
std::map<FaceKey, std::vector<Point2>> add_regular_contacts(std::map<FaceKey, std::vector<Point2>> faces,
                                                            std::vector<Contact>& contacts) {
  std::map<FaceKey, std::vector<Point2>> hulls;
  for (auto& [key, corners] : faces) {
    std::vector<Point2> hull = convex_hull(std::move(corners));
    const auto& [a, b, axis, sign, plane] = key;
    const auto [i, j] = plane_axes(axis);
    for (const Point2& h : hull) {
      GridPoint point{};
      point[axis] = plane;
      point[i] = h[0];
      point[j] = h[1];
      contacts.push_back(Contact{a, b, to_vector(point), axis_normal(axis, sign)});
    }
    hulls.emplace_hint(hulls.end(), key, std::move(hull));
  }
  return hulls;
}

// The other end of the edge from p of a cube pair with offset d (p + e_k for the axis with d_k = 0).
GridPoint second_end(GridPoint p, const GridPoint& d) {
  for (int k = 0; k < 3; ++k)
    if (d[k] == 0) p[k] += 1;
  return p;
}

// One union contact of a degenerate cube pair, before merging: it sits at
// `point` (the common vertex; under the outer bound the edge's end; under
// the inner bound the edge's first end, the other is point + e_k for the
// axis with D_k = 0). Its union key is a function of (moving, fixed, point,
// D) and determines them back (the point-planes carry the points and -D_k on
// the nonzero axes), so equal instances are exactly the identical union
// contacts. `pair` indexes the degenerate cube pairs, for the sources.
struct UnionInstance {
  std::size_t moving = 0;
  std::size_t fixed = 0;
  GridPoint point{};
  GridPoint offset{};
  std::size_t pair = 0;

  bool same_union(const UnionInstance& o) const {
    return moving == o.moving && fixed == o.fixed && point == o.point && offset == o.offset;
  }
  friend bool operator<(const UnionInstance& a, const UnionInstance& b) {
    return std::tie(a.moving, a.fixed, a.point, a.offset, a.pair) <
           std::tie(b.moving, b.fixed, b.point, b.offset, b.pair);
  }
};

// The instances of every degenerate pair, sorted: identical union contacts
// are adjacent, their cube pairs in scan order.
std::vector<UnionInstance> union_instances(const std::vector<CubePair>& degenerate, ContactBound bound) {
  std::vector<UnionInstance> instances;
  instances.reserve(degenerate.size());
  for (std::size_t u = 0; u < degenerate.size(); ++u) {
    const CubePair& pair = degenerate[u];
    const GridPoint d = pair.offset();
    const GridPoint p = pair.common_corner();
    instances.push_back({pair.moving, pair.fixed, p, d, u});
    if (nonzero_axes(d) == 2 && bound == ContactBound::outer)
      instances.push_back({pair.moving, pair.fixed, second_end(p, d), d, u});
  }
  std::sort(instances.begin(), instances.end());
  return instances;
}

// Under the inner bound an edge's union sits at both ends of the edge.
bool on_segment(const UnionInstance& instance, ContactBound bound) {
  return nonzero_axes(instance.offset) == 2 && bound == ContactBound::inner;
}

// The point-plane n_k = -D_k e_k of an instance at `point`.
AxisPointPlane plane_at(const GridPoint& point, const UnionInstance& instance, int k) {
  return AxisPointPlane{point, k, static_cast<int>(-instance.offset[k])};
}

// One alternative per axis with D_k != 0: n_k at the point (and at the
// edge's second end on a segment).
UnionKey union_key(const UnionInstance& instance, ContactBound bound) {
  UnionKey key{instance.moving, instance.fixed, {}};
  for (int k = 0; k < 3; ++k) {
    if (instance.offset[k] == 0) continue;
    key.alternatives.push_back({plane_at(instance.point, instance, k)});
    if (on_segment(instance, bound))
      key.alternatives.back().push_back(plane_at(second_end(instance.point, instance.offset), instance, k));
  }
  make_antichain(key.alternatives);
  return key;
}

DegenerateSource degenerate_source(const UnionInstance& instance, const CubePair& pair, ContactBound bound) {
  DegenerateSource source;
  source.moving_cell = pair.moving_cell;
  source.fixed_cell = pair.fixed_cell;
  source.p = pair.common_corner();
  source.q = source.p;
  if (nonzero_axes(instance.offset) == 3) {
    source.kind = DegenerateKind::vertex;
    source.union_points = {source.p};
    return source;
  }
  source.kind = DegenerateKind::edge;
  source.q = second_end(source.p, instance.offset);
  source.union_points = bound == ContactBound::outer ? std::vector<GridPoint>{instance.point}
                                                     : std::vector<GridPoint>{source.p, source.q};
  return source;
}

// Some alternative of the instance's union key holds wherever the pair's
// regular contacts do (without building the key: most are implied).
bool implied_by_regular(const UnionInstance& instance, ContactBound bound,
                        const std::map<FaceKey, std::vector<Point2>>& hulls) {
  const auto holds = [&](const AxisPointPlane& pp) {
    const auto it = hulls.find(FaceKey{instance.moving, instance.fixed, pp.axis, pp.sign, pp.point[pp.axis]});
    if (it == hulls.end()) return false;
    const auto [i, j] = plane_axes(pp.axis);
    return in_hull(it->second, Point2{pp.point[i], pp.point[j]});
  };
  for (int k = 0; k < 3; ++k)
    if (instance.offset[k] != 0 && holds(plane_at(instance.point, instance, k)) &&
        (!on_segment(instance, bound) || holds(plane_at(second_end(instance.point, instance.offset), instance, k))))
      return true;
  return false;
}

// Identical union contacts merged, those implied by the regular contacts
// dropped: the others with their sources.
std::map<UnionKey, std::vector<DegenerateSource>> distinct_unions(const std::vector<CubePair>& degenerate,
                                                                  const std::map<FaceKey, std::vector<Point2>>& hulls,
                                                                  ContactBound bound, VoxelContactStats& stats) {
  const std::vector<UnionInstance> instances = union_instances(degenerate, bound);
  std::map<UnionKey, std::vector<DegenerateSource>> merged;
  for (std::size_t first = 0, last = 0; first < instances.size(); first = last) {
    while (last < instances.size() && instances[last].same_union(instances[first])) ++last;
    stats.merged_unions += last - first - 1;
    if (implied_by_regular(instances[first], bound, hulls)) {
      ++stats.implied_unions;
      continue;
    }
    std::vector<DegenerateSource>& sources = merged[union_key(instances[first], bound)];
    for (std::size_t k = first; k < last; ++k)
      sources.push_back(degenerate_source(instances[k], degenerate[instances[k].pair], bound));
  }
  return merged;
}

// The union contacts that another one of the same pair implies. An implying
// union shares a point-plane with the implied one (its first alternative
// contains one of the other's), so only those are compared.
std::vector<bool> dominated_unions(const std::vector<const UnionKey*>& keys) {
  std::map<std::tuple<std::size_t, std::size_t, AxisPointPlane>, std::vector<std::size_t>> users;
  for (std::size_t u = 0; u < keys.size(); ++u)
    for (const Alternative& alternative : keys[u]->alternatives)
      for (const AxisPointPlane& pp : alternative) {
        std::vector<std::size_t>& list = users[{keys[u]->moving, keys[u]->fixed, pp}];
        if (list.empty() || list.back() != u) list.push_back(u);
      }
  const auto is_dominated = [&](std::size_t u) {
    const UnionKey& key = *keys[u];
    for (const Alternative& alternative : key.alternatives)
      for (const AxisPointPlane& pp : alternative)
        for (const std::size_t other : users[{key.moving, key.fixed, pp}])
          if (other != u && implies(*keys[other], key)) return true;
    return false;
  };
  std::vector<bool> dominated(keys.size());
  for (std::size_t u = 0; u < keys.size(); ++u) dominated[u] = is_dominated(u);
  return dominated;
}

UnionContact union_contact(const UnionKey& key) {
  UnionContact contact;
  contact.moving = key.moving;
  contact.fixed = key.fixed;
  for (const Alternative& alternative : key.alternatives) {
    std::vector<PointPlane> constraints;
    for (const AxisPointPlane& pp : alternative)
      constraints.push_back(PointPlane{to_vector(pp.point), axis_normal(pp.axis, pp.sign)});
    contact.alternatives.push_back(std::move(constraints));
  }
  return contact;
}

Vec3 to_vec3(const GridPoint& p) { return {Rational(p[0]), Rational(p[1]), Rational(p[2])}; }

UnionContactPlace union_place(const DegenerateSource& s, ContactBound bound) {
  UnionContactPlace place =
      s.kind == DegenerateKind::vertex
          ? UnionContactPlace::point(to_vec3(s.p))
          : UnionContactPlace::segment(to_vec3(s.p), to_vec3(s.q), bound, to_vec3(s.union_points.front()));
  place.moving_cell = to_vec3(s.moving_cell);
  place.fixed_cell = to_vec3(s.fixed_cell);
  return place;
}

UnionContactNote union_note(const UnionContact& contact, const UnionContactInfo& info, ContactBound bound) {
  UnionContactNote note{UnionContactNote::Source::voxels, contact.moving, contact.fixed, info.from_segment, 0, {}};
  for (const DegenerateSource& s : info.sources) note.places.push_back(union_place(s, bound));
  return note;
}

}  // namespace

VoxelContacts voxel_contacts(const VoxelGrid& grid, ContactBound bound) {
  check_grid(grid);
  VoxelContacts out;
  out.assembly.ambient = 3;
  out.assembly.parts = grid.ids;
  NeighbourPairs pairs = neighbour_pairs(grid, out.stats);
  const std::map<FaceKey, std::vector<Point2>> hulls =
      add_regular_contacts(std::move(pairs.faces), out.assembly.contacts);
  std::map<UnionKey, std::vector<DegenerateSource>> merged = distinct_unions(pairs.degenerate, hulls, bound, out.stats);
  std::vector<const UnionKey*> keys;
  for (const auto& [key, sources] : merged) keys.push_back(&key);
  const std::vector<bool> dominated = dominated_unions(keys);
  std::size_t u = 0;
  for (auto& [key, sources] : merged) {
    if (dominated[u++]) {
      ++out.stats.dominated_unions;
      continue;
    }
    out.assembly.union_contacts.push_back(union_contact(key));
    UnionContactInfo info;
    info.from_segment = std::any_of(sources.begin(), sources.end(),
                                    [](const DegenerateSource& s) { return s.kind == DegenerateKind::edge; });
    info.sources = std::move(sources);
    out.union_info.push_back(std::move(info));
  }
  return out;
}

ContactSet voxel_assembly(const VoxelGrid& grid, ContactBound bound) {
  return std::move(voxel_contacts(grid, bound).assembly);
}

ContactAnalysis voxel_analysis(const VoxelGrid& grid, ContactBound bound) {
  VoxelContacts contacts = voxel_contacts(grid, bound);
  ContactAnalysis out;
  out.pairs = pair_summaries(contacts.assembly);
  for (std::size_t u = 0; u < contacts.union_info.size(); ++u)
    out.union_notes.push_back(union_note(contacts.assembly.union_contacts[u], contacts.union_info[u], bound));
  const VoxelContactStats& s = contacts.stats;
  out.counts = {{"parts", grid.ids.size()},
                {"point_contacts", contacts.assembly.contacts.size()},
                {"union_contacts", contacts.assembly.union_contacts.size()},
                {"face_cube_pairs", s.face_pairs},
                {"edge_cube_pairs", s.edge_pairs},
                {"vertex_cube_pairs", s.vertex_pairs},
                {"implied_unions_dropped", s.implied_unions},
                {"merged_unions", s.merged_unions},
                {"dominated_unions_dropped", s.dominated_unions}};
  out.assembly = std::move(contacts.assembly);
  return out;
}

}  // namespace interlock

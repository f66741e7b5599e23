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

std::string point_text(const GridPoint& p) {
  return "(" + std::to_string(p[0]) + "," + std::to_string(p[1]) + "," + std::to_string(p[2]) + ")";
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

std::string describe(const UnionKey& key, const std::vector<DegenerateSource>& sources, const VoxelGrid& grid,
                     ContactBound bound) {
  const std::string& a = grid.ids[key.moving];
  const std::string& b = grid.ids[key.fixed];
  std::string text = a + " / " + b + ":";
  for (std::size_t i = 0; i < sources.size(); ++i) {
    const DegenerateSource& s = sources[i];
    text += i == 0 ? " " : "; ";
    if (s.kind == DegenerateKind::vertex) {
      text += "vertex " + point_text(s.p);
    } else {
      text += "edge " + point_text(s.p) + "-" + point_text(s.q);
      text += bound == ContactBound::outer ? ", outer bound at " + point_text(s.union_points.front())
                                           : ", inner bound (one plane along the edge)";
    }
    text += " [cells " + point_text(s.moving_cell) + " of " + a + ", " + point_text(s.fixed_cell) + " of " + b + "]";
  }
  return text;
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

}  // namespace

VoxelContacts voxel_contacts(const VoxelGrid& grid, ContactBound bound) {
  check_grid(grid);
  VoxelContacts out;
  out.assembly.ambient = 3;
  out.assembly.parts = grid.ids;

  const long long n[3] = {static_cast<long long>(grid.nx), static_cast<long long>(grid.ny),
                          static_cast<long long>(grid.nz)};
  // The 13 offsets whose first nonzero component is positive: every
  // unordered pair of neighbouring cells is visited once.
  std::vector<GridPoint> offsets;
  for (long long dx = -1; dx <= 1; ++dx)
    for (long long dy = -1; dy <= 1; ++dy)
      for (long long dz = -1; dz <= 1; ++dz) {
        const GridPoint d{dx, dy, dz};
        const auto first = std::find_if(d.begin(), d.end(), [](long long c) { return c != 0; });
        if (first != d.end() && *first > 0) offsets.push_back(d);
      }

  std::map<FaceKey, std::vector<Point2>> faces;  // corners of the common squares
  std::vector<std::pair<UnionKey, DegenerateSource>> degenerate;

  for (long long z = 0; z < n[2]; ++z)
    for (long long y = 0; y < n[1]; ++y)
      for (long long x = 0; x < n[0]; ++x) {
        const std::size_t v =
            grid.at(static_cast<std::size_t>(x), static_cast<std::size_t>(y), static_cast<std::size_t>(z));
        if (v == 0) continue;
        const GridPoint c{x, y, z};
        for (const GridPoint& d : offsets) {
          const GridPoint e{x + d[0], y + d[1], z + d[2]};
          if (e[0] < 0 || e[1] < 0 || e[2] < 0 || e[0] >= n[0] || e[1] >= n[1] || e[2] >= n[2]) continue;
          const std::size_t w =
              grid.at(static_cast<std::size_t>(e[0]), static_cast<std::size_t>(e[1]), static_cast<std::size_t>(e[2]));
          if (w == 0 || w == v) continue;
          // Orient: A = the smaller part index moves, B is fixed, D = c_b - c_a.
          const bool forward = v < w;
          const std::size_t a = (forward ? v : w) - 1;
          const std::size_t b = (forward ? w : v) - 1;
          const GridPoint ca = forward ? c : e;
          const GridPoint cb = forward ? e : c;
          GridPoint D{cb[0] - ca[0], cb[1] - ca[1], cb[2] - ca[2]};
          std::vector<int> axes;  // axes with D_k != 0
          int zero_axis = -1;
          for (int k = 0; k < 3; ++k) {
            if (D[k] != 0)
              axes.push_back(k);
            else
              zero_axis = k;
          }
          // The common corner coordinates: max(ca_k, cb_k) on the nonzero axes.
          GridPoint p = ca;
          for (const int k : axes) p[k] = std::max(ca[k], cb[k]);

          if (axes.size() == 1) {
            ++out.stats.face_pairs;
            const int k = axes[0];
            const auto [i, j] = plane_axes(k);
            std::vector<Point2>& corners = faces[FaceKey{a, b, k, static_cast<int>(-D[k]), p[k]}];
            for (long long di = 0; di <= 1; ++di)
              for (long long dj = 0; dj <= 1; ++dj) corners.push_back(Point2{ca[i] + di, ca[j] + dj});
            continue;
          }

          DegenerateSource source;
          source.moving_cell = ca;
          source.fixed_cell = cb;
          source.p = p;
          source.q = p;
          if (axes.size() == 3) {
            ++out.stats.vertex_pairs;
            source.kind = DegenerateKind::vertex;
            source.union_points = {p};
            UnionKey key{a, b, {}};
            for (const int k : axes) key.alternatives.push_back({AxisPointPlane{p, k, static_cast<int>(-D[k])}});
            degenerate.emplace_back(std::move(key), std::move(source));
            continue;
          }
          ++out.stats.edge_pairs;
          source.kind = DegenerateKind::edge;
          source.q[zero_axis] += 1;
          const GridPoint q = source.q;
          if (bound == ContactBound::outer) {
            for (const GridPoint& end : {p, q}) {
              UnionKey key{a, b, {}};
              for (const int k : axes) key.alternatives.push_back({AxisPointPlane{end, k, static_cast<int>(-D[k])}});
              DegenerateSource at_end = source;
              at_end.union_points = {end};
              degenerate.emplace_back(std::move(key), std::move(at_end));
            }
          } else {
            UnionKey key{a, b, {}};
            for (const int k : axes)
              key.alternatives.push_back(
                  {AxisPointPlane{p, k, static_cast<int>(-D[k])}, AxisPointPlane{q, k, static_cast<int>(-D[k])}});
            source.union_points = {p, q};
            degenerate.emplace_back(std::move(key), std::move(source));
          }
        }
      }

  // Regular contacts: the hull vertices per (pair, normal, plane).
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
      out.assembly.contacts.push_back(Contact{a, b, to_vector(point), axis_normal(axis, sign)});
    }
    hulls.emplace(key, std::move(hull));
  }

  const auto implied_by_regular = [&](std::size_t a, std::size_t b, const AxisPointPlane& pp) {
    const auto it = hulls.find(FaceKey{a, b, pp.axis, pp.sign, pp.point[pp.axis]});
    if (it == hulls.end()) return false;
    const auto [i, j] = plane_axes(pp.axis);
    return in_hull(it->second, Point2{pp.point[i], pp.point[j]});
  };

  // Merge identical union contacts.
  std::map<UnionKey, std::vector<DegenerateSource>> merged;
  for (auto& [key, source] : degenerate) {
    make_antichain(key.alternatives);
    auto [it, inserted] = merged.try_emplace(std::move(key));
    if (!inserted) ++out.stats.merged_unions;
    it->second.push_back(std::move(source));
  }

  // Drop the ones implied by regular contacts.
  std::vector<std::pair<const UnionKey*, const std::vector<DegenerateSource>*>> kept;
  for (const auto& [key, sources] : merged) {
    bool implied = false;
    for (const Alternative& alternative : key.alternatives) {
      implied = std::all_of(alternative.begin(), alternative.end(),
                            [&](const AxisPointPlane& pp) { return implied_by_regular(key.moving, key.fixed, pp); });
      if (implied) break;
    }
    if (implied)
      ++out.stats.implied_unions;
    else
      kept.emplace_back(&key, &sources);
  }

  // Drop the ones implied by another union contact of the same pair. An
  // implying union shares a point-plane with the implied one (its first
  // alternative contains one of the other's), so only those are compared.
  std::map<std::tuple<std::size_t, std::size_t, AxisPointPlane>, std::vector<std::size_t>> users;
  for (std::size_t u = 0; u < kept.size(); ++u)
    for (const Alternative& alternative : kept[u].first->alternatives)
      for (const AxisPointPlane& pp : alternative) {
        std::vector<std::size_t>& list = users[{kept[u].first->moving, kept[u].first->fixed, pp}];
        if (list.empty() || list.back() != u) list.push_back(u);
      }
  for (std::size_t u = 0; u < kept.size(); ++u) {
    const UnionKey& key = *kept[u].first;
    bool dominated = false;
    for (const Alternative& alternative : key.alternatives) {
      for (const AxisPointPlane& pp : alternative) {
        for (const std::size_t other : users[{key.moving, key.fixed, pp}])
          if (other != u && implies(*kept[other].first, key)) {
            dominated = true;
            break;
          }
        if (dominated) break;
      }
      if (dominated) break;
    }
    if (dominated) {
      ++out.stats.dominated_unions;
      continue;
    }
    UnionContact contact;
    contact.moving = key.moving;
    contact.fixed = key.fixed;
    for (const Alternative& alternative : key.alternatives) {
      std::vector<PointPlane> constraints;
      for (const AxisPointPlane& pp : alternative)
        constraints.push_back(PointPlane{to_vector(pp.point), axis_normal(pp.axis, pp.sign)});
      contact.alternatives.push_back(std::move(constraints));
    }
    out.assembly.union_contacts.push_back(std::move(contact));
    UnionContactInfo info;
    info.sources = *kept[u].second;
    info.from_segment = std::any_of(info.sources.begin(), info.sources.end(),
                                    [](const DegenerateSource& s) { return s.kind == DegenerateKind::edge; });
    info.description = describe(key, info.sources, grid, bound);
    out.union_info.push_back(std::move(info));
  }
  return out;
}

ContactSet voxel_assembly(const VoxelGrid& grid, ContactBound bound, std::vector<std::string>* notes) {
  VoxelContacts result = voxel_contacts(grid, bound);
  if (notes != nullptr) {
    notes->clear();
    for (UnionContactInfo& info : result.union_info) notes->push_back(std::move(info.description));
  }
  return std::move(result.assembly);
}

ContactAnalysis voxel_analysis(const VoxelGrid& grid, ContactBound bound) {
  VoxelContacts contacts = voxel_contacts(grid, bound);
  ContactAnalysis out;
  out.pairs = pair_summaries(contacts.assembly);
  for (const UnionContactInfo& info : contacts.union_info) out.union_notes.push_back({info.from_segment, info.description});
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

// Independent cross-check of maximal_covering_sets in the plane against a full
// CGAL Arrangement_2 (exact segment traits over Gmpq).
//
// Reference: each polygon is clipped to the domain by exact vertex enumeration
// (every pair of boundary lines, kept if it satisfies every row), ordered by
// CGAL's convex hull, and its boundary (a polygon, a segment or an isolated
// point) is inserted into one arrangement together with the domain's boundary.
// The covering set is constant on every open cell of that arrangement, so the
// covering sets met at one point of every vertex, every edge (its midpoint)
// and every bounded face (a point located strictly inside it by CGAL point
// location) are all the covering sets of the domain. Their inclusion-maximal
// members must be exactly the covers reported by maximal_covering_sets, and
// every cover streamed by stream_covering_sets must be one of them.
#include <gmp.h>
#include <gtest/gtest.h>

#include <CGAL/Arr_naive_point_location.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Cartesian.h>
#include <CGAL/Gmpq.h>
#include <CGAL/convex_hull_2.h>

#include <algorithm>
#include <cstddef>
#include <functional>
#include <iostream>
#include <iterator>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "interlock/arrangement/covered_cells.h"
#include "interlock/kernel/linear_algebra.h"
#include "interlock/kernel/rational.h"
#include "interlock/kernel/rational_gmp.h"
#include "interlock/lp/halfspace.h"

namespace interlock {
namespace {

using NT = CGAL::Gmpq;
using Kernel = CGAL::Cartesian<NT>;
using Traits = CGAL::Arr_segment_traits_2<Kernel>;
using Arr = CGAL::Arrangement_2<Traits>;
using Point = Kernel::Point_2;
using Segment = Traits::Curve_2;
using PointLocation = CGAL::Arr_naive_point_location<Arr>;
using Cover = std::vector<std::size_t>;

// ---------------------------------------------------------------------------
// Exact numbers on both sides, converted through GMP without rounding.

NT to_nt(const Rational& r) { return NT(MpqView(r).get()); }

Rational to_rational(const NT& q) { return rational_from_mpq(q.mpq()); }

NT q(long n, long d = 1) { return NT(n, static_cast<unsigned long>(d)); }

// a0 x + a1 y <= b, kept in the test's own number type.
struct Row {
  NT a0, a1, b;
};
using Rows = std::vector<Row>;

Row row(long a0, long a1, long b) { return Row{NT(a0), NT(a1), NT(b)}; }

bool holds(const Row& r, const NT& x, const NT& y) { return r.a0 * x + r.a1 * y <= r.b; }
bool holds_all(const Rows& rows, const NT& x, const NT& y) {
  for (const Row& r : rows)
    if (!holds(r, x, y)) return false;
  return true;
}

struct Instance {
  std::string family;
  unsigned seed = 0;
  Rows domain;
  std::vector<Rows> polygons;
};

std::string describe(const Instance& inst) {
  std::ostringstream out;
  auto rows_text = [&out](const Rows& rows) {
    if (rows.empty()) out << "    (no rows: the whole plane)\n";
    for (const Row& r : rows) out << "    " << r.a0 << "*x + " << r.a1 << "*y <= " << r.b << "\n";
  };
  out << "instance family=" << inst.family << " seed=" << inst.seed << "\n  domain:\n";
  rows_text(inst.domain);
  for (std::size_t k = 0; k < inst.polygons.size(); ++k) {
    out << "  polygon " << k << ":\n";
    rows_text(inst.polygons[k]);
  }
  return out.str();
}

std::string covers_text(const std::vector<Cover>& covers) {
  std::ostringstream out;
  out << "{";
  for (const Cover& c : covers) {
    out << " {";
    for (std::size_t i = 0; i < c.size(); ++i) out << (i ? "," : "") << c[i];
    out << "}";
  }
  out << " }";
  return out.str();
}

CoveredCellsProblem to_problem(const Instance& inst) {
  auto convert = [](const Rows& rows) {
    std::vector<Halfspace> out;
    for (const Row& r : rows) out.push_back(Halfspace{Vector{to_rational(r.a0), to_rational(r.a1)}, to_rational(r.b)});
    return out;
  };
  CoveredCellsProblem problem;
  problem.dimension = 2;
  problem.domain = convert(inst.domain);
  for (const Rows& p : inst.polygons) problem.polytopes.push_back(convert(p));
  return problem;
}

// ---------------------------------------------------------------------------
// Reference geometry.

// Vertices of the (bounded) set { rows }, counterclockwise; 0, 1 or 2 points
// for an empty set, a point or a segment. Every feasible intersection of two
// independent boundary lines is a vertex, hence in convex position.
std::vector<Point> clipped_vertices(const Rows& rows) {
  std::vector<Point> points;
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = i + 1; j < rows.size(); ++j) {
      const Row& u = rows[i];
      const Row& v = rows[j];
      const NT det = u.a0 * v.a1 - u.a1 * v.a0;
      if (det == 0) continue;
      const NT x = (u.b * v.a1 - u.a1 * v.b) / det;
      const NT y = (u.a0 * v.b - u.b * v.a0) / det;
      if (holds_all(rows, x, y)) points.emplace_back(x, y);
    }
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  std::vector<Point> hull;
  CGAL::convex_hull_2(points.begin(), points.end(), std::back_inserter(hull));
  EXPECT_EQ(hull.size(), points.size()) << "vertex enumeration produced a non-extreme point";
  return hull;
}

Rows concat(const Rows& a, const Rows& b) {
  Rows out = a;
  out.insert(out.end(), b.begin(), b.end());
  return out;
}

void add_boundary(const std::vector<Point>& vertices, std::vector<Segment>& segments, std::vector<Point>& isolated) {
  if (vertices.size() == 1) isolated.push_back(vertices[0]);
  if (vertices.size() == 2) segments.emplace_back(vertices[0], vertices[1]);
  if (vertices.size() >= 3)
    for (std::size_t i = 0; i < vertices.size(); ++i)
      segments.emplace_back(vertices[i], vertices[(i + 1) % vertices.size()]);
}

Point midpoint(const Point& s, const Point& t) { return Point((s.x() + t.x()) / 2, (s.y() + t.y()) / 2); }

// A point strictly inside bounded face f: from the midpoint of an outer-boundary
// halfedge (f lies to its left), a shrinking exact step along the left normal,
// until point location answers f itself.
std::optional<Point> face_interior_point(const PointLocation& pl, Arr::Face_const_handle f) {
  Arr::Ccb_halfedge_const_circulator first = f->outer_ccb();
  Arr::Ccb_halfedge_const_circulator cur = first;
  do {
    const Point& s = cur->source()->point();
    const Point& t = cur->target()->point();
    const Point m = midpoint(s, t);
    const NT nx = -(t.y() - s.y());
    const NT ny = t.x() - s.x();
    NT step(1);
    for (int k = 0; k < 80; ++k, step /= 2) {
      const Point p(m.x() + step * nx, m.y() + step * ny);
      const auto located = pl.locate(p);
      const Arr::Face_const_handle* face = boost::get<Arr::Face_const_handle>(&located);
      if (face != nullptr && *face == f) return p;
    }
  } while (++cur != first);
  return std::nullopt;
}

Cover covering_set(const Instance& inst, const NT& x, const NT& y) {
  Cover cover;
  for (std::size_t r = 0; r < inst.polygons.size(); ++r)
    if (holds_all(inst.polygons[r], x, y)) cover.push_back(r);
  return cover;
}

std::vector<Cover> inclusion_maximal(const std::set<Cover>& all) {
  std::vector<Cover> maximal;
  for (const Cover& c : all) {
    bool dominated = false;
    for (const Cover& o : all)
      if (o.size() > c.size() && std::includes(o.begin(), o.end(), c.begin(), c.end())) dominated = true;
    if (!dominated) maximal.push_back(c);
  }
  return maximal;  // sorted, since `all` is
}

struct Reference {
  std::set<Cover> all;  // covering sets of every cell inside the domain
  std::vector<Cover> maximal;
  std::size_t vertices = 0, edges = 0, faces = 0, cells_in_domain = 0;
};

Reference reference_covers(const Instance& inst) {
  Reference ref;
  std::vector<Segment> segments;
  std::vector<Point> isolated;
  const std::vector<Point> domain_vertices = clipped_vertices(inst.domain);
  add_boundary(domain_vertices, segments, isolated);
  for (const Rows& polygon : inst.polygons)
    add_boundary(clipped_vertices(concat(polygon, inst.domain)), segments, isolated);

  Arr arr;
  CGAL::insert(arr, segments.begin(), segments.end());
  for (const Point& p : isolated) CGAL::insert_point(arr, p);
  EXPECT_TRUE(arr.is_valid());
  const Arr& carr = arr;
  PointLocation pl(carr);

  auto sample = [&](const Point& p) {
    if (!holds_all(inst.domain, p.x(), p.y())) return;
    ++ref.cells_in_domain;
    ref.all.insert(covering_set(inst, p.x(), p.y()));
  };
  for (auto v = carr.vertices_begin(); v != carr.vertices_end(); ++v, ++ref.vertices) sample(v->point());
  for (auto e = carr.edges_begin(); e != carr.edges_end(); ++e, ++ref.edges)
    sample(midpoint(e->curve().source(), e->curve().target()));
  for (auto f = carr.faces_begin(); f != carr.faces_end(); ++f) {
    if (f->is_unbounded()) continue;
    ++ref.faces;
    const std::optional<Point> p = face_interior_point(pl, f);
    EXPECT_TRUE(p.has_value()) << "no interior point found for a bounded face";
    if (p) sample(*p);
  }
  // The domain is nonempty iff some cell lies in it.
  EXPECT_EQ(domain_vertices.empty(), ref.cells_in_domain == 0);
  ref.maximal = inclusion_maximal(ref.all);
  return ref;
}

// A second, arrangement-free reference for the maximal sets only: the
// inclusion-maximal subsets S with F ∩ (∩_S P_r) nonempty (decided by the same
// exact vertex enumeration), walked depth-first with empty sets pruned.
std::vector<Cover> maximal_feasible_subsets(const Instance& inst) {
  std::set<Cover> feasible;
  Cover chosen;
  std::function<void(std::size_t, const Rows&)> walk = [&](std::size_t first, const Rows& rows) {
    feasible.insert(chosen);
    for (std::size_t r = first; r < inst.polygons.size(); ++r) {
      const Rows more = concat(rows, inst.polygons[r]);
      if (clipped_vertices(more).empty()) continue;
      chosen.push_back(r);
      walk(r + 1, more);
      chosen.pop_back();
    }
  };
  if (!clipped_vertices(inst.domain).empty()) walk(0, inst.domain);
  return inclusion_maximal(feasible);
}

// ---------------------------------------------------------------------------
// The cross-check itself.

struct FamilyStats {
  std::size_t instances = 0, polygons = 0, cells = 0, maximal = 0, streamed = 0, empty_domains = 0;
};

// The point is in the domain and in exactly the polytopes of `cover`, checked
// both with the module's polytope_contains and with the test's own evaluation.
void expect_point_matches(const Instance& inst, const CoveredCellsProblem& problem, const CoveringSet& set,
                          const std::string& context) {
  ASSERT_EQ(set.point.size(), 2u) << context;
  const NT x = to_nt(set.point[0]);
  const NT y = to_nt(set.point[1]);
  EXPECT_TRUE(holds_all(inst.domain, x, y)) << context << "point outside the domain";
  EXPECT_TRUE(contains_all(problem.domain, set.point)) << context;
  EXPECT_TRUE(std::is_sorted(set.cover.begin(), set.cover.end())) << context;
  EXPECT_EQ(covering_set(inst, x, y), set.cover)
      << context << "point (" << x << ", " << y << ") does not lie in exactly its cover";
  for (std::size_t r = 0; r < inst.polygons.size(); ++r)
    EXPECT_EQ(polytope_contains(problem, r, set.point), std::binary_search(set.cover.begin(), set.cover.end(), r))
        << context << "polytope_contains disagrees for polytope " << r;
}

// Returns false on disagreement (after reporting the instance).
bool crosscheck(const Instance& inst, FamilyStats& stats, bool certificates) {
  const std::string context = describe(inst);
  const Reference ref = reference_covers(inst);
  EXPECT_EQ(maximal_feasible_subsets(inst), ref.maximal) << context << "the two references disagree";
  const CoveredCellsProblem problem = to_problem(inst);
  CoveredCellsOptions options;
  options.check_certificates = certificates;
  const CoveredCellsResult result = maximal_covering_sets(problem, options);

  std::vector<Cover> module;
  for (const CoveringSet& set : result.maximal) {
    module.push_back(set.cover);
    expect_point_matches(inst, problem, set, context);
  }
  EXPECT_TRUE(std::is_sorted(module.begin(), module.end())) << context;
  const bool agree = module == ref.maximal;
  EXPECT_TRUE(agree) << context << "  reference maximal: " << covers_text(ref.maximal)
                     << "\n  module maximal:    " << covers_text(module)
                     << "\n  all reference covers: " << covers_text({ref.all.begin(), ref.all.end()});

  // Every streamed cover (maximal or not) is the covering set of some cell.
  std::set<Cover> streamed;
  const CoveredCellsStats sstats = stream_covering_sets(problem, [&](const CoveringSet& set) {
    EXPECT_TRUE(streamed.insert(set.cover).second) << context << "cover streamed twice";
    EXPECT_TRUE(ref.all.count(set.cover))
        << context << "streamed cover " << covers_text({set.cover}) << " is the covering set of no cell";
    expect_point_matches(inst, problem, set, context);
    return Visit::proceed;
  });
  EXPECT_EQ(sstats.covering_sets, streamed.size()) << context;

  ++stats.instances;
  stats.polygons += inst.polygons.size();
  stats.cells += ref.cells_in_domain;
  stats.maximal += ref.maximal.size();
  stats.streamed += streamed.size();
  if (ref.cells_in_domain == 0) ++stats.empty_domains;
  return agree;
}

// ---------------------------------------------------------------------------
// Instance generation (all deterministic from the seed).

using Rng = std::mt19937;
long rint(Rng& g, long lo, long hi) { return std::uniform_int_distribution<long>(lo, hi)(g); }
bool coin(Rng& g, int percent) { return rint(g, 0, 99) < percent; }

Rows box_rows(const NT& x0, const NT& y0, const NT& x1, const NT& y1) {
  return {Row{NT(1), NT(0), x1}, Row{NT(-1), NT(0), -x0}, Row{NT(0), NT(1), y1}, Row{NT(0), NT(-1), -y0}};
}
Rows box_rows(long x0, long y0, long x1, long y1) { return box_rows(NT(x0), NT(y0), NT(x1), NT(y1)); }

// a.x <= a.p for the line through p, q with the left side of p->q inside.
Row edge_row(const Point& p, const Point& q) {
  const NT a0 = q.y() - p.y();
  const NT a1 = -(q.x() - p.x());
  return Row{a0, a1, a0 * p.x() + a1 * p.y()};
}

// The convex hull of the points as rows: a polygon, a segment (four rows) or a point.
Rows hull_rows(std::vector<Point> points) {
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  std::vector<Point> hull;
  CGAL::convex_hull_2(points.begin(), points.end(), std::back_inserter(hull));
  Rows rows;
  if (hull.size() >= 3) {
    for (std::size_t i = 0; i < hull.size(); ++i) rows.push_back(edge_row(hull[i], hull[(i + 1) % hull.size()]));
  } else if (hull.size() == 2) {
    const Point& p = hull[0];
    const Point& s = hull[1];
    const Row line = edge_row(p, s);
    rows.push_back(line);
    rows.push_back(Row{-line.a0, -line.a1, -line.b});
    const NT dx = s.x() - p.x(), dy = s.y() - p.y();
    rows.push_back(Row{dx, dy, dx * s.x() + dy * s.y()});
    rows.push_back(Row{-dx, -dy, -(dx * p.x() + dy * p.y())});
  } else if (hull.size() == 1) {
    rows = box_rows(hull[0].x(), hull[0].y(), hull[0].x(), hull[0].y());
  }
  return rows;
}

// (Draws are sequenced explicitly: argument evaluation order is unspecified.)
Point rpoint(Rng& g, long xlo, long xhi, long ylo, long yhi) {
  const long x = rint(g, xlo, xhi);
  const long y = rint(g, ylo, yhi);
  return Point(NT(x), NT(y));
}
Point rpoint(Rng& g, long lo, long hi) { return rpoint(g, lo, hi, lo, hi); }
Rows random_box(Rng& g, long x0lo, long x0hi, long y0lo, long y0hi, long x1lo, long x1hi, long y1lo, long y1hi) {
  const long x0 = rint(g, x0lo, x0hi);
  const long y0 = rint(g, y0lo, y0hi);
  const long x1 = rint(g, x1lo, x1hi);
  const long y1 = rint(g, y1lo, y1hi);
  return box_rows(x0, y0, x1, y1);
}

Rows random_hull_polygon(Rng& g, long xlo, long xhi, long ylo, long yhi) {
  std::vector<Point> pts;
  const long n = rint(g, 3, 6);
  for (long i = 0; i < n; ++i) pts.push_back(rpoint(g, xlo, xhi, ylo, yhi));
  return hull_rows(pts);
}

// m rows a.(x - c) <= slack through a centre c: possibly unbounded, never empty.
Rows random_halfspace_polygon(Rng& g, long lo, long hi, long denominator = 1) {
  const long cx = rint(g, lo, hi), cy = rint(g, lo, hi);
  const long m = rint(g, 1, 5);
  Rows rows;
  for (long i = 0; i < m; ++i) {
    long a0 = 0, a1 = 0;
    while (a0 == 0 && a1 == 0) a0 = rint(g, -3, 3), a1 = rint(g, -3, 3);
    const long slack = rint(g, 0, 4 * denominator);
    rows.push_back(Row{NT(a0), NT(a1), NT(a0 * cx + a1 * cy) + q(slack, denominator)});
  }
  return rows;
}

// Same set, another description: shuffled, rows scaled by positive rationals,
// duplicated or joined by redundant rows (a weaker copy, or 0.x <= b >= 0).
Rows rerepresent(Rng& g, Rows rows) {
  std::shuffle(rows.begin(), rows.end(), g);
  for (Row& r : rows)
    if (coin(g, 40)) {
      const long num = rint(g, 1, 4);
      const NT s = q(num, rint(g, 1, 5));
      r = Row{r.a0 * s, r.a1 * s, r.b * s};
    }
  const std::size_t n = rows.size();
  if (n > 0 && coin(g, 30)) rows.push_back(rows[rint(g, 0, n - 1)]);
  if (n > 0 && coin(g, 30)) {
    Row weaker = rows[rint(g, 0, n - 1)];
    const long num = rint(g, 1, 3);
    weaker.b += q(num, rint(g, 1, 2));
    rows.push_back(weaker);
  }
  if (coin(g, 15)) rows.push_back(Row{NT(0), NT(0), q(rint(g, 0, 2), 2)});
  return rows;
}

Rows random_box_domain(Rng& g) { return random_box(g, -2, 0, -2, 0, 3, 8, 3, 8); }

Rows random_convex_domain(Rng& g) {
  for (;;) {
    std::vector<Point> pts;
    const long n = rint(g, 3, 8);
    for (long i = 0; i < n; ++i) pts.push_back(rpoint(g, -6, 6));
    Rows rows = hull_rows(pts);
    if (rows.size() >= 3 && !(rows.size() == 4 && clipped_vertices(rows).size() < 3)) return rows;
  }
}

// Wedge with apex p: n1.(x - p) <= 0, n2.(x - p) <= 0, sometimes closed by a third row.
Rows wedge(Rng& g, const Point& p) {
  Rows rows;
  for (int i = 0; i < 2; ++i) {
    long a0 = 0, a1 = 0;
    while (a0 == 0 && a1 == 0) a0 = rint(g, -2, 2), a1 = rint(g, -2, 2);
    rows.push_back(Row{NT(a0), NT(a1), NT(a0) * p.x() + NT(a1) * p.y()});
  }
  if (coin(g, 60)) {
    long a0 = 0, a1 = 0;
    while (a0 == 0 && a1 == 0) a0 = rint(g, -2, 2), a1 = rint(g, -2, 2);
    rows.push_back(Row{NT(a0), NT(a1), NT(a0) * p.x() + NT(a1) * p.y() + NT(rint(g, 1, 6))});
  }
  return rows;
}

// An inconsistent description (empty set), in several styles.
Rows empty_polygon(Rng& g) {
  switch (rint(g, 0, 3)) {
    case 0: {  // a.x <= b and a.x >= b + 1
      const long a0 = rint(g, -2, 2), a1 = rint(g, 1, 2), b = rint(g, -3, 6);
      return {row(a0, a1, b), row(-a0, -a1, -b - 1), row(1, 0, 8)};
    }
    case 1:  // x >= 3, y >= 3, x + y <= 5
      return {row(-1, 0, -3), row(0, -1, -3), row(1, 1, 5)};
    case 2: {  // a valid box with 0.x <= -1 added
      Rows rows = box_rows(1, 1, 3, 3);
      rows.push_back(row(0, 0, -1));
      return rows;
    }
    default:  // a box with x0 > x1
      return box_rows(4, 0, 2, 3);
  }
}

using Generator = std::function<Instance(Rng&)>;

Instance generic_box(Rng& g) {
  Instance inst;
  inst.domain = random_box_domain(g);
  const long k = rint(g, 1, 8);
  for (long i = 0; i < k; ++i) {
    Rows p = random_hull_polygon(g, -3, 9, -3, 9);
    inst.polygons.push_back(coin(g, 40) ? rerepresent(g, p) : p);
  }
  return inst;
}

Instance generic_convex(Rng& g) {
  Instance inst;
  inst.domain = random_convex_domain(g);
  if (coin(g, 30)) inst.domain = rerepresent(g, inst.domain);
  const long k = rint(g, 1, 8);
  for (long i = 0; i < k; ++i)
    inst.polygons.push_back(coin(g, 50) ? random_halfspace_polygon(g, -5, 5) : random_hull_polygon(g, -7, 7, -7, 7));
  return inst;
}

Instance rational(Rng& g) {
  Instance inst;
  const long d = rint(g, 2, 7);
  const NT x0 = q(rint(g, -3 * d, 0), d);
  const NT y0 = q(rint(g, -3 * d, 0), d);
  const NT x1 = q(rint(g, 3 * d, 7 * d), d);
  const NT y1 = q(rint(g, 3 * d, 7 * d), d);
  inst.domain = box_rows(x0, y0, x1, y1);
  const long k = rint(g, 1, 8);
  for (long i = 0; i < k; ++i)
    inst.polygons.push_back(rerepresent(g, random_halfspace_polygon(g, -1, 5, rint(g, 2, 6))));
  return inst;
}

Instance coincident(Rng& g) {
  Instance inst;
  inst.domain = coin(g, 50) ? random_box_domain(g) : random_convex_domain(g);
  std::vector<Rows> bases;
  const long nb = rint(g, 1, 3);
  for (long i = 0; i < nb; ++i)
    bases.push_back(coin(g, 70) ? random_hull_polygon(g, -2, 7, -2, 7) : random_halfspace_polygon(g, -2, 6));
  const long k = rint(g, 2, 8);
  for (long i = 0; i < k; ++i) {
    const Rows& base = bases[rint(g, 0, nb - 1)];
    inst.polygons.push_back(coin(g, 30) ? base : rerepresent(g, base));
  }
  return inst;
}

Instance nested(Rng& g) {
  Instance inst;
  inst.domain = random_box_domain(g);
  const long k = rint(g, 2, 8);
  while (static_cast<long>(inst.polygons.size()) < k) {
    // A polygon and copies shrunk towards one of its vertices or its centre,
    // so the nested ones share a vertex, edges, or nothing with the outer one.
    std::vector<Point> pts;
    const long n = rint(g, 3, 5);
    for (long i = 0; i < n; ++i) pts.push_back(rpoint(g, -2, 8));
    Point centre = pts[0];
    if (coin(g, 50))
      centre = Point((pts[0].x() + pts[1].x() + pts[2].x()) / 3, (pts[0].y() + pts[1].y() + pts[2].y()) / 3);
    inst.polygons.push_back(hull_rows(pts));
    const long copies = rint(g, 1, 3);
    for (long c = 0; c < copies && static_cast<long>(inst.polygons.size()) < k; ++c) {
      const NT t = q(rint(g, 1, 4), 4);  // 1/4 .. 1 (1 = coincident)
      std::vector<Point> shrunk;
      for (const Point& p : pts)
        shrunk.emplace_back(centre.x() + t * (p.x() - centre.x()), centre.y() + t * (p.y() - centre.y()));
      inst.polygons.push_back(hull_rows(shrunk));
    }
  }
  // Also nested boxes touching inside along an edge.
  if (coin(g, 50)) {
    inst.polygons.back() = box_rows(0, 0, 4, 4);
    inst.polygons.push_back(box_rows(0, 1, 2, 3));
  }
  return inst;
}

Instance grid_shared(Rng& g) {
  Instance inst;
  inst.domain =
      coin(g, 70) ? box_rows(0, 0, 6, 6) : hull_rows({Point(0, 0), Point(6, 0), Point(6, 4), Point(2, 6), Point(0, 4)});
  const long k = rint(g, 2, 8);
  for (long i = 0; i < k; ++i) {
    auto c = [&g] { return 2 * rint(g, 0, 3); };  // coordinates in {0, 2, 4, 6}
    if (coin(g, 50)) {
      long x0 = c(), x1 = c(), y0 = c(), y1 = c();
      if (x0 > x1) std::swap(x0, x1);
      if (y0 > y1) std::swap(y0, y1);
      if (x0 == x1) x1 += 2;
      if (y0 == y1) y1 += 2;
      inst.polygons.push_back(box_rows(x0, y0, x1, y1));
    } else {
      std::vector<Point> pts;
      for (int j = 0; j < 3; ++j) {
        const long x = c();
        pts.emplace_back(x, c());
      }
      inst.polygons.push_back(hull_rows(pts));
    }
  }
  return inst;
}

Instance segments_points(Rng& g) {
  Instance inst;
  inst.domain = box_rows(0, 0, 6, 6);
  const long k = rint(g, 1, 8);
  for (long i = 0; i < k; ++i) {
    switch (rint(g, 0, 4)) {
      case 0:  // a segment between grid points (often on the domain boundary)
        inst.polygons.push_back(hull_rows({rpoint(g, 0, 6), rpoint(g, 0, 6)}));
        break;
      case 1:  // a point (four rows), sometimes outside the domain
        inst.polygons.push_back(hull_rows({rpoint(g, -1, 7)}));
        break;
      case 2: {  // a line by two opposite halfspaces, cut by a random box
        const long a0 = rint(g, -2, 2), a1 = rint(g, -2, 2), b = rint(g, -4, 8);
        Rows rows = {row(a0, a1, b), row(-a0, -a1, -b)};
        if (coin(g, 70)) {
          const Rows cut = random_box(g, -1, 3, -1, 3, 3, 7, 3, 7);
          rows.insert(rows.end(), cut.begin(), cut.end());
        }
        inst.polygons.push_back(rows);
        break;
      }
      case 3:  // three collinear points: a segment described by a hull
      {
        const Point p = rpoint(g, 0, 3);
        const long dx = rint(g, -1, 1), dy = rint(g, -1, 1);
        inst.polygons.push_back(hull_rows({p, Point(p.x() + dx, p.y() + dy), Point(p.x() + 3 * dx, p.y() + 3 * dy)}));
        break;
      }
      default:
        inst.polygons.push_back(random_hull_polygon(g, 0, 6, 0, 6));
    }
  }
  return inst;
}

Instance empty_polygons(Rng& g) {
  Instance inst;
  inst.domain = random_box_domain(g);
  const long k = rint(g, 1, 8);
  for (long i = 0; i < k; ++i)
    inst.polygons.push_back(coin(g, 45) ? empty_polygon(g) : random_hull_polygon(g, -3, 8, -3, 8));
  return inst;
}

Instance boundary(Rng& g) {
  Instance inst;
  const long w = rint(g, 3, 6), h = rint(g, 3, 6);
  inst.domain = box_rows(0, 0, w, h);
  const long k = rint(g, 1, 8);
  for (long i = 0; i < k; ++i) {
    switch (rint(g, 0, 6)) {
      case 0:  // inside, sharing the edge x = 0
        inst.polygons.push_back(random_box(g, 0, 0, 0, 1, 1, 2, 2, h));
        break;
      case 1:  // outside, touching the edge x = w from the right (a segment of the domain)
        inst.polygons.push_back(random_box(g, w, w, 0, 2, w + 2, w + 2, 2, h + 1));
        break;
      case 2:  // outside, touching the corner (0, 0) only
        inst.polygons.push_back(hull_rows({Point(0, 0), Point(-2, -1), Point(-1, -3)}));
        break;
      case 3:  // extending outside across a corner
        inst.polygons.push_back(random_hull_polygon(g, -4, 2, -4, 2));
        break;
      case 4:  // a single halfplane, or the whole plane (no rows)
        if (coin(g, 25)) {
          inst.polygons.push_back({});
        } else {
          long a0 = 0, a1 = 0;
          while (a0 == 0 && a1 == 0) a0 = rint(g, -2, 2), a1 = rint(g, -2, 2);
          inst.polygons.push_back({row(a0, a1, rint(g, -4, 8))});
        }
        break;
      case 5:  // entirely outside
        inst.polygons.push_back(box_rows(w + 1, h + 1, w + 3, h + 2));
        break;
      default:  // containing the whole domain
        inst.polygons.push_back(box_rows(-1, -1, w + rint(g, 0, 1), h + 1));
    }
  }
  return inst;
}

Instance fan(Rng& g) {
  Instance inst;
  inst.domain = coin(g, 60) ? box_rows(0, 0, 6, 6) : random_convex_domain(g);
  // The common vertex: interior, on an edge, or a domain corner.
  const std::vector<Point> apexes = {Point(3, 3), Point(0, 3), Point(0, 0), Point(6, 6), Point(2, 5)};
  const Point apex = apexes[rint(g, 0, apexes.size() - 1)];
  const long k = rint(g, 3, 8);
  for (long i = 0; i < k; ++i) {
    switch (rint(g, 0, 5)) {
      case 0:  // a triangle with a vertex at the apex
        inst.polygons.push_back(hull_rows({apex, rpoint(g, -1, 7), rpoint(g, -1, 7)}));
        break;
      case 1:  // a segment through the apex
        inst.polygons.push_back(hull_rows({apex, rpoint(g, 0, 6)}));
        break;
      case 2:
        inst.polygons.push_back(hull_rows({apex}));
        break;
      default:
        inst.polygons.push_back(wedge(g, apex));
    }
  }
  return inst;
}

Instance zero_rows(Rng& g) {
  Instance inst;
  inst.domain = random_box_domain(g);
  if (coin(g, 40)) inst.domain.push_back(row(0, 0, rint(g, 0, 2)));
  const long k = rint(g, 1, 8);
  for (long i = 0; i < k; ++i) {
    switch (rint(g, 0, 3)) {
      case 0:  // only zero rows: the whole plane or nothing
        inst.polygons.push_back({Row{NT(0), NT(0), q(rint(g, -1, 2), 2)}});
        break;
      case 1:  // zero rows with b = 0 around a polygon
      {
        Rows p = random_hull_polygon(g, -2, 8, -2, 8);
        p.insert(p.begin() + rint(g, 0, p.size()), row(0, 0, 0));
        inst.polygons.push_back(p);
        break;
      }
      case 2:  // a zero row with b < 0 makes a real polygon empty
      {
        Rows p = random_hull_polygon(g, -2, 8, -2, 8);
        p.push_back(Row{NT(0), NT(0), q(-1, rint(g, 1, 3))});
        inst.polygons.push_back(p);
        break;
      }
      default:
        inst.polygons.push_back(random_halfspace_polygon(g, -1, 7));
    }
  }
  return inst;
}

// Domains that are a segment, a point or empty (all bounded).
Instance degenerate_domain(Rng& g) {
  Instance inst;
  switch (rint(g, 0, 3)) {
    case 0:
      inst.domain = hull_rows({rpoint(g, 0, 6), rpoint(g, 0, 6)});
      break;
    case 1:
      inst.domain = hull_rows({rpoint(g, 0, 6)});
      break;
    case 2:
      inst.domain = box_rows(0, 2, 6, 2);
      break;
    default:
      inst.domain = box_rows(3, 0, 1, 6);  // empty
  }
  const long k = rint(g, 1, 6);
  for (long i = 0; i < k; ++i)
    inst.polygons.push_back(coin(g, 50) ? random_hull_polygon(g, -1, 7, -1, 7)
                                        : hull_rows({rpoint(g, 0, 6), rpoint(g, 0, 6)}));
  return inst;
}

FamilyStats run_family(const std::string& name, unsigned base_seed, int count, const Generator& generate) {
  FamilyStats stats;
  int failures = 0;
  for (int i = 0; i < count; ++i) {
    const unsigned seed = base_seed + static_cast<unsigned>(i);
    Rng g(seed);
    Instance inst = generate(g);
    inst.family = name;
    inst.seed = seed;
    if (!crosscheck(inst, stats, /*certificates=*/i % 2 == 1) && ++failures >= 3) {
      ADD_FAILURE() << "stopping family " << name << " after 3 disagreements";
      break;
    }
  }
  std::cout << "[ family   ] " << name << ": " << stats.instances << " instances, " << stats.polygons << " polygons, "
            << stats.cells << " cells in the domain, " << stats.maximal << " maximal sets, " << stats.streamed
            << " streamed covers, " << stats.empty_domains << " empty domains\n";
  return stats;
}

// ---------------------------------------------------------------------------
// Random and degenerate families (generic: 300 instances; degenerate: 500).

TEST(Arrangement2Crosscheck, GenericBoxDomain) { run_family("generic_box", 1000, 120, generic_box); }
TEST(Arrangement2Crosscheck, GenericConvexDomain) { run_family("generic_convex", 2000, 120, generic_convex); }
TEST(Arrangement2Crosscheck, RationalCoefficients) { run_family("rational", 3000, 60, rational); }
TEST(Arrangement2Crosscheck, CoincidentPolygons) { run_family("coincident", 4000, 50, coincident); }
TEST(Arrangement2Crosscheck, NestedPolygons) { run_family("nested", 5000, 50, nested); }
TEST(Arrangement2Crosscheck, SharedEdgesAndVertices) { run_family("grid_shared", 6000, 60, grid_shared); }
TEST(Arrangement2Crosscheck, SegmentsAndPoints) { run_family("segments_points", 7000, 60, segments_points); }
TEST(Arrangement2Crosscheck, EmptyPolygons) { run_family("empty_polygons", 8000, 50, empty_polygons); }
TEST(Arrangement2Crosscheck, DomainBoundary) { run_family("boundary", 9000, 60, boundary); }
TEST(Arrangement2Crosscheck, ManyThroughOneVertex) { run_family("fan", 10000, 60, fan); }
TEST(Arrangement2Crosscheck, ZeroNormalRows) { run_family("zero_rows", 11000, 50, zero_rows); }
TEST(Arrangement2Crosscheck, DegenerateDomains) { run_family("degenerate_domain", 12000, 60, degenerate_domain); }

// ---------------------------------------------------------------------------
// Hand-made cases with known answers, checked against both the module and
// the reference (which validates the reference itself).

void expect_known(const Instance& inst, const std::vector<Cover>& expected) {
  const Reference ref = reference_covers(inst);
  EXPECT_EQ(ref.maximal, expected) << "reference: " << covers_text(ref.maximal) << "\n" << describe(inst);
  const CoveredCellsProblem problem = to_problem(inst);
  const CoveredCellsResult result = maximal_covering_sets(problem);
  std::vector<Cover> module;
  for (const CoveringSet& set : result.maximal) {
    module.push_back(set.cover);
    expect_point_matches(inst, problem, set, describe(inst));
  }
  EXPECT_EQ(module, expected) << "module: " << covers_text(module) << "\n" << describe(inst);
  FamilyStats stats;
  crosscheck(inst, stats, true);
}

Instance known(Rows domain, std::vector<Rows> polygons) {
  Instance inst;
  inst.family = "hand-made";
  inst.domain = std::move(domain);
  inst.polygons = std::move(polygons);
  return inst;
}

TEST(Arrangement2Known, TwoOverlappingSquares) {
  expect_known(known(box_rows(0, 0, 10, 10), {box_rows(1, 1, 5, 5), box_rows(3, 3, 7, 7)}), {{0, 1}});
}

TEST(Arrangement2Known, TwoSquaresTouchingAlongAnEdge) {
  const Instance inst = known(box_rows(0, 0, 10, 10), {box_rows(1, 1, 3, 3), box_rows(3, 1, 5, 3)});
  expect_known(inst, {{0, 1}});
  const CoveredCellsResult result = maximal_covering_sets(to_problem(inst));
  ASSERT_EQ(result.maximal.size(), 1u);
  EXPECT_EQ(result.maximal[0].point[0], Rational(3));  // on the shared edge
}

TEST(Arrangement2Known, TwoSquaresTouchingAtACorner) {
  expect_known(known(box_rows(0, 0, 10, 10), {box_rows(1, 1, 3, 3), box_rows(3, 3, 5, 5)}), {{0, 1}});
}

TEST(Arrangement2Known, DisjointSquares) {
  expect_known(known(box_rows(0, 0, 10, 10), {box_rows(1, 1, 2, 2), box_rows(4, 4, 5, 5)}), {{0}, {1}});
}

TEST(Arrangement2Known, PolygonInsideAnother) {
  expect_known(known(box_rows(0, 0, 10, 10), {box_rows(1, 1, 8, 8), box_rows(2, 2, 3, 3)}), {{0, 1}});
}

TEST(Arrangement2Known, ThreePairwiseButNoTriple) {
  // x >= 2, y >= 2, x + y <= 3 in [0,5]^2.
  expect_known(known(box_rows(0, 0, 5, 5), {{row(-1, 0, -2)}, {row(0, -1, -2)}, {row(1, 1, 3)}}),
               {{0, 1}, {0, 2}, {1, 2}});
}

TEST(Arrangement2Known, NoPolygonMeetsTheDomain) {
  expect_known(known(box_rows(0, 0, 4, 4), {box_rows(5, 5, 6, 6), Rows{row(-1, 0, -3), row(0, -1, -3), row(1, 1, 5)},
                                            box_rows(-3, 0, -1, 4)}),
               {{}});
}

TEST(Arrangement2Known, EmptyDomainHasNoCells) {
  const Instance inst = known(box_rows(3, 0, 1, 4), {box_rows(0, 0, 4, 4), {}});
  expect_known(inst, {});
  int calls = 0;
  stream_covering_sets(to_problem(inst), [&calls](const CoveringSet&) {
    ++calls;
    return Visit::proceed;
  });
  EXPECT_EQ(calls, 0);
}

TEST(Arrangement2Known, PointAndSegmentOnTheDomainCorner) {
  // A point polygon at the corner (0,0), a segment along the bottom edge, a
  // square touching the corner from outside: all three meet only at (0,0).
  expect_known(known(box_rows(0, 0, 4, 4), {hull_rows({Point(0, 0)}), hull_rows({Point(0, 0), Point(2, 0)}),
                                            hull_rows({Point(0, 0), Point(-1, 0), Point(-1, -1), Point(0, -1)})}),
               {{0, 1, 2}});
}

TEST(Arrangement2Known, StreamingStopsWhenAsked) {
  const Instance inst =
      known(box_rows(0, 0, 10, 10), {box_rows(1, 1, 2, 2), box_rows(4, 4, 5, 5), box_rows(7, 7, 8, 8)});
  int calls = 0;
  stream_covering_sets(to_problem(inst), [&calls](const CoveringSet&) {
    ++calls;
    return Visit::stop;
  });
  EXPECT_EQ(calls, 1);
}

}  // namespace
}  // namespace interlock

// Tests of the CGAL-backed exact LP (cgal_minimize, cgal_lexmin, cgal_lp_count).
// Every answer is checked here again, exactly and independently of the solver.
#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>
#include <functional>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "interlock/kernel/linear_algebra.h"
#include "interlock/kernel/rational.h"
#include "interlock/lp/cgal_lp.h"
#include "interlock/lp/halfspace.h"
#include "interlock/lp/lexmin.h"

namespace interlock {
namespace {

using Status = LinearProgramResult::Status;

Vector vec(std::initializer_list<long> values) {
  Vector v;
  for (long x : values) v.emplace_back(x);
  return v;
}

Halfspace row(std::initializer_list<long> a, long b) { return Halfspace{vec(a), Rational(b)}; }

Rational row_value(const Vector& a, const Vector& x) {
  Rational s;
  for (std::size_t j = 0; j < a.size(); ++j) s += a[j] * x[j];
  return s;
}

bool feasible(const std::vector<Halfspace>& rows, const Vector& x) {
  for (const Halfspace& h : rows)
    if (row_value(h.a, x) > h.b) return false;
  return true;
}

// Independent exact check of a Farkas certificate.
::testing::AssertionResult farkas_ok(const std::vector<Halfspace>& rows, std::size_t dimension,
                                     const RowCombination& farkas) {
  if (farkas.empty()) return ::testing::AssertionFailure() << "empty certificate";
  Vector sum_a(dimension);
  Rational sum_b;
  for (const auto& [index, lambda] : farkas) {
    if (index >= rows.size()) return ::testing::AssertionFailure() << "row index " << index << " out of range";
    if (lambda.sign() < 0) return ::testing::AssertionFailure() << "negative multiplier on row " << index;
    for (std::size_t j = 0; j < dimension; ++j) sum_a[j] += lambda * rows[index].a[j];
    sum_b += lambda * rows[index].b;
  }
  for (std::size_t j = 0; j < dimension; ++j)
    if (!sum_a[j].is_zero()) return ::testing::AssertionFailure() << "coordinate " << j << " does not cancel";
  if (sum_b.sign() >= 0) return ::testing::AssertionFailure() << "right-hand side " << sum_b << " is not negative";
  return ::testing::AssertionSuccess();
}

// Checks an optimal answer: feasible, value = objective . point, value as expected.
void expect_optimal(const std::vector<Halfspace>& rows, const Vector& objective, const LinearProgramResult& r,
                    const Rational& expected_value) {
  ASSERT_EQ(r.status, Status::optimal);
  ASSERT_EQ(r.point.size(), objective.size());
  EXPECT_TRUE(feasible(rows, r.point));
  EXPECT_EQ(r.value, row_value(objective, r.point));
  EXPECT_EQ(r.value, expected_value) << "value " << r.value << " expected " << expected_value;
}

void expect_infeasible(const std::vector<Halfspace>& rows, std::size_t dimension, const LinearProgramResult& r) {
  ASSERT_EQ(r.status, Status::infeasible);
  EXPECT_TRUE(farkas_ok(rows, dimension, r.farkas));
}

std::vector<Halfspace> box(const Vector& lo, const Vector& hi) {
  const std::size_t d = lo.size();
  std::vector<Halfspace> rows;
  for (std::size_t j = 0; j < d; ++j) {
    Vector e(d);
    e[j] = Rational(1);
    rows.push_back(Halfspace{e, hi[j]});
    e[j] = Rational(-1);
    rows.push_back(Halfspace{e, -lo[j]});
  }
  return rows;
}

// All vertices by brute force: every d-subset of rows whose system is
// nonsingular and whose solution satisfies all rows.
std::vector<Vector> brute_force_vertices(const std::vector<Halfspace>& rows, std::size_t d) {
  std::vector<Vector> vertices;
  std::vector<std::size_t> pick;
  std::function<void(std::size_t)> recurse = [&](std::size_t start) {
    if (pick.size() == d) {
      Matrix a;
      Vector b;
      for (std::size_t i : pick) {
        a.push_back(rows[i].a);
        b.push_back(rows[i].b);
      }
      std::optional<Vector> x = solve(a, b);
      if (x && feasible(rows, *x)) vertices.push_back(*x);
      return;
    }
    for (std::size_t i = start; i < rows.size(); ++i) {
      pick.push_back(i);
      recurse(i + 1);
      pick.pop_back();
    }
  };
  recurse(0);
  return vertices;
}

// x lexicographically smaller than y in interlock's order (x[d-1] most significant).
bool lex_less(const Vector& x, const Vector& y) {
  for (std::size_t k = x.size(); k-- > 0;) {
    if (x[k] < y[k]) return true;
    if (x[k] > y[k]) return false;
  }
  return false;
}

// ---------------------------------------------------------------------------
// cgal_minimize

TEST(CgalLp, SimpleBox) {
  const std::vector<Halfspace> rows = box(vec({0, 0}), vec({1, 2}));
  expect_optimal(rows, vec({1, 1}), cgal_minimize(rows, 2, vec({1, 1})), Rational(0));
  expect_optimal(rows, vec({-1, -1}), cgal_minimize(rows, 2, vec({-1, -1})), Rational(-3));
  const LinearProgramResult r = cgal_minimize(rows, 2, vec({1, -1}));
  expect_optimal(rows, vec({1, -1}), r, Rational(-2));
  EXPECT_EQ(r.point, vec({0, 2}));
  // Zero objective: any feasible point, value 0.
  expect_optimal(rows, vec({0, 0}), cgal_minimize(rows, 2, vec({0, 0})), Rational(0));
}

TEST(CgalLp, Unbounded) {
  // x0 >= 0, x1 >= 0, min -x0.
  const std::vector<Halfspace> quadrant = {row({-1, 0}, 0), row({0, -1}, 0)};
  EXPECT_EQ(cgal_minimize(quadrant, 2, vec({-1, 0})).status, Status::unbounded);
  // Same quadrant, objective bounded below.
  expect_optimal(quadrant, vec({1, 2}), cgal_minimize(quadrant, 2, vec({1, 2})), Rational(0));
  // A half-plane: min x1 over x0 + x1 >= 1 (c is not in the cone of the rows).
  const std::vector<Halfspace> half = {row({-1, -1}, -1)};
  EXPECT_EQ(cgal_minimize(half, 2, vec({0, 1})).status, Status::unbounded);
  // ... but min x0 + x1 there is 1 along the whole boundary line.
  expect_optimal(half, vec({1, 1}), cgal_minimize(half, 2, vec({1, 1})), Rational(1));
  // A coordinate not mentioned by any row.
  const std::vector<Halfspace> strip = {row({1, 0}, 1), row({-1, 0}, 1)};
  EXPECT_EQ(cgal_minimize(strip, 2, vec({0, -1})).status, Status::unbounded);
  expect_optimal(strip, vec({1, 0}), cgal_minimize(strip, 2, vec({1, 0})), Rational(-1));
  // No rows at all.
  EXPECT_EQ(cgal_minimize({}, 3, vec({0, 0, 1})).status, Status::unbounded);
  expect_optimal({}, vec({0, 0, 0}), cgal_minimize({}, 3, vec({0, 0, 0})), Rational(0));
}

TEST(CgalLp, Infeasible) {
  // x <= 0 and x >= 1.
  const std::vector<Halfspace> one_d = {row({1}, 0), row({-1}, -1)};
  expect_infeasible(one_d, 1, cgal_minimize(one_d, 1, vec({1})));
  expect_infeasible(one_d, 1, cgal_minimize(one_d, 1, vec({-1})));
  // A triangle x0 >= 0, x1 >= 0, x0 + x1 <= 1 cut by x0 + 2 x1 >= 3, with
  // redundant box rows that must not break the certificate.
  std::vector<Halfspace> tri = {row({-1, 0}, 0), row({0, -1}, 0), row({1, 1}, 1), row({-1, -2}, -3)};
  for (const Halfspace& h : box(vec({-5, -5}), vec({5, 5}))) tri.push_back(h);
  for (const Vector& c : {vec({0, 0}), vec({1, 0}), vec({-3, 7})}) expect_infeasible(tri, 2, cgal_minimize(tri, 2, c));
  // Infeasible with an objective the rows cannot bound (the dual is infeasible,
  // so the solver has to decide feasibility separately).
  const std::vector<Halfspace> unbounded_direction = {row({1, 0}, 0), row({-1, 0}, -1)};
  expect_infeasible(unbounded_direction, 2, cgal_minimize(unbounded_direction, 2, vec({0, -1})));
  // A row 0 . x <= -1.
  const std::vector<Halfspace> zero_row = {row({0, 0}, -1), row({1, 0}, 4)};
  expect_infeasible(zero_row, 2, cgal_minimize(zero_row, 2, vec({1, 1})));
  // Fractions: x <= 1/3 and x >= 1/3 + 1/10^30.
  const std::vector<Halfspace> close = {
      Halfspace{vec({1}), Rational(1, 3)},
      Halfspace{vec({-1}), -(Rational(1, 3) + Rational(1) / Rational::power_of_ten(30))}};
  expect_infeasible(close, 1, cgal_minimize(close, 1, vec({1})));
}

TEST(CgalLp, DegenerateManyRowsThroughOptimum) {
  // x1 >= k x0 for k = -20..20: the optimum (0,0) of min x1 lies on 41 rows.
  std::vector<Halfspace> rows;
  for (long k = -20; k <= 20; ++k) rows.push_back(row({k, -1}, 0));
  const LinearProgramResult r = cgal_minimize(rows, 2, vec({0, 1}));
  expect_optimal(rows, vec({0, 1}), r, Rational(0));
  EXPECT_EQ(r.point, vec({0, 0}));
  // A 3-D cone: apex (1,2,3), rows a.(x - apex) <= 0 for all a in {-1,0,1}^3
  // with a_2 = -1 (so x2 >= ...); min x2 is at the apex, on 9 rows.
  std::vector<Halfspace> cone;
  const Vector apex = vec({1, 2, 3});
  for (long a0 = -1; a0 <= 1; ++a0)
    for (long a1 = -1; a1 <= 1; ++a1) {
      const Vector a = vec({a0, a1, -1});
      cone.push_back(Halfspace{a, row_value(a, apex)});
    }
  const LinearProgramResult c = cgal_minimize(cone, 3, vec({0, 0, 1}));
  expect_optimal(cone, vec({0, 0, 1}), c, Rational(3));
  EXPECT_EQ(c.point, apex);
}

TEST(CgalLp, DuplicateRows) {
  std::vector<Halfspace> rows;
  for (int copy = 0; copy < 3; ++copy)
    for (const Halfspace& h : box(vec({-1, -1}), vec({1, 1}))) rows.push_back(h);
  // Scaled duplicates: 2 x0 <= 2, 3/7 x1 <= 3/7.
  rows.push_back(row({2, 0}, 2));
  rows.push_back(Halfspace{Vector{Rational(0), Rational(3, 7)}, Rational(3, 7)});
  const LinearProgramResult r = cgal_minimize(rows, 2, vec({-1, -1}));
  expect_optimal(rows, vec({-1, -1}), r, Rational(-2));
  EXPECT_EQ(r.point, vec({1, 1}));
  expect_optimal(rows, vec({1, 0}), cgal_minimize(rows, 2, vec({1, 0})), Rational(-1));
}

TEST(CgalLp, LowerDimensionalFeasibleSet) {
  // x0 = 1 written as two inequalities, 0 <= x1 <= 3.
  const std::vector<Halfspace> rows = {row({1, 0}, 1), row({-1, 0}, -1), row({0, -1}, 0), row({0, 1}, 3)};
  const LinearProgramResult r = cgal_minimize(rows, 2, vec({1, 1}));
  expect_optimal(rows, vec({1, 1}), r, Rational(1));
  EXPECT_EQ(r.point, vec({1, 0}));
  expect_optimal(rows, vec({-1, 0}), cgal_minimize(rows, 2, vec({-1, 0})), Rational(-1));
  expect_optimal(rows, vec({2, -1}), cgal_minimize(rows, 2, vec({2, -1})), Rational(-1));
  // A line in 3-D: x0 = x1 = x2 with 0 <= x0 <= 1, rows written both ways.
  const std::vector<Halfspace> line = {row({1, -1, 0}, 0), row({-1, 1, 0}, 0), row({0, 1, -1}, 0),
                                       row({0, -1, 1}, 0), row({1, 0, 0}, 1),  row({-1, 0, 0}, 0)};
  const LinearProgramResult l = cgal_minimize(line, 3, vec({-1, -2, -3}));
  expect_optimal(line, vec({-1, -2, -3}), l, Rational(-6));
  EXPECT_EQ(l.point, vec({1, 1, 1}));
}

TEST(CgalLp, SingleFeasiblePoint) {
  // x0 >= 0, x1 >= 0, x0 + x1 <= 0.
  const std::vector<Halfspace> rows = {row({-1, 0}, 0), row({0, -1}, 0), row({1, 1}, 0)};
  for (const Vector& c : {vec({1, 0}), vec({-1, 0}), vec({0, -1}), vec({3, -5}), vec({0, 0})}) {
    const LinearProgramResult r = cgal_minimize(rows, 2, c);
    expect_optimal(rows, c, r, Rational(0));
    EXPECT_EQ(r.point, vec({0, 0}));
  }
  // The point (1/3, -2/7) in 2-D as the intersection of three rows.
  const Rational p0(1, 3), p1(-2, 7);
  const std::vector<Halfspace> point = {Halfspace{vec({-1, 0}), -p0}, Halfspace{vec({0, -1}), -p1},
                                        Halfspace{vec({1, 1}), p0 + p1}};
  const LinearProgramResult r = cgal_minimize(point, 2, vec({-1, -1}));
  expect_optimal(point, vec({-1, -1}), r, -(p0 + p1));
  EXPECT_EQ(r.point, (Vector{p0, p1}));
}

TEST(CgalLp, HugeNumbers) {
  // 500-digit integers: N - 1 <= x0 <= N, x1 between -N and 3, min -x0 + x1.
  const Rational n = Rational::power_of_ten(499) * Rational(7) + Rational(12345);  // 500 digits
  ASSERT_EQ(n.to_string().size(), 500u);
  const std::vector<Halfspace> rows = {Halfspace{vec({1, 0}), n}, Halfspace{vec({-1, 0}), -(n - Rational(1))},
                                       Halfspace{vec({0, 1}), Rational(3)}, Halfspace{vec({0, -1}), n}};
  const LinearProgramResult r = cgal_minimize(rows, 2, vec({-1, 1}));
  expect_optimal(rows, vec({-1, 1}), r, -n - n);
  EXPECT_EQ(r.point, (Vector{n, -n}));
  // Huge coefficients in a and huge objective: N x0 + x1 <= N^2, x >= 0.
  const Vector c = {n + Rational(1), n};
  const std::vector<Halfspace> tri = {Halfspace{Vector{n, Rational(1)}, n * n}, row({-1, 0}, 0), row({0, -1}, 0)};
  // max (N+1) x0 + N x1: vertices (N, 0) -> N^2 + N, (0, N^2) -> N^3.
  const LinearProgramResult t = cgal_minimize(tri, 2, -c);
  expect_optimal(tri, -c, t, -(n * n * n));
  // Infeasible with huge numbers: x <= N, x >= N + 1/N.
  const std::vector<Halfspace> bad = {Halfspace{vec({1}), n}, Halfspace{vec({-1}), -(n + Rational(1) / n)}};
  expect_infeasible(bad, 1, cgal_minimize(bad, 1, vec({1})));
  // 1/3-type fractions: x0 <= 1/3, x1 <= 2/7, x0 + x1 >= 1/11 + 1/13.
  const std::vector<Halfspace> frac = {Halfspace{vec({1, 0}), Rational(1, 3)}, Halfspace{vec({0, 1}), Rational(2, 7)},
                                       Halfspace{vec({-1, -1}), -(Rational(1, 11) + Rational(1, 13))},
                                       Halfspace{Vector{Rational(-1, 3), Rational(0)}, Rational(1, 9)}};
  expect_optimal(frac, vec({-1, -1}), cgal_minimize(frac, 2, vec({-1, -1})), -(Rational(1, 3) + Rational(2, 7)));
  const LinearProgramResult f = cgal_minimize(frac, 2, vec({1, 1}));
  expect_optimal(frac, vec({1, 1}), f, Rational(1, 11) + Rational(1, 13));
  // Fractional objective: min x0/3 + x1/5 on the same set.
  const Vector fc = {Rational(1, 3), Rational(1, 5)};
  // x1 is the cheaper coordinate: x1 = 2/7 at its bound, x0 = 24/143 - 2/7 on the sum row.
  const Rational x1(2, 7), x0 = Rational(24, 143) - x1;
  expect_optimal(frac, fc, cgal_minimize(frac, 2, fc), x0 / Rational(3) + x1 / Rational(5));
  // A 500-digit denominator.
  const Rational tiny = Rational(1) / n;
  const std::vector<Halfspace> small = {Halfspace{vec({-1}), -tiny}, Halfspace{vec({1}), Rational(1)}};
  const LinearProgramResult s = cgal_minimize(small, 1, vec({1}));
  expect_optimal(small, vec({1}), s, tiny);
}

TEST(CgalLp, IntegersAroundTwoToThe53) {
  // 2^53 + 1 is the first integer a double cannot hold: the answer must stay exact
  // whichever input type the solver picks.
  const Rational two53 = Rational::from_canonical_string("9007199254740992");
  for (const Rational& n : {two53 - Rational(1), two53, two53 + Rational(1), two53 * two53 + Rational(1)}) {
    SCOPED_TRACE(n.to_string());
    const std::vector<Halfspace> rows = {Halfspace{vec({1, 0}), n}, Halfspace{vec({-1, 0}), Rational(0)},
                                         Halfspace{Vector{Rational(0), n}, n + Rational(1)},
                                         Halfspace{vec({0, -1}), Rational(0)}};
    const LinearProgramResult r = cgal_minimize(rows, 2, vec({-1, -1}));
    expect_optimal(rows, vec({-1, -1}), r, -(n + (n + Rational(1)) / n));
  }
}

TEST(CgalLp, OneDimensional) {
  const std::vector<Halfspace> rows = {row({1}, 3), row({-1}, 2), row({2}, 10)};
  expect_optimal(rows, vec({1}), cgal_minimize(rows, 1, vec({1})), Rational(-2));
  expect_optimal(rows, vec({-1}), cgal_minimize(rows, 1, vec({-1})), Rational(-3));
  expect_optimal(rows, vec({0}), cgal_minimize(rows, 1, vec({0})), Rational(0));
  const std::vector<Halfspace> ray = {row({-3}, 2)};
  EXPECT_EQ(cgal_minimize(ray, 1, vec({-1})).status, Status::unbounded);
  expect_optimal(ray, vec({1}), cgal_minimize(ray, 1, vec({1})), Rational(-2, 3));
}

TEST(CgalLp, SixDimensional) {
  // Cube [-1, 2]^6 cut by sum x >= -3.
  std::vector<Halfspace> rows = box(vec({-1, -1, -1, -1, -1, -1}), vec({2, 2, 2, 2, 2, 2}));
  rows.push_back(row({-1, -1, -1, -1, -1, -1}, 3));
  expect_optimal(rows, vec({1, 1, 1, 1, 1, 1}), cgal_minimize(rows, 6, vec({1, 1, 1, 1, 1, 1})), Rational(-3));
  expect_optimal(rows, vec({-1, 0, 2, 0, 0, 0}), cgal_minimize(rows, 6, vec({-1, 0, 2, 0, 0, 0})), Rational(-4));
  expect_optimal(rows, vec({1, 2, 3, 4, 5, 6}), cgal_minimize(rows, 6, vec({1, 2, 3, 4, 5, 6})),
                 Rational(-18));  // all at -1 except x0 raised by 3 to meet the sum
}

TEST(CgalLp, DimensionZero) {
  const std::vector<Halfspace> ok = {Halfspace{Vector{}, Rational(0)}, Halfspace{Vector{}, Rational(5)}};
  const LinearProgramResult r = cgal_minimize(ok, 0, Vector{});
  EXPECT_EQ(r.status, Status::optimal);
  EXPECT_TRUE(r.point.empty());
  const std::vector<Halfspace> bad = {Halfspace{Vector{}, Rational(1)}, Halfspace{Vector{}, Rational(-1)}};
  expect_infeasible(bad, 0, cgal_minimize(bad, 0, Vector{}));
}

TEST(CgalLp, RejectsWrongDimensions) {
  const std::vector<Halfspace> rows = {row({1, 0}, 1)};
  EXPECT_THROW(cgal_minimize(rows, 3, vec({1, 0, 0})), std::invalid_argument);
  EXPECT_THROW(cgal_minimize(rows, 2, vec({1})), std::invalid_argument);
}

TEST(CgalLp, CountsSolves) {
  const std::vector<Halfspace> rows = box(vec({0, 0}), vec({1, 1}));
  const std::size_t before = cgal_lp_count();
  cgal_minimize(rows, 2, vec({1, 1}));
  EXPECT_GE(cgal_lp_count(), before + 1);
  // Concurrent solves are all counted and all correct.
  const std::size_t start = cgal_lp_count();
  std::atomic<int> wrong{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t)
    threads.emplace_back([&] {
      for (int i = 0; i < 20; ++i) {
        const LinearProgramResult r = cgal_minimize(rows, 2, vec({1, -1}));
        if (r.status != Status::optimal || r.value != Rational(-1)) ++wrong;
      }
    });
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(wrong.load(), 0);
  EXPECT_GE(cgal_lp_count(), start + 40);
}

// ---------------------------------------------------------------------------
// Random LPs against brute-force vertex enumeration.

struct RandomLp {
  std::size_t d;
  std::vector<Halfspace> rows;  // without a box
  Vector objective;
};

RandomLp random_lp(std::mt19937& rng) {
  std::uniform_int_distribution<int> coefficient(-5, 5);
  std::uniform_int_distribution<int> dim(1, 4);
  RandomLp lp;
  lp.d = static_cast<std::size_t>(dim(rng));
  std::uniform_int_distribution<int> count(1, lp.d <= 2 ? 8 : (lp.d == 3 ? 7 : 5));
  const int m = count(rng);
  for (int i = 0; i < m; ++i) {
    Vector a(lp.d);
    for (Rational& x : a) x = Rational(coefficient(rng));
    lp.rows.push_back(Halfspace{a, Rational(coefficient(rng))});
  }
  // Sometimes duplicate or negate-and-tighten a row, to make ties and thin sets.
  if (m >= 2 && coefficient(rng) > 2) lp.rows.push_back(lp.rows[0]);
  if (m >= 2 && coefficient(rng) > 2) lp.rows.push_back(Halfspace{-lp.rows[1].a, -lp.rows[1].b});
  lp.objective.resize(lp.d);
  for (Rational& x : lp.objective) x = Rational(coefficient(rng));
  return lp;
}

std::vector<Halfspace> with_box(const std::vector<Halfspace>& rows, std::size_t d, const Rational& size) {
  std::vector<Halfspace> out = rows;
  for (const Halfspace& h : box(Vector(d, -size), Vector(d, size))) out.push_back(h);
  return out;
}

TEST(CgalLp, RandomAgainstVertexEnumeration) {
  std::mt19937 rng(20240517);
  std::uniform_int_distribution<int> box_size(1, 6);
  int optimal = 0, infeasible = 0, unbounded = 0;
  for (int trial = 0; trial < 300; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const RandomLp lp = random_lp(rng);
    // Boxed: bounded and pointed, so the optimum (if feasible) is the best vertex.
    const std::vector<Halfspace> boxed = with_box(lp.rows, lp.d, Rational(box_size(rng)));
    const std::vector<Vector> vertices = brute_force_vertices(boxed, lp.d);
    const LinearProgramResult r = cgal_minimize(boxed, lp.d, lp.objective);
    if (vertices.empty()) {
      expect_infeasible(boxed, lp.d, r);
    } else {
      Rational best = row_value(lp.objective, vertices[0]);
      for (const Vector& v : vertices) best = std::min(best, row_value(lp.objective, v));
      expect_optimal(boxed, lp.objective, r, best);
    }
    // Unboxed: compare with a box so large it cuts off no optimum. For d <= 4
    // and entries <= 5 every minimal face has a point with coordinates below
    // 10^5 and every recession direction has a small integer representative, so
    // an unbounded LP has boxed value below -10^8 and a bounded one above it.
    const Rational huge = Rational::power_of_ten(12);
    const LinearProgramResult u = cgal_minimize(lp.rows, lp.d, lp.objective);
    const LinearProgramResult h = cgal_minimize(with_box(lp.rows, lp.d, huge), lp.d, lp.objective);
    if (u.status == Status::infeasible) {
      ++infeasible;
      EXPECT_TRUE(farkas_ok(lp.rows, lp.d, u.farkas));
      EXPECT_EQ(h.status, Status::infeasible);
    } else if (u.status == Status::unbounded) {
      ++unbounded;
      ASSERT_EQ(h.status, Status::optimal);
      EXPECT_LT(h.value, -Rational::power_of_ten(7));
    } else {
      ++optimal;
      EXPECT_TRUE(feasible(lp.rows, u.point));
      EXPECT_EQ(u.value, row_value(lp.objective, u.point));
      ASSERT_EQ(h.status, Status::optimal);
      EXPECT_EQ(u.value, h.value);
    }
  }
  // The generator must exercise all three outcomes.
  EXPECT_GT(optimal, 10);
  EXPECT_GT(infeasible, 10);
  EXPECT_GT(unbounded, 10);
}

// ---------------------------------------------------------------------------
// cgal_lexmin

TEST(CgalLexmin, SquareEdgeTieResolvedByX0) {
  // The bottom edge x1 = -1 of [2,5] x [-1,3] minimises x1; x0 breaks the tie.
  const std::vector<Halfspace> square = box(vec({2, -1}), vec({5, 3}));
  const LexminResult r = cgal_lexmin(square, 2);
  ASSERT_EQ(r.status, LpStatus::optimal);
  EXPECT_EQ(r.point, vec({2, -1}));
  EXPECT_TRUE(r.basis.empty());
  // A pentagon whose bottom edge [2,5] x {0} does not contain the smallest x0:
  // x1 >= 0, x0 <= 5, x1 <= 4, x0 + x1 >= 2, x0 >= 0.
  const std::vector<Halfspace> pentagon = {row({0, -1}, 0), row({1, 0}, 5), row({0, 1}, 4), row({-1, -1}, -2),
                                           row({-1, 0}, 0)};
  const LexminResult p = cgal_lexmin(pentagon, 2);
  ASSERT_EQ(p.status, LpStatus::optimal);
  EXPECT_EQ(p.point, vec({2, 0}));
}

TEST(CgalLexmin, OneDimensional) {
  const std::vector<Halfspace> rows = {row({3}, 7), row({-2}, 1)};
  const LexminResult r = cgal_lexmin(rows, 1);
  ASSERT_EQ(r.status, LpStatus::optimal);
  EXPECT_EQ(r.point, (Vector{Rational(-1, 2)}));
  const std::vector<Halfspace> ray = {row({1}, 7)};
  EXPECT_THROW(cgal_lexmin(ray, 1), std::invalid_argument);
}

TEST(CgalLexmin, SixDimensional) {
  std::vector<Halfspace> rows = box(vec({-1, -1, -1, -1, -1, -1}), vec({2, 2, 2, 2, 2, 2}));
  rows.push_back(row({-1, -1, -1, -1, -1, -1}, 3));
  rows.push_back(row({-1, -1, 0, 0, 0, 0}, -1));  // x0 + x1 >= 1
  const LexminResult r = cgal_lexmin(rows, 6);
  ASSERT_EQ(r.status, LpStatus::optimal);
  // x5..x2 = -1 each; then x0 + x1 >= 1 with x0 <= 2 gives x1 = -1, x0 = 2.
  EXPECT_EQ(r.point, vec({2, -1, -1, -1, -1, -1}));
  EXPECT_TRUE(feasible(rows, r.point));
}

TEST(CgalLexmin, DegenerateSixDimensionalPoint) {
  // All 728 rows a.(x - p) <= 0, a in {-1,0,1}^6 \ {0}, meet only at p.
  const Vector p = {Rational(1, 2), Rational(-3), Rational(0), Rational(7, 3), Rational(1), Rational(-1, 5)};
  std::vector<Halfspace> rows;
  for (int code = 0; code < 729; ++code) {
    Vector a(6);
    int c = code;
    for (std::size_t j = 0; j < 6; ++j, c /= 3) a[j] = Rational(c % 3 - 1);
    if (is_zero(a)) continue;
    rows.push_back(Halfspace{a, row_value(a, p)});
  }
  ASSERT_EQ(rows.size(), 728u);
  const LexminResult r = cgal_lexmin(rows, 6);
  ASSERT_EQ(r.status, LpStatus::optimal);
  EXPECT_EQ(r.point, p);
}

TEST(CgalLexmin, InfeasibleAndUnbounded) {
  const std::vector<Halfspace> bad = {row({1, 1}, 0), row({-1, 0}, -1), row({0, -1}, 0)};
  const LexminResult r = cgal_lexmin(bad, 2);
  ASSERT_EQ(r.status, LpStatus::infeasible);
  EXPECT_TRUE(farkas_ok(bad, 2, r.farkas));
  // x1 bounded below, x0 not (given x1 at its minimum).
  const std::vector<Halfspace> open = {row({0, -1}, 0), row({1, 0}, 3)};
  EXPECT_THROW(cgal_lexmin(open, 2), std::invalid_argument);
  // x1 unbounded below.
  const std::vector<Halfspace> down = {row({1, 0}, 3), row({-1, 0}, 3)};
  EXPECT_THROW(cgal_lexmin(down, 2), std::invalid_argument);
}

TEST(CgalLexmin, RandomAgainstVertexEnumeration) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> box_size(1, 6);
  int feasible_count = 0;
  for (int trial = 0; trial < 120; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const RandomLp lp = random_lp(rng);
    const std::vector<Halfspace> boxed = with_box(lp.rows, lp.d, Rational(box_size(rng)));
    const std::vector<Vector> vertices = brute_force_vertices(boxed, lp.d);
    const LexminResult r = cgal_lexmin(boxed, lp.d);
    if (vertices.empty()) {
      ASSERT_EQ(r.status, LpStatus::infeasible);
      EXPECT_TRUE(farkas_ok(boxed, lp.d, r.farkas));
      continue;
    }
    ++feasible_count;
    Vector best = vertices[0];
    for (const Vector& v : vertices)
      if (lex_less(v, best)) best = v;
    ASSERT_EQ(r.status, LpStatus::optimal);
    EXPECT_EQ(r.point, best);
  }
  EXPECT_GT(feasible_count, 20);
}

}  // namespace
}  // namespace interlock

#include "interlock/lp/lexmin.h"

#include <gtest/gtest.h>

#include <random>

#include "interlock/lp/certificate.h"
#include "interlock/lp/cgal_lp.h"

namespace interlock {
namespace {

Halfspace row(std::initializer_list<long> a, long b) {
  Halfspace h;
  for (long x : a) h.a.emplace_back(x);
  h.b = b;
  return h;
}

Vector vec(std::initializer_list<Rational> values) { return Vector(values); }

// Cold lexmin of the whole table, certificate checked.
LexminResult cold_lexmin(std::vector<Halfspace> table, std::size_t d) {
  const RowRange all{0, table.size()};
  std::optional<LexSimplex> state = start_at_lexmin(table, all, d);
  LexminResult result;
  if (state) {
    result.status = LpStatus::optimal;
    result.point = state->point();
    result.basis = state->basis();
  }
  if (state) {
    const CertificateCheck check = check_lexmin(table, {all}, result);
    EXPECT_TRUE(check.valid) << check.reason;
  }
  return result;
}

std::vector<Halfspace> unit_square() { return {row({1, 0}, 1), row({-1, 0}, 0), row({0, 1}, 1), row({0, -1}, 0)}; }

TEST(Lexmin, SquareTieOnEdgeIsResolvedByTheNextCoordinate) {
  // min x1 is the whole bottom edge; the tie goes to the smallest x0.
  const LexminResult r = cold_lexmin(unit_square(), 2);
  ASSERT_EQ(r.status, LpStatus::optimal);
  EXPECT_EQ(r.point, vec({0, 0}));
}

TEST(Lexmin, PriorityIsLastCoordinateFirst) {
  // Triangle with vertices (0,1), (2,0), (3,0): lexmin is (2,0).
  std::vector<Halfspace> t = {row({0, -1}, 0), row({1, 2}, 3), row({-1, -2}, -2), row({1, 3}, 3)};
  const LexminResult r = cold_lexmin(t, 2);
  ASSERT_EQ(r.status, LpStatus::optimal);
  EXPECT_EQ(r.point, vec({2, 0}));
  EXPECT_EQ(lex_priority(3), (std::vector<std::size_t>{2, 1, 0}));
}

TEST(Lexmin, ManyRowsThroughTheOptimumAndDuplicates) {
  std::vector<Halfspace> t = unit_square();
  for (long k = -5; k <= 5; ++k) t.push_back(row({-1, -k}, 0));  // x0 + k x1 >= 0, all through the origin
  for (int copies = 0; copies < 4; ++copies) t.push_back(row({0, -1}, 0));
  const LexminResult r = cold_lexmin(t, 2);
  ASSERT_EQ(r.status, LpStatus::optimal);
  EXPECT_EQ(r.point, vec({0, 0}));
}

TEST(Lexmin, LowerDimensionalSets) {
  // The segment x1 = 1/3, 0 <= x0 <= 1 written with two opposite rows.
  std::vector<Halfspace> t = {row({0, 3}, 1), row({0, -3}, -1), row({1, 0}, 1), row({-1, 0}, 0)};
  LexminResult r = cold_lexmin(t, 2);
  ASSERT_EQ(r.status, LpStatus::optimal);
  EXPECT_EQ(r.point, vec({0, Rational(1, 3)}));
  // A single point in 3-D.
  std::vector<Halfspace> p;
  for (std::size_t l = 0; l < 3; ++l) {
    Halfspace up, down;
    up.a = down.a = Vector(3);
    up.a[l] = 2;
    down.a[l] = -2;
    up.b = static_cast<long>(l);
    down.b = -static_cast<long>(l);
    p.push_back(up);
    p.push_back(down);
  }
  r = cold_lexmin(p, 3);
  ASSERT_EQ(r.status, LpStatus::optimal);
  EXPECT_EQ(r.point, vec({0, Rational(1, 2), 1}));
}

TEST(Lexmin, InfeasibleGivesACheckedFarkasCertificate) {
  std::vector<Halfspace> table = unit_square();
  const RowRange square{0, table.size()};
  std::optional<LexSimplex> state = start_at_lexmin(table, square, 2);
  ASSERT_TRUE(state.has_value());
  const std::size_t begin = table.size();
  table.push_back(row({-1, -1}, -3));  // x0 + x1 >= 3: misses the square
  const std::vector<RowRange> active = {square, {begin, table.size()}};
  const LexminResult r = state->solve(active);
  ASSERT_EQ(r.status, LpStatus::infeasible);
  const CertificateCheck check = check_lexmin(table, active, r);
  EXPECT_TRUE(check.valid) << check.reason;
}

TEST(Lexmin, EmptyAndUnboundedColdStarts) {
  std::vector<Halfspace> empty = {row({1}, 0), row({-1}, -1)};
  EXPECT_FALSE(start_at_lexmin(empty, {0, 2}, 1).has_value());
  std::vector<Halfspace> ray = {row({-1}, 0)};
  EXPECT_THROW(start_at_lexmin(ray, {0, 1}, 1), std::invalid_argument);
}

TEST(Lexmin, HugeCoefficients) {
  const Rational big = Rational::power_of_ten(200);
  std::vector<Halfspace> t = unit_square();
  t.push_back(Halfspace{vec({-big, -1}), -Rational(1, 3)});  // big x0 + x1 >= 1/3
  const LexminResult r = cold_lexmin(t, 2);
  ASSERT_EQ(r.status, LpStatus::optimal);
  EXPECT_EQ(r.point, vec({Rational(1, 3) / big, 0}));
}

TEST(Certificate, RejectsWrongAnswers) {
  std::vector<Halfspace> table = unit_square();
  const RowRange all{0, table.size()};
  LexminResult good = cold_lexmin(table, 2);
  LexminResult moved = good;
  moved.point = vec({Rational(1, 2), 0});  // feasible but not the lexmin
  EXPECT_FALSE(check_lexmin(table, {all}, moved).valid);
  LexminResult wrong_basis = good;
  wrong_basis.basis = {0, 2};  // rows not tight at the point
  EXPECT_FALSE(check_lexmin(table, {all}, wrong_basis).valid);
  LexminResult max_corner;
  max_corner.status = LpStatus::optimal;
  max_corner.point = vec({1, 1});
  max_corner.basis = {0, 2};  // tight but the multipliers have the wrong sign
  EXPECT_FALSE(check_lexmin(table, {all}, max_corner).valid);
  LexminResult fake_empty;
  fake_empty.status = LpStatus::infeasible;
  fake_empty.farkas = {{0, Rational(1)}, {1, Rational(1)}};  // sums to 0 <= 1: not a proof
  EXPECT_FALSE(check_lexmin(table, {all}, fake_empty).valid);
}

// Random polytopes in d = 1..6 inside a box: the warm-started simplex agrees
// with CGAL's successive LPs and every answer passes the checker.
TEST(Lexmin, RandomAgainstCgalWithWarmStarts) {
  std::mt19937 rng(20261213);
  std::uniform_int_distribution<long> coef(-4, 4);
  std::size_t optimal = 0, infeasible = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t d = 1 + static_cast<std::size_t>(trial % 6);
    std::vector<Halfspace> table;
    for (std::size_t l = 0; l < d; ++l) {
      Vector up(d), down(d);
      up[l] = 1;
      down[l] = -1;
      table.push_back(Halfspace{up, Rational(3)});
      table.push_back(Halfspace{down, Rational(3)});
    }
    const RowRange box{0, table.size()};
    std::optional<LexSimplex> state = start_at_lexmin(table, box, d);
    ASSERT_TRUE(state.has_value());
    std::vector<RowRange> active = {box};
    for (int layer = 0; layer < 3; ++layer) {
      const std::size_t begin = table.size();
      const int rows = 1 + trial % 4;
      for (int k = 0; k < rows; ++k) {
        Halfspace h;
        for (std::size_t l = 0; l < d; ++l) h.a.emplace_back(coef(rng));
        h.b = coef(rng) / 2;  // small right-hand sides: degenerate vertices are common
        table.push_back(h);
        if (trial % 5 == 0) table.push_back(h);  // duplicates
      }
      active.push_back({begin, table.size()});
      LexSimplex child = *state;
      const LexminResult r = child.solve(active);
      const CertificateCheck check = check_lexmin(table, active, r);
      ASSERT_TRUE(check.valid) << check.reason;
      std::vector<Halfspace> flat;
      for (const RowRange& range : active)
        flat.insert(flat.end(), table.begin() + range.first, table.begin() + range.second);
      const LexminResult reference = cgal_lexmin(flat, d);
      ASSERT_EQ(r.status, reference.status) << "trial " << trial;
      if (r.status == LpStatus::infeasible) {
        ++infeasible;
        break;
      }
      ++optimal;
      ASSERT_EQ(r.point, reference.point) << "trial " << trial;
      *state = child;
    }
  }
  EXPECT_GT(optimal, 100u);
  EXPECT_GT(infeasible, 20u);
}

}  // namespace
}  // namespace interlock

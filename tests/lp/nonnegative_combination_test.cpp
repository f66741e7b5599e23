#include "interlock/lp/nonnegative_combination.h"

#include <gtest/gtest.h>

#include <random>

namespace interlock {
namespace {

Vector ints(std::initializer_list<long> values) {
  Vector v;
  for (long x : values) v.emplace_back(x);
  return v;
}

Vector combination(const Matrix& rows, const BasisCombination& c, std::size_t dimension) {
  Vector sum(dimension);
  for (std::size_t k = 0; k < c.basis.size(); ++k)
    for (std::size_t l = 0; l < dimension; ++l) sum[l] += c.weights[k] * rows[c.basis[k]][l];
  return sum;
}

TEST(SolveColumns, ExactRationalSolution) {
  // x0 (2, 1, 0) + x1 (0, 3, 1) + x2 (1, 0, 5) = (1, 1, 1)
  const Matrix columns = {ints({2, 1, 0}), ints({0, 3, 1}), ints({1, 0, 5})};
  const std::optional<Vector> x = solve_columns(columns, ints({1, 1, 1}));
  ASSERT_TRUE(x.has_value());
  EXPECT_EQ((*x)[0], Rational(13, 31));
  EXPECT_EQ((*x)[1], Rational(6, 31));
  EXPECT_EQ((*x)[2], Rational(5, 31));
}

TEST(SolveColumns, RefusesSingularAndFractionalColumns) {
  EXPECT_FALSE(solve_columns({ints({1, 2}), ints({2, 4})}, ints({1, 2})).has_value());
  Matrix identity(13, Vector(13));
  for (std::size_t k = 0; k < 13; ++k) identity[k][k] = 1;
  const Vector ones(13, Rational(1));
  EXPECT_EQ(solve_columns(identity, ones), ones);  // lifting from 13 columns on
  identity[0][0] = Rational(1, 2);
  EXPECT_FALSE(solve_columns(identity, ones).has_value());  // which needs integers
  identity[0][0] = 0;
  EXPECT_FALSE(solve_columns(identity, ones).has_value());
  EXPECT_FALSE(solve_columns({ints({1, 0})}, ints({1, 1})).has_value());  // not square
}

TEST(NonnegativeCombination, FindsOneWhereTheTargetIsInTheCone) {
  const Matrix rows = {ints({1, 0, 0}), ints({0, 1, 0}), ints({0, 0, 1}), ints({-1, -1, -1}), ints({1, 1, 0})};
  const std::optional<BasisCombination> c = nonnegative_combination(rows, ints({-2, 3, 1})).combination;
  ASSERT_TRUE(c.has_value());
  ASSERT_EQ(c->basis.size(), 3u);
  for (const Rational& w : c->weights) EXPECT_GE(w.sign(), 0);
  EXPECT_EQ(combination(rows, *c, 3), ints({-2, 3, 1}));
  Matrix basis;
  for (std::size_t k : c->basis) basis.push_back(rows[k]);
  EXPECT_EQ(rank(basis), 3u);
}

TEST(NonnegativeCombination, NoneOutsideTheConeOrWithoutSpan) {
  const Matrix orthant = {ints({1, 0, 0}), ints({0, 1, 0}), ints({0, 0, 1})};
  const NonnegativeCombination outside = nonnegative_combination(orthant, ints({-1, 2, 0}));
  EXPECT_FALSE(outside.combination.has_value());
  ASSERT_TRUE(outside.separation.has_value());  // rows . y <= 0 < target . y
  EXPECT_GT(dot(ints({-1, 2, 0}), *outside.separation).sign(), 0);
  for (const Vector& row : orthant) EXPECT_LE(dot(row, *outside.separation).sign(), 0);
  const Matrix plane = {ints({1, 0, 0}), ints({0, 1, 0}), ints({-1, -1, 0})};
  EXPECT_FALSE(nonnegative_combination(plane, ints({1, 1, 0})).combination.has_value());  // no 3 independent rows
}

// Sparse integer rows in dimension 60, the target a positive combination
// of some of them: the weights found combine to it exactly.
TEST(NonnegativeCombination, HighDimensionSparseRows) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coordinate(0, 59), entry(-9, 9), weight(1, 5);
  const std::size_t d = 60;
  Matrix rows;
  for (std::size_t l = 0; l < d; ++l) {  // +-e_l keep the cone all of R^d
    Vector plus(d), minus(d);
    plus[l] = 1;
    minus[l] = -1;
    rows.push_back(plus);
    rows.push_back(minus);
  }
  for (int i = 0; i < 200; ++i) {
    Vector row(d);
    for (int t = 0; t < 4; ++t) row[static_cast<std::size_t>(coordinate(rng))] = entry(rng);
    rows.push_back(row);
  }
  Vector target(d);
  for (std::size_t i = 2 * d; i < rows.size(); i += 3)
    for (std::size_t l = 0; l < d; ++l) target[l] += Rational(weight(rng)) * rows[i][l];
  const std::optional<BasisCombination> c = nonnegative_combination(rows, target).combination;
  ASSERT_TRUE(c.has_value());
  for (const Rational& w : c->weights) EXPECT_GE(w.sign(), 0);
  EXPECT_EQ(combination(rows, *c, d), target);
}

// The same rows with nothing below 0 in the first coordinate: a target
// with a negative first coordinate is separated, in dimension 60 (lifting).
TEST(NonnegativeCombination, HighDimensionSeparation) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> coordinate(1, 59), entry(-9, 9), first(0, 3);
  const std::size_t d = 60;
  Matrix rows;
  for (std::size_t l = 0; l < d; ++l) {
    Vector plus(d), minus(d);
    plus[l] = 1;
    minus[l] = -1;
    rows.push_back(plus);
    if (l > 0) rows.push_back(minus);
  }
  for (int i = 0; i < 200; ++i) {
    Vector row(d);
    row[0] = first(rng);
    for (int t = 0; t < 3; ++t) row[static_cast<std::size_t>(coordinate(rng))] = entry(rng);
    rows.push_back(row);
  }
  Vector target(d);
  for (std::size_t l = 0; l < d; ++l) target[l] = entry(rng);
  target[0] = -1;
  const NonnegativeCombination answer = nonnegative_combination(rows, target);
  EXPECT_FALSE(answer.combination.has_value());
  ASSERT_TRUE(answer.separation.has_value());
  EXPECT_GT(dot(target, *answer.separation).sign(), 0);
  for (const Vector& row : rows) EXPECT_LE(dot(row, *answer.separation).sign(), 0);
}

}  // namespace
}  // namespace interlock

#include "interlock/kernel/rational.h"

#include <gtest/gtest.h>

#include <limits>

#include "interlock/kernel/linear_algebra.h"

namespace interlock {
namespace {

TEST(Rational, ArithmeticIsExact) {
  const Rational third(1, 3);
  EXPECT_EQ(third + third + third, Rational(1));
  EXPECT_EQ(Rational(2, 4), Rational(1, 2));
  EXPECT_EQ((Rational(3, 4) * Rational(-8, 9)).to_string(), "-2/3");
  EXPECT_EQ((Rational(1) / Rational(7)).to_string(), "1/7");
  EXPECT_THROW(Rational(1) / Rational(0), std::domain_error);
  EXPECT_THROW(Rational(1, 0), std::domain_error);
  EXPECT_LT(Rational(1, 3), Rational(1, 2));
  EXPECT_EQ(Rational(-5, 2).sign(), -1);
  EXPECT_TRUE(Rational(4, 2).is_integer());
  Rational acc(1);
  acc.add_product(Rational(2), Rational(3));
  EXPECT_EQ(acc, Rational(7));
}

TEST(Rational, FromDoubleIsTheExactBinaryValue) {
  EXPECT_EQ(Rational::from_double(0.5), Rational(1, 2));
  EXPECT_NE(Rational::from_double(0.1), Rational(1, 10));
  EXPECT_EQ(Rational::from_double(0.1) * Rational::power_of_ten(0), Rational::from_double(0.1));
  EXPECT_THROW(Rational::from_double(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
}

TEST(Rational, CopyMoveAndHash) {
  Rational a(22, 7);
  Rational b = a;
  Rational c = std::move(b);
  EXPECT_EQ(a, c);
  EXPECT_EQ(a.hash(), Rational(44, 14).hash());
  c = Rational(1);
  EXPECT_EQ(a, Rational(22, 7));
}

TEST(LinearAlgebra, PrimitiveScaling) {
  Vector v = {Rational(1, 2), Rational(-3, 4), Rational(0)};
  make_primitive(v);
  EXPECT_EQ(v, (Vector{Rational(2), Rational(-3), Rational(0)}));
  Vector a = {Rational(2), Rational(4)};
  Rational b(6);
  make_primitive(a, b);
  EXPECT_EQ(a, (Vector{Rational(1), Rational(2)}));
  EXPECT_EQ(b, Rational(3));
  Vector zero = {Rational(0), Rational(0)};
  make_primitive(zero);
  EXPECT_TRUE(is_zero(zero));
}

TEST(LinearAlgebra, RankKernelSolveInverse) {
  const Matrix m = {{Rational(1), Rational(2), Rational(3)}, {Rational(2), Rational(4), Rational(6)}};
  EXPECT_EQ(rank(m), 1u);
  const auto k = kernel_vector(m, 3);
  ASSERT_TRUE(k.has_value());
  EXPECT_FALSE(is_zero(*k));
  EXPECT_TRUE(dot(m[0], *k).is_zero());
  const Matrix a = {{Rational(2), Rational(1)}, {Rational(1), Rational(3)}};
  const auto x = solve(a, {Rational(3), Rational(5)});
  ASSERT_TRUE(x.has_value());
  EXPECT_EQ(*x, (Vector{Rational(4, 5), Rational(7, 5)}));
  const auto inv = inverse(a);
  ASSERT_TRUE(inv.has_value());
  EXPECT_EQ((*inv)[0][0], Rational(3, 5));
  EXPECT_EQ((*inv)[0][1], Rational(-1, 5));
  EXPECT_FALSE(inverse({{Rational(1), Rational(2)}, {Rational(2), Rational(4)}}).has_value());
  EXPECT_FALSE(kernel_vector(a, 2).has_value());
}

}  // namespace
}  // namespace interlock

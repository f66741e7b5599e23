// Rational's two forms (machine words, GMP) against GMP's own mpq_class on
// random values chosen around the boundary between them.
#include <gmpxx.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include "interlock/kernel/rational.h"
#include "interlock/kernel/rational_gmp.h"

namespace interlock {
namespace {

mpq_class reference(const Rational& r) { return mpq_class(MpqView(r).get()); }

// Integers of every size up to 2^66: small ones, ones near 2^62 and 2^63,
// and some that only GMP can hold.
mpz_class random_integer(std::mt19937_64& rng) {
  const std::int64_t max = std::numeric_limits<std::int64_t>::max();
  mpz_class v;
  switch (rng() % 6) {
    case 0:
      v = static_cast<long>(rng() % 10);
      break;
    case 1:
      v = static_cast<long>(rng() % 2000);
      break;
    case 2:
      v = static_cast<long>(rng() >> (rng() % 64));
      break;
    case 3:
      v = static_cast<long>(max - static_cast<std::int64_t>(rng() % 3));
      break;
    case 4:
      v = static_cast<long>((std::int64_t(1) << 62) + static_cast<std::int64_t>(rng() % 5) - 2);
      break;
    default: {
      v = static_cast<unsigned long>(rng());
      v <<= static_cast<unsigned>(rng() % 3);
      v += 1;
    }
  }
  return rng() % 2 ? mpz_class(-v) : v;
}

mpq_class random_value(std::mt19937_64& rng) {
  mpz_class den = abs(random_integer(rng));
  if (den == 0) den = 1;
  mpq_class q(random_integer(rng), den);
  q.canonicalize();
  return q;
}

void expect_same(const Rational& r, const mpq_class& q) {
  ASSERT_EQ(reference(r), q);
  ASSERT_EQ(r.to_string(), q.get_str());
  ASSERT_EQ(r.sign(), sgn(q));
  ASSERT_EQ(r.is_zero(), q == 0);
  ASSERT_EQ(r.is_integer(), q.get_den() == 1);
  ASSERT_EQ(r.bit_size(), mpz_sizeinbase(q.get_num_mpz_t(), 2) + mpz_sizeinbase(q.get_den_mpz_t(), 2));
  // Faithful: within one unit in the last place of the exact value.
  const double d = r.to_double(), truncated = q.get_d();
  ASSERT_TRUE(d == truncated || d == std::nextafter(truncated, d)) << q.get_str();
  ASSERT_EQ(r, rational_from_mpq(q.get_mpq_t()));
  ASSERT_EQ(r.hash(), rational_from_mpq(q.get_mpq_t()).hash());
}

TEST(RationalSmallForm, ArithmeticAgreesWithGmpOnBothSidesOfTheBoundary) {
  std::mt19937_64 rng(20261216);
  for (int trial = 0; trial < 20000; ++trial) {
    const mpq_class qa = random_value(rng), qb = random_value(rng), qc = random_value(rng);
    const Rational a = rational_from_mpq(qa.get_mpq_t()), b = rational_from_mpq(qb.get_mpq_t());
    const Rational c = rational_from_mpq(qc.get_mpq_t());
    expect_same(a, qa);
    expect_same(a + b, qa + qb);
    expect_same(a - b, qa - qb);
    expect_same(a * b, qa * qb);
    expect_same(-a, mpq_class(-qa));
    expect_same(a.abs(), mpq_class(abs(qa)));
    if (qb != 0) expect_same(a / b, qa / qb);
    Rational acc = c;
    acc.add_product(a, b);
    expect_same(acc, qc + qa * qb);
    acc = c;
    acc.sub_product(a, b);
    expect_same(acc, qc - qa * qb);
    ASSERT_EQ(compare(a, b), cmp(qa, qb) > 0 ? 1 : cmp(qa, qb) < 0 ? -1 : 0);
    ASSERT_EQ(a == b, qa == qb);
    expect_same(a.numerator(), mpq_class(qa.get_num()));
    expect_same(a.denominator(), mpq_class(qa.get_den()));
    const Rational na = a.numerator(), nb = b.numerator();
    expect_same(Rational::gcd(na, nb), mpq_class(gcd(qa.get_num(), qb.get_num())));
    expect_same(Rational::lcm(na, nb), mpq_class(lcm(qa.get_num(), qb.get_num())));
  }
}

TEST(RationalSmallForm, OperandsMayBeTheResult) {
  const Rational big = Rational::power_of_ten(30) + Rational(1, 3);
  for (const Rational& start : {Rational(7, 3), Rational(std::numeric_limits<long>::max()), big}) {
    const mpq_class q = reference(start);
    Rational x = start;
    x += x;
    expect_same(x, q + q);
    x = start;
    x *= x;
    expect_same(x, q * q);
    x = start;
    x -= x;
    expect_same(x, mpq_class(0));
    x = start;
    x /= x;
    expect_same(x, mpq_class(1));
    x = start;
    x.add_product(x, x);
    expect_same(x, q + q * q);
  }
}

TEST(RationalSmallForm, LimitsOfTheMachineWords) {
  const long max = std::numeric_limits<long>::max(), min = std::numeric_limits<long>::min();
  expect_same(Rational(min), mpq_class(mpz_class(min)));
  expect_same(-Rational(min), -mpq_class(mpz_class(min)));
  expect_same(Rational(min, -1), -mpq_class(mpz_class(min)));
  expect_same(Rational(1, min), mpq_class(mpz_class(1), -mpz_class(min)) * -1);
  expect_same(Rational(max) + Rational(1), mpq_class(mpz_class(max) + 1));
  expect_same(Rational(max) + Rational(1) - Rational(1), mpq_class(mpz_class(max)));
  expect_same(Rational(-max) - Rational(1), mpq_class(-mpz_class(max) - 1));
  expect_same(Rational(1, max) + Rational(1, max - 1), mpq_class(1, max) + mpq_class(1, max - 1));
  expect_same(Rational(max) * Rational(max) / Rational(max), mpq_class(mpz_class(max)));
  expect_same(Rational(-3, 6), mpq_class(-1, 2));
  expect_same(Rational(3, -6), mpq_class(-1, 2));
}

TEST(RationalSmallForm, CopiesAndMovesBetweenForms) {
  const Rational big = Rational::power_of_ten(40), small(5, 7);
  std::vector<Rational> values{small, big, Rational(0), big + small};
  std::vector<Rational> moved;
  for (Rational& v : values) moved.push_back(std::move(v));
  for (Rational& v : values) EXPECT_TRUE(v.is_zero() || !v.is_zero());  // valid after a move
  Rational x = big;
  x = small;
  expect_same(x, mpq_class(5, 7));
  x = big;
  expect_same(x, reference(Rational::power_of_ten(40)));
  x = std::move(moved[3]);
  expect_same(x, reference(big) + mpq_class(5, 7));
  x = Rational(2);
  expect_same(x, mpq_class(2));
}

}  // namespace
}  // namespace interlock

#include "interlock/lp/row_filter.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

namespace interlock {
namespace {

// 2^bits as a rational.
Rational power_of_two(int bits) {
  Rational p(1);
  for (int i = 0; i < bits; ++i) p *= Rational(2);
  return p;
}

// Points N / D with |N| and D up to 2^bits, integer rows D a' (so that a . x
// is an integer) exactly through the point or 1 off it: across the limits of
// the double filter (2^-52) and of the 128-bit integer path (62-bit
// values), every sign equals the rational one.
TEST(RowFilter, SignsAreExactAcrossTheIntegerLimits) {
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<long> small(-1000, 1000);
  std::size_t zero = 0, positive = 0, negative = 0;
  for (int bits : {2, 20, 31, 40, 52, 60, 62, 63, 70}) {
    const Rational big = power_of_two(bits);
    for (int trial = 0; trial < 60; ++trial) {
      const std::size_t d = 1 + static_cast<std::size_t>(trial % 5);
      const Rational denominator = big + Rational(1 + 2 * (trial % 7));
      Vector numerators(d), x(d);
      for (std::size_t j = 0; j < d; ++j) {
        numerators[j] = Rational(small(rng)) * big + Rational(small(rng));
        x[j] = numerators[j] / denominator;
      }
      std::vector<Halfspace> table;
      for (int r = 0; r < 6; ++r) {
        Halfspace h;
        Vector reduced(d);
        for (std::size_t j = 0; j < d; ++j) {
          reduced[j] = Rational(small(rng));
          h.a.push_back(reduced[j] * denominator);
        }
        h.b = dot(reduced, numerators) + Rational(r % 3 == 0 ? 0 : r % 3 == 1 ? 1 : -1);
        table.push_back(h);
      }
      const RowFilter filter(table);
      const ApproxPoint approx = approximate(x);
      for (std::size_t i = 0; i < table.size(); ++i) {
        const int expected = excess(table[i], x).sign();
        EXPECT_EQ(filter.excess_sign(i, x, approx), expected) << "bits " << bits << " trial " << trial << " row " << i;
        (expected == 0 ? zero : expected > 0 ? positive : negative)++;
      }
    }
  }
  EXPECT_GT(zero, 100u);
  EXPECT_GT(positive, 100u);
  EXPECT_GT(negative, 100u);
}

// Rows appended after the filter was made are seen after sync(), with their
// entries in doubles; a row of another length is refused.
TEST(RowFilter, SyncsAppendedRowsAndRefusesOtherLengths) {
  std::vector<Halfspace> table = {{{Rational(1), Rational(0)}, Rational(1)}};
  RowFilter filter(table);
  for (long r = 2; r < 40; ++r) table.push_back({{Rational(r), Rational(-r)}, Rational(r, 3)});
  filter.sync();
  const ApproximateRow last = filter.approximate_row(table.size() - 1);
  EXPECT_EQ(last.a[0], 39.0);
  EXPECT_EQ(last.a[1], -39.0);
  EXPECT_EQ(last.norm, 78.0);
  const Vector x = {Rational(1, 3), Rational(0)};
  EXPECT_EQ(filter.excess_sign(table.size() - 1, x, approximate(x)), 0);
  EXPECT_EQ(filter.excess_sign(0, x, approximate(x)), -1);
  table.push_back({{Rational(1)}, Rational(0)});
  EXPECT_THROW(filter.sync(), std::invalid_argument);
}

}  // namespace
}  // namespace interlock

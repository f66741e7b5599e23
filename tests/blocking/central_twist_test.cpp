// central_twist: a central, simple twist of a separating cone.
#include "../../blocking/src/central_twist.h"

#include <gtest/gtest.h>

#include <cstddef>

namespace interlock {
namespace {

Vector v(std::initializer_list<long> xs) {
  Vector out;
  for (long x : xs) out.push_back(Rational(x));
  return out;
}

bool in_cone(const Matrix& rows, const Vector& x) {
  for (const Vector& g : rows)
    if (dot(g, x).sign() < 0) return false;
  return !is_zero(x);
}

// A peg in a blind square hole: the walls hold x and y at zero, the bottom
// lets it rise. The search may find any rising twist; the answer is the axis.
TEST(CentralTwistTest, PegInABlindHoleComesOutAlongItsAxis) {
  const Matrix rows = {v({1, 0, 0}), v({-1, 0, 0}), v({0, 1, 0}), v({0, -1, 0}), v({0, 0, 1})};
  EXPECT_EQ(central_twist(rows, v({0, 0, 7})), v({0, 0, 1}));
}

// A block on a table: any twist with vz >= 0 separates; a corner of the
// cone such as (1, -1, 1) is what a search finds, (0, 0, 1) what people expect.
TEST(CentralTwistTest, BlockOnATableLiftsStraightUp) {
  const Matrix rows = {v({0, 0, 1}), v({0, 0, 1}), v({0, 0, 1}), v({0, 0, 1})};
  EXPECT_EQ(central_twist(rows, v({1, -1, 1})), v({0, 0, 1}));
}

// A wedge between two slopes: the cone between normals (1, 1) and (-1, 1)
// is centred on (0, 1), whatever corner the search found.
TEST(CentralTwistTest, CornerOfAWedgeBecomesItsMiddle) {
  const Matrix rows = {v({1, 1}), v({-1, 1})};
  EXPECT_EQ(central_twist(rows, v({1, 1})), v({0, 1}));
  EXPECT_EQ(central_twist(rows, v({-3, 3})), v({0, 1}));
}

// Rows that are all zero on the cone (a peg in a through hole): the twist
// found is kept, made simple.
TEST(CentralTwistTest, SubspaceKeepsTheTwistFound) {
  const Matrix rows = {v({1, 0, 0}), v({-1, 0, 0}), v({0, 1, 0}), v({0, -1, 0})};
  EXPECT_EQ(central_twist(rows, v({0, 0, -5})), v({0, 0, -1}));
  EXPECT_EQ(central_twist({}, v({2, 0, 0})), v({1, 0, 0}));
}

// Whatever the rows, the answer lies in the cone and keeps which rows are
// zero on all of it at zero.
TEST(CentralTwistTest, StaysInTheConeWithTheSameZeroRows) {
  const Matrix rows = {v({3, -1, 2}), v({-3, 1, -2}), v({1, 4, 0}), v({0, 1, 5}), v({2, 7, -1})};
  const Vector found = v({-2, 2, 4});  // on 3x - y + 2z = 0
  ASSERT_TRUE(in_cone(rows, found));
  const Vector central = central_twist(rows, found);
  EXPECT_TRUE(in_cone(rows, central));
  EXPECT_TRUE(dot(rows[0], central).is_zero());
  for (std::size_t i = 2; i < rows.size(); ++i) EXPECT_GT(dot(rows[i], central).sign(), 0) << i;
}

}  // namespace
}  // namespace interlock

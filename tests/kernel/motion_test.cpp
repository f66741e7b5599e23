#include "interlock/kernel/motion.h"

#include <gtest/gtest.h>

namespace interlock {
namespace {

Vector vec(std::initializer_list<long> values) {
  Vector v;
  for (long x : values) v.emplace_back(x);
  return v;
}

TEST(Motion, Dimensions) {
  EXPECT_EQ((MotionSpace{2, MotionKind::translation}).dimension(), 2);
  EXPECT_EQ((MotionSpace{2, MotionKind::rigid}).dimension(), 3);
  EXPECT_EQ((MotionSpace{3, MotionKind::translation}).dimension(), 3);
  EXPECT_EQ((MotionSpace{3, MotionKind::rigid}).dimension(), 6);
  EXPECT_EQ((MotionSpace{3, MotionKind::rigid}).component_names(),
            (std::vector<std::string>{"vx", "vy", "vz", "wx", "wy", "wz"}));
  EXPECT_EQ((MotionSpace{2, MotionKind::rigid}).component_names(), (std::vector<std::string>{"vx", "vy", "w"}));
}

TEST(Motion, ContactRowIsNormalDotPointVelocity) {
  // a_c . X must equal n . (v + w x p) for every twist: check on a basis.
  for (const MotionSpace space : {MotionSpace{2, MotionKind::rigid}, MotionSpace{3, MotionKind::rigid},
                                  MotionSpace{3, MotionKind::translation}, MotionSpace{2, MotionKind::translation}}) {
    const Vector p = space.ambient == 2 ? vec({3, -2}) : vec({3, -2, 5});
    const Vector n = space.ambient == 2 ? vec({1, 4}) : vec({1, 4, -7});
    const Vector row = contact_row(space, p, n);
    ASSERT_EQ(row.size(), static_cast<std::size_t>(space.dimension()));
    for (int k = 0; k < space.dimension(); ++k) {
      Vector twist(static_cast<std::size_t>(space.dimension()));
      twist[static_cast<std::size_t>(k)] = 1;
      EXPECT_EQ(dot(row, twist), dot(n, point_velocity(space, twist, p)));
    }
  }
}

TEST(Motion, SpatialRigidRowIsPluecker) {
  const Vector row = contact_row({3, MotionKind::rigid}, vec({1, 0, 0}), vec({0, 0, 1}));
  EXPECT_EQ(row, vec({0, 0, 1, 0, -1, 0}));  // (n, p x n)
}

}  // namespace
}  // namespace interlock

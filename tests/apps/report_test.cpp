#include "interlock/apps/report.h"

#include <gtest/gtest.h>

#include <random>

#include "interlock/apps/input_files.h"
#include "support/assemblies.h"

namespace interlock {
namespace {

bool same(const PointPlane& a, const PointPlane& b) { return a.point == b.point && a.normal == b.normal; }

TEST(ContactsJson, RoundTripsExactly) {
  std::mt19937 rng(99);
  testing::RandomAssemblyOptions gen;
  gen.degenerate = true;
  for (int i = 0; i < 50; ++i) {
    gen.ambient = 2 + i % 2;
    ContactSet a = testing::random_assembly(rng, gen);
    if (!a.contacts.empty()) a.contacts[0].point[0] = Rational(1, 3) + Rational::power_of_ten(60);
    const ContactSet b = parse_contacts(contacts_json(a, "round trip"), "round-trip.json");
    ASSERT_EQ(b.parts, a.parts);
    ASSERT_EQ(b.contacts.size(), a.contacts.size());
    for (std::size_t c = 0; c < a.contacts.size(); ++c) {
      EXPECT_EQ(b.contacts[c].moving, a.contacts[c].moving);
      EXPECT_EQ(b.contacts[c].fixed, a.contacts[c].fixed);
      EXPECT_TRUE(same({b.contacts[c].point, b.contacts[c].normal}, {a.contacts[c].point, a.contacts[c].normal}));
    }
    ASSERT_EQ(b.union_contacts.size(), a.union_contacts.size());
    for (std::size_t u = 0; u < a.union_contacts.size(); ++u) {
      ASSERT_EQ(b.union_contacts[u].alternatives.size(), a.union_contacts[u].alternatives.size());
      for (std::size_t k = 0; k < a.union_contacts[u].alternatives.size(); ++k) {
        ASSERT_EQ(b.union_contacts[u].alternatives[k].size(), a.union_contacts[u].alternatives[k].size());
        for (std::size_t m = 0; m < a.union_contacts[u].alternatives[k].size(); ++m)
          EXPECT_TRUE(same(b.union_contacts[u].alternatives[k][m], a.union_contacts[u].alternatives[k][m]));
      }
    }
  }
}

TEST(DescribeTwist, TranslationRotationAndScrew) {
  using testing::ints;
  EXPECT_EQ(describe_twist({3, MotionKind::translation}, ints({0, 0, 1})), "translation along (0, 0, 1)");
  EXPECT_EQ(describe_twist({2, MotionKind::rigid}, ints({1, -1, -1})), "clockwise rotation about (-1, -1)");
  // w = (0, 0, 1), v = (1, 0, 2): axis through (0, 1, 0) (w x v = (0, 1, 0)), pitch 2.
  EXPECT_EQ(describe_twist({3, MotionKind::rigid}, ints({1, 0, 2, 0, 0, 1})),
            "screw about axis (0, 0, 1) through (0, 1, 0), pitch 2");
  EXPECT_EQ(describe_twist({3, MotionKind::rigid}, ints({1, 0, 0, 0, 0, 0})), "translation along (1, 0, 0)");
}

}  // namespace
}  // namespace interlock

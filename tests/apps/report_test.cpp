#include "interlock/apps/report.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <random>

#include "interlock/io/input_files.h"
#include "interlock/io/writers.h"
#include "support/assemblies.h"

namespace interlock {
namespace {

bool same(const PointPlane& a, const PointPlane& b) { return a.point == b.point && a.normal == b.normal; }

TEST(ContactsJson, WritesFixedGroupsAndBoundByName) {
  ContactSet a;
  a.parts = {"floor", "box", "lid"};
  ContactsFileSettings settings;
  settings.fixed = {0};
  settings.groups = {{1, 2}};
  settings.bound = ContactBound::inner;
  const nlohmann::json doc = nlohmann::json::parse(contacts_json(a, "", settings));
  EXPECT_EQ(doc["fixed"], nlohmann::json::array({"floor"}));
  EXPECT_EQ(doc["groups"], nlohmann::json::parse(R"([["box", "lid"]])"));
  EXPECT_EQ(doc["bound"], "inner");
  ContactsFileSettings read;
  parse_contacts(doc.dump(), "settings.json", &read);
  EXPECT_EQ(read.fixed, settings.fixed);
  EXPECT_EQ(read.groups, settings.groups);
  EXPECT_EQ(read.bound, settings.bound);
  // Without settings, none of the members.
  const nlohmann::json plain = nlohmann::json::parse(contacts_json(a));
  EXPECT_FALSE(plain.contains("fixed") || plain.contains("groups") || plain.contains("bound")) << plain.dump();
}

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

TEST(PartitionText, NumbersAgreeWithTheirNouns) {
  EXPECT_EQ(counted(1, "plane"), "1 plane");
  EXPECT_EQ(counted(0, "plane"), "0 planes");
  EXPECT_EQ(counted(2, "search node"), "2 search nodes");
  EXPECT_EQ(counted(3, "body", "bodies"), "3 bodies");
}

// "0 witness blocking graphs, all strongly connected" and "0 blocking
// graphs tested" said nothing a reader could use.
TEST(PartitionText, InterlockedEvidenceWithoutEmptyCounts) {
  ContactSet a;
  a.parts = {"A", "B"};
  PartitionResult r;
  r.method = PartitionMethod::mcc;
  r.stats.pruned = 2;
  const MotionSpace space{3, MotionKind::translation};
  std::string text = partition_text(a, space, r);
  EXPECT_NE(text.find("evidence: every part of the search excluded: 2 parts of the search whose most permissive "
                      "blocking graph is strongly connected"),
            std::string::npos)
      << text;
  r.stats.covering_sets = 1;
  text = partition_text(a, space, r);
  EXPECT_NE(text.find("evidence: 1 blocking graph tested, strongly connected; 2 parts"), std::string::npos) << text;
  r.method = PartitionMethod::sides;
  r.stats.candidates = 1;
  r.stats.pruned = 0;
  r.stats.covering_sets = 0;
  text = partition_text(a, space, r);
  EXPECT_NE(text.find("evidence: every assignment of the bodies to two sides ruled out (1 search node)\n"),
            std::string::npos)
      << text;
  EXPECT_EQ(text.find("witness"), std::string::npos) << text;
}

// With --fixed part_1 on 80 parts, the 79 others were listed by name.
TEST(PartitionText, EverythingExceptTheFewThatStay) {
  ContactSet a;
  for (int p = 0; p < 80; ++p) a.parts.push_back("part_" + std::to_string(p + 1));
  PartitionResult r;
  r.separable = true;
  Separation s;
  for (std::size_t p = 1; p < 80; ++p) s.subset.push_back(p);
  s.twist = testing::ints({0, 0, 1});
  r.separations.push_back(s);
  const MotionSpace space{3, MotionKind::translation};
  std::string text = partition_text(a, space, r);
  EXPECT_EQ(text.rfind("SEPARABLE: everything except {part_1} moves with twist (0, 0, 1) while the rest stays\n", 0),
            0u)
      << text;
  // A long list of movers is cut short; JSON has them all.
  r.separations[0].subset.resize(30);
  a.parts.resize(60);
  text = partition_text(a, space, r);
  EXPECT_NE(text.find("part_21, and 10 more (see --json)} moves"), std::string::npos) << text;
  EXPECT_EQ(nlohmann::json::parse(partition_json(a, space, r))["subset"].size(), 30u);
}

// A body that touches nothing moves because of that: the answer says so.
TEST(PartitionText, ABodyThatNothingTouchesIsSaidToMoveForThat) {
  ContactSet a = testing::block_on_table();
  a.parts.push_back("floating");
  const PartitionResult r = partition(a, PartitionOptions{});
  const std::string text = partition_text(a, {3, MotionKind::translation}, r);
  EXPECT_NE(text.find("SEPARABLE: {floating} moves"), std::string::npos) << text;
  EXPECT_NE(text.find("it moves because nothing touches it: no contact with the rest\n"), std::string::npos) << text;
  const std::string lifted = partition_text(testing::block_on_table(), {3, MotionKind::translation},
                                            partition(testing::block_on_table(), PartitionOptions{}));
  EXPECT_EQ(lifted.find("nothing touches"), std::string::npos) << lifted;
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

// "Unit tests in exact mode": a solver's answers on a bundled contacts file,
// compared exactly (twists are exact rationals, not floats near them).
#include <gtest/gtest.h>
#include <interlock/interlock.h>

namespace {

const std::string kData = DATA_DIR;

std::vector<interlock::Rational> twist(std::initializer_list<const char*> components) {
  std::vector<interlock::Rational> out;
  for (const char* c : components) out.push_back(interlock::parse_rational(c));
  return out;
}

TEST(ExactMode, TheSquareInItsFrameOnlyTurns) {
  const interlock::ContactSet contacts = interlock::read_contacts(kData + "/square_in_frame_2d.json");
  EXPECT_EQ(interlock::partition(contacts, interlock::Motion::translation).result, interlock::Result::interlocked);
  const interlock::Partition rigid = interlock::partition(contacts, interlock::Motion::rigid);
  ASSERT_EQ(rigid.result, interlock::Result::separable);
  EXPECT_EQ(rigid.subset, (std::vector<std::string>{"B1", "B2"}));
  EXPECT_EQ(rigid.twist, twist({"1", "-1", "-1"}));
  EXPECT_TRUE(interlock::verify(contacts, interlock::Motion::rigid, rigid.subset, rigid.twist).valid);
}

TEST(ExactMode, AWrongClaimIsRejected) {
  const interlock::ContactSet contacts = interlock::read_contacts(kData + "/square_in_frame_2d.json");
  // A claim that the square slides out: it cannot (it only turns).
  const interlock::Verification wrong =
      interlock::verify(contacts, interlock::Motion::rigid, {"A"}, twist({"1", "0", "0"}));
  EXPECT_FALSE(wrong.valid);
  EXPECT_FALSE(wrong.violated.empty());
}

TEST(ExactMode, AMeshDirectoryIsSolved) {
  // A block on a slab: it lifts off in any direction with an upward part.
  const interlock::Assembly stack = interlock::read_assembly(kData + "/stack");
  const interlock::Partition p = interlock::solve(stack, interlock::Motion::translation);
  ASSERT_EQ(p.result, interlock::Result::separable);
  EXPECT_EQ(p.subset, std::vector<std::string>{"middle"});
  ASSERT_EQ(p.twist.size(), 3u);
  EXPECT_GT(p.twist[2], interlock::Rational(0));
  const interlock::ContactSet contacts = interlock::find_contacts(stack);
  EXPECT_TRUE(interlock::verify(contacts, interlock::Motion::translation, p.subset, p.twist).valid);
  EXPECT_FALSE(interlock::verify(contacts, interlock::Motion::translation, {"middle"}, twist({"0", "0", "-1"})).valid);
}

TEST(ExactMode, BadInputNamesFilePlaceAndProblem) {
  try {
    interlock::read_contacts(kData + "/missing.json");
    FAIL() << "no InputError";
  } catch (const interlock::InputError& e) {
    EXPECT_EQ(e.file(), kData + "/missing.json");
    EXPECT_NE(e.problem().find("cannot read file"), std::string::npos) << e.what();
  }
}

}  // namespace

// The bound logic of `solve` (apps/solve.h) on hand-made contact sets: the
// analysis is injected, so each case says exactly what the bounds contain.
#include "interlock/apps/solve.h"

#include <gtest/gtest.h>

namespace interlock {
namespace {

Vector v2(long x, long y) { return {Rational(x), Rational(y)}; }

// Planar: part 0 is the unit square, enclosed by part 1 on all four sides
// (two contacts per side): no planar motion at all.
Assembly enclosed() {
  Assembly a;
  a.ambient = 2;
  a.parts = {"in", "out"};
  for (long t : {0L, 1L}) {
    a.contacts.push_back({0, 1, v2(0, t), v2(1, 0)});
    a.contacts.push_back({0, 1, v2(1, t), v2(-1, 0)});
    a.contacts.push_back({0, 1, v2(t, 0), v2(0, 1)});
    a.contacts.push_back({0, 1, v2(t, 1), v2(0, -1)});
  }
  return a;
}

ContactAnalysis analysis(Assembly a, bool from_segment_union) {
  ContactAnalysis c;
  if (from_segment_union) {
    // The right side is a segment contact whose outer bound allows leaving
    // towards +x (an alternative that -x does not block).
    std::vector<Contact> kept;
    for (const Contact& k : a.contacts)
      if (!(k.normal == v2(-1, 0))) kept.push_back(k);
    a.contacts = kept;
    a.union_contacts.push_back({0, 1, {{{v2(1, 0), v2(-1, 0)}}, {{v2(1, 0), v2(1, 0)}}}});
    c.union_notes.push_back({true, "\"in\" / \"out\": segment (1, 0)-(1, 1), outer bound at (1, 0)"});
  }
  c.assembly = std::move(a);
  c.pairs = pair_summaries(c.assembly);
  return c;
}

TEST(Solve, BoundsThatDisagreeGiveUndecidedWithTheResponsibleContacts) {
  PartitionOptions options;
  options.motion = MotionKind::rigid;
  const SolveResult r = solve(
      [](ContactBound bound) { return analysis(enclosed(), bound == ContactBound::outer); }, options);
  EXPECT_EQ(r.answer, Answer::undecided);
  EXPECT_EQ(r.bound, "outer");
  ASSERT_EQ(r.reasons.size(), 1u);
  EXPECT_NE(r.reasons[0].find("segment"), std::string::npos);
  EXPECT_NE(solve_text(r, MotionKind::rigid).find("UNDECIDED"), std::string::npos);
  EXPECT_NE(solve_json(r, MotionKind::rigid).find("\"undecided\""), std::string::npos);
}

TEST(Solve, InnerSeparableIsSeparableAndOuterInterlockedIsInterlocked) {
  PartitionOptions options;
  options.motion = MotionKind::rigid;
  // Both bounds permissive: the inner one decides.
  SolveResult r = solve([](ContactBound) { return analysis(enclosed(), true); }, options);
  EXPECT_EQ(r.answer, Answer::separable);
  EXPECT_EQ(r.bound, "inner");
  // Both bounds interlocked (no segment union left between the bodies).
  r = solve([](ContactBound) { return analysis(enclosed(), false); }, options);
  EXPECT_EQ(r.answer, Answer::interlocked);
  EXPECT_EQ(r.bound, "exact");
  // Translations never need bounds.
  options.motion = MotionKind::translation;
  r = solve([](ContactBound bound) { return analysis(enclosed(), bound == ContactBound::outer); }, options);
  EXPECT_EQ(r.bound, "exact");
}

}  // namespace
}  // namespace interlock

// The bound logic of `solve` (apps/solve.h) on hand-made contact sets: the
// analysis is injected, so each case says exactly what the bounds contain
// (and, as real bounds do, the two agree on translations).
#include "interlock/apps/solve_report.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace interlock {
namespace {

Vector v2(long x, long y) { return {Rational(x), Rational(y)}; }
Vector half_v2(long x2, long y2) { return {Rational(x2, 2), Rational(y2, 2)}; }

// Planar, part "in" = the unit square in a frame "out". Its regular contacts
// (normals into "in") leave exactly one ray of twists (vx, vy, w):
// t (-1/2, 1, -1), a clockwise turn about (1, 1/2), the middle of its right
// side; no translation.
ContactSet turning_only() {
  ContactSet a;
  a.ambient = 2;
  a.parts = {"in", "out"};
  a.contacts.push_back({0, 1, v2(0, 0), v2(0, 1)});        // vy >= 0
  a.contacts.push_back({0, 1, v2(1, 0), v2(0, 1)});        // vy + w >= 0
  a.contacts.push_back({0, 1, v2(1, 1), v2(0, -1)});       // vy + w <= 0
  a.contacts.push_back({0, 1, half_v2(0, 1), v2(1, 0)});   // vx - w/2 >= 0
  a.contacts.push_back({0, 1, half_v2(2, 1), v2(-1, 0)});  // vx - w/2 <= 0
  return a;
}

// The right side (1,0)-(1,1) as a segment contact whose union is "+x or -x"
// (a knife edge). The inner bound (one plane for the whole segment) forbids
// the turn, whose velocities there are (-1/2, 0) and (1/2, 0); the outer one
// (the union at each endpoint) allows it. `locked` adds a contact that stops
// the turn, so that no bound is needed; `lift` drops the top contact, so
// that "in" also translates upwards.
enum class Variant { plain, locked, lift };

// The note of the side's union contact under `bound`, at `outer_at` for the outer bound.
UnionContactNote side_note(ContactBound bound, const Vec3& outer_at = {}) {
  const UnionContactPlace side = UnionContactPlace::segment({Rational(1), Rational(0), Rational(0)},
                                                            {Rational(1), Rational(1), Rational(0)}, bound, outer_at);
  return {UnionContactNote::Source::meshes, 0, 1, true, 2, {side}};
}

ContactAnalysis analysis(ContactBound bound, Variant variant = Variant::plain) {
  ContactAnalysis c;
  ContactSet a = turning_only();
  if (variant == Variant::lift) a.contacts.erase(a.contacts.begin() + 2);
  if (variant == Variant::locked) {
    a.contacts.push_back({0, 1, v2(1, 1), v2(-1, 0)});  // vx <= w
  } else {
    const auto side = [](const Vector& n) { return std::vector<PointPlane>{{v2(1, 0), n}, {v2(1, 1), n}}; };
    if (bound == ContactBound::inner) {
      a.union_contacts.push_back({0, 1, {side(v2(1, 0)), side(v2(-1, 0))}});
      c.union_notes.push_back(side_note(ContactBound::inner));
    } else {
      for (const Vector& p : {v2(1, 0), v2(1, 1)}) {
        a.union_contacts.push_back({0, 1, {{{p, v2(1, 0)}}, {{p, v2(-1, 0)}}}});
        c.union_notes.push_back(side_note(ContactBound::outer, {p[0], p[1], Rational(0)}));
      }
    }
  }
  c.assembly = std::move(a);
  c.pairs = pair_summaries(c.assembly);
  return c;
}

PartitionOptions rigid() {
  PartitionOptions options;
  options.motion = MotionKind::rigid;
  return options;
}

TEST(Solve, BoundsThatDisagreeGiveUndecidedWithTheResponsibleContacts) {
  const SolveResult r = solve([](ContactBound bound) { return analysis(bound); }, rigid());
  EXPECT_EQ(r.result, Result::undecided);
  EXPECT_EQ(r.bound, SolveBound::outer);
  // The outer separation breaks the inner bound's segment union, nothing else.
  EXPECT_TRUE(r.violated_contacts.empty());
  ASSERT_EQ(r.violated_unions.size(), 1u);
  const UnionContactNote& reason = r.inner.union_notes.at(r.violated_unions[0]);
  EXPECT_TRUE(reason.from_segment);
  EXPECT_EQ(reason.places.at(0).bound, ContactBound::inner);
  ASSERT_EQ(r.segment_contacts.size(), 2u);  // the outer bound's two endpoint unions
  EXPECT_EQ(r.contacts.union_notes.at(r.segment_contacts[0]).places.at(0).bound, ContactBound::outer);
  const std::string text = solve_text(r, MotionKind::rigid);
  EXPECT_NE(text.find("UNDECIDED"), std::string::npos) << text;
  EXPECT_NE(text.find("outer bound's separation: {"), std::string::npos) << text;
  const std::string inner_line =
      "\"in\" / \"out\": segment (1, 0, 0)-(1, 1, 0), 2 separating planes, inner bound (one plane for the whole "
      "segment)";
  EXPECT_NE(text.find("    " + inner_line + "\n"), std::string::npos) << text;
  EXPECT_NE(text.find("outer bound at (1, 1, 0)\n"), std::string::npos) << text;
  const nlohmann::json json = nlohmann::json::parse(solve_json(r, MotionKind::rigid));
  EXPECT_EQ(json["result"], "undecided");
  EXPECT_EQ(json["reasons"], nlohmann::json::array({inner_line}));
  EXPECT_EQ(json["tried"]["twist"].size(), 3u);
  EXPECT_FALSE(json.contains("subset"));
}

TEST(Solve, ResponsibleContactsAreTheInnerOnesTheTriedSeparationViolates) {
  // An inner bound of regular rows (the row that stops the turn): the row the
  // outer separation breaks is named, not the other sides' rows.
  const SolveResult r = solve(
      [](ContactBound bound) {
        return analysis(bound, bound == ContactBound::inner ? Variant::locked : Variant::plain);
      },
      rigid());
  ASSERT_EQ(r.result, Result::undecided);
  ASSERT_FALSE(r.violated_contacts.empty());
  EXPECT_TRUE(r.violated_unions.empty());
  for (std::size_t row : r.violated_contacts) {
    const Vector& normal = r.inner.assembly.contacts.at(row).normal;
    EXPECT_EQ(normal[0].to_string() + " " + normal[1].to_string(), "-1 0");
  }
}

TEST(Solve, InnerSeparableIsSeparableAndOuterInterlockedIsInterlocked) {
  // Both bounds as permissive as the outer one: the inner one decides.
  SolveResult r = solve([](ContactBound) { return analysis(ContactBound::outer); }, rigid());
  EXPECT_EQ(r.result, Result::separable);
  EXPECT_EQ(r.bound, SolveBound::inner);
  ASSERT_EQ(r.partition.separations.size(), 1u);
  EXPECT_FALSE(r.partition.separations[0].twist[2].is_zero());  // it turns
  // No segment union between the bodies: no bounds, interlocked.
  r = solve([](ContactBound bound) { return analysis(bound, Variant::locked); }, rigid());
  EXPECT_EQ(r.result, Result::interlocked);
  EXPECT_EQ(r.bound, SolveBound::exact);
  // Translations never need bounds.
  PartitionOptions translation;
  r = solve([](ContactBound bound) { return analysis(bound); }, translation);
  EXPECT_EQ(r.bound, SolveBound::exact);
  EXPECT_EQ(r.result, Result::interlocked);
}

TEST(Solve, AnOuterSeparationByTranslationNeedsNoInnerBound) {
  // Without a turn every point of the segment moves alike: both bounds are
  // the exact union, so the outer bound's translation is an exact answer.
  int inner_calls = 0;
  const SolveResult r = solve(
      [&inner_calls](ContactBound bound) {
        inner_calls += bound == ContactBound::inner;
        return analysis(bound, Variant::lift);
      },
      rigid());
  EXPECT_EQ(r.result, Result::separable);
  EXPECT_EQ(r.bound, SolveBound::outer);
  EXPECT_EQ(inner_calls, 0);
  ASSERT_FALSE(r.partition.separations.empty());
  EXPECT_TRUE(r.partition.separations[0].twist[2].is_zero());
}

}  // namespace
}  // namespace interlock

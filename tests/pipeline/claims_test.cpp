// Claims of other solvers (pipeline/claims.h): every kind valid and
// invalid, counterexamples that verify, decimals taken exactly as written,
// and segment contacts judged along the whole segment.
#include "interlock/pipeline/claims.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "interlock/blocking/multi_hand.h"
#include "interlock/blocking/verify.h"
#include "interlock/io/assembly_input.h"
#include "interlock/io/input_files.h"

namespace interlock {
namespace {

std::string example(const std::string& name) { return std::string(INTERLOCK_SOURCE_DIR) + "/examples/" + name; }

ClaimsInput contacts_file_input(const std::string& path) {
  ContactsFileSettings settings;
  const ContactSet contacts = read_contacts_file(path, &settings);
  return claims_input(contacts, settings);
}

// The square A in its frame B1, B2: interlocked under translation, A turns.
ClaimsInput square() { return contacts_file_input(example("contacts/square_in_frame_2d.json")); }

std::vector<ClaimVerdict> judge(const ClaimsInput& input, const std::string& list) {
  const std::string text = R"({"format": "interlock-claims/1", "claims": [)" + list + "]}";
  const ContactSet& contacts = input.contacts.assembly;
  return evaluate_claims(input, parse_claims(text, "claims.json", contacts.parts, contacts.ambient));
}

ClaimVerdict judge_one(const ClaimsInput& input, const std::string& claim) { return judge(input, claim).at(0); }

MotionSpace planar_rigid() { return {2, MotionKind::rigid}; }

TEST(Claims, SeparableClaimsAreCheckedExactly) {
  const ClaimsInput input = square();
  const ClaimVerdict turn = judge_one(input, R"({"claim": "separable", "motion": "rigid", "subset": ["A"],
                                                 "twist": ["0", "0", "0.1"]})");
  EXPECT_EQ(turn.verdict, Verdict::valid);
  EXPECT_EQ(turn.problem, ClaimProblem::none);
  const ClaimVerdict slide = judge_one(input, R"({"claim": "separable", "motion": "rigid", "subset": ["A"],
                                                  "twist": [0.1, 0, 0]})");
  EXPECT_EQ(slide.verdict, Verdict::invalid);
  EXPECT_EQ(slide.problem, ClaimProblem::violates_contacts);
  EXPECT_EQ(slide.violated, std::vector<std::size_t>{0});
  EXPECT_FALSE(slide.separation.has_value());
}

TEST(Claims, SeparationsMustKeepTheGroundAndTheBodies) {
  const ClaimsInput input = square();
  const auto problem = [&](const std::string& claim) { return judge_one(input, claim).problem; };
  EXPECT_EQ(problem(R"({"claim": "separable", "motion": "rigid", "subset": ["A"], "twist": [0, "0/5", 0]})"),
            ClaimProblem::no_motion);
  EXPECT_EQ(problem(R"({"claim": "separable", "motion": "rigid", "fixed": ["A"], "subset": ["A"],
                        "twist": [0, 0, 1]})"),
            ClaimProblem::moves_fixed_part);
  EXPECT_EQ(problem(R"({"claim": "separable", "motion": "rigid", "group": ["A", "B1"], "subset": ["A"],
                        "twist": [0, 0, 1]})"),
            ClaimProblem::splits_body);
}

TEST(Claims, UncertifiedInterlockedClaimsAreDecidedWithACounterexampleThatVerifies) {
  const ClaimsInput input = square();
  const std::vector<ClaimVerdict> v = judge(input, R"({"claim": "interlocked", "motion": "translation"},
                                                      {"claim": "interlocked", "motion": "rigid"})");
  EXPECT_EQ(v[0].verdict, Verdict::valid);
  ASSERT_EQ(v[1].verdict, Verdict::invalid);
  EXPECT_EQ(v[1].problem, ClaimProblem::separates);
  ASSERT_TRUE(v[1].separation.has_value());
  EXPECT_TRUE(
      verify_separation(input.contacts.assembly, planar_rigid(), v[1].separation->subset, v[1].separation->twist)
          .valid);
}

TEST(Claims, MobileClaimsAreCheckedExactly) {
  const ClaimsInput input = square();
  const auto verdict = [&](const std::string& field, const std::string& fixed = R"(["B1"])") {
    return judge_one(
        input, R"({"claim": "mobile", "motion": "rigid", "fixed": )" + fixed + R"(, "motion_field": )" + field + "}");
  };
  EXPECT_EQ(verdict(R"({"A": ["0", "0", "1"]})").verdict, Verdict::valid);
  const ClaimVerdict slide = verdict(R"({"A": ["1", "0", "0"]})");
  EXPECT_EQ(slide.problem, ClaimProblem::violates_contacts);
  EXPECT_EQ(slide.violated, std::vector<std::size_t>{0});
  EXPECT_EQ(verdict(R"({"B1": ["0", "0", "1"]})").problem, ClaimProblem::moves_fixed_part);
  // Nothing fixed: all parts with one twist is no motion at all.
  EXPECT_EQ(verdict(R"({"A": [1, 0, 0], "B1": [1, 0, 0], "B2": [1, 0, 0]})", "[]").problem, ClaimProblem::no_motion);
}

TEST(Claims, UncertifiedLockedClaimsAreDecidedWithAMotionFieldThatVerifies) {
  const ClaimsInput input = square();
  const std::vector<ClaimVerdict> v = judge(input, R"({"claim": "locked", "motion": "translation", "fixed": ["B1"]},
                                                      {"claim": "locked", "motion": "rigid", "fixed": ["B1"]})");
  EXPECT_EQ(v[0].verdict, Verdict::valid);
  ASSERT_EQ(v[1].verdict, Verdict::invalid);
  EXPECT_EQ(v[1].problem, ClaimProblem::moves);
  ASSERT_EQ(v[1].motion_field.size(), 3u);
  EXPECT_TRUE(is_zero(v[1].motion_field[1]));  // B1 stays
  EXPECT_TRUE(motion_field_allowed(input.contacts.assembly, planar_rigid(), v[1].motion_field));
}

TEST(Claims, ClaimsThatLeaveOneBodyAreInputErrors) {
  try {
    judge(square(), R"({"claim": "locked", "motion": "rigid"}, {"claim": "interlocked", "motion": "rigid",
                       "group": ["A", "B1", "B2"]})");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "claims.json");
    EXPECT_EQ(e.place(), "/claims/1");
  }
}

// A part A resting against B along the normal (-3, 3/10): a velocity
// (1/10, 1) grazes it (-3/10 + 3/10 = 0), which floats do not see; and the
// float 0.10000000000000001 is 0.1 in floats but not as written.
TEST(Claims, AGrazingFloatTwistIsJudgedExactlyAsWritten) {
  ContactsFileSettings none;
  const ClaimsInput input = claims_input(parse_contacts(R"({"format": "interlock-contacts/1", "parts": ["A", "B"],
                         "contacts": [{"moving": "A", "fixed": "B", "point": [0, 0], "normal": [-3, 0.3]}]})",
                                                        "grazing.json"),
                                         none);
  const double in_floats = -3 * 0.1 + 0.3 * 1.0;
  EXPECT_NE(in_floats, 0.0);
  const auto verdict = [&](const std::string& twist) {
    return judge_one(input,
                     R"({"claim": "separable", "motion": "translation", "subset": ["A"], "twist": )" + twist + "}");
  };
  EXPECT_EQ(verdict(R"(["0.1", "1"])").verdict, Verdict::valid);
  EXPECT_EQ(verdict("[0.1, 1]").verdict, Verdict::valid);  // a JSON number literal, read from its text
  EXPECT_EQ(verdict("[1e-1, 1.0]").verdict, Verdict::valid);
  const ClaimVerdict beyond = verdict("[0.10000000000000001, 1]");
  EXPECT_EQ(beyond.verdict, Verdict::invalid);
  EXPECT_EQ(beyond.violated, std::vector<std::size_t>{0});
}

// Planar: "in" touches "out" along the segment (0, 0)-(0, 1) with a union of
// two separating planes. The outer bound puts the union at each end, the
// inner bound asks one plane for both ends; exactly, every point of the
// segment needs one. The twist (2, 1, 4) moves (0, y) with (2 - 4y, 1).
// `regular`: point contacts of "in" on "out" in both bounds.
UnionContactNote segment_note() {
  UnionContactNote note;
  note.moving = 0;
  note.fixed = 1;
  note.from_segment = true;
  return note;
}

ClaimsInput segment_contact(const Vector& n1, const Vector& n2, const std::vector<Contact>& regular = {}) {
  const Vector start = {Rational(0), Rational(0)};
  const Vector end = {Rational(0), Rational(1)};
  ClaimsInput input;
  input.contacts.assembly.ambient = 2;
  input.contacts.assembly.parts = {"in", "out"};
  input.contacts.assembly.contacts = regular;
  for (const Vector& p : {start, end}) {
    input.contacts.assembly.union_contacts.push_back({0, 1, {{{p, n1}}, {{p, n2}}}});
    input.contacts.union_notes.push_back(segment_note());
  }
  ContactAnalysis inner;
  inner.assembly.ambient = 2;
  inner.assembly.parts = input.contacts.assembly.parts;
  inner.assembly.contacts = regular;
  inner.assembly.union_contacts.push_back({0, 1, {{{start, n1}, {end, n1}}, {{start, n2}, {end, n2}}}});
  inner.union_notes.push_back(segment_note());
  input.inner = [inner] { return inner; };
  return input;
}

Vector v2(long x, long y) { return {Rational(x), Rational(y)}; }

const char* const kTurn = R"({"claim": "separable", "motion": "rigid", "subset": ["in"], "twist": [2, 1, 4]})";

TEST(Claims, ASegmentContactHoldsWhenEveryPointRespectsOnePlane) {
  // A knife edge (+x or -x): every velocity respects one of them, although
  // no one plane holds at both ends (the inner bound rejects the turn).
  const ClaimsInput knife = segment_contact(v2(1, 0), v2(-1, 0));
  EXPECT_FALSE(
      verify_separation(knife.inner().assembly, planar_rigid(), {0}, {Rational(2), Rational(1), Rational(4)}).valid);
  EXPECT_EQ(judge_one(knife, kTurn).verdict, Verdict::valid);
  const VerifyResult direct =
      verify_claimed_separation(knife, MotionKind::rigid, {0}, {Rational(2), Rational(1), Rational(4)});
  EXPECT_TRUE(direct.valid);
}

TEST(Claims, ASegmentContactFailsWhereNoPlaneHoldsInTheMiddle) {
  // A ridge under a cap (normals (1, -1) and (-1, -1)): each end respects
  // one plane (the outer bound allows the turn), the middle (0, 1/2),
  // lifting straight up, respects neither.
  const ClaimsInput ridge = segment_contact(v2(1, -1), v2(-1, -1));
  EXPECT_TRUE(
      verify_separation(ridge.contacts.assembly, planar_rigid(), {0}, {Rational(2), Rational(1), Rational(4)}).valid);
  const ClaimVerdict turn = judge_one(ridge, kTurn);
  EXPECT_EQ(turn.verdict, Verdict::invalid);
  EXPECT_EQ(turn.violated_unions, std::vector<std::size_t>{0});
  // Under translation the bounds agree and the outer contacts decide.
  EXPECT_EQ(judge_one(ridge, R"({"claim": "separable", "motion": "translation", "subset": ["in"], "twist": [0, -1]})")
                .verdict,
            Verdict::valid);
}

// Point contacts that allow exactly the twists t (2, 1, 4), t > 0.
std::vector<Contact> turn_only() {
  const Vector left = {Rational(-1, 4), Rational(0)};
  const Vector far = {Rational(1), Rational(7, 4)};
  return {{0, 1, left, v2(0, 1)},
          {0, 1, left, v2(0, -1)},
          {0, 1, far, v2(1, 1)},
          {0, 1, far, v2(-1, -1)},
          {0, 1, v2(0, 0), v2(0, 1)}};
}

// The outer bound separates with the turn and the inner one does not (solve
// says undecided); the turn itself is then judged exactly.
TEST(Claims, WhenTheBoundsDisagreeTheOuterSeparationIsJudgedExactly) {
  const char* const claim = R"({"claim": "interlocked", "motion": "rigid"})";
  const ClaimVerdict knife = judge_one(segment_contact(v2(1, 0), v2(-1, 0), turn_only()), claim);
  EXPECT_EQ(knife.verdict, Verdict::invalid);
  ASSERT_TRUE(knife.separation.has_value());
  EXPECT_EQ(knife.separation->twist, (Vector{Rational(2), Rational(1), Rational(4)}));
  const ClaimVerdict ridge = judge_one(segment_contact(v2(1, -1), v2(-1, -1), turn_only()), claim);
  EXPECT_EQ(ridge.verdict, Verdict::undecided);
  EXPECT_EQ(ridge.problem, ClaimProblem::bounds_disagree);
  EXPECT_FALSE(ridge.separation.has_value());
  // The same for the multi-handed question.
  const char* const locked = R"({"claim": "locked", "motion": "rigid", "fixed": ["out"]})";
  const ClaimVerdict moves = judge_one(segment_contact(v2(1, 0), v2(-1, 0), turn_only()), locked);
  EXPECT_EQ(moves.problem, ClaimProblem::moves);
  ASSERT_EQ(moves.motion_field.size(), 2u);
  EXPECT_EQ(moves.motion_field[0], (Vector{Rational(2), Rational(1), Rational(4)}));
  EXPECT_EQ(judge_one(segment_contact(v2(1, -1), v2(-1, -1), turn_only()), locked).verdict, Verdict::undecided);
}

// The same contacts written to a file with "bound": under rotation only
// what that bound decides exactly is decided.
ClaimsInput as_file_with_bound(ClaimsInput input, ContactBound bound) {
  ClaimsInput out;
  out.contacts.assembly = bound == ContactBound::outer ? input.contacts.assembly : input.inner().assembly;
  out.file_bound = bound;
  return out;
}

TEST(Claims, AContactsFileWithOneBoundDecidesOnlyWhatThatBoundDecides) {
  const ClaimsInput knife = segment_contact(v2(1, 0), v2(-1, 0));
  const ClaimVerdict outer = judge_one(as_file_with_bound(knife, ContactBound::outer), kTurn);
  EXPECT_EQ(outer.verdict, Verdict::undecided);
  EXPECT_EQ(outer.problem, ClaimProblem::one_bound);
  EXPECT_EQ(judge_one(as_file_with_bound(knife, ContactBound::inner), kTurn).verdict, Verdict::undecided);
  // Violating the outer bound is violating the exact contacts; translations are exact in either bound.
  const ClaimsInput ridge = segment_contact(v2(1, -1), v2(-1, -1));
  const char* const lift = R"({"claim": "separable", "motion": "rigid", "subset": ["in"], "twist": [0, 1, 0]})";
  EXPECT_EQ(judge_one(as_file_with_bound(ridge, ContactBound::outer), lift).verdict, Verdict::invalid);
  EXPECT_EQ(judge_one(as_file_with_bound(ridge, ContactBound::inner), lift).verdict, Verdict::invalid);
  const char* const drop = R"({"claim": "separable", "motion": "rigid", "subset": ["in"], "twist": [0, -1, 0]})";
  EXPECT_EQ(judge_one(as_file_with_bound(ridge, ContactBound::inner), drop).verdict, Verdict::valid);
  // The outer bound's interlocked is exact, its turning separation is not.
  const ClaimsInput turning = segment_contact(v2(1, 0), v2(-1, 0), turn_only());
  EXPECT_EQ(
      judge_one(as_file_with_bound(turning, ContactBound::outer), R"({"claim": "interlocked", "motion": "rigid"})")
          .verdict,
      Verdict::undecided);
  EXPECT_EQ(
      judge_one(as_file_with_bound(turning, ContactBound::inner), R"({"claim": "interlocked", "motion": "rigid"})")
          .verdict,
      Verdict::undecided);
}

// The dovetail's meshes: contacts as solve finds them, its own ground.
TEST(Claims, AnAssemblyIsJudgedOnItsContactsWithItsGround) {
  const ClaimsInput input = claims_input(read_assembly_file(example("dovetail/assembly.json")));
  ASSERT_EQ(input.contacts.assembly.parts, (std::vector<std::string>{"tail", "socket"}));
  EXPECT_EQ(input.fixed, std::vector<std::size_t>{1});
  // Both bounds have the same regular contacts: violated indices are those of `interlock contacts`.
  EXPECT_EQ(input.inner().assembly.contacts.size(), input.contacts.assembly.contacts.size());
  const std::vector<ClaimVerdict> v =
      judge(input, R"({"claim": "separable", "motion": "rigid", "subset": ["tail"], "twist": [0, 0, 1, 0, 0, 0]},
                      {"claim": "separable", "motion": "rigid", "subset": ["tail"], "twist": [0, 0, 1, 0, 0, 0.5]},
                      {"claim": "interlocked", "motion": "rigid"},
                      {"claim": "locked", "motion": "translation"})");
  EXPECT_EQ(v[0].verdict, Verdict::valid);
  EXPECT_EQ(v[1].verdict, Verdict::invalid);
  EXPECT_FALSE(v[1].violated.empty());
  EXPECT_EQ(v[2].problem, ClaimProblem::separates);
  EXPECT_EQ(v[2].separation->subset, std::vector<std::size_t>{0});
  EXPECT_EQ(v[3].problem, ClaimProblem::moves);
  EXPECT_TRUE(is_zero(v[3].motion_field[1]));  // the socket is the ground
}

}  // namespace
}  // namespace interlock

// Snoeyink and Stolfi's two assemblies (examples/six_tetrahedra,
// examples/thirty_parts): the contacts are the papers' (K ordered pairs,
// quadrilateral regions), and the answers are the known ones.
#include <gtest/gtest.h>

#include <chrono>
#include <set>
#include <string>

#include "interlock/blocking/verify.h"
#include "interlock/io/assembly_input.h"
#include "interlock/pipeline/contacts.h"
#include "interlock/pipeline/solve.h"
#include "support/decisions.h"

namespace interlock {
namespace {

std::string example(const std::string& name) { return std::string(INTERLOCK_SOURCE_DIR) + "/examples/" + name; }

SolveResult solve_example(const std::string& name, MotionKind motion, PartitionMethod method) {
  const ContactAnalysis contacts =
      analyse_contacts(read_assembly_file(example(name + "/assembly.json")), ContactBound::outer);
  PartitionOptions options;
  options.motion = motion;
  options.method = method;
  return solve([&](ContactBound) { return contacts; }, options);
}

// Every pair in contact touches in one quadrilateral on one plane: four
// regular point contacts and nothing degenerate.
void expect_quadrilateral_contacts(const ContactAnalysis& contacts) {
  for (const PairSummary& pair : contacts.pairs) {
    SCOPED_TRACE(contacts.assembly.parts[pair.moving] + " / " + contacts.assembly.parts[pair.fixed]);
    EXPECT_EQ(pair.contacts, 4u);
    EXPECT_EQ(pair.planes, 1u);
    EXPECT_EQ(pair.union_contacts, 0u);
    EXPECT_EQ(pair.degenerate_points + pair.degenerate_segments, 0u);
  }
}

TEST(SnoeyinkStolfi, SixTetrahedraTouchInTwelveQuadrilaterals) {
  const ContactAnalysis contacts =
      analyse_contacts(read_assembly_file(example("six_tetrahedra/assembly.json")), ContactBound::outer);
  ASSERT_EQ(contacts.assembly.parts.size(), 6u);
  EXPECT_EQ(contacts.pairs.size(), 12u);  // K = 24 ordered pairs
  expect_quadrilateral_contacts(contacts);
  // Each tetrahedron touches four others: all but the one opposite.
  std::vector<std::size_t> neighbours(6);
  for (const PairSummary& pair : contacts.pairs) {
    ++neighbours[pair.moving];
    ++neighbours[pair.fixed];
  }
  EXPECT_EQ(neighbours, std::vector<std::size_t>(6, 4));
}

TEST(SnoeyinkStolfi, SixTetrahedraAreInterlockedUnderTranslation) {
  for (PartitionMethod method : {PartitionMethod::mcc, PartitionMethod::subsets}) {
    SCOPED_TRACE(to_string(method));
    const SolveResult r = solve_example("six_tetrahedra", MotionKind::translation, method);
    EXPECT_EQ(r.result, Result::interlocked);
    EXPECT_EQ(r.partition.stats.pairs, 24u);
  }
}

TEST(SnoeyinkStolfi, SixTetrahedraComeApartUnderRigidMotion) {
  const MotionSpace space{3, MotionKind::rigid};
  for (PartitionMethod method : {PartitionMethod::mcc, PartitionMethod::subsets}) {
    SCOPED_TRACE(to_string(method));
    const SolveResult r = solve_example("six_tetrahedra", MotionKind::rigid, method);
    ASSERT_EQ(r.result, Result::separable);
    ASSERT_FALSE(r.partition.separations.empty());
    const Separation& s = r.partition.separations.front();
    const VerifyResult check = verify_separation(r.contacts.assembly, space, s.subset, s.twist);
    EXPECT_TRUE(check.valid);
    EXPECT_GT(check.contacts_checked, 0u);
    // The motion turns: no translation separates them.
    EXPECT_FALSE(s.twist[3].is_zero() && s.twist[4].is_zero() && s.twist[5].is_zero());
  }
  // As in the paper, one tetrahedron alone can be taken out; by the
  // symmetry any of them, and each only with a rotation.
  const ContactSet assembly =
      analyse_contacts(read_assembly_file(example("six_tetrahedra/assembly.json")), ContactBound::outer).assembly;
  for (std::size_t p = 0; p < assembly.parts.size(); ++p) {
    SCOPED_TRACE(assembly.parts[p]);
    EXPECT_TRUE(testing::single_part_moves(assembly, p, MotionKind::rigid));
    EXPECT_FALSE(testing::single_part_moves(assembly, p, MotionKind::translation));
  }
}

TEST(SnoeyinkStolfi, ThirtyPartsTouchTenEachInQuadrilaterals) {
  const ContactAnalysis contacts =
      analyse_contacts(read_assembly_file(example("thirty_parts/assembly.json")), ContactBound::outer);
  ASSERT_EQ(contacts.assembly.parts.size(), 30u);
  EXPECT_EQ(contacts.pairs.size(), 150u);  // K = 300 ordered pairs
  expect_quadrilateral_contacts(contacts);
  std::vector<std::size_t> neighbours(30);
  for (const PairSummary& pair : contacts.pairs) {
    ++neighbours[pair.moving];
    ++neighbours[pair.fixed];
  }
  EXPECT_EQ(neighbours, std::vector<std::size_t>(30, 10));
}

TEST(SnoeyinkStolfi, ThirtyPartsAreInterlockedUnderTranslation) {
  const auto start = std::chrono::steady_clock::now();
  const SolveResult r = solve_example("thirty_parts", MotionKind::translation, PartitionMethod::mcc);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.result, Result::interlocked);
  EXPECT_EQ(r.partition.stats.pairs, 300u);
  // No tube alone slides along its axis: the taper blocks it.
  for (std::size_t p = 0; p < r.contacts.assembly.parts.size(); ++p)
    EXPECT_FALSE(testing::single_part_moves(r.contacts.assembly, p, MotionKind::translation))
        << r.contacts.assembly.parts[p];
  RecordProperty("seconds", std::to_string(seconds));
  // The side search agrees.
  EXPECT_EQ(solve_example("thirty_parts", MotionKind::translation, PartitionMethod::sides).result, Result::interlocked);
}

// auto starts with the side search, which needs less than its first budget here.
TEST(SnoeyinkStolfi, AutoDecidesThirtyPartsWithinTheFirstBudget) {
  const SolveResult r = solve_example("thirty_parts", MotionKind::translation, PartitionMethod::automatic);
  EXPECT_EQ(r.result, Result::interlocked);
  EXPECT_EQ(r.partition.method, PartitionMethod::sides);
  EXPECT_EQ(r.partition.stats.abandoned_attempts, 0u);
  EXPECT_LE(work(r.partition.stats), PartitionTuning().first_auto_budget);
}

// The case the paper could not run: d = 5 over 300 pair polytopes. Their
// paper shows it cannot be taken apart with two hands by rigid motions; to
// first order it is interlocked too. Decided by the side search (mcc's
// candidate sets are far too many here, docs/results.md), which auto runs
// alone over this many pairs under rigid motion. Release only: run-tests
// leaves it out of the sanitizer pass.
TEST(SnoeyinkStolfi, ThirtyPartsRigidIsInterlocked) {
  const SolveResult r = solve_example("thirty_parts", MotionKind::rigid, PartitionMethod::automatic);
  EXPECT_EQ(r.result, Result::interlocked);
  EXPECT_EQ(r.partition.method, PartitionMethod::sides);
  EXPECT_EQ(r.partition.stats.abandoned_attempts, 0u);
  EXPECT_EQ(r.bound, SolveBound::exact);
  EXPECT_EQ(r.partition.stats.bodies, 30u);
}

}  // namespace
}  // namespace interlock

#include "interlock/blocking/partition.h"
#include "interlock/blocking/partition_internal.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>

#include "interlock/arrangement/covered_cells.h"
#include "interlock/blocking/pair_cones.h"
#include "interlock/blocking/verify.h"
#include "support/assemblies.h"

namespace interlock {
namespace {

using testing::ints;

PartitionResult run(const ContactSet& a, MotionKind motion, PartitionMethod method = PartitionMethod::mcc,
                    bool all = false) {
  PartitionOptions options;
  options.motion = motion;
  options.method = method;
  options.all = all;
  options.check_certificates = true;
  return partition(a, options);
}

void expect_valid(const ContactSet& a, MotionKind motion, const PartitionResult& r) {
  for (const Separation& s : r.separations) {
    const VerifyResult v = verify_separation(a, MotionSpace{a.ambient, motion}, s.subset, s.twist);
    EXPECT_TRUE(v.valid);
  }
}

TEST(PairCones, GlueAndOrientation) {
  const Bodies bodies = glue(4, {{0, 2}, {2, 3}});
  EXPECT_EQ(bodies.members, (std::vector<std::vector<std::size_t>>{{0, 2, 3}, {1}}));
  ContactSet a = testing::block_on_table();
  // The same contact stated from the table's side gives the opposite row.
  a.contacts.push_back(Contact{1, 0, ints({0, 0, 0}), ints({0, 0, -1})});
  const std::vector<PairCone> cones = pair_cones(a, {3, MotionKind::translation}, glue(2, {}));
  ASSERT_EQ(cones.size(), 1u);
  ASSERT_EQ(cones[0].pieces.size(), 1u);
  EXPECT_EQ(cones[0].pieces[0], (Matrix{ints({0, 0, 1})}));  // deduplicated
}

// Two unit squares touching only at the corner (1, 1): B may move relative
// to A with vx >= 0 or vy >= 0, a union of two halfplanes.
ContactSet corner_touch() {
  ContactSet a;
  a.ambient = 2;
  a.parts = {"A", "B"};
  a.union_contacts.push_back(
      UnionContact{1, 0, {{PointPlane{ints({1, 1}), ints({1, 0})}}, {PointPlane{ints({1, 1}), ints({0, 1})}}}});
  return a;
}

TEST(PairCones, UnionsExpandIntoPieces) {
  const MotionSpace t{2, MotionKind::translation};
  ContactSet a = corner_touch();
  std::vector<PairCone> cones = pair_cones(a, t, glue(2, {}));
  ASSERT_EQ(cones.size(), 1u);
  // X of A relative to B: -vx >= 0 or -vy >= 0.
  EXPECT_EQ(cones[0].pieces, (std::vector<Matrix>{{ints({-1, 0})}, {ints({0, -1})}}));
  // A face contact with normal (1, 0) implies the first alternative: one piece.
  a.contacts.push_back(Contact{1, 0, ints({1, 0}), ints({1, 0})});
  cones = pair_cones(a, t, glue(2, {}));
  ASSERT_EQ(cones[0].pieces.size(), 1u);
  EXPECT_EQ(cones[0].pieces[0], (Matrix{ints({-1, 0})}));
  // Two unions of two give four choices: {a}, {a, c}, {a, b}, {b, c} with
  // a = (-1, 0), b = (0, -1), c = (-1, -1); the two that contain {a} are dropped.
  ContactSet b = corner_touch();
  b.union_contacts.push_back(
      UnionContact{1, 0, {{PointPlane{ints({1, 1}), ints({1, 0})}}, {PointPlane{ints({1, 1}), ints({1, 1})}}}});
  cones = pair_cones(b, t, glue(2, {}));
  EXPECT_EQ(cones[0].pieces, (std::vector<Matrix>{{ints({-1, 0})}, {ints({-1, -1}), ints({0, -1})}}));
}

// 13 unions of two alternatives, all rows distinct: 2^13 pieces, none
// containing another, beyond kMaxPiecesPerPair; the error names the parts
// (a glued body by its first parts).
TEST(PairCones, TooManyPiecesNameTheParts) {
  ContactSet a;
  a.ambient = 3;
  a.parts = {"lid", "box", "pin"};
  for (long i = 1; i <= 13; ++i)
    a.union_contacts.push_back(UnionContact{
        1, 0, {{PointPlane{ints({0, 0, 0}), ints({1, i, 0})}}, {PointPlane{ints({0, 0, 0}), ints({1, 0, i})}}}});
  const MotionSpace t{3, MotionKind::translation};
  const auto message = [&](const Bodies& bodies) {
    try {
      pair_cones(a, t, bodies);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(glue(3, {})), "the union contacts of part lid and part box expand to more than " +
                                      std::to_string(kMaxPiecesPerPair) + " convex pieces");
  EXPECT_EQ(message(glue(3, {{1, 2}})),
            "the union contacts of part lid and the body of parts box, pin expand to "
            "more than " +
                std::to_string(kMaxPiecesPerPair) + " convex pieces");
}

TEST(Partition, UnionContactsDecideLikeTheirPieces) {
  for (MotionKind motion : {MotionKind::translation, MotionKind::rigid}) {
    const ContactSet a = corner_touch();
    for (PartitionMethod method : {PartitionMethod::mcc, PartitionMethod::subsets}) {
      const PartitionResult r = run(a, motion, method);
      ASSERT_TRUE(r.separable);
      expect_valid(a, motion, r);
    }
  }
  // Verify: moving B along (-1, -1) enters A's corner; along (-1, 1) it slides off.
  const ContactSet a = corner_touch();
  const MotionSpace t{2, MotionKind::translation};
  VerifyResult v = verify_separation(a, t, {1}, ints({-1, -1}));
  EXPECT_FALSE(v.valid);
  EXPECT_EQ(v.violated_unions, (std::vector<std::size_t>{0}));
  EXPECT_TRUE(verify_separation(a, t, {1}, ints({-1, 1})).valid);
}

TEST(Partition, BlockOnTable) {
  for (MotionKind motion : {MotionKind::translation, MotionKind::rigid}) {
    const ContactSet a = testing::block_on_table();
    const PartitionResult r = run(a, motion);
    ASSERT_TRUE(r.separable);
    expect_valid(a, motion, r);
  }
}

const std::vector<PartitionMethod> kMethods = {PartitionMethod::mcc, PartitionMethod::sides, PartitionMethod::subsets,
                                               PartitionMethod::automatic};

// The search ends at a corner of the separating cone (the table dropping
// along (1, -1, -1), say); the answer is the block lifting straight up.
TEST(Partition, BlockOnTableLiftsAlongZ) {
  const ContactSet a = testing::block_on_table();
  for (PartitionMethod method : kMethods) {
    SCOPED_TRACE(to_string(method));
    const PartitionResult translation = run(a, MotionKind::translation, method);
    ASSERT_TRUE(translation.separable);
    EXPECT_EQ(translation.separations[0].subset, std::vector<std::size_t>{0});
    EXPECT_EQ(translation.separations[0].twist, ints({0, 0, 1}));
    const PartitionResult rigid = run(a, MotionKind::rigid, method);
    ASSERT_TRUE(rigid.separable);
    EXPECT_EQ(rigid.separations[0].subset, std::vector<std::size_t>{0});
    EXPECT_EQ(rigid.separations[0].twist, ints({0, 0, 1, 0, 0, 0}));
  }
}

// The peg comes out along its axis, also when rotations are allowed.
TEST(Partition, PegComesOutAlongItsAxis) {
  const ContactSet a = testing::peg_in_hole();
  for (PartitionMethod method : kMethods)
    for (MotionKind motion : {MotionKind::translation, MotionKind::rigid}) {
      SCOPED_TRACE(std::string(to_string(method)) + " " + to_string(motion));
      const PartitionResult r = run(a, motion, method);
      ASSERT_TRUE(r.separable);
      EXPECT_EQ(r.separations[0].subset, std::vector<std::size_t>{0});
      Vector up = ints({0, 0, 1});
      up.resize(static_cast<std::size_t>(MotionSpace{3, motion}.dimension()));
      EXPECT_EQ(r.separations[0].twist, up);
    }
}

// Two blocks on a table: the table (the part with the most contacts) is
// the base, so a block is reported lifting off, not the table and the other
// block dropping. With a block ground, the side without it is reported.
TEST(Partition, ReportsTheSideWithoutTheBase) {
  ContactSet a;
  a.ambient = 3;
  a.parts = {"table", "left", "right"};
  for (std::size_t block : {1, 2})
    for (auto [x, y] : {std::pair{0, 0}, {1, 0}, {1, 1}, {0, 1}})
      testing::add_contact(a, block, 0, ints({x + 3 * static_cast<long>(block), y, 0}), ints({0, 0, 1}));
  for (PartitionMethod method : kMethods) {
    SCOPED_TRACE(to_string(method));
    for (const bool all : {false, true}) {
      const PartitionResult r = run(a, MotionKind::translation, method, all);
      ASSERT_TRUE(r.separable);
      for (const Separation& s : r.separations) {
        EXPECT_TRUE(s.subset == std::vector<std::size_t>{1} || s.subset == std::vector<std::size_t>{2} ||
                    s.subset == (std::vector<std::size_t>{1, 2}));
        EXPECT_EQ(s.twist, ints({0, 0, 1}));
      }
    }
    PartitionOptions grounded;
    grounded.method = method;
    grounded.stationary = {1};
    grounded.groups = {{1}};
    const PartitionResult r = partition(a, grounded);
    ASSERT_TRUE(r.separable);
    const std::vector<std::size_t>& subset = r.separations[0].subset;
    EXPECT_EQ(std::count(subset.begin(), subset.end(), 1u), 0);
    EXPECT_EQ(r.separations[0].twist, subset == std::vector<std::size_t>{2} ? ints({0, 0, 1}) : ints({0, 0, -1}));
  }
}

TEST(Partition, PegInHoleOnlyRises) {
  const ContactSet a = testing::peg_in_hole();
  const PartitionResult r = run(a, MotionKind::translation, PartitionMethod::mcc, true);
  ASSERT_TRUE(r.separable);
  ASSERT_EQ(r.separations.size(), 1u);
  const Separation& s = r.separations[0];
  // Either the peg rises or the block drops.
  if (s.subset == std::vector<std::size_t>{0})
    EXPECT_EQ(s.twist, ints({0, 0, 1}));
  else
    EXPECT_EQ(s.twist, ints({0, 0, -1}));
  const PartitionResult rigid = run(a, MotionKind::rigid);
  ASSERT_TRUE(rigid.separable);
  expect_valid(a, MotionKind::rigid, rigid);
  // A sideways push is blocked.
  EXPECT_FALSE(verify_separation(a, {3, MotionKind::translation}, {0}, ints({1, 0, 1})).valid);
}

TEST(Partition, DrawerSlidesAlongY) {
  const ContactSet a = testing::drawer();
  const PartitionResult r = run(a, MotionKind::translation, PartitionMethod::mcc, true);
  ASSERT_TRUE(r.separable);
  const Separation& s = r.separations[0];
  EXPECT_EQ(s.subset == std::vector<std::size_t>{0} ? s.twist : -s.twist, ints({0, 1, 0}));
  EXPECT_TRUE(run(a, MotionKind::rigid).separable);
}

TEST(Partition, ThreePartsOnlyRotationSeparates) {
  const ContactSet a = testing::rotation_only_planar();
  for (PartitionMethod method : {PartitionMethod::mcc, PartitionMethod::subsets}) {
    EXPECT_FALSE(run(a, MotionKind::translation, method).separable);
    const PartitionResult r = run(a, MotionKind::rigid, method, true);
    ASSERT_TRUE(r.separable);
    ASSERT_EQ(r.separations.size(), 1u);
    const Separation& s = r.separations[0];
    EXPECT_TRUE(s.subset == std::vector<std::size_t>{0} || s.subset == (std::vector<std::size_t>{1, 2}));
    // A turns inside its frame: the twist has a rotation part.
    EXPECT_FALSE(s.twist[2].is_zero());
  }
}

TEST(Partition, GroupsAndTheDisconnectedShortcut) {
  ContactSet a = testing::block_on_table();
  a.parts.push_back("loose");
  const PartitionResult r = run(a, MotionKind::translation);
  EXPECT_TRUE(r.separable);
  EXPECT_EQ(r.shortcut, Shortcut::disconnected);
  expect_valid(a, MotionKind::translation, r);
  PartitionOptions glued;
  glued.groups = {{0, 1}};
  EXPECT_THROW(partition(testing::block_on_table(), glued), std::invalid_argument);
  const ContactSet frame = testing::rotation_only_planar();
  PartitionOptions pinned;
  pinned.motion = MotionKind::rigid;
  pinned.groups = {{0, 1}};
  EXPECT_FALSE(partition(frame, pinned).separable);  // A+B1 against B2: pinned
}

TEST(Partition, LpBudgetStopsTheSearch) {
  const ContactSet a = testing::rotation_only_planar();
  for (PartitionMethod method : {PartitionMethod::mcc, PartitionMethod::sides}) {
    SCOPED_TRACE(to_string(method));
    PartitionSettings options;
    options.motion = MotionKind::rigid;
    options.method = method;
    options.all = true;
    const PartitionResult unlimited = partition(a, options);
    ASSERT_GT(work(unlimited.stats), 1u);
    options.lp_budget = work(unlimited.stats);  // exactly enough
    EXPECT_EQ(partition(a, options).stats.lps, unlimited.stats.lps);
    options.lp_budget = work(unlimited.stats) / 2;
    EXPECT_THROW(partition(a, options), LpBudgetExhausted);
  }
}

TEST(Partition, AutoDecidesLikeMccAndNamesTheMethodThatDecided) {
  const ContactSet a = testing::rotation_only_planar();
  for (MotionKind motion : {MotionKind::translation, MotionKind::rigid}) {
    const PartitionResult automatic = run(a, motion, PartitionMethod::automatic);
    EXPECT_EQ(automatic.separable, run(a, motion).separable);
    EXPECT_EQ(automatic.method, PartitionMethod::sides);  // small: the first budget suffices
    EXPECT_EQ(automatic.stats.abandoned_attempts, 0u);
    expect_valid(a, motion, automatic);
  }
  EXPECT_EQ(parse_partition_method("auto"), PartitionMethod::automatic);
  EXPECT_EQ(parse_partition_method("fast"), std::nullopt);
}

TEST(Partition, AutoGivesTheSameResultOnOneThreadOrTwo) {
  // A tiny first budget makes both methods run out and win rounds, so that
  // every path of the side-by-side rounds is taken.
  std::mt19937 rng(1216);
  testing::RandomAssemblyOptions gen;
  gen.ambient = 3;
  gen.max_parts = 6;
  gen.max_contacts_per_pair = 5;
  gen.degenerate = true;
  std::set<PartitionMethod> deciders;
  std::size_t abandoned = 0;
  for (int i = 0; i < 40; ++i) {
    const ContactSet a = testing::random_assembly(rng, gen);
    for (MotionKind motion : {MotionKind::translation, MotionKind::rigid}) {
      PartitionSettings options;
      options.motion = motion;
      options.method = PartitionMethod::automatic;
      options.first_auto_budget = 1 + static_cast<std::size_t>(i % 7);
      options.threads = 1;
      const PartitionResult in_turn = partition(a, options);
      options.threads = 2;
      const PartitionResult side_by_side = partition(a, options);
      SCOPED_TRACE("instance " + std::to_string(i) + (motion == MotionKind::rigid ? " rigid" : " translation"));
      EXPECT_EQ(side_by_side.separable, in_turn.separable);
      EXPECT_EQ(side_by_side.method, in_turn.method);
      ASSERT_EQ(side_by_side.separations.size(), in_turn.separations.size());
      for (std::size_t s = 0; s < in_turn.separations.size(); ++s) {
        EXPECT_EQ(side_by_side.separations[s].subset, in_turn.separations[s].subset);
        EXPECT_EQ(side_by_side.separations[s].twist, in_turn.separations[s].twist);
      }
      EXPECT_EQ(side_by_side.stats.lps, in_turn.stats.lps);
      EXPECT_EQ(side_by_side.stats.candidates, in_turn.stats.candidates);
      EXPECT_EQ(side_by_side.stats.abandoned_attempts, in_turn.stats.abandoned_attempts);
      EXPECT_EQ(side_by_side.stats.abandoned_work, in_turn.stats.abandoned_work);
      deciders.insert(in_turn.method);
      abandoned += in_turn.stats.abandoned_attempts;
    }
  }
  EXPECT_EQ(deciders.size(), 2u);  // both methods decided some
  EXPECT_GT(abandoned, 0u);
}

TEST(Partition, AutoRunsSidesAloneFromManyPairsUnderRigidMotion) {
  // With a tiny first budget mcc decides some of these small assemblies;
  // from auto_sides_alone_pairs pairs on (here every assembly) sides decides
  // every rigid one, and translation keeps both.
  std::mt19937 rng(3119);
  testing::RandomAssemblyOptions gen;
  gen.ambient = 3;
  gen.max_parts = 6;
  gen.max_contacts_per_pair = 5;
  std::map<std::pair<MotionKind, std::size_t>, std::set<PartitionMethod>> deciders;  // by motion and threshold
  for (int i = 0; i < 40; ++i) {
    const ContactSet a = testing::random_assembly(rng, gen);
    SCOPED_TRACE("instance " + std::to_string(i));
    for (MotionKind motion : {MotionKind::translation, MotionKind::rigid}) {
      for (std::size_t threshold : {std::size_t{0}, PartitionTuning().auto_sides_alone_pairs}) {
        PartitionSettings options;
        options.motion = motion;
        options.method = PartitionMethod::automatic;
        options.first_auto_budget = 1;
        options.threads = 1;
        options.auto_sides_alone_pairs = threshold;
        const PartitionResult automatic = partition(a, options);
        deciders[{motion, threshold}].insert(automatic.method);
        EXPECT_EQ(automatic.separable, run(a, motion).separable);
        expect_valid(a, motion, automatic);
      }
    }
  }
  const auto decided_by = [&](MotionKind motion, std::size_t threshold) { return deciders[{motion, threshold}]; };
  const std::size_t default_threshold = PartitionTuning().auto_sides_alone_pairs;
  EXPECT_EQ(decided_by(MotionKind::rigid, 0), std::set<PartitionMethod>{PartitionMethod::sides});
  EXPECT_EQ(decided_by(MotionKind::rigid, default_threshold).count(PartitionMethod::mcc), 1u);
  EXPECT_EQ(decided_by(MotionKind::translation, 0).count(PartitionMethod::mcc), 1u);
}

TEST(Partition, AutoGoesOnWithSidesAsAFreshRunWould) {
  // sides is not restarted when a round's budget is spent: where it decides
  // after such rounds, its result and counts are those of one unlimited run
  // (translation: no shortcut whose method differs between the two).
  std::mt19937 rng(2207);
  testing::RandomAssemblyOptions gen;
  gen.ambient = 3;
  gen.max_parts = 6;
  gen.max_contacts_per_pair = 5;
  gen.degenerate = true;
  std::size_t went_on = 0;
  for (int i = 0; i < 40; ++i) {
    const ContactSet a = testing::random_assembly(rng, gen);
    PartitionSettings options;
    options.method = PartitionMethod::automatic;
    options.first_auto_budget = 1;
    options.threads = 1;
    const PartitionResult automatic = partition(a, options);
    if (automatic.method != PartitionMethod::sides || automatic.stats.abandoned_attempts == 0) continue;
    ++went_on;
    options.method = PartitionMethod::sides;
    const PartitionResult sides = partition(a, options);
    SCOPED_TRACE("instance " + std::to_string(i));
    EXPECT_EQ(automatic.separable, sides.separable);
    ASSERT_EQ(automatic.separations.size(), sides.separations.size());
    for (std::size_t s = 0; s < sides.separations.size(); ++s) {
      EXPECT_EQ(automatic.separations[s].subset, sides.separations[s].subset);
      EXPECT_EQ(automatic.separations[s].twist, sides.separations[s].twist);
    }
    EXPECT_EQ(automatic.stats.lps, sides.stats.lps);
    EXPECT_EQ(automatic.stats.candidates, sides.stats.candidates);
    EXPECT_EQ(automatic.stats.pivots, sides.stats.pivots);
  }
  EXPECT_GT(went_on, 0u);
}

TEST(Partition, SubsetsRefusesLargeAssemblies) {
  ContactSet a;
  a.ambient = 3;
  for (int i = 0; i < 21; ++i) a.parts.push_back("P" + std::to_string(i));
  for (std::size_t i = 0; i + 1 < 21; ++i) testing::add_contact(a, i, i + 1, ints({0, 0, 0}), ints({0, 0, 1}));
  PartitionOptions options;
  options.method = PartitionMethod::subsets;
  EXPECT_THROW(partition(a, options), std::invalid_argument);
}

TEST(Verify, ReportsViolationsAndZeroTwist) {
  const ContactSet a = testing::block_on_table();
  const MotionSpace t{3, MotionKind::translation};
  VerifyResult v = verify_separation(a, t, {0}, ints({0, 0, -1}));
  EXPECT_FALSE(v.valid);
  EXPECT_EQ(v.violated, (std::vector<std::size_t>{0, 1, 2, 3}));
  v = verify_separation(a, t, {1}, ints({0, 0, -1}));  // the table drops
  EXPECT_TRUE(v.valid);
  v = verify_separation(a, t, {0}, ints({0, 0, 0}));
  EXPECT_FALSE(v.valid);
  EXPECT_TRUE(v.zero_twist);
  // Rigid: tipping about the edge x = 1 lifts the other corners (valid);
  // tipping about the edge x = 0 the other way pushes corners into the table.
  const MotionSpace r{3, MotionKind::rigid};
  EXPECT_TRUE(verify_separation(a, r, {0}, ints({0, 0, 0, 0, -1, 0})).valid == false ||
              verify_separation(a, r, {0}, ints({0, 0, 0, 0, 1, 0})).valid == false);
  EXPECT_THROW(verify_separation(a, r, {0}, ints({0, 0, 1})), std::invalid_argument);
}

}  // namespace
}  // namespace interlock

#include "interlock/blocking/locked_bodies.h"

#include <gtest/gtest.h>

#include "interlock/blocking/partition.h"
#include "support/assemblies.h"

namespace interlock {
namespace {

Vector v3(long x, long y, long z) { return {Rational(x), Rational(y), Rational(z)}; }

// `moving` touches `fixed` on all six sides of the unit cube [0,1]^3 (as if
// in a closed cavity): under translation they cannot move relative to each other.
void enclose(ContactSet& a, std::size_t moving, std::size_t fixed) {
  for (int k = 0; k < 3; ++k)
    for (int side : {0, 1}) {
      Vector n(3), p{Rational(1, 2), Rational(1, 2), Rational(1, 2)};
      n[k] = side ? -1 : 1;  // from the fixed part into the moving one
      p[k] = side;
      a.contacts.push_back({moving, fixed, p, n});
    }
}

TEST(LockedBodies, EnclosedPartsAreGluedAndTheRestStillMoves) {
  ContactSet a;
  a.parts = {"core", "shell", "lid"};
  enclose(a, 0, 1);
  a.contacts.push_back({2, 1, v3(0, 0, 2), v3(0, 0, 1)});  // the lid rests on the shell
  PartitionOptions options;
  const std::vector<PairCone> cones = pair_cones(a, {3, MotionKind::translation}, glue(3, {}));
  const LockedBodies locked = locked_bodies(cones, 3, {3, MotionKind::translation});
  EXPECT_EQ(locked.groups, (std::vector<std::vector<std::size_t>>{{0, 1}, {2}}));
  const PartitionResult r = partition(a, options);
  ASSERT_TRUE(r.separable);
  EXPECT_EQ(r.stats.locked, 1u);
  const std::vector<std::size_t>& moved = r.separations.front().subset;  // either side of the cut
  EXPECT_TRUE(moved == std::vector<std::size_t>{2} || moved == (std::vector<std::size_t>{0, 1}));
  // Under rotation the core turns in its cavity (the contacts at face centres allow it).
  options.motion = MotionKind::rigid;
  EXPECT_EQ(locked_bodies(pair_cones(a, {3, MotionKind::rigid}, glue(3, {})), 3, {3, MotionKind::rigid}).groups.size(),
            3u);
}

TEST(LockedBodies, ChainsOfLocksProveInterlockedWithoutSearch) {
  ContactSet a;
  a.parts = {"a", "b", "c", "d"};
  enclose(a, 0, 1);
  enclose(a, 2, 1);
  enclose(a, 3, 2);
  const PartitionResult r = partition(a, {});
  EXPECT_FALSE(r.separable);
  EXPECT_EQ(r.shortcut, Shortcut::every_body_locked);
  EXPECT_EQ(r.stats.covering_sets, 0u);
  PartitionOptions subsets;
  subsets.method = PartitionMethod::subsets;
  EXPECT_FALSE(partition(a, subsets).separable);  // the baseline, without locking, agrees
}

TEST(LockedBodies, LocksThroughAGluedGroup) {
  // b alone allows c to slide along +x, and a alone along -x; glued (once a
  // and b lock), they block c both ways.
  ContactSet a;
  a.parts = {"a", "b", "c"};
  enclose(a, 0, 1);
  for (int k : {1, 2})
    for (int side : {0, 1}) {
      Vector n(3), p{Rational(1, 2), Rational(1, 2), Rational(1, 2)};
      n[k] = side ? -1 : 1;
      p[k] = side;
      a.contacts.push_back({2, 1, p, n});
    }
  a.contacts.push_back({2, 1, v3(0, 0, 0), v3(1, 0, 0)});   // b blocks -x
  a.contacts.push_back({2, 0, v3(1, 0, 0), v3(-1, 0, 0)});  // a blocks +x
  const LockedBodies locked =
      locked_bodies(pair_cones(a, {3, MotionKind::translation}, glue(3, {})), 3, {3, MotionKind::translation});
  EXPECT_EQ(locked.groups, (std::vector<std::vector<std::size_t>>{{0, 1, 2}}));
}

}  // namespace
}  // namespace interlock

namespace interlock {
namespace {

TEST(BlockingArcs, OneArcPerBlockedDirection) {
  // A block on a table: lifting it (+z) is free, pushing it down is blocked;
  // the table moved up collides with the block.
  ContactSet a;
  a.parts = {"block", "table"};
  a.contacts.push_back({0, 1, v3(0, 0, 0), v3(0, 0, 1)});
  const MotionSpace space{3, MotionKind::translation};
  const std::vector<PairCone> cones = pair_cones(a, space, glue(2, {}));
  EXPECT_EQ(blocking_arcs(cones, v3(0, 0, 1)), (std::vector<std::pair<std::size_t, std::size_t>>{{1, 0}}));
  EXPECT_EQ(blocking_arcs(cones, v3(0, 0, -1)), (std::vector<std::pair<std::size_t, std::size_t>>{{0, 1}}));
  EXPECT_TRUE(blocking_arcs(cones, v3(1, 0, 0)).empty());  // sliding: neither collides
}

}  // namespace
}  // namespace interlock

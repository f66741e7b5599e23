#include "interlock/blocking/multi_hand.h"

#include <gtest/gtest.h>

#include "support/assemblies.h"
#include "support/certificates.h"

namespace interlock {
namespace {

using testing::add_contact;
using testing::ints;

// Ground G, parts A and B (planar translation): A alone, B alone and A with
// B together are each held, but A moving with (1, 0) while B moves with
// (0, 1) violates nothing. Two-handed interlocked, multi-handed mobile.
ContactSet moving_apart_together() {
  ContactSet a;
  a.ambient = 2;
  a.parts = {"G", "A", "B"};
  for (Vector s : {ints({1, 1}), ints({1, -1}), ints({1, 2})}) add_contact(a, 1, 0, ints({0, 0}), s);
  for (Vector r : {ints({-1, -1}), ints({0, -1}), ints({1, 1})}) add_contact(a, 1, 2, ints({0, 0}), r);
  for (Vector t : {ints({-1, 0}), ints({1, 0}), ints({0, 1})}) add_contact(a, 2, 0, ints({0, 0}), t);
  return a;
}

std::string certificate_text(const MultiHandResult& result, const ContactSet& assembly) {
  return certificate_json(result.certificate, assembly);
}

TEST(MultiHand, MobileWhereTwoHandsAreInterlocked) {
  const ContactSet a = moving_apart_together();
  PartitionOptions options;
  options.stationary = {0};
  options.groups = {{0}};
  ASSERT_FALSE(partition(a, options).separable);
  const MultiHandResult result = multi_hand(a, options);
  ASSERT_EQ(result.certificate.claim, CertificateClaim::mobile);
  const std::vector<Vector>& field = result.certificate.motion_field;
  EXPECT_TRUE(is_zero(field[0]));
  EXPECT_FALSE(is_zero(field[1]));
  EXPECT_FALSE(is_zero(field[2]));
  EXPECT_TRUE(motion_field_allowed(a, {2, MotionKind::translation}, field));
  testing::expect_valid_certificate("multi_hand_mobile", certificate_text(result, a));
}

TEST(MultiHand, TheMotionFieldCheckCatchesAViolation) {
  const ContactSet a = moving_apart_together();
  const MotionSpace space{2, MotionKind::translation};
  EXPECT_TRUE(motion_field_allowed(a, space, {ints({0, 0}), ints({1, 0}), ints({0, 1})}));
  EXPECT_FALSE(motion_field_allowed(a, space, {ints({0, 0}), ints({1, 0}), ints({0, 0})}));
  EXPECT_FALSE(motion_field_allowed(a, space, {ints({1, 0}), ints({1, 0}), ints({1, 0})}));  // all alike
}

TEST(MultiHand, LockedWithAZeroCombination) {
  const ContactSet a = testing::rotation_only_planar();
  PartitionOptions options;
  const MultiHandResult result = multi_hand(a, options);
  ASSERT_EQ(result.certificate.claim, CertificateClaim::locked);
  EXPECT_EQ(result.certificate.tree.kind, CertificateNode::Kind::zero);
  EXPECT_EQ(result.certificate.tree.zero.basis.size(), 4u);  // D = 2 x (3 bodies - 1)
  testing::expect_valid_certificate("multi_hand_locked", certificate_text(result, a));
  options.motion = MotionKind::rigid;  // the square turns in its frame
  const MultiHandResult rigid = multi_hand(a, options);
  EXPECT_EQ(rigid.certificate.claim, CertificateClaim::mobile);
  testing::expect_valid_certificate("multi_hand_rigid_mobile", certificate_text(rigid, a));
}

// The channel (support/assemblies.h): each alternative of the union locks.
TEST(MultiHand, UnionContactsAreBranchedOn) {
  const ContactSet a = testing::channel_with_union();
  const MultiHandResult result = multi_hand(a, {});
  ASSERT_EQ(result.certificate.claim, CertificateClaim::locked);
  ASSERT_EQ(result.certificate.tree.kind, CertificateNode::Kind::choose);
  EXPECT_EQ(result.certificate.tree.children.size(), 2u);
  testing::expect_valid_certificate("multi_hand_union", certificate_text(result, a));
}

// Planar translation, parts 1..n after the ground 0. chain: part i rests
// on part i - 1 with normals positively spanning R^2, so each part is held
// by the one below alone (peeled one by one). cycle: part i pushes on part
// i + 1 (the last on the ground) along (1, 0) and (0, 1) only, and the
// ground on part 1: no part is held by its neighbours alone, but around the
// cycle X_1 >= X_2 >= ... >= X_n >= 0 >= X_1.
ContactSet planar_chain_or_cycle(std::size_t n, bool cycle) {
  ContactSet a;
  a.ambient = 2;
  for (std::size_t i = 0; i <= n; ++i) a.parts.push_back("P" + std::to_string(i));
  for (std::size_t i = 1; i <= n; ++i) {
    if (!cycle) {
      for (Vector normal : {ints({1, 1}), ints({-1, 1}), ints({0, -1})}) add_contact(a, i, i - 1, ints({0, 0}), normal);
      continue;
    }
    for (Vector normal : {ints({1, 0}), ints({0, 1})}) add_contact(a, i, i == n ? 0 : i + 1, ints({0, 0}), normal);
  }
  if (cycle)
    for (Vector normal : {ints({-1, 0}), ints({0, -1})}) add_contact(a, 1, 0, ints({0, 0}), normal);
  return a;
}

// multi_hand with part 0 fixed.
MultiHandResult on_ground(const ContactSet& a) {
  PartitionOptions options;
  options.stationary = {0};
  return multi_hand(a, options);
}

TEST(MultiHand, PartsHeldByThePartsBelowArePeeled) {
  const ContactSet a = planar_chain_or_cycle(20, false);
  const MultiHandResult result = on_ground(a);
  ASSERT_EQ(result.certificate.claim, CertificateClaim::locked);
  ASSERT_EQ(result.certificate.tree.kind, CertificateNode::Kind::zero);
  EXPECT_EQ(result.certificate.tree.zero.basis.size(), 40u);
  EXPECT_EQ(result.certificate.tree.zero.rows.size(), 60u);  // every row, by the cancellation from the top down
  testing::expect_valid_certificate("multi_hand_chain", certificate_text(result, a));
}

// D = 30: the LP in doubles proposes the rows, the exact solve proves them.
TEST(MultiHand, ALockingCycleIsProvedInOneCombination) {
  const ContactSet a = planar_chain_or_cycle(15, true);
  const MultiHandResult result = on_ground(a);
  ASSERT_EQ(result.certificate.claim, CertificateClaim::locked);
  ASSERT_EQ(result.certificate.tree.kind, CertificateNode::Kind::zero);
  EXPECT_EQ(result.certificate.tree.zero.basis.size(), 30u);
  EXPECT_EQ(result.certificate.tree.zero.rows.size(), 32u);  // 1 + the LP's weight on every row
  testing::expect_valid_certificate("multi_hand_cycle", certificate_text(result, a));
}

// A chain of 5 parts on the ground, then a cycle of 15 closing on the
// chain's top: the cycle's proof leaves weight on the top part's twist,
// which the chain's rows cancel, part by part down to the ground.
TEST(MultiHand, ACycleOnAPeeledChainIsOneCombination) {
  ContactSet a = planar_chain_or_cycle(5, false);
  const ContactSet cycle = planar_chain_or_cycle(15, true);
  for (std::size_t i = 1; i < cycle.parts.size(); ++i) a.parts.push_back("C" + std::to_string(i));
  const auto part = [](std::size_t i) { return i == 0 ? std::size_t{5} : i + 5; };  // the cycle's ground is P5
  for (const Contact& c : cycle.contacts) add_contact(a, part(c.moving), part(c.fixed), c.point, c.normal);
  const MultiHandResult result = on_ground(a);
  ASSERT_EQ(result.certificate.claim, CertificateClaim::locked);
  ASSERT_EQ(result.certificate.tree.kind, CertificateNode::Kind::zero);
  EXPECT_EQ(result.certificate.tree.zero.basis.size(), 40u);
  testing::expect_valid_certificate("multi_hand_chain_and_cycle", certificate_text(result, a));
}

TEST(MultiHand, ACycleWithALinkMissingMoves) {
  ContactSet a = planar_chain_or_cycle(15, true);
  a.contacts.erase(a.contacts.begin() + 10);  // part 6 pushes on part 7 along (0, 1) only
  const MultiHandResult result = on_ground(a);
  ASSERT_EQ(result.certificate.claim, CertificateClaim::mobile);
  EXPECT_TRUE(motion_field_allowed(a, {2, MotionKind::translation}, result.certificate.motion_field));
  testing::expect_valid_certificate("multi_hand_open_cycle", certificate_text(result, a));
}

// Random assemblies: the answer agrees with the two-handed one where that
// is mobile, and every certificate is valid.
TEST(MultiHand, RandomAssemblies) {
  std::mt19937 rng(29);
  for (int trial = 0; trial < 30; ++trial) {
    testing::RandomAssemblyOptions random;
    random.ambient = trial % 3 == 0 ? 2 : 3;
    random.max_parts = 5;
    random.degenerate = trial % 2 == 0;
    const ContactSet a = testing::random_assembly(rng, random);
    PartitionOptions options;
    options.motion = trial % 4 == 0 ? MotionKind::rigid : MotionKind::translation;
    const MultiHandResult result = multi_hand(a, options);
    if (partition(a, options).separable) {
      EXPECT_EQ(result.certificate.claim, CertificateClaim::mobile);
    }
    testing::expect_valid_certificate("multi_hand_random_" + std::to_string(trial), certificate_text(result, a));
  }
}

}  // namespace
}  // namespace interlock

#include "interlock/blocking/certificate.h"

#include <gtest/gtest.h>

#include <random>

#include "bench/families.h"
#include "support/assemblies.h"
#include "support/certificates.h"

namespace interlock {
namespace {

using testing::add_contact;
using testing::certify;
using testing::channel_with_union;
using testing::ints;

std::size_t count(const CertificateNode& node, CertificateNode::Kind kind) {
  std::size_t n = node.kind == kind ? 1 : 0;
  for (const CertificateNode& c : node.children) n += count(c, kind);
  return n;
}

TEST(Certificate, UnionContactsThatLockAreChosen) {
  PartitionOptions options;
  const Certificate c = certify("channel_with_union", channel_with_union(), options);
  ASSERT_EQ(c.claim, CertificateClaim::interlocked);
  EXPECT_EQ(count(c.tree, CertificateNode::Kind::choose), 1u);
  EXPECT_EQ(count(c.tree, CertificateNode::Kind::zero), 2u);
  EXPECT_EQ(count(c.tree, CertificateNode::Kind::no_mover), 1u);
}

// B1 and B2 are pinned (the engine glues them as locked); the certificate
// keeps them apart and proves it.
TEST(Certificate, LockedBodiesAreSplitNotGlued) {
  PartitionOptions options;
  const Certificate c = certify("rotation_only_planar_translation", testing::rotation_only_planar(), options);
  ASSERT_EQ(c.claim, CertificateClaim::interlocked);
  EXPECT_EQ(c.bodies.size(), 3u);
  EXPECT_GE(count(c.tree, CertificateNode::Kind::split), 2u);  // B1 and B2 split apart too
}

TEST(Certificate, SeparableAnswersCarryTheirSeparation) {
  PartitionOptions options;
  options.motion = MotionKind::rigid;
  const Certificate c = certify("rotation_only_planar_rigid", testing::rotation_only_planar(), options);
  ASSERT_EQ(c.claim, CertificateClaim::separable);
  EXPECT_EQ(c.separation.twist.size(), 3u);
}

TEST(Certificate, GroupsAndTheGroundAreGlued) {
  PartitionOptions options;
  options.groups = {{1, 2}};
  options.stationary = {0};
  const Certificate c = certify("rotation_only_planar_grouped", testing::rotation_only_planar(), options);
  ASSERT_EQ(c.bodies.size(), 2u);
  EXPECT_EQ(c.bodies[0], (std::vector<std::size_t>{0}));  // the ground body is the root
  EXPECT_EQ(c.fixed, (std::vector<std::size_t>{0}));
}

// With options.certificate the sides decision keeps its tree, which the
// certificate then uses: the same proof as a certifying run's.
TEST(Certificate, TheSidesDecisionsOwnTreeIsUsed) {
  const ContactSet a = channel_with_union();
  PartitionOptions options;
  options.method = PartitionMethod::sides;
  options.certificate = true;
  const PartitionResult result = partition(a, options);
  ASSERT_FALSE(result.separable);
  ASSERT_TRUE(result.sides_tree);
  const Certificate from_decision = make_certificate(a, options, result);
  testing::expect_valid_certificate("recorded_channel", certificate_json(from_decision, a));
  PartitionResult without_tree = result;
  without_tree.sides_tree.reset();
  EXPECT_EQ(certificate_json(from_decision, a), certificate_json(make_certificate(a, options, without_tree), a));
  PartitionResult emptied = result;  // a recorded tree without events: it is used, so this fails
  emptied.sides_tree = std::make_shared<SidesTree>(SidesTree{result.sides_tree->bodies, result.sides_tree->root, {}});
  EXPECT_THROW(make_certificate(a, options, emptied), std::logic_error);
  options.certificate = false;
  EXPECT_FALSE(partition(a, options).sides_tree);
}

// Some regular contacts become unions with a random second alternative.
ContactSet with_random_unions(ContactSet a, std::mt19937& rng) {
  std::vector<Contact> kept;
  for (const Contact& c : a.contacts) {
    if (rng() % 3 != 0) {
      kept.push_back(c);
      continue;
    }
    Vector other = c.normal;
    other[rng() % other.size()] += Rational(static_cast<long>(rng() % 3) - 1);
    if (is_zero(other)) other = c.normal;
    a.union_contacts.push_back(
        UnionContact{c.moving, c.fixed, {{PointPlane{c.point, c.normal}}, {PointPlane{c.point, other}}}});
  }
  a.contacts = kept;
  return a;
}

// Leaf proofs stay sparse: a basis of the cut rows and the rows of one LP
// basis, at most 2 D rows however many the sides cut.
void expect_sparse_zero_nodes(const CertificateNode& node) {
  if (node.kind == CertificateNode::Kind::zero) {
    EXPECT_LE(node.zero.rows.size(), 2 * node.zero.basis.size());
  }
  for (const CertificateNode& c : node.children) expect_sparse_zero_nodes(c);
}

// Every answer of every method, on random assemblies with and without
// unions, gets a certificate both checkers accept; interlocked ones occur.
TEST(Certificate, RandomAssembliesAllMethods) {
  std::mt19937 rng(13);
  std::size_t interlocked = 0;
  for (int trial = 0; trial < 40; ++trial) {
    testing::RandomAssemblyOptions random;
    random.ambient = trial % 4 == 0 ? 2 : 3;
    random.max_parts = 6;
    random.max_contacts_per_pair = 5;
    random.degenerate = trial % 2 == 0;
    ContactSet a = testing::random_assembly(rng, random);
    if (trial % 3 == 0) a = with_random_unions(a, rng);
    PartitionOptions options;
    options.motion = trial % 5 < 2 ? MotionKind::rigid : MotionKind::translation;
    options.method = std::array{PartitionMethod::automatic, PartitionMethod::mcc, PartitionMethod::sides}[trial % 3];
    if (trial % 7 == 0) options.stationary = {a.parts.size() - 1};
    options.certificate = trial % 2 == 0;
    const Certificate c = certify("random_" + std::to_string(trial), a, options);
    if (c.claim == CertificateClaim::interlocked) ++interlocked;
    expect_sparse_zero_nodes(c.tree);
  }
  EXPECT_GE(interlocked, 5u);
}

// The interlocked instances of the benchmarks' family (bench/families.h,
// drawn as bench_mcc_vs_subsets --interlocked draws them, seed 1): each
// auto answer comes with a certificate both checkers accept.
TEST(Certificate, TheBenchFamilysInterlockedInstances) {
  for (const MotionKind motion : {MotionKind::translation, MotionKind::rigid}) {
    for (const std::size_t parts : {6u, 8u}) {
      std::mt19937 rng(1);
      std::size_t certified = 0;
      for (int draw = 0; draw < 300 && certified < 2; ++draw) {
        const ContactSet a = testing::random_assembly(rng, bench::dense_family(parts, motion));
        PartitionOptions options;
        options.motion = motion;
        if (partition(a, options).separable) continue;
        options.certificate = true;
        const std::string name =
            std::string("bench_family_") + to_string(motion) + "_" + std::to_string(parts) + "_" + std::to_string(draw);
        EXPECT_EQ(certify(name, a, options).claim, CertificateClaim::interlocked) << name;
        ++certified;
      }
      EXPECT_EQ(certified, 2u) << to_string(motion) << ", " << parts << " parts";
    }
  }
}

}  // namespace
}  // namespace interlock

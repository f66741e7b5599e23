// mcc, the side search and auto against the subset-enumeration baseline on seeded random assemblies,
// regular and degenerate, both motions, 2-D and 3-D.
#include <gtest/gtest.h>

#include <cstdlib>
#include <set>

#include "interlock/blocking/partition.h"
#include "interlock/blocking/verify.h"
#include "support/assemblies.h"

namespace interlock {
namespace {

struct Family {
  const char* name;
  MotionKind motion;
  testing::RandomAssemblyOptions gen;
  int instances;
};

testing::RandomAssemblyOptions generator(int ambient, std::size_t max_parts, std::size_t max_contacts, bool degenerate,
                                         bool dense = false) {
  testing::RandomAssemblyOptions gen;
  gen.ambient = ambient;
  gen.max_parts = max_parts;
  gen.max_contacts_per_pair = max_contacts;
  gen.degenerate = degenerate;
  if (dense) {  // many pairs with small cones: mostly interlocked, full searches
    gen.min_parts = max_parts;
    gen.extra_pairs = 2 * max_parts;
    gen.min_contacts_per_pair = max_contacts - 1;
  }
  return gen;
}

std::set<std::vector<std::size_t>> partitions_of(const ContactSet& a, const PartitionResult& r) {
  std::set<std::vector<std::size_t>> keys;
  for (const Separation& s : r.separations) {
    std::vector<bool> in(a.parts.size(), false);
    for (std::size_t p : s.subset) in[p] = true;
    std::vector<std::size_t> key;  // the side without part 0
    for (std::size_t p = 0; p < a.parts.size(); ++p)
      if (in[p] != in[0]) key.push_back(p);
    keys.insert(key);
  }
  return keys;
}

TEST(CrossCheck, MccAndSidesAgreeWithSubsets) {
  const Family families[] = {
      {"planar translation", MotionKind::translation, generator(2, 6, 4, false), 70},
      {"planar translation degenerate", MotionKind::translation, generator(2, 6, 4, true), 70},
      {"planar translation dense", MotionKind::translation, generator(2, 6, 3, true, true), 30},
      {"planar rigid", MotionKind::rigid, generator(2, 5, 5, false), 50},
      {"planar rigid degenerate", MotionKind::rigid, generator(2, 5, 5, true), 50},
      {"planar rigid dense", MotionKind::rigid, generator(2, 5, 3, true, true), 30},
      {"spatial translation", MotionKind::translation, generator(3, 5, 4, false), 70},
      {"spatial translation degenerate", MotionKind::translation, generator(3, 5, 4, true), 70},
      {"spatial translation dense", MotionKind::translation, generator(3, 6, 3, true, true), 30},
      {"spatial rigid", MotionKind::rigid, generator(3, 4, 10, false), 35},
      {"spatial rigid degenerate", MotionKind::rigid, generator(3, 4, 10, true), 35},
      {"spatial rigid dense", MotionKind::rigid, generator(3, 4, 5, true, true), 20},
  };
  // INTERLOCK_CROSSCHECK_SEED=N runs other instances (for longer runs by hand).
  const char* seed = std::getenv("INTERLOCK_CROSSCHECK_SEED");
  std::mt19937 rng(seed != nullptr ? static_cast<std::uint32_t>(std::strtoul(seed, nullptr, 10)) : 424242u);
  int total = 0, separable = 0;
  for (const Family& f : families) {
    int family_separable = 0;
    for (int i = 0; i < f.instances; ++i) {
      const ContactSet a = testing::random_assembly(rng, f.gen);
      PartitionOptions options;
      options.motion = f.motion;
      options.all = true;
      options.check_certificates = true;
      const PartitionResult mcc = partition(a, options);
      options.method = PartitionMethod::subsets;
      const PartitionResult subsets = partition(a, options);
      ASSERT_EQ(mcc.separable, subsets.separable) << f.name << " instance " << i;
      options.method = PartitionMethod::sides;
      const PartitionResult sides = partition(a, options);
      options.method = PartitionMethod::mcc;
      options.all = false;  // the decision alone (rigid: translations are tried first)
      const PartitionResult first = partition(a, options);
      ASSERT_EQ(first.separable, subsets.separable) << f.name << " instance " << i;
      ASSERT_LE(first.separations.size(), 1u);
      const MotionSpace space{a.ambient, f.motion};
      options.method = PartitionMethod::sides;
      const PartitionResult sides_first = partition(a, options);
      ASSERT_EQ(sides_first.separable, subsets.separable) << f.name << " instance " << i;
      options.method = PartitionMethod::automatic;
      const PartitionResult automatic = partition(a, options);
      ASSERT_EQ(automatic.separable, subsets.separable) << f.name << " instance " << i;
      for (const PartitionResult* r : {&mcc, &subsets, &first, &sides, &sides_first, &automatic})
        for (const Separation& s : r->separations)
          ASSERT_TRUE(verify_separation(a, space, s.subset, s.twist).valid) << f.name << " instance " << i;
      // Every partition mcc finds is one the exhaustive baseline finds.
      const auto found = partitions_of(a, mcc), all = partitions_of(a, subsets);
      for (const auto& key : found) EXPECT_TRUE(all.count(key)) << f.name << " instance " << i;
      // The side search visits every assignment it cannot rule out: with
      // --all it finds exactly the baseline's partitions.
      EXPECT_EQ(partitions_of(a, sides), all) << f.name << " instance " << i;
      family_separable += mcc.separable;
      ++total;
    }
    // Both answers must occur, or the family tests nothing.
    EXPECT_GT(family_separable, 0) << f.name;
    EXPECT_LT(family_separable, f.instances) << f.name;
    separable += family_separable;
    RecordProperty(std::string(f.name),
                   std::to_string(family_separable) + "/" + std::to_string(f.instances) + " separable");
  }
  EXPECT_GE(total, 500);
  RecordProperty("instances", total);
  RecordProperty("separable", separable);
}

}  // namespace
}  // namespace interlock

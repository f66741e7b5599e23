// mcc against the subset-enumeration baseline on seeded random assemblies,
// regular and degenerate, both motions, 2-D and 3-D.
#include <gtest/gtest.h>

#include <set>

#include "interlock/blocking/partition.h"
#include "interlock/blocking/verify.h"
#include "support/assemblies.h"

namespace interlock {
namespace {

struct Family {
  const char* name;
  int ambient;
  MotionKind motion;
  std::size_t max_parts;
  std::size_t max_contacts_per_pair;
  bool degenerate;
  int instances;
};

std::set<std::vector<std::size_t>> partitions_of(const Assembly& a, const PartitionResult& r) {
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

TEST(CrossCheck, MccAgreesWithSubsets) {
  const Family families[] = {
      {"planar translation", 2, MotionKind::translation, 6, 4, false, 80},
      {"planar translation degenerate", 2, MotionKind::translation, 6, 4, true, 80},
      {"planar rigid", 2, MotionKind::rigid, 5, 5, false, 60},
      {"planar rigid degenerate", 2, MotionKind::rigid, 5, 5, true, 60},
      {"spatial translation", 3, MotionKind::translation, 5, 4, false, 80},
      {"spatial translation degenerate", 3, MotionKind::translation, 5, 4, true, 80},
      {"spatial rigid", 3, MotionKind::rigid, 4, 10, false, 40},
      {"spatial rigid degenerate", 3, MotionKind::rigid, 4, 10, true, 40},
  };
  std::mt19937 rng(424242);
  int total = 0, separable = 0;
  for (const Family& f : families) {
    int family_separable = 0;
    for (int i = 0; i < f.instances; ++i) {
      testing::RandomAssemblyOptions gen;
      gen.ambient = f.ambient;
      gen.max_parts = f.max_parts;
      gen.degenerate = f.degenerate;
      gen.max_contacts_per_pair = f.max_contacts_per_pair;
      const Assembly a = testing::random_assembly(rng, gen);
      PartitionOptions options;
      options.motion = f.motion;
      options.all = true;
      options.check_certificates = true;
      const PartitionResult mcc = partition(a, options);
      options.method = PartitionMethod::subsets;
      const PartitionResult subsets = partition(a, options);
      ASSERT_EQ(mcc.separable, subsets.separable) << f.name << " instance " << i;
      const MotionSpace space{a.ambient, f.motion};
      for (const PartitionResult* r : {&mcc, &subsets})
        for (const Separation& s : r->separations)
          ASSERT_TRUE(verify_separation(a, space, s.subset, s.twist).valid) << f.name << " instance " << i;
      // Every partition mcc finds is one the exhaustive baseline finds.
      const auto found = partitions_of(a, mcc), all = partitions_of(a, subsets);
      for (const auto& key : found) EXPECT_TRUE(all.count(key)) << f.name << " instance " << i;
      family_separable += mcc.separable;
      ++total;
    }
    // Both answers must occur, or the family tests nothing.
    EXPECT_GT(family_separable, 0) << f.name;
    EXPECT_LT(family_separable, f.instances) << f.name;
    separable += family_separable;
    RecordProperty(std::string(f.name), std::to_string(family_separable) + "/" + std::to_string(f.instances) + " separable");
  }
  EXPECT_GE(total, 500);
  RecordProperty("instances", total);
  RecordProperty("separable", separable);
}

}  // namespace
}  // namespace interlock

// mcc against the subset-enumeration baseline, side by side in one run, on
// growing random assemblies (the tests' seeded generator).
//
//   bench_mcc_vs_subsets [--max-parts N] [--max-rigid-parts N] [--per-size K] [--seed S] [--csv]
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>

#include "interlock/blocking/partition.h"
#include "support/assemblies.h"

namespace {

using namespace interlock;

struct Timing {
  double seconds = 0;
  std::size_t lps = 0;
  std::size_t pivots = 0;
  std::size_t separable = 0;
};

void add(Timing& t, const PartitionResult& r) {
  t.seconds += r.stats.seconds;
  t.lps += r.stats.lps;
  t.pivots += r.stats.pivots;
  t.separable += r.separable;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t max_parts = 16, max_rigid_parts = 16, per_size = 3;
  unsigned seed = 1;
  bool csv = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--max-parts" && i + 1 < argc) max_parts = std::stoul(argv[++i]);
    else if (arg == "--max-rigid-parts" && i + 1 < argc) max_rigid_parts = std::stoul(argv[++i]);
    else if (arg == "--per-size" && i + 1 < argc) per_size = std::stoul(argv[++i]);
    else if (arg == "--seed" && i + 1 < argc) seed = static_cast<unsigned>(std::stoul(argv[++i]));
    else if (arg == "--csv") csv = true;
    else {
      std::fprintf(stderr, "usage: %s [--max-parts N] [--max-rigid-parts N] [--per-size K] [--seed S] [--csv]\n",
                   argv[0]);
      return 2;
    }
  }
  if (csv) std::printf("motion,parts,instances,separable,mcc_seconds,mcc_lps,mcc_pivots,subsets_seconds,subsets_lps,ratio\n");
  else
    std::printf("%-12s %5s %4s %4s | %10s %9s %9s | %10s %9s | %8s\n", "motion", "parts", "inst", "sep", "mcc s",
                "mcc LPs", "pivots", "subsets s", "subs LPs", "subs/mcc");
  for (MotionKind motion : {MotionKind::translation, MotionKind::rigid}) {
    const std::size_t largest = motion == MotionKind::rigid ? max_rigid_parts : max_parts;
    for (std::size_t n = 6; n <= largest; n += 2) {
      std::mt19937 rng(seed * 1000 + static_cast<unsigned>(n));
      Timing mcc, subsets;
      for (std::size_t k = 0; k < per_size; ++k) {
        testing::RandomAssemblyOptions gen;
        gen.ambient = 3;
        gen.min_parts = gen.max_parts = n;
        // Dense contact graphs with small cones per pair: mostly interlocked,
        // so both methods search in full rather than stopping early.
        gen.extra_pairs = 2 * n;
        gen.min_contacts_per_pair = motion == MotionKind::rigid ? 4 : 2;
        gen.max_contacts_per_pair = motion == MotionKind::rigid ? 5 : 3;
        const Assembly a = testing::random_assembly(rng, gen);
        PartitionOptions options;
        options.motion = motion;
        add(mcc, partition(a, options));
        options.method = PartitionMethod::subsets;
        add(subsets, partition(a, options));
      }
      const double ratio = mcc.seconds > 0 ? subsets.seconds / mcc.seconds : 0;
      if (csv)
        std::printf("%s,%zu,%zu,%zu,%.6f,%zu,%zu,%.6f,%zu,%.3f\n", to_string(motion), n, per_size, mcc.separable,
                    mcc.seconds, mcc.lps, mcc.pivots, subsets.seconds, subsets.lps, ratio);
      else
        std::printf("%-12s %5zu %4zu %4zu | %10.4f %9zu %9zu | %10.4f %9zu | %8.2f\n", to_string(motion), n,
                    per_size, mcc.separable, mcc.seconds, mcc.lps, mcc.pivots, subsets.seconds, subsets.lps, ratio);
      std::fflush(stdout);
    }
  }
  return 0;
}

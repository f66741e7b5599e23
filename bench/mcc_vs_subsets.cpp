// mcc against the subset-enumeration baseline (and sides), side by side in
// one run, on growing random assemblies (bench/families.h: dense_family).
// Each method decides (stops at its first separation).
//
//   bench_mcc_vs_subsets [--min-parts N] [--max-parts N] [--max-rigid-parts N] [--per-size K] [--seed S]
//                        [--interlocked] [--csv]
//
// Rows run from --min-parts (default 6) to the largest in steps of 2; a row's
// instances do not depend on the other rows (e.g. --min-parts 16 --per-size 8).
// --interlocked keeps only interlocked instances (drawn from the same stream
// until sides, the fastest method, finds one interlocked; at most
// kMaxDraws draws per instance), so every method searches in full.
//
// Columns (--csv):
//   motion, parts, instances, separable
//   mcc_seconds, mcc_lps, mcc_pivots, subsets_seconds, subsets_lps
//                          sums over the row's instances of wall seconds
//                          (PartitionStats), exact LPs, pivots
//   ratio                  subsets / mcc wall seconds, of the sums
//   sides_seconds, sides_lps   the same sums for sides
//   mcc_cpu_seconds, subsets_cpu_seconds, sides_cpu_seconds
//                          sums of CPU seconds (bench/cpu_time.h: less
//                          disturbed by other work on a shared machine)
//   cpu_ratio              subsets / mcc CPU seconds, of the sums
//   median_cpu_ratio       median over the instances of subsets / mcc CPU seconds
//   interlocked            instances that are interlocked (both methods search in full)
//   interlocked_cpu_ratio  subsets / mcc CPU seconds over those only (empty if none)
//   draws                  instances drawn for the row (more than `instances`
//                          with --interlocked: the separable ones were dropped)
// The text form shows CPU seconds.
// The methods' answers are compared: a disagreement is an error (exit 1).
#include <cstdio>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "cpu_time.h"
#include "families.h"
#include "interlock/blocking/partition.h"
#include "statistics.h"

namespace {

using namespace interlock;

struct Timing {
  double seconds = 0;
  double cpu_seconds = 0;
  std::size_t lps = 0;
  std::size_t pivots = 0;
  std::size_t separable = 0;
};

void add(Timing& t, const bench::TimedPartition& timed) {
  const PartitionResult& r = timed.result;
  t.seconds += r.stats.seconds;
  t.cpu_seconds += timed.cpu_seconds;
  t.lps += r.stats.lps;
  t.pivots += r.stats.pivots;
  t.separable += r.separable;
}

constexpr std::size_t kMaxDraws = 2000;

// The next instance of the family, or with `interlocked` the next one that
// sides finds interlocked (nullopt after kMaxDraws draws).
std::optional<ContactSet> draw(std::mt19937& rng, std::size_t parts, MotionKind motion, bool interlocked,
                               std::size_t& draws) {
  for (std::size_t attempt = 0; attempt < kMaxDraws; ++attempt) {
    ++draws;
    ContactSet a = testing::random_assembly(rng, bench::dense_family(parts, motion));
    if (!interlocked) return a;
    PartitionOptions options;
    options.motion = motion;
    options.method = PartitionMethod::sides;
    if (!partition(a, options).separable) return a;
  }
  return std::nullopt;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t min_parts = 6, max_parts = 16, max_rigid_parts = 16, per_size = 3;
  unsigned seed = 1;
  bool csv = false, interlocked_only = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--min-parts" && i + 1 < argc)
      min_parts = std::stoul(argv[++i]);
    else if (arg == "--max-parts" && i + 1 < argc)
      max_parts = std::stoul(argv[++i]);
    else if (arg == "--max-rigid-parts" && i + 1 < argc)
      max_rigid_parts = std::stoul(argv[++i]);
    else if (arg == "--per-size" && i + 1 < argc)
      per_size = std::stoul(argv[++i]);
    else if (arg == "--seed" && i + 1 < argc)
      seed = static_cast<unsigned>(std::stoul(argv[++i]));
    else if (arg == "--csv")
      csv = true;
    else if (arg == "--interlocked")
      interlocked_only = true;
    else {
      std::fprintf(stderr,
                   "usage: %s [--min-parts N] [--max-parts N] [--max-rigid-parts N] [--per-size K] [--seed S] "
                   "[--interlocked] [--csv]\n",
                   argv[0]);
      return 2;
    }
  }
  if (csv)
    std::printf(
        "motion,parts,instances,separable,mcc_seconds,mcc_lps,mcc_pivots,subsets_seconds,subsets_lps,ratio,"
        "sides_seconds,sides_lps,mcc_cpu_seconds,subsets_cpu_seconds,sides_cpu_seconds,cpu_ratio,"
        "median_cpu_ratio,interlocked,interlocked_cpu_ratio,draws\n");
  else
    std::printf("%-12s %5s %4s %4s | %9s %8s %8s | %9s %8s | %9s %8s | %8s %8s | %4s %8s | %5s\n", "motion", "parts",
                "inst", "sep", "mcc cpu", "mcc LPs", "pivots", "subs cpu", "subs LPs", "sides cpu", "sideLPs",
                "subs/mcc", "median", "intl", "intl s/m", "draws");
  for (MotionKind motion : {MotionKind::translation, MotionKind::rigid}) {
    const std::size_t largest = motion == MotionKind::rigid ? max_rigid_parts : max_parts;
    for (std::size_t n = min_parts; n <= largest; n += 2) {
      std::mt19937 rng(seed * 1000 + static_cast<unsigned>(n));
      Timing mcc, subsets, sides, interlocked_mcc, interlocked_subsets;
      std::vector<double> ratios;
      std::size_t draws = 0;
      for (std::size_t k = 0; k < per_size; ++k) {
        const std::optional<ContactSet> drawn = draw(rng, n, motion, interlocked_only, draws);
        if (!drawn) {
          std::fprintf(stderr, "%s, %zu parts: no interlocked instance in %zu draws\n", to_string(motion), n,
                       kMaxDraws);
          return 1;
        }
        const ContactSet& a = *drawn;
        PartitionOptions options;
        options.motion = motion;
        const bench::TimedPartition by_mcc = bench::timed_partition(a, options);
        options.method = PartitionMethod::subsets;
        const bench::TimedPartition by_subsets = bench::timed_partition(a, options);
        options.method = PartitionMethod::sides;
        const bench::TimedPartition by_sides = bench::timed_partition(a, options);
        const bool separable = by_mcc.result.separable;
        if (separable != by_subsets.result.separable || separable != by_sides.result.separable) {
          std::fprintf(stderr, "%s, %zu parts, instance %zu: the methods disagree\n", to_string(motion), n, k);
          return 1;
        }
        add(mcc, by_mcc);
        add(subsets, by_subsets);
        add(sides, by_sides);
        if (!separable) add(interlocked_mcc, by_mcc), add(interlocked_subsets, by_subsets);
        if (by_mcc.cpu_seconds > 0) ratios.push_back(by_subsets.cpu_seconds / by_mcc.cpu_seconds);
      }
      const auto ratio = [](double numerator, double denominator) {
        return denominator > 0 ? numerator / denominator : 0;
      };
      const auto cpu_ratio = [&](const Timing& numerator, const Timing& denominator) {
        return ratio(numerator.cpu_seconds, denominator.cpu_seconds);
      };
      const std::size_t interlocked = per_size - mcc.separable;
      const double median_ratio = ratios.empty() ? 0 : bench::median(ratios);
      char interlocked_ratio[32] = "";
      if (interlocked > 0)
        std::snprintf(interlocked_ratio, sizeof interlocked_ratio, "%.3f",
                      cpu_ratio(interlocked_subsets, interlocked_mcc));
      if (csv)
        std::printf("%s,%zu,%zu,%zu,%.6f,%zu,%zu,%.6f,%zu,%.3f,%.6f,%zu,%.6f,%.6f,%.6f,%.3f,%.3f,%zu,%s,%zu\n",
                    to_string(motion), n, per_size, mcc.separable, mcc.seconds, mcc.lps, mcc.pivots, subsets.seconds,
                    subsets.lps, ratio(subsets.seconds, mcc.seconds), sides.seconds, sides.lps, mcc.cpu_seconds,
                    subsets.cpu_seconds, sides.cpu_seconds, cpu_ratio(subsets, mcc), median_ratio, interlocked,
                    interlocked_ratio, draws);
      else
        std::printf(
            "%-12s %5zu %4zu %4zu | %9.4f %8zu %8zu | %9.4f %8zu | %9.4f %8zu | %8.2f %8.2f | %4zu %8s | %5zu\n",
            to_string(motion), n, per_size, mcc.separable, mcc.cpu_seconds, mcc.lps, mcc.pivots, subsets.cpu_seconds,
            subsets.lps, sides.cpu_seconds, sides.lps, cpu_ratio(subsets, mcc), median_ratio, interlocked,
            interlocked > 0 ? interlocked_ratio : "-", draws);
      std::fflush(stdout);
    }
  }
  return 0;
}

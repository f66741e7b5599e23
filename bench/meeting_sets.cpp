// How many sets of at most d pair polytopes meet, per chart: the size of the
// search that mcc (plain enumeration of maximally covered cells) faces,
// counted before deciding whether it can finish. Each chart's enumeration
// runs without pruning up to an LP budget; where the budget runs out the
// counts are lower bounds (">="). Beside it, an estimate that needs no
// enumeration: the fraction of uniformly drawn sets of k of the chart's
// polytopes that meet (one exact LP each) times C(n, k), with a 95% interval.
//
//   bench_meeting_sets --assembly PATH [--motion translation|rigid] [--lp-budget N] [--samples S]
//                      [--seed X] [--csv]
//
// PATH is anything `interlock solve` reads (outer bound for segment unions);
// every part is its own body. Columns (--csv):
//   chart, polytopes (2 per convex piece of each pair cone), lps, seconds,
//   complete (1: the enumeration finished), meeting_pairs (edges of the
//   pairwise intersection graph), sets_1..sets_d (sets of that many distinct
//   polytopes found to meet; sets_1 counts the nonempty distinct polytopes
//   that do not contain the whole chart), then for k = 2..d
//   estimate_k, interval_k (C(n, k) times the sampled fraction, and the
//   half-width of its 95% normal interval; n = polytopes, S samples each).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "charts.h"
#include "interlock/arrangement/covered_cells.h"
#include "interlock/blocking/pair_cones.h"
#include "interlock/io/assembly_input.h"
#include "interlock/lp/filtered_lexmin.h"
#include "interlock/lp/lexmin.h"
#include "interlock/pipeline/contacts.h"

namespace {

using namespace interlock;

struct ChartCount {
  CoveredCellsStats stats;
  bool complete = true;
  double seconds = 0;
};

ChartCount count_chart(const CoveredCellsProblem& problem, std::size_t lp_budget) {
  CoveredCellsOptions options;
  options.lp_budget = lp_budget;
  ChartCount count;
  const auto start = std::chrono::steady_clock::now();
  try {
    count.stats = stream_covering_sets(
        problem, [](const CoveringSet&) { return Visit::proceed; }, options);
  } catch (const LpBudgetExhausted& exhausted) {
    count.stats = exhausted.stats;
    count.complete = false;
  }
  count.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return count;
}

struct SampledCount {
  double estimate = 0, half_width = 0;
};

double binomial(std::size_t n, std::size_t k) {
  double c = 1;
  for (std::size_t i = 0; i < k; ++i) c = c * static_cast<double>(n - i) / static_cast<double>(i + 1);
  return c;
}

// Index k - 2 of the result: sets of k polytopes, k = 2..d.
std::vector<SampledCount> sample_counts(const CoveredCellsProblem& problem, std::size_t samples, std::mt19937& rng) {
  const std::size_t n = problem.polytopes.size(), d = problem.dimension;
  std::vector<Halfspace> table = problem.domain;
  const RowRange domain{0, table.size()};
  std::vector<RowRange> ranges;
  for (const std::vector<Halfspace>& polytope : problem.polytopes) {
    const std::size_t begin = table.size();
    table.insert(table.end(), polytope.begin(), polytope.end());
    ranges.emplace_back(begin, table.size());
  }
  const FilteredLexSimplex root(start_at_lexmin(table, domain, Box{Vector(d, Rational(-1)), Vector(d, Rational(1))}));
  std::vector<std::size_t> indices(n);
  std::iota(indices.begin(), indices.end(), 0);
  std::vector<SampledCount> counts;
  for (std::size_t k = 2; k <= d && k <= n; ++k) {
    std::size_t meeting = 0;
    for (std::size_t i = 0; i < samples; ++i) {
      for (std::size_t j = 0; j < k; ++j)  // a uniform k-subset: the first k of a partial shuffle
        std::swap(indices[j], indices[j + std::uniform_int_distribution<std::size_t>(0, n - 1 - j)(rng)]);
      std::vector<RowRange> active = {domain};
      for (std::size_t j = 0; j < k; ++j) active.push_back(ranges[indices[j]]);
      FilteredLexSimplex state = root;
      meeting += state.solve(active).status == LpStatus::optimal;
    }
    const double fraction = static_cast<double>(meeting) / static_cast<double>(samples);
    const double sets = binomial(n, k);
    counts.push_back(
        {sets * fraction, sets * 1.96 * std::sqrt(fraction * (1 - fraction) / static_cast<double>(samples))});
  }
  return counts;
}

}  // namespace

int main(int argc, char** argv) {
  std::string assembly_path, motion_name = "rigid";
  std::size_t lp_budget = 20000, samples = 1000;
  unsigned seed = 1;
  bool csv = false, bad = false;
  for (int i = 1; i < argc && !bad; ++i) {
    const std::string arg = argv[i];
    if (arg == "--assembly" && i + 1 < argc)
      assembly_path = argv[++i];
    else if (arg == "--motion" && i + 1 < argc)
      motion_name = argv[++i];
    else if (arg == "--lp-budget" && i + 1 < argc)
      lp_budget = std::stoul(argv[++i]);
    else if (arg == "--samples" && i + 1 < argc)
      samples = std::stoul(argv[++i]);
    else if (arg == "--seed" && i + 1 < argc)
      seed = static_cast<unsigned>(std::stoul(argv[++i]));
    else if (arg == "--csv")
      csv = true;
    else
      bad = true;
  }
  if (bad || assembly_path.empty() || (motion_name != "translation" && motion_name != "rigid")) {
    std::fprintf(stderr,
                 "usage: %s --assembly PATH [--motion translation|rigid] [--lp-budget N] [--samples S] [--seed X] "
                 "[--csv]\n",
                 argv[0]);
    return 2;
  }
  const ContactSet assembly = analyse_contacts(read_assembly_file(assembly_path), ContactBound::outer).assembly;
  MotionSpace space;
  space.ambient = assembly.ambient;
  space.kind = motion_name == "rigid" ? MotionKind::rigid : MotionKind::translation;
  const std::vector<PairCone> cones = pair_cones(assembly, space, glue(assembly.parts.size(), {}));
  const std::size_t dimension = static_cast<std::size_t>(space.dimension());
  const std::size_t d = dimension - 1;

  if (csv) {
    std::printf("chart,polytopes,lps,seconds,complete,meeting_pairs");
    for (std::size_t k = 1; k <= d; ++k) std::printf(",sets_%zu", k);
    for (std::size_t k = 2; k <= d; ++k) std::printf(",estimate_%zu,interval_%zu", k, k);
    std::printf("\n");
  } else {
    std::printf("%s, %s: %zu pair cones, d = %zu, LP budget %zu per chart, %zu samples per estimate\n",
                assembly_path.c_str(), motion_name.c_str(), cones.size(), d, lp_budget, samples);
    std::printf("%5s %9s %8s %8s %12s", "chart", "polytopes", "LPs", "seconds", "pairs meet");
    for (std::size_t k = 1; k <= d; ++k) std::printf(" %12s", ("sets of " + std::to_string(k)).c_str());
    for (std::size_t k = 2; k <= d; ++k) std::printf(" %20s", ("estimate " + std::to_string(k)).c_str());
    std::printf("\n");
  }
  std::mt19937 rng(seed);
  for (std::size_t k = 0; k < dimension; ++k) {
    const ChartProblem chart = chart_problem(cones, dimension, k);
    const ChartCount count = count_chart(chart.cells, lp_budget);
    const CoveredCellsStats& s = count.stats;
    const char* bound = count.complete ? "" : ">=";
    if (csv)
      std::printf("%zu,%zu,%zu,%.3f,%d,%zu", k, chart.cells.polytopes.size(), s.lps, count.seconds,
                  count.complete ? 1 : 0, s.meeting_pairs);
    else
      std::printf("%5zu %9zu %8zu %8.2f %12s", k, chart.cells.polytopes.size(), s.lps, count.seconds,
                  (bound + std::to_string(s.meeting_pairs)).c_str());
    for (std::size_t size = 1; size <= d; ++size) {
      const std::size_t n = size < s.meeting_sets.size() ? s.meeting_sets[size] : 0;
      if (csv)
        std::printf(",%zu", n);
      else
        std::printf(" %12s", (bound + std::to_string(n)).c_str());
    }
    for (const SampledCount& c : sample_counts(chart.cells, samples, rng)) {
      if (csv)
        std::printf(",%.4g,%.2g", c.estimate, c.half_width);
      else
        std::printf(" %11.3g +- %6.2g", c.estimate, c.half_width);
    }
    std::printf("\n");
    std::fflush(stdout);
  }
  return 0;
}

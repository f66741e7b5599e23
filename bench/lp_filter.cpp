// Covered-cells searches with the exact LP only against LPs solved in doubles
// and certified exactly (CoveredCellsOptions::float_lp), side by side in one
// run, on the charts of random assemblies (the tests' seeded generator) and
// of contact files; for scale, the cost of one exact check of a point
// against every row of the table. Both searches must stream the same covers
// at the same points (exit 1 otherwise).
//
//   bench_lp_filter [--seed S] [--per-size K] [--only TEXT] [--contacts FILE]... [--assembly PATH]... [--csv]
//
// Without files: the contact files of examples/contacts. --assembly takes
// anything `interlock solve` reads (outer bound). --only runs the cases whose
// name contains TEXT. --csv: comma-separated, columns
//   case, d, charts, rows (largest table), lps, candidates,
//   exact_seconds, float_seconds, ratio (exact / float searches),
//   exact_lp_us, float_lp_us, lp_ratio (per LP), certified, fallbacks,
//   check_us (one exact point-versus-all-rows check),
//   exact_lp_per_check, float_lp_per_check, candidate_per_check
//   (float search seconds per candidate over check_us: the method's floor is 1).
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "charts.h"
#include "interlock/arrangement/covered_cells.h"
#include "interlock/blocking/pair_cones.h"
#include "interlock/io/assembly_input.h"
#include "interlock/io/input_files.h"
#include "interlock/lp/row_filter.h"
#include "interlock/pipeline/contacts.h"
#include "support/assemblies.h"

namespace {

using namespace interlock;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// The D chart problems of an assembly, as the partitioner builds them (every
// part its own body).
std::vector<CoveredCellsProblem> chart_problems(const ContactSet& assembly, MotionKind motion) {
  MotionSpace space;
  space.ambient = assembly.ambient;
  space.kind = motion;
  const std::vector<PairCone> cones = pair_cones(assembly, space, glue(assembly.parts.size(), {}));
  const std::size_t dimension = static_cast<std::size_t>(space.dimension());
  std::vector<CoveredCellsProblem> charts;
  for (std::size_t k = 0; k < dimension; ++k) charts.push_back(chart_problem(cones, dimension, k).cells);
  return charts;
}

struct Search {
  double seconds = 0;
  CoveredCellsStats stats;
  std::vector<CoveringSet> covers;  // in discovery order
};

Search search(const CoveredCellsProblem& problem, bool float_lp) {
  Search s;
  CoveredCellsOptions options;
  options.float_lp = float_lp;
  const Clock::time_point start = Clock::now();
  s.stats = stream_covering_sets(
      problem,
      [&s](const CoveringSet& set) {
        s.covers.push_back(set);
        return Visit::proceed;
      },
      options);
  s.seconds = seconds_since(start);
  return s;
}

volatile std::size_t check_sink;  // keeps the timed loop from being optimised away

// Seconds for one exact sign of every row of the problem at x (domain and
// polytopes, as one table): what RowFilter::all_contain costs when every row
// holds. x is a candidate vertex, so many rows are tight there and take the
// exact path, as in a certification.
double point_check_seconds(const CoveredCellsProblem& problem, const Vector& x) {
  std::vector<Halfspace> table = problem.domain;
  for (const std::vector<Halfspace>& polytope : problem.polytopes)
    table.insert(table.end(), polytope.begin(), polytope.end());
  const RowFilter filter(table);
  const ApproxPoint approx = approximate(x);
  std::size_t repetitions = 0, holding = 0;
  const Clock::time_point start = Clock::now();
  do {
    for (std::size_t i = 0; i < table.size(); ++i) holding += filter.excess_sign(i, x, approx) <= 0;
    ++repetitions;
  } while (seconds_since(start) < 0.05);
  check_sink = holding;
  return seconds_since(start) / static_cast<double>(repetitions);
}

struct Totals {
  std::size_t charts = 0, rows = 0, lps = 0, candidates = 0, certified = 0, fallbacks = 0, exact_pivots = 0,
              float_pivots = 0;
  double exact_seconds = 0, float_seconds = 0, exact_lp_seconds = 0, float_lp_seconds = 0, check_seconds = 0;
};

bool same_covers(const Search& a, const Search& b) {
  if (a.covers.size() != b.covers.size()) return false;
  for (std::size_t i = 0; i < a.covers.size(); ++i)
    if (a.covers[i].cover != b.covers[i].cover || a.covers[i].point != b.covers[i].point) return false;
  return true;
}

// Adds the searches of every chart of `assembly`; false if they disagree.
bool measure(const ContactSet& assembly, MotionKind motion, Totals& totals) {
  for (const CoveredCellsProblem& chart : chart_problems(assembly, motion)) {
    const Search exact = search(chart, false);
    const Search filtered = search(chart, true);
    if (!same_covers(exact, filtered) || exact.stats.lps != filtered.stats.lps) return false;
    std::size_t rows = chart.domain.size();
    for (const std::vector<Halfspace>& polytope : chart.polytopes) rows += polytope.size();
    ++totals.charts;
    totals.rows = std::max(totals.rows, rows);
    totals.lps += exact.stats.lps;
    totals.candidates += filtered.stats.candidates;
    totals.certified += filtered.stats.float_certified;
    totals.fallbacks += filtered.stats.float_fallbacks;
    totals.exact_pivots += exact.stats.pivots;
    totals.float_pivots += filtered.stats.pivots;
    totals.exact_seconds += exact.seconds;
    totals.float_seconds += filtered.seconds;
    totals.exact_lp_seconds += exact.stats.lp_seconds;
    totals.float_lp_seconds += filtered.stats.lp_seconds;
    if (!exact.covers.empty())
      totals.check_seconds = std::max(totals.check_seconds, point_check_seconds(chart, exact.covers.back().point));
  }
  return true;
}

void print_header(bool csv) {
  if (csv) {
    std::printf(
        "case,d,charts,rows,lps,candidates,exact_seconds,float_seconds,ratio,exact_lp_us,float_lp_us,lp_ratio,"
        "certified,fallbacks,check_us,exact_lp_per_check,float_lp_per_check,candidate_per_check\n");
    return;
  }
  std::printf("%-40s %2s %6s %6s %7s %7s | %9s %9s %6s | %8s %8s %6s | %7s %6s | %7s %7s %7s %7s\n", "case", "d",
              "charts", "rows", "LPs", "cands", "exact s", "float s", "ratio", "exLP us", "flLP us", "ratio", "certif",
              "fallbk", "check us", "exLP/ck", "flLP/ck", "cand/ck");
}

void print_row(bool csv, const std::string& name, std::size_t d, const Totals& t) {
  const double lps = static_cast<double>(t.lps > 0 ? t.lps : 1);
  const double exact_lp = 1e6 * t.exact_lp_seconds / lps, float_lp = 1e6 * t.float_lp_seconds / lps;
  const double per_candidate = 1e6 * t.float_seconds / static_cast<double>(t.candidates > 0 ? t.candidates : 1);
  const double check = 1e6 * t.check_seconds;
  const auto per_check = [check](double us) { return check > 0 ? us / check : 0; };
  const char* format = csv ? "%s,%zu,%zu,%zu,%zu,%zu,%.4f,%.4f,%.2f,%.1f,%.1f,%.2f,%zu,%zu,%.2f,%.1f,%.1f,%.1f\n"
                           : "%-40s %2zu %6zu %6zu %7zu %7zu | %9.4f %9.4f %6.2f | %8.1f %8.1f %6.2f | %7zu %6zu | "
                             "%7.2f %7.1f %7.1f %7.1f\n";
  std::printf(format, name.c_str(), d, t.charts, t.rows, t.lps, t.candidates, t.exact_seconds, t.float_seconds,
              t.float_seconds > 0 ? t.exact_seconds / t.float_seconds : 0, exact_lp, float_lp,
              float_lp > 0 ? exact_lp / float_lp : 0, t.certified, t.fallbacks, check, per_check(exact_lp),
              per_check(float_lp), per_check(per_candidate));
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  unsigned seed = 1;
  std::size_t per_size = 3;
  std::vector<std::string> contact_files, assemblies;
  std::string only;
  bool csv = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--seed" && i + 1 < argc)
      seed = static_cast<unsigned>(std::stoul(argv[++i]));
    else if (arg == "--per-size" && i + 1 < argc)
      per_size = std::stoul(argv[++i]);
    else if (arg == "--only" && i + 1 < argc)
      only = argv[++i];
    else if (arg == "--contacts" && i + 1 < argc)
      contact_files.push_back(argv[++i]);
    else if (arg == "--assembly" && i + 1 < argc)
      assemblies.push_back(argv[++i]);
    else if (arg == "--csv")
      csv = true;
    else {
      std::fprintf(
          stderr,
          "usage: %s [--seed S] [--per-size K] [--only TEXT] [--contacts FILE]... [--assembly PATH]... [--csv]\n",
          argv[0]);
      return 2;
    }
  }
  if (contact_files.empty() && assemblies.empty())
    for (const char* name : {"block_on_table", "peg_in_hole", "drawer", "square_in_frame_2d", "corner_touch_2d"})
      contact_files.push_back(std::string(INTERLOCK_SOURCE_DIR) + "/examples/contacts/" + name + ".json");

  print_header(csv);
  bool agree = true;
  const auto report = [&agree, &only, csv](const std::string& name, const ContactSet& assembly, MotionKind motion) {
    if (name.find(only) == std::string::npos) return;
    Totals totals;
    const bool same = measure(assembly, motion, totals);
    agree = agree && same;
    const int dimension = (motion == MotionKind::rigid ? (assembly.ambient == 3 ? 6 : 3) : assembly.ambient) - 1;
    print_row(csv, name + (same ? "" : " MISMATCH"), static_cast<std::size_t>(dimension), totals);
  };
  for (MotionKind motion : {MotionKind::translation, MotionKind::rigid}) {
    // Parts, and contacts per pair: more contacts make larger polytopes.
    for (const auto& [parts, min_contacts, max_contacts] :
         std::vector<std::array<std::size_t, 3>>{{6, 2, 5}, {10, 2, 5}, {14, 2, 5}, {6, 10, 16}, {10, 10, 16}}) {
      if (motion == MotionKind::rigid && parts > 10) continue;
      std::mt19937 rng(seed * 1000 + static_cast<unsigned>(parts * 100 + max_contacts));
      for (bool degenerate : {false, true}) {
        for (std::size_t k = 0; k < per_size; ++k) {
          testing::RandomAssemblyOptions gen;
          gen.ambient = 3;
          gen.min_parts = gen.max_parts = parts;
          gen.extra_pairs = 2 * parts;
          gen.min_contacts_per_pair = min_contacts;
          gen.max_contacts_per_pair = max_contacts;
          gen.degenerate = degenerate;
          report("random " + std::string(to_string(motion)) + (degenerate ? " degen" : "") + " n" +
                     std::to_string(parts) + " c" + std::to_string(min_contacts) + "-" + std::to_string(max_contacts) +
                     " #" + std::to_string(k),
                 testing::random_assembly(rng, gen), motion);
        }
      }
    }
  }
  for (const std::string& file : contact_files) {
    const ContactSet assembly = read_contacts_file(file);
    const std::string name = file.substr(file.find_last_of('/') + 1);
    for (MotionKind motion : {MotionKind::translation, MotionKind::rigid})
      report(name + " " + to_string(motion), assembly, motion);
  }
  for (const std::string& path : assemblies) {
    const ContactSet assembly = analyse_contacts(read_assembly_file(path), ContactBound::outer).assembly;
    report(path.substr(path.find_last_of('/') + 1) + " translation", assembly, MotionKind::translation);
  }
  return agree ? 0 : 1;
}

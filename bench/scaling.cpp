// Growth of the exact partition methods, side by side in one run: time and
// exact LPs against N (distinct contact rows) with the contact graph fixed,
// and against K (ordered pairs in contact) on growing random assemblies, for
// spatial translation (d = 2) and spatial rigid motion (d = 5).
//
//   bench_scaling [--instances I] [--seed S] [--decide] [--csv]
//                 [--graph-parts P] [--translation-contacts LIST] [--rigid-contacts LIST]
//                 [--translation-parts LIST] [--rigid-parts LIST] [--subsets-parts P]
//   (LIST: comma-separated sizes, e.g. 4,8,16)
//
// Instances (bench/families.h):
// - N sweep: open_cone_family with --graph-parts parts; each instance keeps
//   its contact graph (same seed) while the contacts per pair run through
//   the LIST (a pair's cone keeps a 45-degree cone about its axis, so growing
//   contacts neither locks pairs nor empties the charts).
// - K sweep: dense_family (that of bench_mcc_vs_subsets) with distinct pairs,
//   so that no bodies lock and all K pairs are searched; the number of parts
//   runs through the LIST.
// Every method runs on the same instances; subsets only up to --subsets-parts
// parts (it needs 2^(n-1) LPs). By default each method searches in full
// (PartitionOptions::all), so what grows is the search and not the luck of
// where a first separation lies; --decide times decisions instead.
//
// Output with --csv: two tables separated by one empty line.
// 1. One row per point and method, medians over the instances:
//      sweep              N or K
//      motion, d          translation (d = 2) or rigid (d = 5); d = chart dimension
//      method             mcc, sides, subsets
//      parts              parts per instance
//      contacts_per_pair  the generator's contacts per pair ("4-5": a range)
//      instances          instances run
//      separable          how many of them were separable
//      bodies, K, N       medians of bodies searched (locked ones glued), ordered
//                         pairs in contact, distinct contact rows
//      seconds            median wall seconds (PartitionStats)
//      cpu_seconds        median CPU seconds of the engine (bench/cpu_time.h)
//      lps, pivots, candidates, dbg_seconds   medians of PartitionStats
// 2. The fitted growth exponents, one row per sweep, motion and method:
//      sweep, motion, d, method, points,
//      time_exponent, lps_exponent   least-squares slopes of log median CPU
//                         seconds (LPs) against log median N (N sweep) or K (K sweep)
// Without --csv the same two tables, aligned for reading. Progress on stderr
// when it is a terminal.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "cpu_time.h"
#include "families.h"
#include "interlock/blocking/partition.h"
#include "statistics.h"

namespace {

using namespace interlock;

struct Settings {
  std::size_t instances = 3;
  unsigned seed = 1;
  bool all = true;
  bool csv = false;
  std::size_t graph_parts = 8;
  std::vector<std::size_t> translation_contacts = {4, 8, 16, 32, 64};
  std::vector<std::size_t> rigid_contacts = {4, 8, 16, 32};
  std::vector<std::size_t> translation_parts = {6, 8, 12, 16, 24, 32};
  std::vector<std::size_t> rigid_parts = {6, 8, 10, 12, 14};
  std::size_t subsets_parts = 12;
};

// One setting of a sweep: the generator's options for its instances.
struct Point {
  testing::RandomAssemblyOptions gen;

  std::size_t parts() const { return gen.min_parts; }
  std::string contacts_per_pair() const {
    const std::string low = std::to_string(gen.min_contacts_per_pair);
    return gen.max_contacts_per_pair == gen.min_contacts_per_pair
               ? low
               : low + "-" + std::to_string(gen.max_contacts_per_pair);
  }
};

// One method's results on the instances of a point.
struct Samples {
  std::size_t separable = 0;
  std::vector<double> bodies, pairs, constraints, seconds, cpu_seconds, lps, pivots, candidates, dbg_seconds;

  void add(const bench::TimedPartition& timed) {
    const PartitionResult& r = timed.result;
    cpu_seconds.push_back(timed.cpu_seconds);
    separable += r.separable;
    bodies.push_back(static_cast<double>(r.stats.bodies));
    pairs.push_back(static_cast<double>(r.stats.pairs));
    constraints.push_back(static_cast<double>(r.stats.constraints));
    seconds.push_back(r.stats.seconds);
    lps.push_back(static_cast<double>(r.stats.lps));
    pivots.push_back(static_cast<double>(r.stats.pivots));
    candidates.push_back(static_cast<double>(r.stats.candidates));
    dbg_seconds.push_back(r.stats.dbg_seconds);
  }
};

// A fit's input: per point, the swept size and the medians.
struct Curve {
  std::vector<double> size, cpu_seconds, lps;
};

constexpr PartitionMethod kMethods[] = {PartitionMethod::mcc, PartitionMethod::sides, PartitionMethod::subsets};
constexpr std::size_t kMethodCount = std::size(kMethods);

int chart_dimension(MotionKind motion) { return motion == MotionKind::rigid ? 5 : 2; }

class Report {
 public:
  explicit Report(bool csv) : csv_(csv) {
    if (csv_)
      std::printf(
          "sweep,motion,d,method,parts,contacts_per_pair,instances,separable,bodies,K,N,seconds,cpu_seconds,lps,"
          "pivots,candidates,dbg_seconds\n");
    else
      std::printf("%-5s %-11s %1s %-7s %5s %4s %4s %3s | %6s %5s %6s | %9s %9s %9s %9s %9s %8s\n", "sweep", "motion",
                  "d", "method", "parts", "c/p", "inst", "sep", "bodies", "K", "N", "seconds", "CPU s", "LPs", "pivots",
                  "cands", "dbg s");
  }

  void row(const char* sweep, MotionKind motion, const char* method, const Point& point, std::size_t instances,
           const Samples& s) {
    using bench::median;
    std::printf(csv_ ? "%s,%s,%d,%s,%zu,%s,%zu,%zu,%g,%g,%g,%.6f,%.6f,%g,%g,%g,%.6f\n"
                     : "%-5s %-11s %1d %-7s %5zu %4s %4zu %3zu | %6g %5g %6g | %9.4f %9.4f %9g %9g %9g %8.4f\n",
                sweep, to_string(motion), chart_dimension(motion), method, point.parts(),
                point.contacts_per_pair().c_str(), instances, s.separable, median(s.bodies), median(s.pairs),
                median(s.constraints), median(s.seconds), median(s.cpu_seconds), median(s.lps), median(s.pivots),
                median(s.candidates), median(s.dbg_seconds));
    std::fflush(stdout);
  }

  void fits_header() const {
    if (csv_)
      std::printf("\nsweep,motion,d,method,points,time_exponent,lps_exponent\n");
    else
      std::printf(
          "\nfitted growth exponents (least squares, log-log, of per-point medians of CPU s and LPs)\n"
          "%-5s %-11s %1s %-7s %6s %13s %12s\n",
          "sweep", "motion", "d", "method", "points", "time exponent", "LPs exponent");
  }

  void fit(const char* sweep, MotionKind motion, const char* method, const Curve& curve) const {
    const std::optional<bench::PowerLaw> time = bench::fit_power_law(curve.size, curve.cpu_seconds);
    const std::optional<bench::PowerLaw> lps = bench::fit_power_law(curve.size, curve.lps);
    if (!time && !lps) return;
    const auto exponent = [](const std::optional<bench::PowerLaw>& f) { return f ? f->exponent : std::nan(""); };
    const std::size_t points = std::max(time ? time->points : 0, lps ? lps->points : 0);
    std::printf(csv_ ? "%s,%s,%d,%s,%zu,%.3f,%.3f\n" : "%-5s %-11s %1d %-7s %6zu %13.2f %12.2f\n", sweep,
                to_string(motion), chart_dimension(motion), method, points, exponent(time), exponent(lps));
  }

 private:
  bool csv_;
};

struct Sweep {
  const char* name;  // "N" or "K": the size the fit is against
  MotionKind motion;
  std::vector<Point> points;

  bool against_contacts() const { return name[0] == 'N'; }

  std::mt19937 rng(const Point& point, std::size_t instance, unsigned seed) const {
    // The N sweep keeps each instance's contact graph: its seed ignores the contacts per pair.
    const std::size_t varying = against_contacts() ? 0 : point.parts();
    return std::mt19937(static_cast<unsigned>(seed * 1000003u + varying * 1009u + instance));
  }
};

std::vector<Sweep> sweeps(const Settings& settings) {
  std::vector<Sweep> result;
  for (MotionKind motion : {MotionKind::translation, MotionKind::rigid}) {
    Sweep sweep{"N", motion, {}};
    for (std::size_t c : motion == MotionKind::rigid ? settings.rigid_contacts : settings.translation_contacts)
      sweep.points.push_back({bench::open_cone_family(settings.graph_parts, c)});
    result.push_back(sweep);
  }
  for (MotionKind motion : {MotionKind::translation, MotionKind::rigid}) {
    Sweep sweep{"K", motion, {}};
    for (std::size_t n : motion == MotionKind::rigid ? settings.rigid_parts : settings.translation_parts) {
      sweep.points.push_back({bench::dense_family(n, motion)});
      sweep.points.back().gen.distinct_pairs = true;  // all K pairs searched: no bodies glued
    }
    result.push_back(sweep);
  }
  return result;
}

// Every method on the point's instances, in kMethods order (subsets left
// empty above --subsets-parts parts).
std::vector<Samples> run_point(const Sweep& sweep, const Point& point, const Settings& settings) {
  const bool progress = isatty(STDERR_FILENO);
  std::vector<Samples> samples(kMethodCount);
  for (std::size_t i = 0; i < settings.instances; ++i) {
    if (progress)
      std::fprintf(stderr, "\r%s sweep, %s: %zu parts, %s contacts per pair, instance %zu/%zu   ", sweep.name,
                   to_string(sweep.motion), point.parts(), point.contacts_per_pair().c_str(), i + 1,
                   settings.instances);
    std::mt19937 rng = sweep.rng(point, i, settings.seed);
    const ContactSet a = testing::random_assembly(rng, point.gen);
    PartitionOptions options;
    options.motion = sweep.motion;
    options.all = settings.all;
    for (std::size_t m = 0; m < kMethodCount; ++m) {
      if (kMethods[m] == PartitionMethod::subsets && point.parts() > settings.subsets_parts) continue;
      options.method = kMethods[m];
      samples[m].add(bench::timed_partition(a, options));
    }
  }
  if (progress) std::fprintf(stderr, "\r%80s\r", "");
  return samples;
}

std::vector<std::size_t> parse_sizes(const std::string& text) {
  std::vector<std::size_t> sizes;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) sizes.push_back(std::stoul(item));
  if (sizes.empty()) throw std::invalid_argument("empty list");
  return sizes;
}

bool parse_arguments(int argc, char** argv, Settings& s) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--csv")
      s.csv = true;
    else if (arg == "--decide")
      s.all = false;
    else if (!has_value)
      return false;
    else if (arg == "--instances")
      s.instances = std::stoul(argv[++i]);
    else if (arg == "--seed")
      s.seed = static_cast<unsigned>(std::stoul(argv[++i]));
    else if (arg == "--graph-parts")
      s.graph_parts = std::stoul(argv[++i]);
    else if (arg == "--translation-contacts")
      s.translation_contacts = parse_sizes(argv[++i]);
    else if (arg == "--rigid-contacts")
      s.rigid_contacts = parse_sizes(argv[++i]);
    else if (arg == "--translation-parts")
      s.translation_parts = parse_sizes(argv[++i]);
    else if (arg == "--rigid-parts")
      s.rigid_parts = parse_sizes(argv[++i]);
    else if (arg == "--subsets-parts")
      s.subsets_parts = std::stoul(argv[++i]);
    else
      return false;
  }
  return s.instances > 0 && s.graph_parts >= 2;
}

}  // namespace

int main(int argc, char** argv) {
  Settings settings;
  bool usable = false;
  try {
    usable = parse_arguments(argc, argv, settings);
  } catch (const std::exception&) {}
  if (!usable) {
    std::fprintf(stderr,
                 "usage: %s [--instances I] [--seed S] [--decide] [--csv] [--graph-parts P]\n"
                 "  [--translation-contacts LIST] [--rigid-contacts LIST] [--translation-parts LIST]\n"
                 "  [--rigid-parts LIST] [--subsets-parts P]\n",
                 argv[0]);
    return 2;
  }
  const std::vector<Sweep> all_sweeps = sweeps(settings);
  Report report(settings.csv);
  std::map<std::pair<std::size_t, std::size_t>, Curve> curves;  // (sweep, method) -> curve
  for (std::size_t w = 0; w < all_sweeps.size(); ++w) {
    const Sweep& sweep = all_sweeps[w];
    for (const Point& point : sweep.points) {
      const std::vector<Samples> samples = run_point(sweep, point, settings);
      for (std::size_t m = 0; m < kMethodCount; ++m) {
        if (samples[m].seconds.empty()) continue;
        report.row(sweep.name, sweep.motion, to_string(kMethods[m]), point, settings.instances, samples[m]);
        Curve& curve = curves[{w, m}];
        curve.size.push_back(bench::median(sweep.against_contacts() ? samples[m].constraints : samples[m].pairs));
        curve.cpu_seconds.push_back(bench::median(samples[m].cpu_seconds));
        curve.lps.push_back(bench::median(samples[m].lps));
      }
    }
  }
  report.fits_header();
  for (const auto& [key, curve] : curves) {
    const Sweep& sweep = all_sweeps[key.first];
    report.fit(sweep.name, sweep.motion, to_string(kMethods[key.second]), curve);
  }
  return 0;
}

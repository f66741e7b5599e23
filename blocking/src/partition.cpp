#include "interlock/blocking/partition.h"
#include "interlock/blocking/partition_internal.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>

#include "central_twist.h"
#include "charts.h"
#include "cut_polytopes.h"
#include "interlock/arrangement/covered_cells.h"
#include "interlock/blocking/blocking_graph.h"
#include "interlock/blocking/locked_bodies.h"
#include "interlock/blocking/pair_cones.h"
#include "interlock/blocking/verify.h"
#include "interlock/lp/certificate.h"
#include "interlock/lp/cgal_lp.h"
#include "nonzero_cone.h"
#include "side_search.h"

namespace interlock {
namespace {

// At most this many cuts (an LP each) are tried to rule out part of an mcc search.
constexpr std::size_t kMaxCuts = 64;

// Adds the lifetime of the timer to `total`.
class DbgTimer {
 public:
  explicit DbgTimer(double& total) : total_(total), start_(std::chrono::steady_clock::now()) {}
  ~DbgTimer() { total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  DbgTimer(const DbgTimer&) = delete;
  DbgTimer& operator=(const DbgTimer&) = delete;

 private:
  double& total_;
  std::chrono::steady_clock::time_point start_;
};

// Prepares the pair cones once (and glues locked bodies); run() then decides
// with one method, as often as auto needs.
class Engine {
 public:
  Engine(const ContactSet& assembly, const PartitionSettings& options)
      : assembly_(assembly), options_(options), start_(std::chrono::steady_clock::now()) {
    space_.ambient = assembly.ambient;
    space_.kind = options.motion;
    bodies_ = glue(assembly.parts.size(), options.groups);
    if (bodies_.members.size() < 2) throw std::invalid_argument("fewer than two bodies: there is nothing to separate");
    cones_ = pair_cones(assembly, space_, bodies_);
    result_.stats.pairs = 2 * cones_.size();
    for (const PairCone& cone : cones_) result_.stats.constraints += cone.distinct_rows;
    if (options.method != PartitionMethod::subsets) glue_locked_bodies();
    result_.stats.bodies = bodies_.members.size();
    result_.method = options.method;
    prepared_ = result_;
    base_ = base_part(assembly);
  }

  // Decides with `method` (not automatic) within `budget` (for sides, and
  // whatever extend_budget grants); throws LpBudgetExhausted when that runs
  // out or *cancelled is set.
  PartitionResult run(PartitionMethod method, std::optional<std::size_t> budget,
                      const std::atomic<bool>* cancelled = nullptr, BudgetExtension extend_budget = {}) {
    options_.method = method;
    options_.lp_budget = budget;
    options_.cancelled = cancelled;
    options_.extend_budget = std::move(extend_budget);
    result_ = prepared_;
    result_.method = method;
    result_.stats.running = method;
    result_.stats.budget = budget.value_or(0);
    seen_.clear();
    if (!locked_shortcut() && !disconnected_shortcut() && !translation_shortcut()) {
      switch (options_.method) {
        case PartitionMethod::mcc:
          run_mcc();
          break;
        case PartitionMethod::subsets:
          run_subsets();
          break;
        case PartitionMethod::sides:
          run_sides();
          break;
        case PartitionMethod::automatic:
          throw std::logic_error("auto is resolved before the engine runs");
      }
    }
    result_.separable = !result_.separations.empty();
    result_.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    return result_;
  }

  // Bodies that cannot move relative to each other move as one: glue them
  // (exact, locked_bodies.h). The subsets baseline stays without this, so
  // the cross-checks test it.
  void glue_locked_bodies() {
    const LockedBodies locked = locked_bodies(cones_, body_count(), space_);
    result_.stats.lps += locked.lps;
    if (locked.groups.size() == body_count()) return;
    std::vector<std::vector<std::size_t>> groups = options_.groups;
    for (const std::vector<std::size_t>& group : locked.groups) {
      if (group.size() < 2) continue;
      std::vector<std::size_t> parts;
      for (const std::size_t b : group) parts.insert(parts.end(), bodies_.members[b].begin(), bodies_.members[b].end());
      groups.push_back(std::move(parts));
    }
    result_.stats.locked = body_count() - locked.groups.size();
    bodies_ = glue(assembly_.parts.size(), groups);
    cones_ = pair_cones(assembly_, space_, bodies_);
  }

  // A contact graph that is not connected separates with any twist.
  bool disconnected_shortcut() {
    const std::vector<std::size_t> component = contact_components(body_count(), cones_);
    std::size_t components = 0;
    for (std::size_t c : component) components = std::max(components, c + 1);
    if (components < 2) return false;
    result_.shortcut = Shortcut::disconnected;
    Vector twist(static_cast<std::size_t>(space_.dimension()));
    twist[0] = 1;
    for (std::size_t c = 0; c < components; ++c) {
      std::vector<std::size_t> subset;
      for (std::size_t b = 0; b < body_count(); ++b)
        if (component[b] == c) subset.push_back(b);
      if (!report(subset, twist)) break;
    }
    return true;
  }

  void without_progress() { options_.progress = nullptr; }

  // auto's rule for sides alone: under rigid motion in space, mcc's charts
  // are 5-d, and over this many pair polytopes their covering sets are far
  // too many for it to decide before sides (docs/method.md §6b).
  bool clearly_for_sides(std::size_t pairs) const { return space_.dimension() >= 6 && prepared_.stats.pairs >= pairs; }

  // The translation decision of the rigid shortcut, made once and kept for
  // later runs (auto calls it before copying the engine).
  void decide_translation() {
    if (translation_ || !has_translation_shortcut()) return;
    PartitionSettings translation = options_;
    translation.motion = MotionKind::translation;
    translation.certificate = false;
    if (prepared_.method == PartitionMethod::automatic) {
      translation.method = PartitionMethod::automatic;
      translation.lp_budget.reset();
    }
    translation_ = partition(assembly_, translation);
  }

 private:
  std::size_t body_count() const { return bodies_.members.size(); }

  // The one part with the most contacts, regular and union (none on a tie).
  static std::optional<std::size_t> base_part(const ContactSet& assembly) {
    std::vector<std::size_t> contacts(assembly.parts.size(), 0);
    for (const Contact& c : assembly.contacts) ++contacts[c.moving], ++contacts[c.fixed];
    for (const UnionContact& c : assembly.union_contacts) ++contacts[c.moving], ++contacts[c.fixed];
    const auto most = std::max_element(contacts.begin(), contacts.end());
    if (most == contacts.end() || std::count(contacts.begin(), contacts.end(), *most) > 1) return std::nullopt;
    return static_cast<std::size_t>(most - contacts.begin());
  }

  bool has_translation_shortcut() const {
    return options_.motion == MotionKind::rigid && !options_.all && prepared_.method != PartitionMethod::subsets;
  }

  // Every body locked to the others (locked_bodies.h): interlocked.
  bool locked_shortcut() {
    if (body_count() > 1) return false;
    result_.shortcut = Shortcut::every_body_locked;
    return true;
  }

  // A translation is a rigid motion: for the rigid decision, first run the
  // much smaller translation search (d = D_translation - 1) and stop if it
  // separates. Not with --all (which wants every subset the rigid search
  // finds) and not for the subsets baseline (kept independent).
  bool translation_shortcut() {
    if (!has_translation_shortcut()) return false;
    decide_translation();
    const PartitionResult& r = *translation_;
    result_.stats.charts += r.stats.charts;
    result_.stats.candidates += r.stats.candidates;
    result_.stats.lps += r.stats.lps;
    result_.stats.containment_checks += r.stats.containment_checks;
    result_.stats.abandoned_attempts += r.stats.abandoned_attempts;
    result_.stats.abandoned_work += r.stats.abandoned_work;
    result_.stats.pivots += r.stats.pivots;
    result_.stats.covering_sets += r.stats.covering_sets;
    result_.stats.strongly_connected += r.stats.strongly_connected;
    result_.stats.pruned += r.stats.pruned;
    result_.stats.dbg_seconds += r.stats.dbg_seconds;
    if (!r.separable) return false;
    const Separation& s = r.separations.front();
    std::vector<std::size_t> bodies;
    for (std::size_t p : s.subset) bodies.push_back(bodies_.body_of_part[p]);
    std::sort(bodies.begin(), bodies.end());
    bodies.erase(std::unique(bodies.begin(), bodies.end()), bodies.end());
    Vector twist = s.twist;
    twist.resize(static_cast<std::size_t>(space_.dimension()));  // w = 0
    result_.shortcut = Shortcut::translation_separates;
    report(bodies, twist);
    return true;
  }

  void run_mcc() {
    const std::size_t dimension = static_cast<std::size_t>(space_.dimension());
    for (std::size_t k = 0; k < dimension; ++k) {
      ++result_.stats.charts;
      ChartProblem chart = chart_problem(cones_, dimension, k);
      polytope_owners_ = std::move(chart.owners);
      bool stopped = false;
      CoveredCellsOptions cell_options;
      // Only separating covers matter: skip the parts of the search where
      // even the most permissive blocking graph possible is strongly connected.
      cell_options.may_matter = [this](const std::vector<std::size_t>& possible) {
        const DbgTimer timer(result_.stats.dbg_seconds);
        return !is_strongly_connected(body_count(), arcs_outside(possible));
      };
      // Where that graph is not strongly connected, a separating point must
      // still lie in every polytope of some cut: an LP per cut can rule it out.
      const CutPolytopes cuts(cones_, polytope_owners_, body_count());
      cell_options.must_contain_one_of = [this, &cuts](const std::vector<std::size_t>& possible) {
        const DbgTimer timer(result_.stats.dbg_seconds);
        return cuts.of(possible, kMaxCuts);
      };
      cell_options.check_certificates = options_.check_certificates;
      // The budget counts the work of earlier charts (and of the translation shortcut) too.
      if (options_.lp_budget)
        cell_options.lp_budget = *options_.lp_budget - std::min(*options_.lp_budget, work(result_.stats));
      cell_options.cancelled = options_.cancelled;
      cell_options.corrupt_answers_for_testing = options_.corrupt_answers_for_testing;
      const CoveredCellsStats stats = stream_covering_sets(
          chart.cells,
          [&](const CoveringSet& set) {
            ++result_.stats.covering_sets;
            bool go_on = true;
            {
              const DbgTimer timer(result_.stats.dbg_seconds);
              go_on = test_cover(set, k);
            }
            if (options_.progress) options_.progress(result_.stats);
            stopped = !go_on;
            return go_on ? Visit::proceed : Visit::stop;
          },
          cell_options);
      result_.stats.candidates += stats.candidates;
      result_.stats.lps += stats.lps;
      result_.stats.containment_checks += stats.containment_checks;
      result_.stats.pivots += stats.pivots;
      result_.stats.pruned += stats.pruned;
      if (stopped) return;
    }
  }

  std::vector<Arc> arcs_outside(const std::vector<std::size_t>& cover) const {
    return interlock::arcs_outside(cones_, polytope_owners_, cover);
  }

  // Tests the DBG of a covering set; false = stop searching.
  bool test_cover(const CoveringSet& set, std::size_t chart) {
    const std::vector<Arc> arcs = arcs_outside(set.cover);
    if (is_strongly_connected(body_count(), arcs)) {
      ++result_.stats.strongly_connected;
      return true;
    }
    const std::vector<std::vector<std::size_t>> sinks = sink_components(body_count(), arcs);
    Vector twist = embed_chart_point(set.point, chart);
    make_primitive(twist);
    for (const std::vector<std::size_t>& sink : sinks)
      if (!report(sink, twist)) return false;
    return true;
  }

  // Branch and bound over sides (side_search.h), rooted at a ground body if
  // there is one, else at the body with the most contacts.
  void run_sides() {
    std::size_t root = 0;
    if (!options_.stationary.empty()) {
      root = bodies_.body_of_part.at(options_.stationary.front());
    } else {
      std::vector<std::size_t> degree(body_count(), 0);
      for (const PairCone& cone : cones_) ++degree[cone.first], ++degree[cone.second];
      root = static_cast<std::size_t>(std::max_element(degree.begin(), degree.end()) - degree.begin());
    }
    std::shared_ptr<SidesTree> tree;
    std::optional<SidesTreeRecorder> recorder;
    if (options_.certificate) {
      tree = std::make_shared<SidesTree>(SidesTree{bodies_.members, root, {}});
      recorder.emplace(*tree, cones_);
    }
    side_search(
        cones_, body_count(), space_, root,
        [this](const std::vector<std::size_t>& moving, const Vector& twist) {
          Vector primitive = twist;
          make_primitive(primitive);
          return report(moving, primitive);
        },
        result_.stats, options_.lp_budget, options_.cancelled, options_.progress, recorder ? &*recorder : nullptr,
        options_.extend_budget);
    result_.sides_tree = std::move(tree);
  }

  void run_subsets() {
    const std::size_t n = body_count();
    if (n > kMaxSubsetBodies)
      throw std::invalid_argument("--method subsets handles at most " + std::to_string(kMaxSubsetBodies) +
                                  " bodies; this assembly has " + std::to_string(n));
    const std::size_t dimension = static_cast<std::size_t>(space_.dimension());
    // Subsets without the last body: each partition {S, rest} once.
    for (unsigned long mask = 1; mask < (1ul << (n - 1)); ++mask) {
      ++result_.stats.candidates;
      std::vector<bool> in_subset(n, false);
      std::vector<std::size_t> subset;
      for (std::size_t b = 0; b + 1 < n; ++b)
        if (mask & (1ul << b)) {
          in_subset[b] = true;
          subset.push_back(b);
        }
      if (const std::optional<Vector> twist = subset_twist(in_subset, dimension)) {
        Vector primitive = *twist;
        make_primitive(primitive);
        if (!report(subset, primitive)) return;
      }
      if (options_.progress && (mask & 1023) == 0) options_.progress(result_.stats);
    }
  }

  // A nonzero twist of S against the rest, if one exists. The admissible set
  // is the intersection over crossing pairs of unions of pieces: nonzero iff
  // the cone of some choice of one piece per pair is.
  std::optional<Vector> subset_twist(const std::vector<bool>& in_subset, std::size_t dimension) {
    std::vector<const PairCone*> crossing;
    for (const PairCone& cone : cones_)
      if (in_subset[cone.first] != in_subset[cone.second]) crossing.push_back(&cone);
    std::vector<std::size_t> choice(crossing.size(), 0);  // odometer over piece choices
    for (;;) {
      Matrix rows;  // g . X >= 0 for the twist X of S against the rest
      for (std::size_t c = 0; c < crossing.size(); ++c)
        for (const Vector& g : crossing[c]->pieces[choice[c]]) rows.push_back(in_subset[crossing[c]->first] ? g : -g);
      if (std::optional<Vector> twist = nonzero_cone_element(rows, dimension, result_.stats.lps)) return twist;
      std::size_t c = 0;
      while (c < crossing.size() && ++choice[c] == crossing[c]->pieces.size()) choice[c++] = 0;
      if (c == crossing.size()) return std::nullopt;
    }
  }

  // Whether to report the complement of `in_subset` (moving with `twist`):
  // the side without the stationary parts is reported, else the side
  // without the base (the one part with the most contacts), else the
  // smaller side, else the side that rises (see rises).
  bool report_complement(const std::vector<bool>& in_subset, std::size_t subset_size, const Vector& twist) const {
    if (!options_.stationary.empty())
      return std::any_of(options_.stationary.begin(), options_.stationary.end(),
                         [&](std::size_t p) { return in_subset[bodies_.body_of_part.at(p)]; });
    if (base_) return in_subset[bodies_.body_of_part[*base_]];
    if (2 * subset_size != body_count()) return 2 * subset_size > body_count();
    return !rises(twist);
  }

  // The last nonzero translation component (z in space: up) is positive,
  // or without translation the last nonzero rotation component.
  bool rises(const Vector& twist) const {
    const auto last_nonzero = [](auto begin, auto end) {
      for (auto it = end; it != begin;)
        if (!(--it)->is_zero()) return it->sign() > 0 ? 1 : -1;
      return 0;
    };
    const auto rotation = twist.begin() + space_.ambient;
    const int translation = last_nonzero(twist.begin(), rotation);
    return (translation != 0 ? translation : last_nonzero(rotation, twist.end())) > 0;
  }

  // The twist to report for the bodies `moving` against the rest: central
  // and simple (central_twist.h) over the rows of each pair across the cut,
  // from the piece of its cone that holds `twist`. A translation stays one.
  Vector central(const std::vector<bool>& moving, const Vector& twist) const {
    const std::size_t ambient = static_cast<std::size_t>(space_.ambient);
    const bool translation =
        std::all_of(twist.begin() + space_.ambient, twist.end(), [](const Rational& x) { return x.is_zero(); });
    const std::size_t d = translation ? ambient : twist.size();
    Matrix rows;
    for (const PairCone& cone : cones_) {
      if (moving[cone.first] == moving[cone.second]) continue;
      const bool first_moves = moving[cone.first];
      const auto holds = [&](const Matrix& piece) {
        return std::all_of(piece.begin(), piece.end(),
                           [&](const Vector& g) { return dot(g, twist).sign() * (first_moves ? 1 : -1) >= 0; });
      };
      const auto piece = std::find_if(cone.pieces.begin(), cone.pieces.end(), holds);
      if (piece == cone.pieces.end()) throw std::logic_error("a separating twist outside a pair's cone");
      for (const Vector& g : *piece) {
        Vector row(g.begin(), g.begin() + static_cast<std::ptrdiff_t>(d));
        rows.push_back(first_moves ? row : -row);
      }
    }
    Vector out = central_twist(rows, Vector(twist.begin(), twist.begin() + static_cast<std::ptrdiff_t>(d)));
    out.resize(twist.size());  // a translation's rotation stays zero
    return out;
  }

  // Records body set `subset` moving with `twist` after an exact check;
  // false = stop searching. The side report_complement chooses is
  // reported, with its central twist.
  bool report(const std::vector<std::size_t>& subset, const Vector& twist) {
    std::vector<bool> in_subset(body_count(), false);
    for (std::size_t b : subset) in_subset[b] = true;
    std::vector<std::size_t> key;  // the side without body 0 names the partition
    for (std::size_t b = 0; b < body_count(); ++b)
      if (in_subset[b] != in_subset[0]) key.push_back(b);
    if (!seen_.insert(key).second) return options_.all;
    const Vector simple = central(in_subset, twist);
    const bool flip = report_complement(in_subset, subset.size(), simple);
    Separation separation;
    for (std::size_t b = 0; b < body_count(); ++b)
      if (in_subset[b] != flip)
        separation.subset.insert(separation.subset.end(), bodies_.members[b].begin(), bodies_.members[b].end());
    std::sort(separation.subset.begin(), separation.subset.end());
    separation.twist = flip ? -simple : simple;
    const VerifyResult check = verify_separation(assembly_, space_, separation.subset, separation.twist);
    if (!check.valid) throw std::logic_error("a reported separation fails verification");
    result_.separations.push_back(std::move(separation));
    return options_.all;
  }

  const ContactSet& assembly_;
  PartitionSettings options_;
  std::chrono::steady_clock::time_point start_;
  MotionSpace space_;
  Bodies bodies_;
  std::vector<PairCone> cones_;
  std::vector<ChartPolytopeOwner> polytope_owners_;  // of the current chart's polytopes
  std::set<std::vector<std::size_t>> seen_;
  std::optional<std::size_t> base_;             // see report_complement
  PartitionResult prepared_;                    // the counts of the preparation; method: as asked
  std::optional<PartitionResult> translation_;  // the translation shortcut's decision, once made
  PartitionResult result_;
};

// auto: the two complete methods are good at different inputs (mcc when few
// sets of pair polytopes meet, sides when small sets of bodies lock each
// other), and which is which is not known in advance. So each runs in turn
// with a work budget that grows fourfold per round: abandoned runs cost less
// than 7 times the work of the faster method (docs/method.md §6b), and
// budgets are counts, so the answer and the reported separation are the same
// on every machine. sides goes first: its work per LP is the smaller.
//
// sides is not restarted each round: when it has spent a round's budget, the
// round's mcc run decides or the next round begins with sides going on where
// it stands (its search is the same whatever the budget, which only says
// where it stops). mcc restarts each round. On two threads mcc runs beside
// sides, on a copy of the engine, and the rounds keep what the sequential
// order would: sides' answer if it decided within the round's budget (mcc is
// then cancelled), else mcc's. So the result does not depend on the threads.
class AutomaticPartition {
 public:
  AutomaticPartition(Engine& engine, std::size_t first_budget, std::size_t threads)
      : sides_(with_translation_decided(engine)), mcc_(engine), budget_(first_budget), side_by_side_(threads >= 2) {
    if (side_by_side_) mcc_.without_progress();  // one thread reports progress
  }

  PartitionResult run() {
    if (side_by_side_) start_mcc();
    std::optional<PartitionResult> decided;
    try {
      decided = sides_.run(PartitionMethod::sides, budget_, nullptr, [this] { return next_round(); });
    } catch (const LpBudgetExhausted&) {
      // mcc decided (or failed) in a round: sides was stopped.
      abandon(budget_);
    } catch (...) {
      stop_mcc();
      throw;
    }
    stop_mcc();
    if (!decided && mcc_error_) std::rethrow_exception(mcc_error_);
    if (!decided) decided = std::move(mcc_result_);
    decided->stats.abandoned_attempts += abandoned_.abandoned_attempts;
    decided->stats.abandoned_work += abandoned_.abandoned_work;
    return std::move(*decided);
  }

 private:
  static Engine& with_translation_decided(Engine& engine) {
    engine.decide_translation();  // once, before the copy
    return engine;
  }

  void abandon(std::size_t budget) {
    ++abandoned_.abandoned_attempts;
    abandoned_.abandoned_work += budget;
  }

  // The mcc run of the round, or nullopt if it ran out (errors are kept).
  std::optional<PartitionResult> attempt_mcc(const std::atomic<bool>* cancelled) {
    try {
      return mcc_.run(PartitionMethod::mcc, budget_, cancelled);
    } catch (const LpBudgetExhausted&) {
      return std::nullopt;
    } catch (...) {
      mcc_error_ = std::current_exception();
      return std::nullopt;
    }
  }

  void start_mcc() {
    cancel_mcc_ = false;
    mcc_thread_ = std::thread([this] { mcc_round_ = attempt_mcc(&cancel_mcc_); });
  }

  void stop_mcc() {
    if (!mcc_thread_.joinable()) return;
    cancel_mcc_ = true;  // its outcome no longer matters
    mcc_thread_.join();
  }

  // sides has spent the round's budget: the round's mcc run decides (sides
  // then stops: nullopt), or the next round's budget lets sides go on.
  std::optional<std::size_t> next_round() {
    std::optional<PartitionResult> mcc;
    if (side_by_side_) {
      mcc_thread_.join();
      mcc = std::move(mcc_round_);
    } else {
      mcc = attempt_mcc(nullptr);
    }
    if (mcc || mcc_error_) {
      mcc_result_ = std::move(mcc);
      return std::nullopt;
    }
    abandon(budget_);
    budget_ *= 4;
    if (side_by_side_) start_mcc();
    return budget_;
  }

  Engine& sides_;
  Engine mcc_;  // a copy, so that it runs while sides stands paused (or beside it)
  std::size_t budget_;
  bool side_by_side_;
  std::thread mcc_thread_;
  std::atomic<bool> cancel_mcc_{false};
  std::optional<PartitionResult> mcc_round_;  // written by the mcc thread, read after join
  std::optional<PartitionResult> mcc_result_;
  std::exception_ptr mcc_error_;
  PartitionStats abandoned_;
};

std::size_t auto_threads(std::size_t requested) {
  if (requested != 0) return requested;
  return std::thread::hardware_concurrency() >= 2 ? 2 : 1;
}

}  // namespace

PartitionResult partition(const ContactSet& assembly, const PartitionOptions& options) {
  return partition(assembly, PartitionSettings{options, PartitionTuning{}});
}

PartitionResult partition(const ContactSet& assembly, const PartitionSettings& options) {
  Engine engine(assembly, options);
  if (options.method != PartitionMethod::automatic) return engine.run(options.method, options.lp_budget);
  if (engine.clearly_for_sides(options.auto_sides_alone_pairs)) return engine.run(PartitionMethod::sides, std::nullopt);
  return AutomaticPartition(engine, std::max<std::size_t>(options.first_auto_budget, 1), auto_threads(options.threads))
      .run();
}

const char* to_string(PartitionMethod method) {
  switch (method) {
    case PartitionMethod::mcc:
      return "mcc";
    case PartitionMethod::subsets:
      return "subsets";
    case PartitionMethod::sides:
      return "sides";
    case PartitionMethod::automatic:
      return "auto";
  }
  return "?";
}

const char* to_string(Shortcut shortcut) {
  switch (shortcut) {
    case Shortcut::none:
      return "none";
    case Shortcut::disconnected:
      return "disconnected";
    case Shortcut::every_body_locked:
      return "every_body_locked";
    case Shortcut::translation_separates:
      return "translation_separates";
  }
  return "?";
}

std::optional<PartitionMethod> parse_partition_method(const std::string& name) {
  for (PartitionMethod m :
       {PartitionMethod::mcc, PartitionMethod::subsets, PartitionMethod::sides, PartitionMethod::automatic})
    if (name == to_string(m)) return m;
  return std::nullopt;
}

}  // namespace interlock

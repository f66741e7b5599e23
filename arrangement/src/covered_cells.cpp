#include "interlock/arrangement/covered_cells.h"

#include <algorithm>
#include <chrono>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "distinct_polytopes.h"
#include "index_set.h"
#include "interlock/lp/certificate.h"
#include "interlock/lp/filtered_lexmin.h"
#include "interlock/lp/lexmin.h"

namespace interlock {
namespace {

void check_dimensions(const CoveredCellsProblem& problem) {
  const std::size_t d = problem.dimension;
  if (d == 0) throw std::invalid_argument("dimension must be at least 1");
  if (d > kMaxCoveredCellsDimension)
    throw std::invalid_argument("dimension " + std::to_string(d) + " is above " +
                                std::to_string(kMaxCoveredCellsDimension) +
                                ", the largest the exact search accepts (the domain's bounding box alone takes 2 d "
                                "exact LPs, each growing like d^3)");
  for (std::size_t i = 0; i < problem.domain.size(); ++i)
    if (problem.domain[i].a.size() != d)
      throw std::invalid_argument("domain halfspace " + std::to_string(i) + " has the wrong dimension");
  for (std::size_t r = 0; r < problem.polytopes.size(); ++r)
    for (std::size_t i = 0; i < problem.polytopes[r].size(); ++i)
      if (problem.polytopes[r][i].a.size() != d)
        throw std::invalid_argument("polytope " + std::to_string(r) + " halfspace " + std::to_string(i) +
                                    " has the wrong dimension");
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// LpState is LexSimplex (exact only) or FilteredLexSimplex (doubles,
// certified exactly); both give the same points and statuses.
template <class LpState>
class CoverSearch {
 public:
  CoverSearch(const CoveredCellsProblem& problem, const std::function<Visit(const CoveringSet&)>& on_new_cover,
              const CoveredCellsOptions& options)
      : problem_(problem), on_new_cover_(on_new_cover), options_(options) {}

  CoveredCellsStats run() {
    const std::optional<Box> box = bounding_box(problem_.domain, problem_.dimension);
    if (!box) return stats_;
    polytopes_ = distinct_polytopes(problem_, *box);
    distinct_of_.assign(problem_.polytopes.size(), kEmpty);
    for (const std::size_t original : polytopes_.universal) distinct_of_[original] = kUniversal;
    for (std::size_t r = 0; r < polytopes_.members.size(); ++r)
      for (const std::size_t original : polytopes_.members[r]) distinct_of_[original] = r;
    table_ = problem_.domain;
    domain_range_ = {0, table_.size()};
    for (const std::vector<Halfspace>& polytope : polytopes_.rows) {
      const std::size_t begin = table_.size();
      table_.insert(table_.end(), polytope.begin(), polytope.end());
      polytope_ranges_.emplace_back(begin, table_.size());
    }
    const auto start = std::chrono::steady_clock::now();
    const LpState root(start_at_lexmin(table_, domain_range_, *box));
    stats_.lp_seconds += seconds_since(start);
    ++stats_.lps;
    stats_.pivots += root.pivots();
    ++stats_.candidates;
    const std::size_t k = polytopes_.rows.size();
    if (!may_matter(IndexSet(k, true)) || !record(root)) return stats_;
    solve_singletons(root);
    build_intersection_graph();
    std::vector<std::size_t> chosen;
    IndexSet nonempty(k, false);
    for (std::size_t s = 0; s < k; ++s)
      if (singletons_[s]) nonempty.insert(s);
    descend(root, chosen, nonempty);
    return stats_;
  }

 private:
  void solve_singletons(const LpState& root) {
    for (std::size_t s = 0; s < polytopes_.rows.size(); ++s) {
      if (contains(root, s)) {
        singletons_.push_back(root);
        continue;
      }
      LpState state = root;
      if (solve(state, active_ranges({s})).status == LpStatus::optimal) {
        singletons_.push_back(std::move(state));
      } else {
        ++stats_.empty;
        singletons_.emplace_back();
      }
    }
  }

  // neighbours_[r] holds s when P_r and P_s meet inside the domain (r itself included).
  // A pair meets for certain when some singleton's lexmin lies in both (each
  // lies in its own polytope); only the other pairs need an LP.
  void build_intersection_graph() {
    const std::size_t k = polytopes_.rows.size();
    std::vector<IndexSet> witnesses(k, IndexSet(k, false));
    for (std::size_t w = 0; w < k; ++w) {
      if (!singletons_[w]) continue;
      check_budget();
      for (std::size_t r = 0; r < k; ++r)
        if (singletons_[r] && (r == w || contains(*singletons_[w], r))) witnesses[r].insert(w);
    }
    neighbours_.assign(k, IndexSet(k, false));
    for (std::size_t r = 0; r < k; ++r) {
      if (!singletons_[r]) continue;
      neighbours_[r].insert(r);
      for (std::size_t s = r + 1; s < k; ++s) {
        if (!singletons_[s]) continue;
        bool meet = witnesses[r].intersects(witnesses[s]);
        if (!meet) {
          LpState state = *singletons_[r];
          ++stats_.pair_lps;
          meet = solve(state, active_ranges({r, s})).status == LpStatus::optimal;
        }
        if (meet) {
          neighbours_[r].insert(s);
          neighbours_[s].insert(r);
          ++stats_.meeting_pairs;
        }
      }
    }
  }

  // The original polytopes that could cover a point meeting every member of
  // a set whose common neighbours are `candidates`, for may_matter.
  bool may_matter(const IndexSet& candidates) {
    if (!options_.may_matter) return true;
    if (options_.may_matter(possible_cover(candidates))) return true;
    ++stats_.pruned;
    return false;
  }

  std::vector<std::size_t> possible_cover(const IndexSet& candidates) const {
    std::vector<std::size_t> possible = polytopes_.universal;
    candidates.for_each([&](std::size_t r) {
      possible.insert(possible.end(), polytopes_.members[r].begin(), polytopes_.members[r].end());
    });
    std::sort(possible.begin(), possible.end());
    return possible;
  }

  // Whether must_contain_one_of rules out the part of the search below
  // `chosen` (whose lexmin is `state`, whose candidates are `candidates`):
  // it offers sets, and none meets the intersection of `chosen`.
  bool ruled_out(const LpState& state, const std::vector<std::size_t>& chosen, const IndexSet& candidates) {
    if (!options_.must_contain_one_of || chosen.size() == problem_.dimension) return false;
    const auto alternatives = options_.must_contain_one_of(possible_cover(candidates));
    if (!alternatives) return false;
    // One level above the leaves only the children's LPs could be skipped:
    // tried when they outnumber the sets' LPs fourfold (ti_plate, rigid: 16%
    // faster than trying always).
    if (chosen.size() + 1 == problem_.dimension && candidates.count_above(chosen.back()) <= 4 * alternatives->size())
      return false;
    for (const std::vector<std::size_t>& alternative : *alternatives) {
      std::vector<std::size_t> needed = chosen;
      bool reachable = true;
      for (const std::size_t original : alternative) {
        const std::size_t r = distinct_of_.at(original);
        if (r == kUniversal) continue;
        reachable = reachable && r != kEmpty && candidates.contains(r);
        if (!reachable) break;
        needed.push_back(r);
      }
      if (!reachable) continue;
      std::sort(needed.begin(), needed.end());
      needed.erase(std::unique(needed.begin(), needed.end()), needed.end());
      LpState trial = state;
      ++stats_.alternative_lps;
      if (solve(trial, active_ranges(needed)).status == LpStatus::optimal) return false;
    }
    ++stats_.pruned;
    return true;
  }

  // Children of `chosen` are the later polytopes in `common`, a superset of
  // those meeting the intersection of its members. All children are solved
  // before any is descended into: an empty child leaves `common`, which then
  // bounds the covers below every sibling (and their children's candidates)
  // more tightly than the pairwise graph does. Returns false when the
  // callback asked to stop.
  bool descend(const LpState& parent, std::vector<std::size_t>& chosen, IndexSet common) {
    if (chosen.size() == problem_.dimension) return true;
    struct Child {
      std::size_t index;
      std::optional<LpState> state;  // nullopt: the parent's point, inherited with no LP
      std::size_t removals_seen;     // `removals` when may_matter last accepted the child
    };
    std::vector<Child> children;
    std::size_t removals = 0;
    const std::size_t first = chosen.empty() ? 0 : chosen.back() + 1;
    for (std::size_t s = first; s < polytopes_.rows.size(); ++s) {
      if (!common.contains(s) || !may_matter(common & neighbours_[s])) continue;
      ++stats_.candidates;
      chosen.push_back(s);
      if (chosen.size() == 1) {
        children.push_back({s, singletons_[s], removals});
      } else if (contains(parent, s)) {
        children.push_back({s, std::nullopt, removals});
      } else {
        LpState child = parent;
        if (solve(child, active_ranges(chosen)).status == LpStatus::infeasible) {
          ++stats_.empty;
          common.erase(s);
          ++removals;
        } else {
          children.push_back({s, std::move(child), removals});
        }
      }
      if (common.contains(s)) count_meeting(chosen);
      chosen.pop_back();
    }
    for (const Child& child : children) {
      const IndexSet child_common = common & neighbours_[child.index];
      if (child.removals_seen != removals && !may_matter(child_common)) continue;
      chosen.push_back(child.index);
      const LpState& state = child.state ? *child.state : parent;
      const bool keep_going = ruled_out(state, chosen, child_common) ||
                              ((!child.state || record(state)) && descend(state, chosen, child_common));
      chosen.pop_back();
      if (!keep_going) return false;
    }
    return true;
  }

  void count_meeting(const std::vector<std::size_t>& chosen) {
    if (stats_.meeting_sets.size() <= chosen.size()) stats_.meeting_sets.resize(chosen.size() + 1, 0);
    ++stats_.meeting_sets[chosen.size()];
  }

  std::vector<RowRange> active_ranges(const std::vector<std::size_t>& chosen) const {
    std::vector<RowRange> active = {domain_range_};
    for (std::size_t r : chosen) active.push_back(polytope_ranges_[r]);
    return active;
  }

  LexminResult solve(LpState& state, const std::vector<RowRange>& active) {
    const std::size_t before = state.pivots();
    if ((options_.lp_budget && work(stats_) >= *options_.lp_budget) || cancelled()) throw LpBudgetExhausted(stats_);
    const auto start = std::chrono::steady_clock::now();
    LexminResult result;
    if constexpr (std::is_same_v<LpState, FilteredLexSimplex>) {
      const std::size_t certified = state.certified(), fallbacks = state.fallbacks();
      result = state.solve(active);
      stats_.float_certified += state.certified() - certified;
      stats_.float_fallbacks += state.fallbacks() - fallbacks;
    } else {
      result = state.solve(active);
    }
    stats_.lp_seconds += seconds_since(start);
    ++stats_.lps;
    stats_.pivots += state.pivots() - before;
    if (options_.corrupt_answers_for_testing && result.status == LpStatus::optimal) result.point[0] += Rational(1, 7);
    if (options_.check_certificates) {
      const CertificateCheck check = check_lexmin(table_, active, result);
      if (!check) throw std::logic_error("lexicographic LP certificate failed: " + check.reason);
    }
    return result;
  }

  // Whether polytope r contains the state's point (exact, filtered).
  bool contains(const LpState& state, std::size_t r) {
    ++stats_.containment_checks;
    return state.filter().all_contain(polytope_ranges_[r].first, polytope_ranges_[r].second, state.point(),
                                      state.approximate_point());
  }

  void check_budget() const {
    if ((options_.lp_budget && work(stats_) > *options_.lp_budget) || cancelled()) throw LpBudgetExhausted(stats_);
  }

  bool cancelled() const { return options_.cancelled && options_.cancelled->load(std::memory_order_relaxed); }

  // Reports the covering set of the state's point if it is new; false = stop.
  bool record(const LpState& state) {
    check_budget();
    std::vector<std::size_t> distinct_cover;
    for (std::size_t r = 0; r < polytopes_.rows.size(); ++r)
      if (contains(state, r)) distinct_cover.push_back(r);
    if (!seen_.insert(distinct_cover).second) return true;
    ++stats_.covering_sets;
    CoveringSet set;
    set.cover = polytopes_.universal;
    for (std::size_t r : distinct_cover)
      set.cover.insert(set.cover.end(), polytopes_.members[r].begin(), polytopes_.members[r].end());
    std::sort(set.cover.begin(), set.cover.end());
    set.point = state.point();
    return on_new_cover_(set) == Visit::proceed;
  }

  const CoveredCellsProblem& problem_;
  const std::function<Visit(const CoveringSet&)>& on_new_cover_;
  CoveredCellsOptions options_;
  DistinctPolytopes polytopes_;
  static constexpr std::size_t kUniversal = static_cast<std::size_t>(-1), kEmpty = kUniversal - 1;
  std::vector<std::size_t> distinct_of_;  // per original polytope: its distinct one, kUniversal or kEmpty
  std::vector<Halfspace> table_;
  RowRange domain_range_;
  std::vector<RowRange> polytope_ranges_;
  std::vector<std::optional<LpState>> singletons_;  // lexmin of each polytope alone (nullopt: empty)
  std::vector<IndexSet> neighbours_;
  std::set<std::vector<std::size_t>> seen_;
  CoveredCellsStats stats_;
};

}  // namespace

bool polytope_contains(const CoveredCellsProblem& problem, std::size_t index, const Vector& x) {
  return contains_all(problem.polytopes[index], x);
}

CoveredCellsStats stream_covering_sets(const CoveredCellsProblem& problem,
                                       const std::function<Visit(const CoveringSet&)>& on_new_cover,
                                       const CoveredCellsOptions& options) {
  check_dimensions(problem);
  if (options.float_lp) return CoverSearch<FilteredLexSimplex>(problem, on_new_cover, options).run();
  return CoverSearch<LexSimplex>(problem, on_new_cover, options).run();
}

std::vector<CoveringSet> keep_maximal(std::vector<CoveringSet> sets) {
  std::sort(sets.begin(), sets.end(), [](const CoveringSet& a, const CoveringSet& b) { return a.cover < b.cover; });
  std::vector<CoveringSet> maximal;
  for (std::size_t i = 0; i < sets.size(); ++i) {
    bool dominated = false;
    for (std::size_t j = 0; j < sets.size() && !dominated; ++j)
      dominated = j != i && sets[j].cover.size() > sets[i].cover.size() &&
                  std::includes(sets[j].cover.begin(), sets[j].cover.end(), sets[i].cover.begin(), sets[i].cover.end());
    if (!dominated) maximal.push_back(sets[i]);
  }
  return maximal;
}

CoveredCellsResult maximal_covering_sets(const CoveredCellsProblem& problem, const CoveredCellsOptions& options) {
  std::vector<CoveringSet> found;
  CoveredCellsResult result;
  result.stats = stream_covering_sets(
      problem,
      [&found](const CoveringSet& set) {
        found.push_back(set);
        return Visit::proceed;
      },
      options);
  result.maximal = keep_maximal(std::move(found));
  return result;
}

}  // namespace interlock

// Maximally covered cells of an arrangement of convex polytopes in R^d.
//
// Input: convex polytopes P_0..P_{K-1} (H-representations) and a bounded
// convex domain F, any d >= 1. The covering set of x in F is
// { r : x in P_r }. Output: every covering set that is maximal under
// inclusion, each with a point of F that lies in exactly those polytopes.
//
// Method (complete without general position): polytopes with equal rows
// (after scaling and dropping rows that hold on the domain's bounding box)
// are searched as one, and polytopes containing the whole domain are in
// every cover without search. Then, for every set R of at most d
// polytopes (the empty set included), the lexicographic minimum of
// F ∩ (∩_{r in R} P_r). Every maximal covering set T is the covering set of
// lexmin(F ∩ ∩_T P_r), and that vertex is certified by a basis of at most d
// rows whose owners form such an R. First the pairwise intersection graph of
// the polytopes is computed (one LP per pair at most); then the sets R are
// walked depth-first in increasing index order over its cliques only (a set
// whose members do not all meet pairwise has an empty intersection), empty
// intersections prune their supersets, and a child whose polytope already
// contains the parent's point inherits it with no LP. A node solves all its
// children before descending, so that an empty child is dropped from what
// its siblings' subtrees may meet. Callers that want only some covers can
// prune with may_matter and must_contain_one_of (CoveredCellsOptions).
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "interlock/lp/halfspace.h"

namespace interlock {

struct CoveredCellsProblem {
  std::size_t dimension = 0;
  std::vector<Halfspace> domain;                  // must describe a bounded set
  std::vector<std::vector<Halfspace>> polytopes;  // may be empty, lower-dimensional, repeated
};

struct CoveringSet {
  std::vector<std::size_t> cover;  // sorted polytope indices containing point
  Vector point;                    // in the domain; a lexicographic-minimal vertex
};

struct CoveredCellsStats {
  std::size_t candidates = 0;     // sets R of distinct polytopes visited (each yields a point or is empty)
  std::size_t lps = 0;            // lexicographic LPs solved (children inheriting a point need none)
  std::size_t pivots = 0;         // dual simplex pivots over all LPs
  std::size_t empty = 0;          // sets R whose intersection is empty (subtree pruned)
  std::size_t pair_lps = 0;       // LPs of the pairwise intersection graph (included in lps)
  std::size_t meeting_pairs = 0;  // edges of that graph: pairs of distinct polytopes that meet
  // meeting_sets[k]: visited sets of k distinct polytopes (of those not
  // containing the whole domain) that meet inside it; index 0 unused. Without
  // may_matter and a budget, that is every such set with k <= d.
  std::vector<std::size_t> meeting_sets;
  std::size_t pruned = 0;              // subtrees skipped because may_matter said no (or must_contain_one_of ruled out)
  std::size_t alternative_lps = 0;     // LPs of must_contain_one_of's sets (included in lps)
  std::size_t covering_sets = 0;       // distinct covering sets met at candidate points
  std::size_t float_certified = 0;     // LPs answered in doubles and certified exactly (float_lp)
  std::size_t float_fallbacks = 0;     // LPs whose double answer failed its certificate: solved exactly
  std::size_t containment_checks = 0;  // point-in-polytope tests (witnesses, covers, inherited points)
  double lp_seconds = 0;               // wall time inside the LPs of the search (root included)
};

// The search's work in LP equivalents, what lp_budget limits: its LPs plus
// one per kChecksPerLp point-in-polytope tests (on the bunny's 2520 chart
// polytopes the witness tests cost more than the LPs; measured ratio about
// 40 tests per LP there).
inline constexpr std::size_t kChecksPerLp = 32;
inline std::size_t work(const CoveredCellsStats& stats) { return stats.lps + stats.containment_checks / kChecksPerLp; }

enum class Visit { proceed, stop };

struct CoveredCellsOptions {
  // Solve each LP in doubles and certify the answer exactly, falling back to
  // the exact solver when the certificate fails (lp/filtered_lexmin.h); false:
  // exact solver only. The answers are the same either way.
  bool float_lp = true;
  // Re-verify every LP answer with check_lexmin (certificate.h); a failure
  // throws std::logic_error. Costs about as much again as the LPs.
  bool check_certificates = false;
  // Tests only: move each optimal point before it is checked, so that the
  // failure path of check_certificates (an internal error) can be exercised.
  bool corrupt_answers_for_testing = false;
  // Optional pruning for callers that want only some covers (a decision).
  // Called with a superset of every cover the search could still meet below
  // the current set R (the polytopes meeting every member of R, sorted); if
  // it returns false that part of the search is skipped. Only covers the
  // predicate accepts are then guaranteed to be found.
  std::function<bool(const std::vector<std::size_t>& possible_cover)> may_matter;
  // Optional, a stronger test where may_matter said yes: sets of polytopes
  // such that every cover that matters below the current set R contains one
  // of them whole (nullopt: no such sets to offer). The search then skips
  // that part unless one of them meets the intersection of R (an LP each;
  // a set with a member outside possible_cover needs none).
  std::function<std::optional<std::vector<std::vector<std::size_t>>>(const std::vector<std::size_t>& possible_cover)>
      must_contain_one_of;
  // Give up (throw LpBudgetExhausted) rather than let work(stats) pass
  // lp_budget; none: no limit. A count, not a time, so that what finishes is
  // the same on every machine.
  std::optional<std::size_t> lp_budget;
  // Another thread sets it to stop this search, which then throws
  // LpBudgetExhausted at its next LP or budget check.
  const std::atomic<bool>* cancelled = nullptr;
};

// Thrown when a search would exceed its LP budget; `stats` holds what the
// search had counted (for stream_covering_sets; empty from other searches).
struct LpBudgetExhausted : std::runtime_error {
  explicit LpBudgetExhausted(CoveredCellsStats partial = {})
      : std::runtime_error("LP budget exhausted"), stats(std::move(partial)) {}
  CoveredCellsStats stats;
};

// The largest dimension d searched: the set-up alone (the domain's bounding
// box, 2 d exact LPs) takes about 2 s at d = 50 on a simplex and grows like
// d^4, so larger inputs are refused rather than left running for minutes.
inline constexpr std::size_t kMaxCoveredCellsDimension = 50;

// Calls `on_new_cover` once per distinct covering set met at a candidate
// point, in discovery order (maximal or not). Stops early when it returns
// Visit::stop. Throws std::invalid_argument for malformed input (wrong sizes,
// d > kMaxCoveredCellsDimension, unbounded domain). An empty domain yields
// no calls.
CoveredCellsStats stream_covering_sets(const CoveredCellsProblem& problem,
                                       const std::function<Visit(const CoveringSet&)>& on_new_cover,
                                       const CoveredCellsOptions& options = {});

struct CoveredCellsResult {
  std::vector<CoveringSet> maximal;  // sorted by cover; empty iff the domain is empty
  CoveredCellsStats stats;
};

CoveredCellsResult maximal_covering_sets(const CoveredCellsProblem& problem, const CoveredCellsOptions& options = {});

// Keeps the sets that no other set strictly contains; input and output sorted by cover.
std::vector<CoveringSet> keep_maximal(std::vector<CoveringSet> sets);

// Membership of x in polytope `index` of the problem, exactly.
bool polytope_contains(const CoveredCellsProblem& problem, std::size_t index, const Vector& x);

}  // namespace interlock

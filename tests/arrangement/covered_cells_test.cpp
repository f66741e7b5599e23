#include "interlock/arrangement/covered_cells.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <random>

#include "interlock/lp/cgal_lp.h"

namespace interlock {
namespace {

using Covers = std::vector<std::vector<std::size_t>>;

std::vector<Halfspace> box(std::size_t d, long lo, long hi) {
  std::vector<Halfspace> rows;
  for (std::size_t l = 0; l < d; ++l) {
    Vector up(d), down(d);
    up[l] = 1;
    down[l] = -1;
    rows.push_back(Halfspace{up, Rational(hi)});
    rows.push_back(Halfspace{down, Rational(-lo)});
  }
  return rows;
}

Covers covers_of(const CoveredCellsResult& result) {
  Covers covers;
  for (const CoveringSet& set : result.maximal) covers.push_back(set.cover);
  return covers;
}

// Every reported point is in the domain and in exactly the polytopes named.
void expect_points_match_covers(const CoveredCellsProblem& problem, const CoveredCellsResult& result) {
  for (const CoveringSet& set : result.maximal) {
    EXPECT_TRUE(contains_all(problem.domain, set.point));
    std::vector<std::size_t> actual;
    for (std::size_t r = 0; r < problem.polytopes.size(); ++r)
      if (contains_all(problem.polytopes[r], set.point)) actual.push_back(r);
    EXPECT_EQ(actual, set.cover);
  }
}

// Reference: the inclusion-maximal subsets S whose intersection with the
// domain is nonempty (one CGAL LP per subset) are the maximal covering sets.
Covers brute_force_maximal(const CoveredCellsProblem& problem) {
  const std::size_t k = problem.polytopes.size();
  std::vector<std::vector<std::size_t>> feasible;
  for (unsigned long mask = 0; mask < (1ul << k); ++mask) {
    std::vector<Halfspace> rows = problem.domain;
    std::vector<std::size_t> subset;
    for (std::size_t r = 0; r < k; ++r)
      if (mask & (1ul << r)) {
        subset.push_back(r);
        rows.insert(rows.end(), problem.polytopes[r].begin(), problem.polytopes[r].end());
      }
    if (cgal_minimize(rows, problem.dimension, Vector(problem.dimension)).status !=
        LinearProgramResult::Status::infeasible)
      feasible.push_back(subset);
  }
  std::vector<CoveringSet> sets;
  for (const auto& s : feasible) sets.push_back(CoveringSet{s, {}});
  Covers covers;
  for (const CoveringSet& set : keep_maximal(sets)) covers.push_back(set.cover);
  return covers;
}

TEST(CoveredCells, OneDimensionalIntervals) {
  // Domain [0, 10]; intervals [1,4], [3,6], [5,9], [6,6]: maximal covers {0,1}, {1,2,3}.
  CoveredCellsProblem p;
  p.dimension = 1;
  p.domain = box(1, 0, 10);
  p.polytopes = {box(1, 1, 4), box(1, 3, 6), box(1, 5, 9), box(1, 6, 6)};
  const CoveredCellsResult r = maximal_covering_sets(p);
  EXPECT_EQ(covers_of(r), (Covers{{0, 1}, {1, 2, 3}}));
  expect_points_match_covers(p, r);
}

TEST(CoveredCells, NoPolytopeMeetsTheDomain) {
  CoveredCellsProblem p;
  p.dimension = 2;
  p.domain = box(2, 0, 1);
  p.polytopes = {box(2, 5, 6), {Halfspace{Vector{Rational(0), Rational(0)}, Rational(-1)}}};  // outside; empty
  const CoveredCellsResult r = maximal_covering_sets(p);
  EXPECT_EQ(covers_of(r), (Covers{{}}));
}

TEST(CoveredCells, EmptyDomainHasNoCells) {
  CoveredCellsProblem p;
  p.dimension = 2;
  p.domain = box(2, 1, 0);
  p.polytopes = {box(2, 0, 1)};
  EXPECT_TRUE(maximal_covering_sets(p).maximal.empty());
}

TEST(CoveredCells, UnboundedDomainAndBadSizesAreErrors) {
  CoveredCellsProblem p;
  p.dimension = 2;
  p.domain = {Halfspace{Vector{Rational(1), Rational(0)}, Rational(1)}};
  EXPECT_THROW(maximal_covering_sets(p), std::invalid_argument);
  p.domain = box(2, 0, 1);
  p.polytopes = {box(3, 0, 1)};
  EXPECT_THROW(maximal_covering_sets(p), std::invalid_argument);
}

// Above the limit the search is refused at once, naming the limit; at the
// limit the input is checked further (here: a wrong size) instead.
TEST(CoveredCells, DimensionsAboveTheLimitAreRefused) {
  const std::size_t d = kMaxCoveredCellsDimension;
  CoveredCellsProblem p;
  p.dimension = d + 1;
  p.domain = box(d + 1, 0, 1);
  try {
    maximal_covering_sets(p);
    ADD_FAILURE() << "dimension " << d + 1 << " was searched";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("dimension " + std::to_string(d + 1) + " is above " + std::to_string(d)),
              std::string::npos)
        << e.what();
  }
  p.dimension = d;
  p.domain = box(d + 1, 0, 1);
  try {
    maximal_covering_sets(p);
    ADD_FAILURE() << "a domain of the wrong size was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("wrong dimension"), std::string::npos) << e.what();
  }
}

TEST(CoveredCells, CoincidentNestedAndLowerDimensional3D) {
  CoveredCellsProblem p;
  p.dimension = 3;
  p.domain = box(3, -2, 2);
  p.polytopes = {box(3, 0, 1), box(3, 0, 1), box(3, 0, 1), box(3, 1, 2)};
  // A flat square on the face x2 = 1 shared by the cubes.
  std::vector<Halfspace> flat = box(3, 0, 1);
  flat[4] = Halfspace{Vector{Rational(0), Rational(0), Rational(1)}, Rational(1)};
  flat[5] = Halfspace{Vector{Rational(0), Rational(0), Rational(-1)}, Rational(-1)};
  p.polytopes.push_back(flat);
  const CoveredCellsResult r = maximal_covering_sets(p);
  // The corner (1,1,1) lies in all five.
  EXPECT_EQ(covers_of(r), (Covers{{0, 1, 2, 3, 4}}));
  expect_points_match_covers(p, r);
}

TEST(CoveredCells, StreamingStopsEarly) {
  CoveredCellsProblem p;
  p.dimension = 1;
  p.domain = box(1, 0, 10);
  p.polytopes = {box(1, 1, 2), box(1, 4, 5), box(1, 7, 8)};
  int calls = 0;
  stream_covering_sets(p, [&calls](const CoveringSet&) {
    ++calls;
    return calls == 2 ? Visit::stop : Visit::proceed;
  });
  EXPECT_EQ(calls, 2);
}

Halfspace row(long a0, long a1, long b) { return Halfspace{Vector{Rational(a0), Rational(a1)}, Rational(b)}; }

TEST(CoveredCells, CountsTheSetsThatMeet) {
  // A = [0,2]^2 and B = [1,3]^2 overlap; B and C = [3,4] x [0,1] touch at
  // (3, 1); A and C are apart; D = [0,1] x [3,4] touches B only at (1, 3).
  CoveredCellsProblem p;
  p.dimension = 2;
  p.domain = box(2, 0, 4);
  const auto rect = [](long x0, long x1, long y0, long y1) {
    return std::vector<Halfspace>{row(1, 0, x1), row(-1, 0, -x0), row(0, 1, y1), row(0, -1, -y0)};
  };
  p.polytopes = {rect(0, 2, 0, 2), rect(1, 3, 1, 3), rect(3, 4, 0, 1), rect(0, 1, 3, 4)};
  const CoveredCellsStats stats = stream_covering_sets(p, [](const CoveringSet&) { return Visit::proceed; });
  EXPECT_EQ(stats.meeting_pairs, 3u);  // AB, BC, BD
  EXPECT_EQ(stats.meeting_sets, (std::vector<std::size_t>{0, 4, 3}));
}

TEST(CoveredCells, LpBudgetThrowsWithWhatWasCounted) {
  CoveredCellsProblem p;
  p.dimension = 1;
  p.domain = box(1, 0, 10);
  p.polytopes = {box(1, 1, 2), box(1, 4, 5), box(1, 7, 8)};
  const auto proceed = [](const CoveringSet&) { return Visit::proceed; };
  const CoveredCellsStats full = stream_covering_sets(p, proceed);
  CoveredCellsOptions options;
  options.lp_budget = full.lps;
  EXPECT_EQ(stream_covering_sets(p, proceed, options).lps, full.lps);
  options.lp_budget = full.lps - 1;
  try {
    stream_covering_sets(p, proceed, options);
    ADD_FAILURE() << "no LpBudgetExhausted";
  } catch (const LpBudgetExhausted& e) {
    EXPECT_EQ(e.stats.lps, full.lps - 1);
  }
}

TEST(CoveredCells, CoincidentPolytopesAreSearchedOnce) {
  // Ten copies of one square, some written with scaled or repeated rows: one
  // distinct polytope, so one LP beyond the domain's.
  CoveredCellsProblem p;
  p.dimension = 2;
  p.domain = box(2, -5, 5);
  for (int i = 0; i < 10; ++i) {
    std::vector<Halfspace> square = box(2, 0, 1);
    if (i % 3 == 1)
      for (Halfspace& h : square) {
        for (Rational& x : h.a) x *= Rational(7, 2);
        h.b *= Rational(7, 2);
      }
    if (i % 3 == 2) square.push_back(square.front());
    p.polytopes.push_back(square);
  }
  CoveredCellsOptions options;
  options.check_certificates = true;
  const CoveredCellsResult r = maximal_covering_sets(p, options);
  ASSERT_EQ(r.maximal.size(), 1u);
  EXPECT_EQ(r.maximal[0].cover.size(), 10u);
  EXPECT_EQ(r.stats.lps, 2u);
  EXPECT_EQ(r.stats.candidates, 2u);
}

TEST(CoveredCells, PolytopesContainingTheDomainAreInEveryCover) {
  CoveredCellsProblem p;
  p.dimension = 2;
  p.domain = box(2, 0, 1);
  p.polytopes = {box(2, -1, 2), box(2, 1, 3), {}, box(2, 5, 6)};  // around, corner-touching, everything, outside
  const CoveredCellsResult r = maximal_covering_sets(p);
  EXPECT_EQ(covers_of(r), (Covers{{0, 1, 2}}));
  expect_points_match_covers(p, r);
  EXPECT_EQ(r.maximal[0].point, (Vector{Rational(1), Rational(1)}));
}

// a . x <= b with coefficients drawn from `coef` and b half of one (rounded to an integer).
Halfspace random_halfspace(std::mt19937& rng, std::uniform_int_distribution<long>& coef, std::size_t d) {
  Halfspace h;
  for (std::size_t l = 0; l < d; ++l) h.a.emplace_back(coef(rng));
  h.b = coef(rng) / 2;
  return h;
}

// Random polytopes in d = 1, 3, 4 (d = 2 has its own Arrangement_2 check):
// the module equals brute-force subset enumeration, with all certificates checked.
TEST(CoveredCells, RandomAgainstBruteForce) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<long> coef(-3, 3);
  const std::size_t dims[] = {1, 3, 4};
  int instances = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const std::size_t d = dims[trial % 3];
    CoveredCellsProblem p;
    p.dimension = d;
    p.domain = box(d, -2, 2);
    const std::size_t k = 2 + static_cast<std::size_t>(trial % 5);
    for (std::size_t r = 0; r < k; ++r) {
      std::vector<Halfspace> poly;
      if (trial % 4 == 0 && r > 0 && coef(rng) > 0) {
        poly = p.polytopes[r - 1];  // coincident
      } else {
        const int rows = 1 + static_cast<int>(rng() % (d + 3));
        for (int i = 0; i < rows; ++i) {
          const Halfspace h = random_halfspace(rng, coef, d);
          poly.push_back(h);
          if (trial % 6 == 1 && i == 0) poly.push_back(Halfspace{-h.a, -h.b});  // a hyperplane: lower-dimensional
        }
      }
      p.polytopes.push_back(poly);
    }
    CoveredCellsOptions options;
    options.check_certificates = true;
    const CoveredCellsResult r = maximal_covering_sets(p, options);
    ASSERT_EQ(covers_of(r), brute_force_maximal(p)) << "trial " << trial;
    expect_points_match_covers(p, r);
    ++instances;
  }
  EXPECT_EQ(instances, 120);
}

// may_matter prunes with a bound on the covers below each set (the pairwise
// graph, tightened by the empty children of each node). With a monotone
// predicate ("the set includes one of a few required sets", as a separating
// blocking graph needs a whole cut) every maximal cover it accepts must still
// be found: checked against brute force on random polytopes in d = 2..4.
// Every other trial also offers the required sets to must_contain_one_of,
// whose LPs then prune where none of them meets the current intersection.
TEST(CoveredCells, MayMatterKeepsEveryAcceptedMaximalCover) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<long> coef(-3, 3);
  std::size_t pruned = 0, accepted = 0, alternative_lps = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const std::size_t d = 2 + static_cast<std::size_t>(trial % 3);
    CoveredCellsProblem p;
    p.dimension = d;
    p.domain = box(d, -2, 2);
    const std::size_t k = 5 + static_cast<std::size_t>(trial % 4);
    for (std::size_t r = 0; r < k; ++r) {
      std::vector<Halfspace> poly;
      const int rows = 1 + static_cast<int>(rng() % (d + 2));
      for (int i = 0; i < rows; ++i) poly.push_back(random_halfspace(rng, coef, d));
      p.polytopes.push_back(poly);
    }
    std::vector<std::vector<std::size_t>> required(1 + rng() % 3);
    for (std::vector<std::size_t>& set : required) {
      for (std::size_t r = 0; r < k; ++r)
        if (rng() % 3 == 0) set.push_back(r);
    }
    const auto accepts = [&required](const std::vector<std::size_t>& cover) {
      for (const std::vector<std::size_t>& set : required)
        if (std::includes(cover.begin(), cover.end(), set.begin(), set.end())) return true;
      return false;
    };
    CoveredCellsOptions options;
    options.check_certificates = true;
    options.may_matter = accepts;
    if (trial % 2 == 1)
      options.must_contain_one_of = [&required, &accepts](const std::vector<std::size_t>& possible) {
        EXPECT_TRUE(accepts(possible));  // asked only where may_matter said yes
        return std::optional<std::vector<std::vector<std::size_t>>>(required);
      };
    const CoveredCellsResult r = maximal_covering_sets(p, options);
    expect_points_match_covers(p, r);
    Covers found, expected;
    for (const std::vector<std::size_t>& cover : covers_of(r))
      if (accepts(cover)) found.push_back(cover);
    for (const std::vector<std::size_t>& cover : brute_force_maximal(p))
      if (accepts(cover)) expected.push_back(cover);
    ASSERT_EQ(found, expected) << "trial " << trial;
    pruned += r.stats.pruned;
    accepted += expected.size();
    alternative_lps += r.stats.alternative_lps;
  }
  EXPECT_GT(pruned, 0u);           // the predicate did cut the search
  EXPECT_GT(accepted, 0u);         // and some covers had to survive it
  EXPECT_GT(alternative_lps, 0u);  // the required sets were tried
}

}  // namespace
}  // namespace interlock

// The polytopes of a problem reduced to what the search must enumerate.
//
// Rows are scaled to primitive integers, rows that hold on the domain's
// bounding box are dropped (the domain rows are always active), and the rest
// sorted and deduplicated. Then polytopes with equal rows are one polytope
// for the search, and polytopes left with no rows contain the whole domain:
// they are in every cover and never change a lexicographic minimum. A
// polytope with a row 0 . x <= b, b < 0, is empty. None of this changes the
// candidate points: the lexmin of a set of polytopes depends only on the set
// of distinct non-universal polytopes in it.
#pragma once

#include <cstddef>
#include <vector>

#include "interlock/arrangement/covered_cells.h"
#include "interlock/lp/cgal_lp.h"

namespace interlock {

struct DistinctPolytopes {
  std::vector<std::vector<Halfspace>> rows;       // each distinct polytope the search enumerates
  std::vector<std::vector<std::size_t>> members;  // the original indices of each
  std::vector<std::size_t> universal;             // originals containing the whole domain
};

DistinctPolytopes distinct_polytopes(const CoveredCellsProblem& problem, const Box& domain_box);

}  // namespace interlock

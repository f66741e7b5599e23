// Exact lexicographic minimum of a polytope, by a lexicographic dual simplex
// that can be warm-started from any lexicographically dual-feasible basis.
//
// The lexicographic order minimises x[d-1] first, then x[d-2], ..., x[0]
// (the paper minimises X_d). Ties and degenerate vertices are resolved by
// the order itself, so no general-position assumption is needed: the dual
// ratio test compares lexicographic vectors, which are never tied, so the
// method cannot cycle.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "interlock/lp/halfspace.h"
#include "interlock/lp/row_filter.h"

namespace interlock {

enum class LpStatus { optimal, infeasible };

struct LexminResult {
  LpStatus status = LpStatus::infeasible;
  Vector point;                    // optimal: the lexicographic minimum
  std::vector<std::size_t> basis;  // optimal: d row indices, tight, lex-dual feasible
  RowCombination farkas;           // infeasible: sum l_i a_i = 0, sum l_i b_i < 0, l >= 0
};

// The solver's state at a lexicographically dual-feasible basis. Copy it to
// branch: a child problem (more active rows) restarts from its parent's state.
class LexSimplex {
 public:
  // A lex-dual-feasible starting basis of `dimension` rows of `table`
  // (nonsingular); throws std::invalid_argument if it is not one.
  LexSimplex(const std::vector<Halfspace>& table, std::vector<std::size_t> basis);
  // The same over the table of an existing filter, shared instead of rebuilt.
  LexSimplex(std::shared_ptr<RowFilter> filter, std::vector<std::size_t> basis);

  // Lexicographic minimum of the rows in `active` (which must contain the
  // current basis rows). Updates the state to the optimal basis when optimal.
  LexminResult solve(const std::vector<RowRange>& active);

  const std::vector<std::size_t>& basis() const { return basis_; }
  const Vector& point() const { return point_; }
  std::size_t pivots() const { return pivots_; }
  // The row filter of the table, shared by all copies of this state.
  const RowFilter& filter() const { return *filter_; }
  const std::shared_ptr<RowFilter>& shared_filter() const { return filter_; }
  const ApproxPoint& approximate_point() const { return approx_point_; }

 private:
  bool is_lex_dual_feasible() const;
  void recompute_point();
  Rational entering_weight(std::size_t position, const Vector& a) const;

  const std::vector<Halfspace>* table_;
  std::shared_ptr<RowFilter> filter_;
  std::size_t dimension_;
  std::vector<std::size_t> basis_;
  Matrix basis_inverse_;  // column k pairs with basis row k
  Vector point_;
  ApproxPoint approx_point_;
  std::size_t pivots_ = 0;
};

// Cold start: the lexicographic minimum of the rows in `rows` (a range of
// `table`, describing a bounded set in R^dimension). Appends `dimension`
// artificial rows x_l >= -(radius + 1) to `table` as the starting basis, the
// radius bounding the set by CGAL LPs; they are slack on the set, so they
// leave the basis. Returns the state at the minimum, or nullopt if the set is
// empty. Throws std::invalid_argument if the set is unbounded.
std::optional<LexSimplex> start_at_lexmin(std::vector<Halfspace>& table, RowRange rows, std::size_t dimension);
// The same with a box around the (nonempty) set already known.
LexSimplex start_at_lexmin(std::vector<Halfspace>& table, RowRange rows, const Box& box);

// The lexicographic order as a list of coordinates, most significant first.
std::vector<std::size_t> lex_priority(std::size_t dimension);

}  // namespace interlock

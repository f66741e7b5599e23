// The lexicographic dual simplex of lexmin.h in double precision: fast, and
// not trusted. It proposes a final basis (a claim); certify_claim.h
// proves or rejects the claim exactly.
//
// Same rules as LexSimplex (most violated active row enters, lexicographic
// ratio test leaves), with tolerances where exact arithmetic would compare
// with zero, relative to the magnitudes that produce each value. The lexicographic ratio test is the anti-cycling rule;
// the pivot cap bounds the rest (near-ties that rounding resolves wrongly).
// The state is the basis and its d x d inverse in doubles, cheap to copy.
#pragma once

#include <cstddef>
#include <vector>

#include "interlock/lp/halfspace.h"
#include "interlock/lp/row_filter.h"

namespace interlock {

struct FloatLexClaim {
  enum class Kind {
    optimal,     // no active row is violated at the basis' vertex (in doubles)
    infeasible,  // `entering` is violated and no basis row may leave: a Farkas ray
    gave_up,     // pivot cap, a row outside the double range, a singular basis, or a basis row looks violated
  };
  Kind kind = Kind::gave_up;
  std::vector<std::size_t> basis;  // the final basis (d row indices)
  std::size_t entering = 0;        // infeasible: the row that found no leaving row
};

class FloatLexSimplex {
 public:
  // `basis`: d rows of rows.table(), meant to be lexicographically dual
  // feasible (a certified basis). Keeps a reference to `rows`, which must be
  // synced with the table and outlive the state.
  FloatLexSimplex(const RowFilter& rows, std::vector<std::size_t> basis, std::size_t pivot_cap);

  // Pivots until a claim about the rows in `active` (which must contain the
  // basis rows); the state is left at the claim's basis.
  FloatLexClaim solve(const std::vector<RowRange>& active);

  const std::vector<std::size_t>& basis() const { return basis_; }
  std::size_t pivots() const { return pivots_; }

 private:
  bool factor();
  // x_B, and per coordinate the sum of the magnitudes of its terms (the
  // scale of its rounding noise).
  struct Vertex {
    std::vector<double> x, scale;
  };
  Vertex vertex() const;
  // Index into basis_ of the leaving row for entering row a, or d if none.
  std::size_t leaving_position(const double* a) const;  // a: d entries
  double inverse(std::size_t j, std::size_t k) const { return basis_inverse_[j * dimension_ + k]; }

  const RowFilter* rows_;
  std::size_t dimension_;
  std::vector<std::size_t> basis_;
  std::vector<double> basis_inverse_;  // row-major (S A_B)^{-1}, S: rows to 1-norm 1; column k pairs with basis row k
  bool factored_ = false;              // basis_inverse_ is valid
  std::size_t pivot_cap_;              // per solve
  std::size_t pivots_ = 0;             // over the state's history
};

}  // namespace interlock

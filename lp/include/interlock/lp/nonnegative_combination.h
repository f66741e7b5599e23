// Exact nonnegative combinations of many sparse rows in high dimension, as
// the multi-handed test needs (hundreds of coordinates, where a simplex in
// rationals is slow): a simplex in doubles proposes which rows, an exact
// solve (p-adic lifting, then checked in rationals) gives the weights.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "interlock/kernel/linear_algebra.h"

namespace interlock {

struct BasisCombination {
  std::vector<std::size_t> basis;  // D linearly independent rows (proved exactly, see solve_columns)
  Vector weights;                  // >= 0, one per basis row: sum weights[k] rows[basis[k]] = target exactly
};

// Weights >= 0 on D independent rows of `rows` (integer vectors of
// dimension D = target.size()) combining to `target` (integer); or, when
// there are none, a separation: y with rows[i] . y <= 0 for every row and
// target . y > 0. Both are checked exactly; when the doubles' answer does
// not survive that, neither is given, which proves nothing: the caller
// decides exactly another way.
struct NonnegativeCombination {
  std::optional<BasisCombination> combination;
  std::optional<Vector> separation;
};
NonnegativeCombination nonnegative_combination(const Matrix& rows, const Vector& target);

// x with sum x[k] columns[k] = b exactly for D independent columns of
// dimension D; nullopt if they are dependent. Up to 12 columns by exact
// elimination; beyond, the columns and b must be integer (else nullopt),
// independence is shown by a nonzero determinant mod a prime (two are
// tried) and x by p-adic lifting, checked in rationals.
std::optional<Vector> solve_columns(const Matrix& columns, const Vector& b);

}  // namespace interlock

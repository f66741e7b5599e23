// Is a polyhedral cone { X : g . X >= 0 for every row g } more than {0}?
// (internal to blocking/)
#pragma once

#include <cstddef>
#include <optional>

#include "interlock/kernel/linear_algebra.h"

namespace interlock {

// Some X != 0 in the cone, or nullopt if the cone is {0}. If the rows have
// rank < D, a kernel vector. Otherwise the cone is pointed: the sum of the
// rows, then each row, is tried as X (checked exactly, no LP); failing that,
// (sum of rows) . X is positive on the cone away from 0, so it is nonzero iff
// { X : rows . X >= 0, (sum of rows) . X = 1 } is feasible: one exact LP
// (counted in `lps`), whose Farkas certificate is always checked.
std::optional<Vector> nonzero_cone_element(const Matrix& rows, std::size_t dimension, std::size_t& lps);

// The proof that the cone is {0}: weights w_i >= 0 with sum w_i g_i = 0,
// positive on D independent rows (the basis); then any X of the cone has
// g . X = 0 for every row of positive weight, so X = 0. nullopt if the cone
// is more than {0}. With s the sum of the basis rows, the cone is {0} iff
// { X : rows . X >= 0, s . X = 1 } is empty (s . X = 0 forces each basis
// row to 0); that LP's Farkas certificate, plus its multiplier of s on the
// basis rows, is the proof (sparse: the LP's final basis).
struct ZeroProof {
  Vector weights;                  // one per row
  std::vector<std::size_t> basis;  // D independent rows, each of positive weight
};
// From dimension 24 up, cone_from_doubles is tried first.
std::optional<ZeroProof> zero_cone_proof(const Matrix& rows, std::size_t dimension, std::size_t& lps);

// The cone decided fast in high dimension, where a simplex in rationals is
// slow: with s the sum of all the rows, weights l >= 0 on D independent
// rows with sum l_i g_i = -s make 1 + l a zero combination (the proof),
// positive on every row; a y with g_i . y <= 0 for every row and -s . y > 0
// gives X = -y != 0 in the cone (the element). An LP in doubles proposes,
// exact solves prove (interlock/lp/nonnegative_combination.h); neither
// proves nothing.
struct ConeFromDoubles {
  std::optional<ZeroProof> proof;
  std::optional<Vector> element;
};
ConeFromDoubles cone_from_doubles(const Matrix& rows, std::size_t dimension);

}  // namespace interlock

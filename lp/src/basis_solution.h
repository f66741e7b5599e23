// The exact inverse and vertex of a basis (internal to lp/): A_B^{-1} and
// x_B = A_B^{-1} b_B for d rows (a_k, b_k), as certification and warm starts
// need them.
//
// The rows are solved by fraction-free Gauss-Jordan elimination, where every
// division is exact and no gcd is taken until the d^2 + d results: in 128-bit
// integers for integer rows whose minors provably fit in 62 bits (Hadamard's
// bound), else in GMP integers after scaling each row to integers.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "interlock/lp/halfspace.h"

namespace interlock {

struct BasisSolution {
  Vector vertex;                                // x_B
  std::vector<std::vector<int>> inverse_signs;  // signs of A_B^{-1}: column k pairs with row k
  Matrix inverse;                               // A_B^{-1}, only if asked for (d^2 reductions)
};

// For the rows table[basis[k]]; nullopt if they are linearly dependent.
std::optional<BasisSolution> solve_basis(const std::vector<Halfspace>& table, const std::vector<std::size_t>& basis,
                                         bool with_inverse);

}  // namespace interlock

#include "basis_solution.h"

#include <cmath>
#include <cstdint>

#include "machine_integers.h"

namespace interlock {
namespace {

// Magnitude bound (log2) under which products of two minors fit in a Wide.
constexpr double kMinorBits = 61;

// [A | b | I] in 64-bit integers, if every entry is an integer and Hadamard's
// bound (the product of the rows' Euclidean norms) bounds every minor below
// 2^kMinorBits.
std::optional<std::vector<std::vector<Wide>>> integer_augmented(const std::vector<Halfspace>& table,
                                                                const std::vector<std::size_t>& basis) {
  const std::size_t d = basis.size();
  std::vector<std::vector<Wide>> m(d, std::vector<Wide>(2 * d + 1, 0));
  double log2_bound = 0;
  for (std::size_t i = 0; i < d; ++i) {
    const Halfspace& row = table[basis[i]];
    double squares = 1;  // the identity entry
    for (std::size_t j = 0; j <= d; ++j) {
      std::int64_t v;
      if (!(j < d ? row.a[j] : row.b).to_int64(v)) return std::nullopt;
      m[i][j] = v;
      squares += static_cast<double>(v) * static_cast<double>(v);
    }
    m[i][d + 1 + i] = 1;
    log2_bound += 0.5 * std::log2(squares);
  }
  if (!(log2_bound < kMinorBits)) return std::nullopt;
  return m;
}

Rational quotient(Wide numerator, Wide denominator) {
  return Rational(static_cast<long>(numerator), static_cast<long>(denominator));
}

// Fraction-free Gauss-Jordan: after step k every entry is a (k+1)-minor of
// the input, so the division by the previous pivot is exact; at the end the
// left block is D I and the rest is D [x | A^{-1}].
std::optional<BasisSolution> solve_integer(std::vector<std::vector<Wide>> m) {
  const std::size_t d = m.size(), width = 2 * d + 1;
  Wide previous = 1;
  for (std::size_t k = 0; k < d; ++k) {
    std::size_t p = k;
    while (p < d && m[p][k] == 0) ++p;
    if (p == d) return std::nullopt;
    std::swap(m[p], m[k]);
    for (std::size_t i = 0; i < d; ++i) {
      if (i == k) continue;
      for (std::size_t j = 0; j < width; ++j)
        if (j != k) m[i][j] = (m[k][k] * m[i][j] - m[i][k] * m[k][j]) / previous;
      m[i][k] = 0;
    }
    previous = m[k][k];
  }
  BasisSolution solution{Matrix(d, Vector(d)), Vector(d)};
  for (std::size_t i = 0; i < d; ++i) {
    solution.vertex[i] = quotient(m[i][d], previous);
    for (std::size_t j = 0; j < d; ++j) solution.inverse[i][j] = quotient(m[i][d + 1 + j], previous);
  }
  return solution;
}

}  // namespace

std::optional<BasisSolution> solve_basis(const std::vector<Halfspace>& table, const std::vector<std::size_t>& basis) {
  if (std::optional<std::vector<std::vector<Wide>>> m = integer_augmented(table, basis)) return solve_integer(std::move(*m));
  Matrix rows;
  for (std::size_t index : basis) rows.push_back(table[index].a);
  std::optional<Matrix> inv = inverse(rows);
  if (!inv) return std::nullopt;
  const std::size_t d = basis.size();
  BasisSolution solution{std::move(*inv), Vector(d)};
  for (std::size_t j = 0; j < d; ++j)
    for (std::size_t k = 0; k < d; ++k) solution.vertex[j].add_product(solution.inverse[j][k], table[basis[k]].b);
  return solution;
}

}  // namespace interlock

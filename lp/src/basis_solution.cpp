#include "basis_solution.h"

#include <gmpxx.h>

#include <cmath>
#include <cstdint>

#include "interlock/kernel/rational_gmp.h"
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

// [A | b | I] scaled row by row to integers (GMP), with the row scales.
std::vector<std::vector<mpz_class>> gmp_augmented(const std::vector<Halfspace>& table,
                                                  const std::vector<std::size_t>& basis, Vector& row_scales) {
  const std::size_t d = basis.size();
  std::vector<std::vector<mpz_class>> m(d, std::vector<mpz_class>(2 * d + 1, 0));
  for (std::size_t i = 0; i < d; ++i) {
    const Halfspace& row = table[basis[i]];
    mpz_class scale = 1;
    for (std::size_t j = 0; j <= d; ++j) {
      const MpqView entry(j < d ? row.a[j] : row.b);
      mpz_lcm(scale.get_mpz_t(), scale.get_mpz_t(), mpq_denref(entry.get()));
    }
    for (std::size_t j = 0; j <= d; ++j) {
      const MpqView entry(j < d ? row.a[j] : row.b);
      mpz_divexact(m[i][j].get_mpz_t(), scale.get_mpz_t(), mpq_denref(entry.get()));
      m[i][j] *= mpz_class(mpq_numref(entry.get()));
    }
    m[i][d + 1 + i] = 1;
    row_scales[i] = rational_from_mpq(mpq_class(scale).get_mpq_t());
  }
  return m;
}

Rational quotient(Wide numerator, Wide denominator) {
  return Rational(static_cast<long>(numerator), static_cast<long>(denominator));
}
Rational quotient(const mpz_class& numerator, const mpz_class& denominator) {
  mpq_class q(numerator, denominator);
  q.canonicalize();
  return rational_from_mpq(q.get_mpq_t());
}

// Fraction-free Gauss-Jordan (Bareiss): after step k every entry is a
// (k+1)-minor of the input, so the division by the previous pivot is exact
// and no gcd is ever taken; at the end the left block is D I and the rest is
// D [x | A^{-1}]. Row i of the input is row i of A scaled by row_scales[i] >
// 0, so column i of the inverse is scaled back by it (signs need no scaling).
template <class Integer>
std::optional<BasisSolution> solve_fraction_free(std::vector<std::vector<Integer>> m, const Vector& row_scales,
                                                 bool with_inverse) {
  const std::size_t d = m.size(), width = 2 * d + 1;
  Integer previous = 1;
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
  BasisSolution solution{Vector(d), std::vector<std::vector<int>>(d, std::vector<int>(d)), {}};
  const int determinant_sign = previous > 0 ? 1 : -1;
  for (std::size_t i = 0; i < d; ++i) {
    solution.vertex[i] = quotient(m[i][d], previous);
    for (std::size_t j = 0; j < d; ++j) {
      const Integer& adjugate = m[i][d + 1 + j];
      solution.inverse_signs[i][j] = adjugate > 0 ? determinant_sign : adjugate < 0 ? -determinant_sign : 0;
    }
  }
  if (with_inverse) {
    solution.inverse.assign(d, Vector(d));
    for (std::size_t i = 0; i < d; ++i)
      for (std::size_t j = 0; j < d; ++j) {
        solution.inverse[i][j] = quotient(m[i][d + 1 + j], previous);
        if (row_scales[j] != Rational(1)) solution.inverse[i][j] *= row_scales[j];
      }
  }
  return solution;
}

}  // namespace

std::optional<BasisSolution> solve_basis(const std::vector<Halfspace>& table, const std::vector<std::size_t>& basis,
                                         bool with_inverse) {
  Vector row_scales(basis.size(), Rational(1));
  if (std::optional<std::vector<std::vector<Wide>>> m = integer_augmented(table, basis))
    return solve_fraction_free(std::move(*m), row_scales, with_inverse);
  return solve_fraction_free(gmp_augmented(table, basis, row_scales), row_scales, with_inverse);
}

}  // namespace interlock

#include "nonzero_cone.h"

#include <stdexcept>

#include "interlock/lp/certificate.h"
#include "interlock/lp/cgal_lp.h"
#include "interlock/lp/nonnegative_combination.h"

namespace interlock {

namespace {

bool in_cone(const Matrix& rows, const Vector& x) {
  for (const Vector& g : rows)
    if (dot(g, x).sign() < 0) return false;
  return true;
}

// A nonzero element found without an LP: `sum` (of the rows), or one row,
// if it lies in the cone (the cones of most pairs that can move apart
// contain one).
std::optional<Vector> easy_cone_element(const Matrix& rows, const Vector& sum) {
  if (!is_zero(sum) && in_cone(rows, sum)) return sum;
  for (const Vector& g : rows)
    if (!is_zero(g) && in_cone(rows, g)) return g;
  return std::nullopt;
}

// { X : rows . X >= 0, s . X = 1 }, one exact LP (counted in `lps`); its
// answer is checked (cgal_minimize).
std::vector<Halfspace> normalized_cone_rows(const Matrix& rows, const Vector& s) {
  std::vector<Halfspace> lp;
  for (const Vector& g : rows) lp.push_back(Halfspace{-g, Rational(0)});
  lp.push_back(Halfspace{s, Rational(1)});
  lp.push_back(Halfspace{-s, Rational(-1)});
  return lp;
}

LinearProgramResult normalized_cone_lp(const Matrix& rows, const Vector& s, std::size_t& lps) {
  const std::vector<Halfspace> lp = normalized_cone_rows(rows, s);
  ++lps;
  return cgal_minimize(lp, s.size(), Vector(s.size()));
}

// Indices of `rows` forming a basis of their span, by exact elimination.
std::vector<std::size_t> independent_rows(const Matrix& rows) {
  std::vector<std::size_t> chosen;
  Matrix reduced;  // the chosen rows, reduced
  std::vector<std::size_t> pivots;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    Vector r = rows[i];
    for (std::size_t k = 0; k < reduced.size(); ++k) {
      if (r[pivots[k]].sign() == 0) continue;
      const Rational factor = r[pivots[k]] / reduced[k][pivots[k]];
      for (std::size_t l = 0; l < r.size(); ++l) r[l] -= factor * reduced[k][l];
    }
    std::size_t pivot = 0;
    while (pivot < r.size() && r[pivot].sign() == 0) ++pivot;
    if (pivot == r.size()) continue;
    chosen.push_back(i);
    reduced.push_back(std::move(r));
    pivots.push_back(pivot);
  }
  return chosen;
}

// Dimension from which an LP in doubles, checked exactly, goes first: in
// rationals an LP costs D^2 big numbers per pivot.
constexpr std::size_t kDoublesFrom = 24;

}  // namespace

std::optional<Vector> nonzero_cone_element(const Matrix& rows, std::size_t dimension, std::size_t& lps) {
  if (rank(rows) < dimension) return kernel_vector(rows, dimension);
  Vector sum(dimension);
  for (const Vector& g : rows)
    for (std::size_t l = 0; l < dimension; ++l) sum[l] += g[l];
  if (std::optional<Vector> easy = easy_cone_element(rows, sum)) return easy;
  const LinearProgramResult r = normalized_cone_lp(rows, sum, lps);
  if (r.status == LinearProgramResult::Status::optimal) return r.point;
  if (!check_farkas(normalized_cone_rows(rows, sum), r.farkas))
    throw std::logic_error("cone test: infeasibility certificate failed");
  return std::nullopt;
}

std::optional<ZeroProof> zero_cone_proof(const Matrix& rows, std::size_t dimension, std::size_t& lps) {
  if (dimension >= kDoublesFrom && rows.size() > dimension) {
    ++lps;
    if (std::optional<ZeroProof> proof = cone_from_doubles(rows, dimension).proof) return proof;
  }
  ZeroProof proof;
  proof.basis = independent_rows(rows);
  if (proof.basis.size() < dimension) return std::nullopt;
  Vector sum(dimension);
  for (std::size_t b : proof.basis)
    for (std::size_t l = 0; l < dimension; ++l) sum[l] += rows[b][l];
  // Weights l >= 0 with sum l_i g_i = -sum, proposed in doubles and solved
  // exactly, plus 1 on the basis rows: a sparse proof without CGAL.
  if (std::optional<BasisCombination> combination = nonnegative_combination(rows, -sum).combination) {
    proof.weights.assign(rows.size(), Rational(0));
    for (std::size_t b : proof.basis) proof.weights[b] += 1;
    for (std::size_t k = 0; k < combination->basis.size(); ++k)
      proof.weights[combination->basis[k]] += combination->weights[k];
    return proof;
  }
  const LinearProgramResult r = normalized_cone_lp(rows, sum, lps);
  if (r.status == LinearProgramResult::Status::optimal) return std::nullopt;
  // sum l_i (-g_i) + (l_m - l_m+1) s = 0 with l_m - l_m+1 < 0: the rows
  // combine to 0 with weights l_i, plus l_m+1 - l_m on the basis rows.
  proof.weights.assign(rows.size(), Rational(0));
  Rational shift;
  for (const auto& [row, weight] : r.farkas) {
    if (row < rows.size()) proof.weights[row] += weight;
    if (row == rows.size()) shift -= weight;
    if (row == rows.size() + 1) shift += weight;
  }
  for (std::size_t b : proof.basis) proof.weights[b] += shift;
  return proof;
}

ConeFromDoubles cone_from_doubles(const Matrix& rows, std::size_t dimension) {
  Vector sum(dimension);
  for (const Vector& g : rows)
    for (std::size_t l = 0; l < dimension; ++l) sum[l] += g[l];
  const NonnegativeCombination answer = nonnegative_combination(rows, -sum);
  if (answer.separation) return {std::nullopt, -*answer.separation};
  if (!answer.combination) return {};
  ZeroProof proof{Vector(rows.size(), Rational(1)), answer.combination->basis};
  for (std::size_t k = 0; k < proof.basis.size(); ++k) proof.weights[proof.basis[k]] += answer.combination->weights[k];
  return {std::move(proof), std::nullopt};
}

}  // namespace interlock

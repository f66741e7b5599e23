#include "interlock/lp/certify_claim.h"

#include "basis_solution.h"
#include "interlock/lp/certificate.h"

namespace interlock {
namespace {

// a = A_B^T w: the Farkas combination a - sum w_k a_{B_k} = 0; its right-hand
// side b - w . b_B = b - a . x_B is negative iff the row is violated at x_B.
RowCombination farkas_combination(const std::vector<Halfspace>& table, const FloatLexClaim& claim,
                                  const Matrix& basis_inverse) {
  const Vector& a = table[claim.entering].a;
  RowCombination farkas = {{claim.entering, Rational(1)}};
  for (std::size_t k = 0; k < claim.basis.size(); ++k) {
    Rational w;
    for (std::size_t j = 0; j < a.size(); ++j) w.add_product(basis_inverse[j][k], a[j]);
    if (!w.is_zero()) farkas.emplace_back(claim.basis[k], -w);
  }
  return farkas;
}

}  // namespace

CertifiedClaim certify_claim(const RowFilter& filter, const std::vector<RowRange>& active, const FloatLexClaim& claim) {
  const std::vector<Halfspace>& table = filter.table();
  CertifiedClaim certified;
  for (std::size_t index : claim.basis)
    if (!in_ranges(active, index)) return certified;
  // Only a Farkas combination needs the inverse's values; the rest, its signs.
  const bool farkas = claim.kind == FloatLexClaim::Kind::infeasible && in_ranges(active, claim.entering);
  std::optional<BasisSolution> basis = solve_basis(table, claim.basis, farkas);
  if (!basis) return certified;
  if (farkas) {
    LexminResult infeasible;
    infeasible.farkas = farkas_combination(table, claim, basis->inverse);
    if (check_farkas(table, infeasible.farkas)) {
      certified.answer = std::move(infeasible);
      return certified;
    }
  }
  certified.warm_start = check_lex_multiplier_signs(basis->inverse_signs, claim.basis).valid;
  if (claim.kind != FloatLexClaim::Kind::optimal || !certified.warm_start) return certified;
  Vector& point = basis->vertex;
  const ApproxPoint approx = approximate(point);
  for (const RowRange& range : active)
    if (!filter.all_contain(range.first, range.second, point, approx)) return certified;
  LexminResult optimal;
  optimal.status = LpStatus::optimal;
  optimal.point = std::move(point);
  optimal.basis = claim.basis;
  certified.answer = std::move(optimal);
  certified.approximate_point = approx;
  return certified;
}

}  // namespace interlock

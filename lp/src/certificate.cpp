#include "interlock/lp/certificate.h"

namespace interlock {
namespace {

CertificateCheck fail(std::string reason) { return CertificateCheck{false, std::move(reason)}; }

}  // namespace

CertificateCheck check_farkas(const std::vector<Halfspace>& table, const RowCombination& farkas) {
  if (farkas.empty()) return fail("empty Farkas combination");
  const std::size_t d = table[farkas.front().first].a.size();
  Vector sum_a(d);
  Rational sum_b;
  for (const auto& [index, lambda] : farkas) {
    if (index >= table.size()) return fail("Farkas row index out of range");
    if (lambda.sign() < 0) return fail("negative Farkas multiplier on row " + std::to_string(index));
    for (std::size_t j = 0; j < d; ++j) sum_a[j].add_product(lambda, table[index].a[j]);
    sum_b.add_product(lambda, table[index].b);
  }
  if (!is_zero(sum_a)) return fail("Farkas combination does not cancel the rows");
  if (sum_b.sign() >= 0) return fail("Farkas combination has nonnegative right-hand side");
  return CertificateCheck{true, {}};
}

CertificateCheck check_lexmin(const std::vector<Halfspace>& table, const std::vector<RowRange>& active,
                              const LexminResult& result) {
  if (result.status == LpStatus::infeasible) {
    for (const auto& entry : result.farkas)
      if (!in_ranges(active, entry.first)) return fail("Farkas certificate uses an inactive row");
    return check_farkas(table, result.farkas);
  }
  const std::size_t d = result.point.size();
  for (const RowRange& range : active)
    for (std::size_t i = range.first; i < range.second; ++i)
      if (!contains(table[i], result.point)) return fail("point violates row " + std::to_string(i));
  if (result.basis.size() != d) return fail("basis does not have d rows");
  Matrix basis_rows;
  for (std::size_t index : result.basis) {
    if (!in_ranges(active, index)) return fail("basis row " + std::to_string(index) + " is not active");
    if (!excess(table[index], result.point).is_zero())
      return fail("basis row " + std::to_string(index) + " is not tight");
    basis_rows.push_back(table[index].a);
  }
  const std::optional<Matrix> basis_inverse = inverse(basis_rows);
  if (!basis_inverse) return fail("basis rows are linearly dependent");
  return check_lex_multipliers(*basis_inverse, result.basis);
}

// KKT for the objective term e_{order[t]} at basis B: A_B^T y^(t) = -e_{order[t]},
// so y^(t) is minus row order[t] of A_B^{-1}.
CertificateCheck check_lex_multipliers(const Matrix& basis_inverse, const std::vector<std::size_t>& basis) {
  std::vector<std::vector<int>> signs(basis_inverse.size());
  for (std::size_t i = 0; i < basis_inverse.size(); ++i)
    for (const Rational& entry : basis_inverse[i]) signs[i].push_back(entry.sign());
  return check_lex_multiplier_signs(signs, basis);
}

CertificateCheck check_lex_multiplier_signs(const std::vector<std::vector<int>>& inverse_signs,
                                            const std::vector<std::size_t>& basis) {
  const std::size_t d = inverse_signs.size();
  const std::vector<std::size_t> order = lex_priority(d);
  for (std::size_t k = 0; k < d; ++k) {
    int s = 0;
    for (std::size_t t = 0; t < d && s == 0; ++t) s = -inverse_signs[order[t]][k];
    if (s <= 0)
      return fail("basis row " + std::to_string(basis[k]) + " has a lexicographically nonpositive multiplier");
  }
  return CertificateCheck{true, {}};
}

}  // namespace interlock

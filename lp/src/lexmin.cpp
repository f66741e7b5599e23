#include "interlock/lp/lexmin.h"

#include <stdexcept>

namespace interlock {
namespace {

// Compares u/su with v/sv lexicographically (su, sv > 0) without dividing.
int compare_scaled(const Vector& u, const Rational& su, const Vector& v, const Rational& sv) {
  for (std::size_t t = 0; t < u.size(); ++t) {
    const int c = compare(u[t] * sv, v[t] * su);
    if (c != 0) return c;
  }
  return 0;
}

}  // namespace

std::vector<std::size_t> lex_priority(std::size_t dimension) {
  std::vector<std::size_t> order(dimension);
  for (std::size_t t = 0; t < dimension; ++t) order[t] = dimension - 1 - t;
  return order;
}

// With the objective c(eps) = sum_t eps^t e_{order[t]}, KKT at basis B reads
// c + A_B^T y = 0, so y = -A_B^{-T} c: the lexicographic multiplier of basis
// row k is the vector (-Binv[order[t]][k])_t. Lex-dual feasibility means each
// such vector is lexicographically positive.
LexSimplex::LexSimplex(const std::vector<Halfspace>& table, std::vector<std::size_t> basis)
    : LexSimplex(std::make_shared<RowFilter>(table), std::move(basis)) {}

LexSimplex::LexSimplex(std::shared_ptr<RowFilter> filter, std::vector<std::size_t> basis)
    : table_(&filter->table()), filter_(std::move(filter)), dimension_(basis.size()), basis_(std::move(basis)) {
  const std::vector<Halfspace>& table = *table_;
  Matrix rows;
  for (std::size_t index : basis_) {
    if (index >= table.size()) throw std::invalid_argument("LexSimplex: basis row out of range");
    if (table[index].a.size() != dimension_) throw std::invalid_argument("LexSimplex: row of wrong dimension");
    rows.push_back(table[index].a);
  }
  std::optional<Matrix> inv = inverse(rows);
  if (!inv) throw std::invalid_argument("LexSimplex: singular starting basis");
  basis_inverse_ = std::move(*inv);
  if (!is_lex_dual_feasible())
    throw std::invalid_argument("LexSimplex: starting basis not lexicographically dual feasible");
  recompute_point();
}

bool LexSimplex::is_lex_dual_feasible() const {
  const std::vector<std::size_t> order = lex_priority(dimension_);
  for (std::size_t k = 0; k < dimension_; ++k) {
    for (std::size_t t = 0; t < dimension_; ++t) {
      const int s = -basis_inverse_[order[t]][k].sign();
      if (s > 0) break;
      if (s < 0) return false;
      if (t + 1 == dimension_) return false;  // zero vector
    }
  }
  return true;
}

void LexSimplex::recompute_point() {
  point_.assign(dimension_, Rational());
  for (std::size_t k = 0; k < dimension_; ++k) {
    const Rational& b = (*table_)[basis_[k]].b;
    if (b.is_zero()) continue;
    for (std::size_t j = 0; j < dimension_; ++j) point_[j].add_product(basis_inverse_[j][k], b);
  }
  approx_point_ = approximate(point_);
}

// w_k = a . (column k of Binv): the weight of basis row k in a = A_B^T w.
Rational LexSimplex::entering_weight(std::size_t k, const Vector& a) const {
  Rational w;
  for (std::size_t j = 0; j < dimension_; ++j) w.add_product(basis_inverse_[j][k], a[j]);
  return w;
}

LexminResult LexSimplex::solve(const std::vector<RowRange>& active) {
  const std::vector<std::size_t> order = lex_priority(dimension_);
  const std::vector<Halfspace>& table = *table_;
  for (;;) {
    // Entering row: the most violated active row (largest excess relative to
    // its 1-norm, ranked approximately: violation itself is decided exactly,
    // and any violated row is correct; the choice only saves pivots).
    filter_->sync();
    std::size_t entering = table.size();
    double best = 0;
    for (const RowRange& range : active) {
      for (std::size_t i = range.first; i < range.second; ++i) {
        if (filter_->excess_sign(i, point_, approx_point_) <= 0) continue;
        const double score = filter_->approximate_score(i, point_, approx_point_);
        if (entering == table.size() || score > best) {
          entering = i;
          best = score;
        }
      }
    }
    if (entering == table.size()) {
      LexminResult result;
      result.status = LpStatus::optimal;
      result.point = point_;
      result.basis = basis_;
      return result;
    }

    // Leaving row: lexicographic ratio test over rows with w_k > 0.
    const Vector& a = table[entering].a;
    Vector w(dimension_);
    for (std::size_t k = 0; k < dimension_; ++k) w[k] = entering_weight(k, a);
    std::size_t leaving = dimension_;
    Vector best_multiplier;
    for (std::size_t k = 0; k < dimension_; ++k) {
      if (w[k].sign() <= 0) continue;
      Vector multiplier(dimension_);
      for (std::size_t t = 0; t < dimension_; ++t) multiplier[t] = -basis_inverse_[order[t]][k];
      if (leaving == dimension_ || compare_scaled(multiplier, w[k], best_multiplier, w[leaving]) < 0) {
        leaving = k;
        best_multiplier = std::move(multiplier);
      }
    }
    if (leaving == dimension_) {
      // a_entering = sum w_k a_{B_k} with all w_k <= 0, yet the entering row
      // is violated at the vertex where the basis rows are tight: infeasible.
      LexminResult result;
      result.status = LpStatus::infeasible;
      result.farkas.emplace_back(entering, Rational(1));
      for (std::size_t k = 0; k < dimension_; ++k)
        if (!w[k].is_zero()) result.farkas.emplace_back(basis_[k], -w[k]);
      return result;
    }

    // Replace basis row `leaving` by `entering` (rank-one update of Binv).
    const Rational pivot = w[leaving];
    for (std::size_t j = 0; j < dimension_; ++j) basis_inverse_[j][leaving] /= pivot;
    for (std::size_t k = 0; k < dimension_; ++k) {
      if (k == leaving || w[k].is_zero()) continue;
      for (std::size_t j = 0; j < dimension_; ++j) basis_inverse_[j][k].sub_product(w[k], basis_inverse_[j][leaving]);
    }
    basis_[leaving] = entering;
    recompute_point();
    ++pivots_;
  }
}

}  // namespace interlock

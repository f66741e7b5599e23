#include "interlock/lp/nonnegative_combination.h"

#include <gmpxx.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "interlock/kernel/rational_gmp.h"

namespace interlock {
namespace {

// Up to this size exact elimination is cheaper than lifting.
constexpr std::size_t kEliminationUpTo = 12;

using SparseColumn = std::vector<std::pair<std::size_t, double>>;

// Phase one of the revised simplex in doubles for { lambda >= 0 : sum
// lambda_j rows[j] = target }, with an explicit dense basis inverse (each
// pivot costs D^2; the rows are sparse). Its answer is only a proposal.
class FloatPhaseOne {
 public:
  FloatPhaseOne(const Matrix& rows, const Vector& target) : d_(target.size()), m_(rows.size()) {
    for (const Vector& row : rows) {
      SparseColumn column;
      for (std::size_t l = 0; l < d_; ++l)
        if (row[l].sign() != 0) column.emplace_back(l, row[l].to_double());
      columns_.push_back(std::move(column));
    }
    // Artificial column r is sign(b_r) e_r, so that the start is feasible.
    inverse_.assign(d_ * d_, 0.0);
    for (std::size_t r = 0; r < d_; ++r) {
      const double b = target[r].to_double();
      scale_ = std::max(scale_, std::fabs(b));
      inverse_[r * d_ + r] = b < 0 ? -1.0 : 1.0;
      x_.push_back(std::fabs(b));
      basis_.push_back(m_ + r);
    }
    in_basis_.assign(m_ + d_, false);
    for (std::size_t r = 0; r < d_; ++r) in_basis_[m_ + r] = true;
  }

  // The D rows of a feasible basis, or nullopt; infeasible() tells whether
  // phase one ended with a positive residual (its basis then separates).
  std::optional<std::vector<std::size_t>> run() {
    const std::size_t cap = 20 * (d_ + m_);
    std::size_t degenerate = 0;
    for (std::size_t step = 0;; ++step) {
      if (step == cap) return std::nullopt;
      const std::optional<std::size_t> q = entering(degenerate > 50);
      if (!q) break;
      const std::vector<double> u = times_inverse(*q);
      const std::optional<std::size_t> r = leaving(u);
      if (!r) return std::nullopt;  // phase one is bounded: the doubles are lost
      degenerate = x_[*r] == 0 ? degenerate + 1 : 0;
      pivot(*r, *q, u);
    }
    double residual = 0;
    for (std::size_t i = 0; i < d_; ++i)
      if (basis_[i] >= m_) residual += x_[i];
    if (residual > 1e-9 * (1 + scale_)) {
      infeasible_ = true;
      return std::nullopt;
    }
    if (!drive_out_artificials()) return std::nullopt;
    return basis_;
  }

  bool infeasible() const { return infeasible_; }

  // The final basis' columns (rows, or sign(b_r) e_r for artificial r) and
  // costs: y with column . y = cost for each has rows . y <= 0 wherever
  // no reduced cost is negative, and target . y = the residual.
  std::pair<Matrix, Vector> basis_system(const Matrix& rows, const Vector& target) const {
    Matrix columns;
    Vector costs;
    for (std::size_t j : basis_) {
      if (j < m_) {
        columns.push_back(rows[j]);
        costs.emplace_back(0);
        continue;
      }
      Vector unit(d_);
      unit[j - m_] = target[j - m_].sign() < 0 ? -1 : 1;
      columns.push_back(std::move(unit));
      costs.emplace_back(1);
    }
    return {columns, costs};
  }

 private:
  std::vector<double> duals() const {
    std::vector<double> pi(d_, 0.0);
    for (std::size_t i = 0; i < d_; ++i)
      if (basis_[i] >= m_)
        for (std::size_t l = 0; l < d_; ++l) pi[l] += inverse_[i * d_ + l];
    return pi;
  }

  // Most negative reduced cost (Bland's smallest index once degenerate
  // steps pile up, against cycling).
  std::optional<std::size_t> entering(bool bland) const {
    const std::vector<double> pi = duals();
    std::optional<std::size_t> best;
    double best_cost = 0;
    for (std::size_t j = 0; j < m_; ++j) {
      if (in_basis_[j]) continue;
      double cost = 0, size = 0;
      for (const auto& [l, v] : columns_[j]) cost -= pi[l] * v, size += std::fabs(pi[l] * v);
      if (!(cost < -1e-9 * (1 + size))) continue;
      if (bland) return j;
      if (!best || cost < best_cost) best = j, best_cost = cost;
    }
    return best;
  }

  std::vector<double> times_inverse(std::size_t j) const {
    std::vector<double> u(d_, 0.0);
    for (std::size_t i = 0; i < d_; ++i)
      for (const auto& [l, v] : columns_[j]) u[i] += inverse_[i * d_ + l] * v;
    return u;
  }

  // Smallest ratio; on ties an artificial leaves first, then the smallest index.
  std::optional<std::size_t> leaving(const std::vector<double>& u) const {
    std::optional<std::size_t> best;
    double best_ratio = 0;
    for (std::size_t i = 0; i < d_; ++i) {
      if (!(u[i] > 1e-9)) continue;
      const double ratio = x_[i] / u[i];
      const bool tie = best && std::fabs(ratio - best_ratio) <= 1e-12 * (1 + best_ratio);
      if (!best || (!tie && ratio < best_ratio) || (tie && basis_[i] >= m_ && basis_[*best] < m_)) {
        best = i;
        best_ratio = ratio;
      }
    }
    return best;
  }

  void pivot(std::size_t r, std::size_t q, const std::vector<double>& u) {
    const double theta = x_[r] / u[r];
    for (std::size_t i = 0; i < d_; ++i) x_[i] = std::max(0.0, x_[i] - theta * u[i]);
    x_[r] = theta;
    double* pivot_row = &inverse_[r * d_];
    for (std::size_t l = 0; l < d_; ++l) pivot_row[l] /= u[r];
    for (std::size_t i = 0; i < d_; ++i) {
      if (i == r || u[i] == 0) continue;
      double* row = &inverse_[i * d_];
      for (std::size_t l = 0; l < d_; ++l) row[l] -= u[i] * pivot_row[l];
    }
    in_basis_[basis_[r]] = false;
    in_basis_[q] = true;
    basis_[r] = q;
  }

  // Artificials left at level 0 swap with any row they can (a degenerate
  // pivot); none possible means the rows do not span.
  bool drive_out_artificials() {
    for (std::size_t i = 0; i < d_; ++i) {
      if (basis_[i] < m_) continue;
      std::optional<std::size_t> best;
      double best_size = 1e-7;
      for (std::size_t j = 0; j < m_; ++j) {
        if (in_basis_[j]) continue;
        double v = 0;
        for (const auto& [l, a] : columns_[j]) v += inverse_[i * d_ + l] * a;
        if (std::fabs(v) > best_size) best = j, best_size = std::fabs(v);
      }
      if (!best) return false;
      x_[i] = 0;
      pivot(i, *best, times_inverse(*best));
    }
    return true;
  }

  std::size_t d_, m_;
  std::vector<SparseColumn> columns_;
  std::vector<double> inverse_;  // row-major B^{-1}
  std::vector<double> x_;        // basic values
  std::vector<std::size_t> basis_;
  std::vector<bool> in_basis_;
  double scale_ = 0;
  bool infeasible_ = false;
};

// LU factors of a dense square matrix mod a prime p < 2^31, row pivoting.
class ModularLu {
 public:
  ModularLu(std::vector<std::uint64_t> a, std::size_t n, std::uint64_t p) : n_(n), p_(p), lu_(std::move(a)) {
    for (std::size_t i = 0; i < n; ++i) perm_.push_back(i);
    for (std::size_t c = 0; c < n && regular_; ++c) eliminate(c);
  }
  bool regular() const { return regular_; }

  std::vector<std::uint64_t> solve(const std::vector<std::uint64_t>& b) const {
    std::vector<std::uint64_t> y(n_);
    for (std::size_t i = 0; i < n_; ++i) {
      unsigned __int128 sum = b[perm_[i]];
      for (std::size_t j = 0; j < i; ++j) sum += static_cast<unsigned __int128>(p_ - at(i, j)) * y[j];
      y[i] = static_cast<std::uint64_t>(sum % p_);
    }
    for (std::size_t i = n_; i-- > 0;) {
      unsigned __int128 sum = y[i];
      for (std::size_t j = i + 1; j < n_; ++j) sum += static_cast<unsigned __int128>(p_ - at(i, j)) * y[j];
      y[i] = static_cast<std::uint64_t>(sum % p_) * inverse_pivots_[i] % p_;
    }
    return y;
  }

 private:
  std::uint64_t& at(std::size_t i, std::size_t j) { return lu_[i * n_ + j]; }
  std::uint64_t at(std::size_t i, std::size_t j) const { return lu_[i * n_ + j]; }

  std::uint64_t power(std::uint64_t base, std::uint64_t e) const {
    std::uint64_t out = 1;
    for (; e > 0; e >>= 1, base = base * base % p_)
      if (e & 1) out = out * base % p_;
    return out;
  }

  void eliminate(std::size_t c) {
    std::size_t pivot = c;
    while (pivot < n_ && at(pivot, c) == 0) ++pivot;
    if (pivot == n_) {
      regular_ = false;
      return;
    }
    for (std::size_t j = 0; j < n_; ++j) std::swap(at(pivot, j), at(c, j));
    std::swap(perm_[pivot], perm_[c]);
    const std::uint64_t inverse = power(at(c, c), p_ - 2);
    inverse_pivots_.push_back(inverse);
    for (std::size_t r = c + 1; r < n_; ++r) {
      if (at(r, c) == 0) continue;
      const std::uint64_t f = at(r, c) * inverse % p_;
      at(r, c) = f;
      for (std::size_t j = c + 1; j < n_; ++j)
        if (at(c, j) != 0) at(r, j) = (at(r, j) + (p_ - f) * at(c, j)) % p_;
    }
  }

  std::size_t n_;
  std::uint64_t p_;
  std::vector<std::uint64_t> lu_;  // unit lower L below the diagonal, U on and above
  std::vector<std::size_t> perm_;  // row i of LU is row perm_[i] of the matrix
  std::vector<std::uint64_t> inverse_pivots_;
  bool regular_ = true;
};

std::optional<mpz_class> integer_of(const Rational& value) {
  const MpqView view(value);
  if (mpz_cmp_ui(mpq_denref(view.get()), 1) != 0) return std::nullopt;
  return mpz_class(mpq_numref(view.get()));
}

// n/d = u mod m with |n|, d <= bound, by the extended Euclidean algorithm.
std::optional<mpq_class> reconstruct(const mpz_class& u, const mpz_class& m, const mpz_class& bound) {
  mpz_class r0 = m, r1 = u, t0 = 0, t1 = 1, q;
  while (r1 > bound) {
    q = r0 / r1;
    r0 -= q * r1;
    std::swap(r0, r1);
    t0 -= q * t1;
    std::swap(t0, t1);
  }
  if (t1 == 0 || abs(t1) > bound) return std::nullopt;
  mpq_class out(r1, t1);
  out.canonicalize();
  return out;
}

// Dixon's p-adic lifting for A x = b (A's columns `columns`, integer,
// sparse), x rational; checked exactly by the caller.
class Lifting {
 public:
  Lifting(const std::vector<std::vector<std::pair<std::size_t, mpz_class>>>& columns, std::size_t n, std::uint64_t p)
      : columns_(columns), n_(n), p_(p), lu_(reduced(p), n, p) {}
  bool regular() const { return lu_.regular(); }

  // x mod p^steps, then its rational reconstruction.
  std::optional<std::vector<mpq_class>> solve(std::vector<mpz_class> residual, std::size_t steps) const {
    std::vector<mpz_class> sum(n_, 0);
    mpz_class modulus = 1;
    std::vector<std::uint64_t> reduced_residual(n_);
    for (std::size_t s = 0; s < steps; ++s) {
      for (std::size_t l = 0; l < n_; ++l) reduced_residual[l] = mpz_fdiv_ui(residual[l].get_mpz_t(), p_);
      const std::vector<std::uint64_t> y = lu_.solve(reduced_residual);
      for (std::size_t k = 0; k < n_; ++k) {
        if (y[k] == 0) continue;
        sum[k] += modulus * static_cast<unsigned long>(y[k]);
        for (const auto& [l, v] : columns_[k]) residual[l] -= v * static_cast<unsigned long>(y[k]);
      }
      for (mpz_class& r : residual) mpz_divexact_ui(r.get_mpz_t(), r.get_mpz_t(), static_cast<unsigned long>(p_));
      modulus *= static_cast<unsigned long>(p_);
    }
    return reconstruct_all(sum, modulus);
  }

 private:
  std::vector<std::uint64_t> reduced(std::uint64_t p) const {
    std::vector<std::uint64_t> a(n_ * n_, 0);
    for (std::size_t k = 0; k < n_; ++k)
      for (const auto& [l, v] : columns_[k]) a[l * n_ + k] = mpz_fdiv_ui(v.get_mpz_t(), static_cast<unsigned long>(p));
    return a;
  }

  // Most entries share one denominator: it is tried first.
  static std::optional<std::vector<mpq_class>> reconstruct_all(const std::vector<mpz_class>& sum,
                                                               const mpz_class& modulus) {
    mpz_class bound;
    mpz_sqrt(bound.get_mpz_t(), mpz_class(modulus / 2).get_mpz_t());
    mpz_class denominator = 1;
    std::vector<mpq_class> x;
    for (const mpz_class& value : sum) {
      mpz_class u = value * denominator % modulus;
      if (u > modulus / 2) u -= modulus;
      if (abs(u) <= bound) {
        mpq_class q(u, denominator);
        q.canonicalize();
        x.push_back(q);
        continue;
      }
      std::optional<mpq_class> q = reconstruct(value * denominator % modulus, modulus, bound);
      if (!q) return std::nullopt;
      denominator *= q->get_den();
      *q /= mpq_class(denominator / q->get_den());
      x.push_back(*q);
    }
    return x;
  }

  const std::vector<std::vector<std::pair<std::size_t, mpz_class>>>& columns_;
  std::size_t n_;
  std::uint64_t p_;
  ModularLu lu_;
};

// Bits of Hadamard's bound on |det| with one column replaced by b (a
// column's 2-norm is at most sqrt(entries) times its largest entry), twice
// over plus margin: enough for numerator and denominator of every x_k.
std::size_t lifting_bits(const std::vector<std::vector<std::pair<std::size_t, mpz_class>>>& columns,
                         const std::vector<mpz_class>& b) {
  const auto norm_bits = [](std::size_t entries, std::size_t largest_bits) {
    return largest_bits + static_cast<std::size_t>(std::ceil(0.5 * std::log2(static_cast<double>(entries) + 1)));
  };
  std::size_t bits = 0, largest = 0;
  for (const auto& column : columns) {
    std::size_t column_largest = 0;
    for (const auto& entry : column)
      column_largest = std::max(column_largest, mpz_sizeinbase(entry.second.get_mpz_t(), 2));
    bits += norm_bits(column.size(), column_largest);
  }
  for (const mpz_class& v : b) largest = std::max(largest, mpz_sizeinbase(v.get_mpz_t(), 2));
  bits += norm_bits(b.size(), largest);
  return 2 * bits + 64;
}

bool combines_to(const Matrix& columns, const Vector& x, const Vector& b) {
  Vector sum(b.size());
  for (std::size_t k = 0; k < columns.size(); ++k)
    for (std::size_t l = 0; l < b.size(); ++l)
      if (columns[k][l].sign() != 0) sum[l].add_product(x[k], columns[k][l]);
  return sum == b;
}

}  // namespace

std::optional<Vector> solve_columns(const Matrix& columns, const Vector& b) {
  const std::size_t n = b.size();
  if (columns.size() != n) return std::nullopt;
  if (n <= kEliminationUpTo) return solve(transpose(columns), b);
  std::vector<std::vector<std::pair<std::size_t, mpz_class>>> sparse(n);
  std::vector<mpz_class> rhs;
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t l = 0; l < n; ++l) {
      if (columns[k][l].sign() == 0) continue;
      std::optional<mpz_class> v = integer_of(columns[k][l]);
      if (!v) return std::nullopt;
      sparse[k].emplace_back(l, std::move(*v));
    }
  for (const Rational& v : b) {
    std::optional<mpz_class> z = integer_of(v);
    if (!z) return std::nullopt;
    rhs.push_back(std::move(*z));
  }
  const std::size_t steps = lifting_bits(sparse, rhs) / 30 + 1;
  for (unsigned long start : {2147000000UL, 2100000000UL}) {
    mpz_class prime;
    mpz_nextprime(prime.get_mpz_t(), mpz_class(start).get_mpz_t());
    const Lifting lifting(sparse, n, prime.get_ui());
    if (!lifting.regular()) continue;
    const std::optional<std::vector<mpq_class>> x = lifting.solve(rhs, steps);
    if (!x) return std::nullopt;
    Vector out;
    for (const mpq_class& q : *x) out.push_back(rational_from_mpq(q.get_mpq_t()));
    if (!combines_to(columns, out, b)) return std::nullopt;
    return out;
  }
  return std::nullopt;
}

namespace {

// y with rows . y <= 0 and target . y > 0, from phase one's final
// basis: the solution of column . y = cost over its columns, checked exactly.
std::optional<Vector> separation_of(const FloatPhaseOne& phase_one, const Matrix& rows, const Vector& target) {
  const auto [columns, costs] = phase_one.basis_system(rows, target);
  std::optional<Vector> y = solve_columns(transpose(columns), costs);
  if (!y || dot(target, *y).sign() <= 0) return std::nullopt;
  for (const Vector& row : rows)
    if (dot(row, *y).sign() > 0) return std::nullopt;
  return y;
}

}  // namespace

NonnegativeCombination nonnegative_combination(const Matrix& rows, const Vector& target) {
  FloatPhaseOne phase_one(rows, target);
  const std::optional<std::vector<std::size_t>> basis = phase_one.run();
  if (!basis) {
    if (!phase_one.infeasible()) return {};
    return {std::nullopt, separation_of(phase_one, rows, target)};
  }
  Matrix columns;
  for (std::size_t k : *basis) columns.push_back(rows[k]);
  std::optional<Vector> weights = solve_columns(columns, target);
  if (!weights) return {};
  for (const Rational& w : *weights)
    if (w.sign() < 0) return {};
  return {BasisCombination{*basis, std::move(*weights)}, std::nullopt};
}

}  // namespace interlock

#include "interlock/lp/float_lexmin.h"

#include <cmath>

#include "interlock/lp/lexmin.h"

namespace interlock {
namespace {

// Relative size below which a double difference is treated as rounding noise
// (excesses, weights, ratio ties). Too small only costs exact fallbacks.
constexpr double kTolerance = 1e-9;
// Pivot size below which a double basis of rows of 1-norm 1 counts as singular.
constexpr double kSingular = 1e-12;

}  // namespace

FloatLexSimplex::FloatLexSimplex(const RowFilter& rows, std::vector<std::size_t> basis, std::size_t pivot_cap)
    : rows_(&rows), dimension_(basis.size()), basis_(std::move(basis)), pivot_cap_(pivot_cap) {
  factored_ = factor();
}

// Gauss-Jordan with partial pivoting on [S A_B | I], S scaling each row to
// 1-norm 1 (the inverse is then of S A_B: column k is A_B^{-1}'s divided by
// s_k > 0, which changes no sign and no ratio of the ratio test, only the
// conditioning).
bool FloatLexSimplex::factor() {
  const std::size_t d = dimension_;
  std::vector<double> left(d * d), right(d * d, 0.0);
  for (std::size_t k = 0; k < d; ++k) {
    const ApproximateRow row = rows_->approximate_row(basis_[k]);
    if (!row.usable || !(row.norm > 0)) return false;
    for (std::size_t j = 0; j < d; ++j) left[k * d + j] = row.a[j] / row.norm;
    right[k * d + k] = 1;
  }
  for (std::size_t c = 0; c < d; ++c) {
    std::size_t p = c;
    for (std::size_t r = c + 1; r < d; ++r)
      if (std::fabs(left[r * d + c]) > std::fabs(left[p * d + c])) p = r;
    const double pivot = left[p * d + c];
    if (!(std::fabs(pivot) > kSingular)) return false;
    for (std::size_t j = 0; j < d; ++j) {
      std::swap(left[p * d + j], left[c * d + j]);
      std::swap(right[p * d + j], right[c * d + j]);
    }
    for (std::size_t j = 0; j < d; ++j) {
      left[c * d + j] /= pivot;
      right[c * d + j] /= pivot;
    }
    for (std::size_t r = 0; r < d; ++r) {
      const double f = left[r * d + c];
      if (r == c || f == 0) continue;
      for (std::size_t j = 0; j < d; ++j) {
        left[r * d + j] -= f * left[c * d + j];
        right[r * d + j] -= f * right[c * d + j];
      }
    }
  }
  basis_inverse_ = std::move(right);
  return true;
}

FloatLexSimplex::Vertex FloatLexSimplex::vertex() const {
  Vertex v{std::vector<double>(dimension_, 0.0), std::vector<double>(dimension_, 0.0)};
  for (std::size_t k = 0; k < dimension_; ++k) {
    const ApproximateRow row = rows_->approximate_row(basis_[k]);
    const double b = row.b / row.norm;
    for (std::size_t j = 0; j < dimension_; ++j) {
      v.x[j] += inverse(j, k) * b;
      v.scale[j] += std::fabs(inverse(j, k) * b);
    }
  }
  return v;
}

// Lexicographic ratio test as in LexSimplex: among basis rows with weight
// w_k > 0 in a = A_B^T w, the smallest multiplier / w_k. Component t of
// ratio k is -inverse(order[t], k) / w_k; its rounding noise is relative to
// the largest entry of that row of the inverse, so differences within it
// are ties that go on to the next component.
std::size_t FloatLexSimplex::leaving_position(const double* a) const {
  const std::size_t d = dimension_;
  const std::vector<std::size_t> order = lex_priority(d);
  std::vector<double> row_size(d, 0.0);
  for (std::size_t t = 0; t < d; ++t)
    for (std::size_t k = 0; k < d; ++k) row_size[t] = std::fmax(row_size[t], std::fabs(inverse(order[t], k)));
  double a_norm = 0;
  for (std::size_t j = 0; j < d; ++j) a_norm += std::fabs(a[j]);
  std::size_t best = d;
  double best_w = 0;
  for (std::size_t k = 0; k < d; ++k) {
    // Noise in w_k comes from every entry of the column, even where a is 0.
    double w = 0, column_size = 0;
    for (std::size_t j = 0; j < d; ++j) {
      w += inverse(j, k) * a[j];
      column_size = std::fmax(column_size, std::fabs(inverse(j, k)));
    }
    if (!(w > kTolerance * column_size * a_norm)) continue;
    bool smaller = best == d;
    for (std::size_t t = 0; t < d && !smaller; ++t) {
      const double difference = inverse(order[t], best) / best_w - inverse(order[t], k) / w;
      if (std::fabs(difference) <= kTolerance * row_size[t] * (1 / w + 1 / best_w)) continue;
      smaller = difference < 0;
      break;
    }
    if (smaller) {
      best = k;
      best_w = w;
    }
  }
  return best;
}

FloatLexClaim FloatLexSimplex::solve(const std::vector<RowRange>& active) {
  FloatLexClaim claim;
  for (std::size_t pivots_here = 0;; ++pivots_here) {
    claim.basis = basis_;
    if (!factored_) return claim;
    const Vertex vertex = this->vertex();
    std::size_t entering = 0;
    bool violated = false;
    double best = 0;
    for (const RowRange& range : active) {
      for (std::size_t i = range.first; i < range.second; ++i) {
        const ApproximateRow row = rows_->approximate_row(i);
        if (!row.usable) return claim;
        double excess = -row.b, magnitude = std::fabs(row.b);
        for (std::size_t j = 0; j < dimension_; ++j) {
          excess += row.a[j] * vertex.x[j];
          magnitude += std::fabs(row.a[j]) * vertex.scale[j];
        }
        if (!(excess > kTolerance * magnitude)) continue;
        const double score = row.norm > 0 ? excess / row.norm : excess;
        if (!violated || score > best) {
          entering = i;
          best = score;
          violated = true;
        }
      }
    }
    if (!violated) {
      claim.kind = FloatLexClaim::Kind::optimal;
      return claim;
    }
    for (std::size_t index : basis_)
      if (index == entering) return claim;  // a basis row looks violated: the doubles are lost
    const std::size_t leaving = leaving_position(rows_->approximate_row(entering).a);
    if (leaving == dimension_) {
      claim.kind = FloatLexClaim::Kind::infeasible;
      claim.entering = entering;
      return claim;
    }
    if (pivots_here == pivot_cap_) return claim;
    basis_[leaving] = entering;
    factored_ = factor();
    ++pivots_;
  }
}

}  // namespace interlock

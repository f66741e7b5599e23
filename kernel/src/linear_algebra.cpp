#include "interlock/kernel/linear_algebra.h"

#include <stdexcept>
#include <utility>

namespace interlock {

Rational dot(const Vector& a, const Vector& b) {
  if (a.size() != b.size()) throw std::invalid_argument("dot: dimension mismatch");
  Rational sum;
  for (std::size_t i = 0; i < a.size(); ++i) sum.add_product(a[i], b[i]);
  return sum;
}

bool is_zero(const Vector& v) {
  for (const Rational& x : v)
    if (!x.is_zero()) return false;
  return true;
}

Vector operator-(const Vector& v) {
  Vector result;
  result.reserve(v.size());
  for (const Rational& x : v) result.push_back(-x);
  return result;
}

namespace {

// Positive factor that turns the entries into coprime integers (1 if all zero).
Rational primitive_factor(const Vector& entries) {
  Rational den_lcm(1), num_gcd(0);
  for (const Rational& x : entries) den_lcm = Rational::lcm(den_lcm, x.denominator());
  for (const Rational& x : entries) num_gcd = Rational::gcd(num_gcd, (x * den_lcm).numerator());
  if (num_gcd.is_zero()) return Rational(1);
  return den_lcm / num_gcd;
}

// Gauss-Jordan on the first `columns` columns (row operations act on whole
// rows, so extra columns are carried along); returns the pivot columns.
std::vector<std::size_t> eliminate(Matrix& rows, std::size_t columns) {
  std::vector<std::size_t> pivots;
  std::size_t r = 0;
  for (std::size_t c = 0; c < columns && r < rows.size(); ++c) {
    std::size_t p = r;
    while (p < rows.size() && rows[p][c].is_zero()) ++p;
    if (p == rows.size()) continue;
    std::swap(rows[r], rows[p]);
    const Rational inv = Rational(1) / rows[r][c];
    const std::size_t width = rows[r].size();
    for (std::size_t k = c; k < width; ++k) rows[r][k] *= inv;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (i == r || rows[i][c].is_zero()) continue;
      const Rational f = rows[i][c];
      for (std::size_t k = c; k < width; ++k) rows[i][k] -= f * rows[r][k];
    }
    pivots.push_back(c);
    ++r;
  }
  return pivots;
}

}  // namespace

void make_primitive(Vector& v) {
  const Rational f = primitive_factor(v);
  for (Rational& x : v) x *= f;
}

void make_primitive(Vector& a, Rational& b) {
  Vector all = a;
  all.push_back(b);
  const Rational f = primitive_factor(all);
  for (Rational& x : a) x *= f;
  b *= f;
}

std::size_t rank(Matrix rows) {
  if (rows.empty()) return 0;
  return eliminate(rows, rows[0].size()).size();
}

std::optional<Vector> kernel_vector(Matrix rows, std::size_t dimension) {
  const std::vector<std::size_t> pivots = eliminate(rows, dimension);
  std::vector<bool> is_pivot(dimension, false);
  for (std::size_t c : pivots) is_pivot[c] = true;
  for (std::size_t free = 0; free < dimension; ++free) {
    if (is_pivot[free]) continue;
    Vector x(dimension);
    x[free] = 1;
    for (std::size_t r = 0; r < pivots.size(); ++r) x[pivots[r]] = -rows[r][free];
    return x;
  }
  return std::nullopt;
}

std::optional<Vector> solve(Matrix a, Vector b) {
  const std::size_t n = a.size();
  for (std::size_t i = 0; i < n; ++i) a[i].push_back(b[i]);
  const std::vector<std::size_t> pivots = eliminate(a, n);
  if (pivots.size() != n) return std::nullopt;
  Vector x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = a[i][n];
  return x;
}

std::optional<Matrix> inverse(const Matrix& a) {
  const std::size_t n = a.size();
  Matrix augmented = a;
  for (std::size_t i = 0; i < n; ++i) {
    augmented[i].resize(2 * n);
    augmented[i][n + i] = 1;
  }
  if (eliminate(augmented, n).size() != n) return std::nullopt;
  Matrix result(n, Vector(n));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) result[i][j] = augmented[i][n + j];
  return result;
}

Matrix transpose(const Matrix& a) {
  if (a.empty()) return {};
  Matrix t(a[0].size(), Vector(a.size()));
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < a[i].size(); ++j) t[j][i] = a[i][j];
  return t;
}

}  // namespace interlock

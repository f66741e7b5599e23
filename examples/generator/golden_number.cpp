#include "golden_number.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace interlock::examples {
namespace {

// The integer part of a nonnegative x: a double guess, corrected by exact
// comparisons (so the guess never decides).
Rational floor_of_nonnegative(const GoldenNumber& x, double guess) {
  Rational n = Rational::from_double(std::floor(guess));
  while ((x - GoldenNumber(n)).sign() < 0) n -= 1;
  while ((x - GoldenNumber(n + 1)).sign() >= 0) n += 1;
  return n;
}

}  // namespace

GoldenNumber::GoldenNumber(Rational rational, Rational root5)
    : rational_(std::move(rational)), root5_(std::move(root5)) {}

GoldenNumber GoldenNumber::phi() { return GoldenNumber(Rational(1, 2), Rational(1, 2)); }

GoldenNumber operator+(const GoldenNumber& x, const GoldenNumber& y) {
  return GoldenNumber(x.rational_ + y.rational_, x.root5_ + y.root5_);
}

GoldenNumber operator-(const GoldenNumber& x, const GoldenNumber& y) {
  return GoldenNumber(x.rational_ - y.rational_, x.root5_ - y.root5_);
}

GoldenNumber operator*(const GoldenNumber& x, const GoldenNumber& y) {
  return GoldenNumber(x.rational_ * y.rational_ + 5 * x.root5_ * y.root5_,
                      x.rational_ * y.root5_ + x.root5_ * y.rational_);
}

// 1 / (a + b sqrt 5) = (a - b sqrt 5) / (a^2 - 5 b^2); the norm is nonzero
// for nonzero y because sqrt 5 is irrational.
GoldenNumber operator/(const GoldenNumber& x, const GoldenNumber& y) {
  const Rational norm = y.rational_ * y.rational_ - 5 * y.root5_ * y.root5_;
  if (norm.is_zero()) throw std::domain_error("division by zero in Q(sqrt 5)");
  return x * GoldenNumber(y.rational_ / norm, -y.root5_ / norm);
}

GoldenNumber GoldenNumber::operator-() const { return GoldenNumber(-rational_, -root5_); }

bool operator==(const GoldenNumber& x, const GoldenNumber& y) {
  return x.rational_ == y.rational_ && x.root5_ == y.root5_;
}

// a + b sqrt 5 has the sign of a and b when they agree; otherwise the one
// with the larger square (a^2 against 5 b^2) wins.
int GoldenNumber::sign() const {
  const int a = rational_.sign();
  const int b = root5_.sign();
  if (a == b || b == 0) return a;
  if (a == 0) return b;
  const int larger = compare(rational_ * rational_, 5 * root5_ * root5_);
  return larger > 0 ? a : larger < 0 ? b : 0;
}

Rational GoldenNumber::rounded(const Rational& denominator) const {
  if (sign() < 0) return -(-*this).rounded(denominator);
  const GoldenNumber scaled = *this * GoldenNumber(denominator) + GoldenNumber(Rational(1, 2));
  const double guess = scaled.rational_.to_double() + scaled.root5_.to_double() * std::sqrt(5.0);
  return floor_of_nonnegative(scaled, guess) / denominator;
}

GoldenNumber dot(const GoldenVector& a, const GoldenVector& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

GoldenVector operator+(const GoldenVector& a, const GoldenVector& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }

GoldenVector operator-(const GoldenVector& a, const GoldenVector& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

GoldenVector operator*(const GoldenNumber& k, const GoldenVector& v) { return {k * v[0], k * v[1], k * v[2]}; }

GoldenVector apply(const GoldenMatrix& m, const GoldenVector& v) { return {dot(m[0], v), dot(m[1], v), dot(m[2], v)}; }

GoldenMatrix product(const GoldenMatrix& a, const GoldenMatrix& b) {
  GoldenMatrix c;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) c[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
  return c;
}

}  // namespace interlock::examples

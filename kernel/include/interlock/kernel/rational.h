// The one exact number type of interlock: an arbitrary-precision rational.
//
// Every decision in the library is made with it. The representation is a GMP
// mpq_t held in place (no heap indirection); GMP itself stays inside
// rational.cpp so that public headers include only the standard library.
#pragma once

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <string>

namespace interlock {

class Rational {
 public:
  Rational();
  Rational(long value);  // NOLINT(google-explicit-constructor): integers are rationals
  Rational(long numerator, long denominator);
  Rational(const Rational& other);
  Rational(Rational&& other) noexcept;
  Rational& operator=(const Rational& other);
  Rational& operator=(Rational&& other) noexcept;
  ~Rational();

  // The exact value of a finite binary double (for binary file formats);
  // throws std::invalid_argument on NaN or infinity.
  static Rational from_double(double value);
  // Exact value of "[-]digits" or "[-]digits/digits" in base 10; the text must
  // already be validated (see parse_number.h for user input).
  static Rational from_canonical_string(const std::string& text);
  // 10^exponent for exponent >= 0.
  static Rational power_of_ten(unsigned long exponent);

  Rational& operator+=(const Rational& other);
  Rational& operator-=(const Rational& other);
  Rational& operator*=(const Rational& other);
  Rational& operator/=(const Rational& other);  // throws std::domain_error on 0
  Rational operator-() const;

  friend Rational operator+(Rational a, const Rational& b) { return a += b; }
  friend Rational operator-(Rational a, const Rational& b) { return a -= b; }
  friend Rational operator*(Rational a, const Rational& b) { return a *= b; }
  friend Rational operator/(Rational a, const Rational& b) { return a /= b; }

  // this += a * b and this -= a * b, with a per-thread scratch value instead
  // of a temporary (no allocation in the simplex's inner loops).
  void add_product(const Rational& a, const Rational& b);
  void sub_product(const Rational& a, const Rational& b);

  int sign() const;
  bool is_zero() const { return sign() == 0; }
  bool is_integer() const;
  Rational abs() const;
  Rational numerator() const;
  Rational denominator() const;
  // Number of bits of numerator plus denominator: a size measure for bounds.
  std::size_t bit_size() const;

  friend int compare(const Rational& a, const Rational& b);
  friend bool operator==(const Rational& a, const Rational& b);
  friend bool operator!=(const Rational& a, const Rational& b) { return !(a == b); }
  friend bool operator<(const Rational& a, const Rational& b) { return compare(a, b) < 0; }
  friend bool operator>(const Rational& a, const Rational& b) { return compare(a, b) > 0; }
  friend bool operator<=(const Rational& a, const Rational& b) { return compare(a, b) <= 0; }
  friend bool operator>=(const Rational& a, const Rational& b) { return compare(a, b) >= 0; }

  // "p" or "p/q" in lowest terms, q > 0.
  std::string to_string() const;
  // Nearest double (for display only).
  double to_double() const;
  std::size_t hash() const;

  // Integer helpers used to scale rows to primitive integer vectors.
  // Both arguments must be integers; results are nonnegative.
  static Rational gcd(const Rational& a, const Rational& b);
  static Rational lcm(const Rational& a, const Rational& b);

  // Raw access for the library's own .cpp files that talk to GMP directly
  // (points to an mpq_t).
  void* raw() { return storage_; }
  const void* raw() const { return storage_; }

 private:
  alignas(8) unsigned char storage_[32];
};

std::ostream& operator<<(std::ostream& out, const Rational& value);

}  // namespace interlock

// The one exact number type of interlock: an arbitrary-precision rational.
//
// Every decision in the library is made with it. Most numbers met in
// geometry are small, so a value whose numerator and denominator fit in 63
// bits is held inline as two machine words and computed with 128-bit
// intermediates; anything larger is a GMP mpq_t on the heap. The form is
// canonical (a value is small exactly when it fits), so equality and hashing
// need not look at both forms. GMP stays inside rational.cpp (and the
// interop header rational_gmp.h for .cpp files that talk to GMP), so that
// public headers include only the standard library.
#pragma once

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <utility>

namespace interlock {

class Rational {
 public:
  Rational() = default;
  Rational(long value) {  // NOLINT(google-explicit-constructor): integers are rationals
    if (value != kLongMin) {
      num_ = value;
    } else {
      set_big_integer(value);
    }
  }
  Rational(long numerator, long denominator);
  Rational(const Rational& other) : num_(other.num_), den_(other.den_) {
    if (other.big_ != nullptr) copy_big(other);
  }
  Rational(Rational&& other) noexcept : num_(other.num_), den_(other.den_), big_(other.big_) {
    other.num_ = 0;
    other.den_ = 1;
    other.big_ = nullptr;
  }
  Rational& operator=(const Rational& other) {
    if (big_ == nullptr && other.big_ == nullptr) {
      num_ = other.num_;
      den_ = other.den_;
    } else if (this != &other) {
      assign_slow(other);
    }
    return *this;
  }
  Rational& operator=(Rational&& other) noexcept {
    if (this != &other) {
      std::swap(num_, other.num_);
      std::swap(den_, other.den_);
      std::swap(big_, other.big_);
    }
    return *this;
  }
  ~Rational() {
    if (big_ != nullptr) free_big();
  }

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

  // this += a * b and this -= a * b without a temporary Rational.
  void add_product(const Rational& a, const Rational& b);
  void sub_product(const Rational& a, const Rational& b);

  int sign() const { return big_ == nullptr ? (num_ > 0) - (num_ < 0) : big_sign(); }
  bool is_zero() const { return big_ == nullptr && num_ == 0; }  // 0 is always small
  bool is_integer() const;
  // The value as a machine integer, if it is an integer that fits in 63 bits.
  bool to_int64(std::int64_t& out) const {
    if (big_ != nullptr || den_ != 1) return false;
    out = num_;
    return true;
  }
  Rational abs() const;
  Rational numerator() const;
  Rational denominator() const;
  // Number of bits of numerator plus denominator: a size measure for bounds.
  std::size_t bit_size() const;

  friend int compare(const Rational& a, const Rational& b);
  friend bool operator==(const Rational& a, const Rational& b) {
    if (a.big_ == nullptr || b.big_ == nullptr) return a.big_ == b.big_ && a.num_ == b.num_ && a.den_ == b.den_;
    return big_equal(a, b);
  }
  friend bool operator!=(const Rational& a, const Rational& b) { return !(a == b); }
  friend bool operator<(const Rational& a, const Rational& b) { return compare(a, b) < 0; }
  friend bool operator>(const Rational& a, const Rational& b) { return compare(a, b) > 0; }
  friend bool operator<=(const Rational& a, const Rational& b) { return compare(a, b) <= 0; }
  friend bool operator>=(const Rational& a, const Rational& b) { return compare(a, b) >= 0; }

  // "p" or "p/q" in lowest terms, q > 0.
  std::string to_string() const;
  // A double within one unit in the last place of the value (faithful).
  double to_double() const;
  std::size_t hash() const;

  // Integer helpers used to scale rows to primitive integer vectors.
  // Both arguments must be integers; results are nonnegative.
  static Rational gcd(const Rational& a, const Rational& b);
  static Rational lcm(const Rational& a, const Rational& b);

 private:
  friend class MpqView;
  friend void assign_mpq(Rational& target, const void* mpq);

  static constexpr long kLongMin = -0x7fffffffffffffffL - 1;

  void set_big_integer(long value);
  // *this = *scratch (a canonical mpq_t), leaving scratch with some other value.
  void take_mpq(void* scratch);
  // out = operation(a, b) on mpq_t's; out may be a or b (defined and used in rational.cpp).
  template <class Operation>
  static void through_gmp(Rational& out, const Rational& a, const Rational& b, Operation operation);
  // this += a * b, or this -= a * b when `subtract`.
  void accumulate_product(const Rational& a, const Rational& b, bool subtract);
  void copy_big(const Rational& other);
  void assign_slow(const Rational& other);
  void free_big();
  int big_sign() const;
  static bool big_equal(const Rational& a, const Rational& b);

  // Small form (big_ == nullptr): num_ / den_ in lowest terms, den_ > 0,
  // num_ != INT64_MIN (so that negation and |num_| stay in range).
  std::int64_t num_ = 0;
  std::int64_t den_ = 1;
  void* big_ = nullptr;  // the mpq_t of a value that does not fit the small form
};

std::ostream& operator<<(std::ostream& out, const Rational& value);

}  // namespace interlock

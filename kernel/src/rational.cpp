#include "interlock/kernel/rational.h"

#include <gmp.h>

#include <cmath>
#include <ostream>
#include <stdexcept>

namespace interlock {
namespace {

static_assert(sizeof(mpq_t) <= 32, "Rational storage too small for mpq_t");
static_assert(alignof(__mpq_struct) <= 8, "Rational storage misaligned for mpq_t");

mpq_ptr q(void* raw) { return static_cast<mpq_ptr>(raw); }
mpq_srcptr q(const void* raw) { return static_cast<mpq_srcptr>(raw); }

}  // namespace

Rational::Rational() { mpq_init(q(storage_)); }

Rational::Rational(long value) {
  mpq_init(q(storage_));
  mpq_set_si(q(storage_), value, 1);
}

Rational::Rational(long numerator, long denominator) {
  if (denominator == 0) throw std::domain_error("rational with zero denominator");
  mpq_init(q(storage_));
  mpz_set_si(mpq_numref(q(storage_)), numerator);
  mpz_set_si(mpq_denref(q(storage_)), denominator);
  mpq_canonicalize(q(storage_));
}

Rational::Rational(const Rational& other) {
  mpq_init(q(storage_));
  mpq_set(q(storage_), q(other.storage_));
}

Rational::Rational(Rational&& other) noexcept {
  mpq_init(q(storage_));
  mpq_swap(q(storage_), q(other.storage_));
}

Rational& Rational::operator=(const Rational& other) {
  if (this != &other) mpq_set(q(storage_), q(other.storage_));
  return *this;
}

Rational& Rational::operator=(Rational&& other) noexcept {
  if (this != &other) mpq_swap(q(storage_), q(other.storage_));
  return *this;
}

Rational::~Rational() { mpq_clear(q(storage_)); }

Rational Rational::from_double(double value) {
  if (!std::isfinite(value)) throw std::invalid_argument("not a finite number");
  Rational result;
  mpq_set_d(q(result.storage_), value);  // exact: every finite double is dyadic
  return result;
}

Rational Rational::from_canonical_string(const std::string& text) {
  Rational result;
  if (mpq_set_str(q(result.storage_), text.c_str(), 10) != 0)
    throw std::invalid_argument("not a rational: '" + text + "'");
  if (mpz_sgn(mpq_denref(q(result.storage_))) == 0)
    throw std::domain_error("rational with zero denominator");
  mpq_canonicalize(q(result.storage_));
  return result;
}

Rational Rational::power_of_ten(unsigned long exponent) {
  Rational result;
  mpz_ui_pow_ui(mpq_numref(q(result.storage_)), 10, exponent);
  return result;
}

Rational& Rational::operator+=(const Rational& other) {
  mpq_add(q(storage_), q(storage_), q(other.storage_));
  return *this;
}

Rational& Rational::operator-=(const Rational& other) {
  mpq_sub(q(storage_), q(storage_), q(other.storage_));
  return *this;
}

Rational& Rational::operator*=(const Rational& other) {
  mpq_mul(q(storage_), q(storage_), q(other.storage_));
  return *this;
}

Rational& Rational::operator/=(const Rational& other) {
  if (other.is_zero()) throw std::domain_error("division by zero");
  mpq_div(q(storage_), q(storage_), q(other.storage_));
  return *this;
}

Rational Rational::operator-() const {
  Rational result;
  mpq_neg(q(result.storage_), q(storage_));
  return result;
}

namespace {

// One scratch rational per thread, kept for the thread's lifetime.
mpq_ptr scratch() {
  thread_local struct Scratch {
    mpq_t value;
    Scratch() { mpq_init(value); }
    ~Scratch() { mpq_clear(value); }
  } s;
  return s.value;
}

}  // namespace

void Rational::add_product(const Rational& a, const Rational& b) {
  if (a.is_zero() || b.is_zero()) return;
  mpq_ptr product = scratch();
  mpq_mul(product, q(a.storage_), q(b.storage_));
  mpq_add(q(storage_), q(storage_), product);
}

void Rational::sub_product(const Rational& a, const Rational& b) {
  if (a.is_zero() || b.is_zero()) return;
  mpq_ptr product = scratch();
  mpq_mul(product, q(a.storage_), q(b.storage_));
  mpq_sub(q(storage_), q(storage_), product);
}

int Rational::sign() const { return mpq_sgn(q(storage_)); }

bool Rational::is_integer() const { return mpz_cmp_ui(mpq_denref(q(storage_)), 1) == 0; }

Rational Rational::abs() const {
  Rational result;
  mpq_abs(q(result.storage_), q(storage_));
  return result;
}

Rational Rational::numerator() const {
  Rational result;
  mpz_set(mpq_numref(q(result.storage_)), mpq_numref(q(storage_)));
  return result;
}

Rational Rational::denominator() const {
  Rational result;
  mpz_set(mpq_numref(q(result.storage_)), mpq_denref(q(storage_)));
  return result;
}

std::size_t Rational::bit_size() const {
  return mpz_sizeinbase(mpq_numref(q(storage_)), 2) + mpz_sizeinbase(mpq_denref(q(storage_)), 2);
}

int compare(const Rational& a, const Rational& b) {
  const int c = mpq_cmp(q(a.storage_), q(b.storage_));
  return (c > 0) - (c < 0);
}

bool operator==(const Rational& a, const Rational& b) {
  return mpq_equal(q(a.storage_), q(b.storage_)) != 0;
}

std::string Rational::to_string() const {
  char* text = mpq_get_str(nullptr, 10, q(storage_));
  std::string result(text);
  void (*free_function)(void*, size_t) = nullptr;
  mp_get_memory_functions(nullptr, nullptr, &free_function);
  free_function(text, result.size() + 1);
  return result;
}

double Rational::to_double() const { return mpq_get_d(q(storage_)); }

std::size_t Rational::hash() const {
  // Canonical form makes equal values hash equally.
  std::size_t h = 1469598103934665603ull;
  const auto mix = [&h](mpz_srcptr z) {
    h ^= static_cast<std::size_t>(mpz_sgn(z) + 1);
    for (std::size_t i = 0, n = mpz_size(z); i < n; ++i) {
      h ^= static_cast<std::size_t>(mpz_getlimbn(z, static_cast<mp_size_t>(i)));
      h *= 1099511628211ull;
    }
  };
  mix(mpq_numref(q(storage_)));
  mix(mpq_denref(q(storage_)));
  return h;
}

Rational Rational::gcd(const Rational& a, const Rational& b) {
  if (!a.is_integer() || !b.is_integer()) throw std::invalid_argument("gcd of non-integers");
  Rational result;
  mpz_gcd(mpq_numref(q(result.storage_)), mpq_numref(q(a.storage_)), mpq_numref(q(b.storage_)));
  return result;
}

Rational Rational::lcm(const Rational& a, const Rational& b) {
  if (!a.is_integer() || !b.is_integer()) throw std::invalid_argument("lcm of non-integers");
  Rational result;
  mpz_lcm(mpq_numref(q(result.storage_)), mpq_numref(q(a.storage_)), mpq_numref(q(b.storage_)));
  return result;
}

std::ostream& operator<<(std::ostream& out, const Rational& value) {
  return out << value.to_string();
}

}  // namespace interlock

#include "interlock/kernel/rational.h"

#include <gmp.h>

#include <cmath>
#include <limits>
#include <ostream>
#include <stdexcept>

#include "interlock/kernel/rational_gmp.h"

namespace interlock {
namespace {

static_assert(sizeof(long) == 8 && sizeof(mp_limb_t) == 8, "Rational's small form assumes 64-bit long and limbs");

using Wide = __int128;
using UWide = unsigned __int128;
constexpr std::int64_t kSmallMax = std::numeric_limits<std::int64_t>::max();

mpq_ptr big(void* p) { return static_cast<mpq_ptr>(p); }
mpq_srcptr big(const void* p) { return static_cast<mpq_srcptr>(p); }

std::uint64_t magnitude(std::int64_t v) {
  return v < 0 ? 0 - static_cast<std::uint64_t>(v) : static_cast<std::uint64_t>(v);
}

// Binary gcd; gcd(0, b) = b.
std::uint64_t gcd64(std::uint64_t a, std::uint64_t b) {
  if (a == 0) return b;
  if (b == 0) return a;
  const int shift = __builtin_ctzll(a | b);
  a >>= __builtin_ctzll(a);
  do {
    b >>= __builtin_ctzll(b);
    if (a > b) std::swap(a, b);
    b -= a;
  } while (b != 0);
  return a << shift;
}

bool fits_small(Wide v) { return v >= -kSmallMax && v <= kSmallMax; }

// One scratch mpq_t per thread and purpose, kept for the thread's lifetime,
// so that the large path allocates only when its values grow.
struct Scratch {
  mpq_t value;
  Scratch() { mpq_init(value); }
  ~Scratch() { mpq_clear(value); }
};
mpq_ptr result_scratch() {
  thread_local Scratch s;
  return s.value;
}
mpq_ptr product_scratch() {
  thread_local Scratch s;
  return s.value;
}

// The small-form arithmetic: each returns false, leaving n and m unchanged,
// when the exact result does not fit the small form (the caller then redoes
// it with GMP). The inputs are copies, so n and m may be the caller's own.

// a/b + c/d in lowest terms (Knuth, TAOCP 4.5.1: only gcds of denominators).
bool add_small(std::int64_t a, std::int64_t b, std::int64_t c, std::int64_t d, std::int64_t& n, std::int64_t& m) {
  if (b == 1 && d == 1) {
    std::int64_t sum;
    if (__builtin_add_overflow(a, c, &sum) || sum == std::numeric_limits<std::int64_t>::min()) return false;
    n = sum;
    m = 1;
    return true;
  }
  const std::uint64_t g = gcd64(static_cast<std::uint64_t>(b), static_cast<std::uint64_t>(d));
  if (g == 1) {
    const Wide num = Wide(a) * d + Wide(c) * b, den = Wide(b) * d;
    if (!fits_small(num) || den > kSmallMax) return false;
    n = static_cast<std::int64_t>(num);
    m = static_cast<std::int64_t>(den);
    return true;
  }
  const std::int64_t bg = b / static_cast<std::int64_t>(g), dg = d / static_cast<std::int64_t>(g);
  const Wide t = Wide(a) * dg + Wide(c) * bg;
  if (t == 0) {
    n = 0;
    m = 1;
    return true;
  }
  // 128-bit division is slow; t mostly fits in 64 bits.
  const bool narrow = fits_small(t);
  const std::uint64_t t_mod_g = narrow ? magnitude(static_cast<std::int64_t>(t)) % g
                                       : static_cast<std::uint64_t>((t < 0 ? UWide(-t) : UWide(t)) % g);
  const std::int64_t g2 = static_cast<std::int64_t>(gcd64(t_mod_g, g));
  const Wide num = narrow ? Wide(static_cast<std::int64_t>(t) / g2) : t / g2;
  const Wide den = Wide(bg) * (d / g2);
  if (!fits_small(num) || den > kSmallMax) return false;
  n = static_cast<std::int64_t>(num);
  m = static_cast<std::int64_t>(den);
  return true;
}

// (a/b) (c/d) in lowest terms, by cancelling across first.
bool multiply_small(std::int64_t a, std::int64_t b, std::int64_t c, std::int64_t d, std::int64_t& n, std::int64_t& m) {
  if (a == 0 || c == 0) {
    n = 0;
    m = 1;
    return true;
  }
  const std::int64_t g1 = d == 1 ? 1 : static_cast<std::int64_t>(gcd64(magnitude(a), static_cast<std::uint64_t>(d)));
  const std::int64_t g2 = b == 1 ? 1 : static_cast<std::int64_t>(gcd64(magnitude(c), static_cast<std::uint64_t>(b)));
  std::int64_t num, den;
  if (__builtin_mul_overflow(a / g1, c / g2, &num) || num == std::numeric_limits<std::int64_t>::min() ||
      __builtin_mul_overflow(b / g2, d / g1, &den))
    return false;
  n = num;
  m = den;
  return true;
}

// The value of a canonical mpq_t in small form, if it fits.
bool small_form_of(mpq_srcptr q, std::int64_t& n, std::int64_t& m) {
  mpz_srcptr num = mpq_numref(q), den = mpq_denref(q);
  if (mpz_size(num) > 1 || mpz_size(den) > 1) return false;
  const mp_limb_t nl = mpz_getlimbn(num, 0), dl = mpz_getlimbn(den, 0);
  if (nl > static_cast<mp_limb_t>(kSmallMax) || dl > static_cast<mp_limb_t>(kSmallMax)) return false;
  n = mpz_sgn(num) < 0 ? -static_cast<std::int64_t>(nl) : static_cast<std::int64_t>(nl);
  m = static_cast<std::int64_t>(dl);
  return true;
}

std::size_t bits_of(std::uint64_t v) { return v == 0 ? 1 : static_cast<std::size_t>(64 - __builtin_clzll(v)); }

}  // namespace

MpqView::MpqView(const Rational& value) {
  if (value.big_ != nullptr) {
    value_ = big(value.big_);
    return;
  }
  limbs_[0] = magnitude(value.num_);
  limbs_[1] = static_cast<mp_limb_t>(value.den_);
  mpz_roinit_n(&local_._mp_num, &limbs_[0], value.num_ < 0 ? -1 : 1);  // a zero limb normalises to 0
  mpz_roinit_n(&local_._mp_den, &limbs_[1], 1);
  value_ = &local_;
}

void assign_mpq(Rational& target, const void* mpq) {
  mpq_srcptr q = big(mpq);
  std::int64_t n, m;
  if (small_form_of(q, n, m)) {
    if (target.big_ != nullptr) target.free_big();
    target.num_ = n;
    target.den_ = m;
    return;
  }
  if (target.big_ == nullptr) {
    target.big_ = new __mpq_struct;
    mpq_init(big(target.big_));
  }
  if (big(target.big_) != q) mpq_set(big(target.big_), q);
}

template <class Operation>
void Rational::through_gmp(Rational& out, const Rational& a, const Rational& b, Operation operation) {
  mpq_ptr result = result_scratch();
  {
    const MpqView x(a), y(b);
    operation(result, x.get(), y.get());
  }
  out.take_mpq(result);
}

void Rational::take_mpq(void* scratch) {
  std::int64_t n, m;
  if (small_form_of(big(scratch), n, m)) {
    if (big_ != nullptr) free_big();
    num_ = n;
    den_ = m;
    return;
  }
  if (big_ == nullptr) {
    big_ = new __mpq_struct;
    mpq_init(big(big_));
  }
  mpq_swap(big(big_), big(scratch));  // no copy of the limbs
}

Rational::Rational(long numerator, long denominator) {
  if (denominator == 0) throw std::domain_error("rational with zero denominator");
  const std::uint64_t g = gcd64(magnitude(numerator), magnitude(denominator));
  Wide n = Wide(numerator) / Wide(g), d = Wide(denominator) / Wide(g);
  if (d < 0) {
    n = -n;
    d = -d;
  }
  if (fits_small(n) && d <= kSmallMax) {
    num_ = static_cast<std::int64_t>(n);
    den_ = static_cast<std::int64_t>(d);
    return;
  }
  mpq_ptr q = result_scratch();
  mpz_set_si(mpq_numref(q), numerator);
  mpz_set_si(mpq_denref(q), denominator);
  mpq_canonicalize(q);
  assign_mpq(*this, q);
}

void Rational::set_big_integer(long value) {
  mpq_ptr q = result_scratch();
  mpq_set_si(q, value, 1);
  assign_mpq(*this, q);
}

void Rational::copy_big(const Rational& other) {
  big_ = new __mpq_struct;
  mpq_init(big(big_));
  mpq_set(big(big_), big(other.big_));
}

void Rational::assign_slow(const Rational& other) {
  if (other.big_ == nullptr) {
    free_big();
    num_ = other.num_;
    den_ = other.den_;
  } else {
    assign_mpq(*this, other.big_);
  }
}

void Rational::free_big() {
  mpq_clear(big(big_));
  delete big(big_);
  big_ = nullptr;
  num_ = 0;
  den_ = 1;
}

int Rational::big_sign() const { return mpq_sgn(big(big_)); }

bool Rational::big_equal(const Rational& a, const Rational& b) { return mpq_equal(big(a.big_), big(b.big_)) != 0; }

Rational Rational::from_double(double value) {
  if (!std::isfinite(value)) throw std::invalid_argument("not a finite number");
  mpq_ptr q = result_scratch();
  mpq_set_d(q, value);  // exact: every finite double is dyadic
  return rational_from_mpq(q);
}

Rational Rational::from_canonical_string(const std::string& text) {
  mpq_ptr q = result_scratch();
  if (mpq_set_str(q, text.c_str(), 10) != 0) throw std::invalid_argument("not a rational: '" + text + "'");
  if (mpz_sgn(mpq_denref(q)) == 0) throw std::domain_error("rational with zero denominator");
  mpq_canonicalize(q);
  return rational_from_mpq(q);
}

Rational Rational::power_of_ten(unsigned long exponent) {
  mpq_ptr q = result_scratch();
  mpz_ui_pow_ui(mpq_numref(q), 10, exponent);
  mpz_set_ui(mpq_denref(q), 1);
  return rational_from_mpq(q);
}

Rational& Rational::operator+=(const Rational& other) {
  if (big_ == nullptr && other.big_ == nullptr && add_small(num_, den_, other.num_, other.den_, num_, den_))
    return *this;
  through_gmp(*this, *this, other, mpq_add);
  return *this;
}

Rational& Rational::operator-=(const Rational& other) {
  // -other.num_ is in range: the small form excludes INT64_MIN.
  if (big_ == nullptr && other.big_ == nullptr && add_small(num_, den_, -other.num_, other.den_, num_, den_))
    return *this;
  through_gmp(*this, *this, other, mpq_sub);
  return *this;
}

Rational& Rational::operator*=(const Rational& other) {
  if (big_ == nullptr && other.big_ == nullptr && multiply_small(num_, den_, other.num_, other.den_, num_, den_))
    return *this;
  through_gmp(*this, *this, other, mpq_mul);
  return *this;
}

Rational& Rational::operator/=(const Rational& other) {
  if (other.is_zero()) throw std::domain_error("division by zero");
  if (big_ == nullptr && other.big_ == nullptr) {
    const std::int64_t c = other.den_ * (other.num_ < 0 ? -1 : 1), d = other.num_ < 0 ? -other.num_ : other.num_;
    if (multiply_small(num_, den_, c, d, num_, den_)) return *this;
  }
  through_gmp(*this, *this, other, mpq_div);
  return *this;
}

Rational Rational::operator-() const {
  Rational result;
  if (big_ == nullptr) {
    result.num_ = -num_;
    result.den_ = den_;
  } else {
    result.copy_big(*this);
    mpq_neg(big(result.big_), big(result.big_));
  }
  return result;
}

void Rational::add_product(const Rational& a, const Rational& b) { accumulate_product(a, b, false); }

void Rational::sub_product(const Rational& a, const Rational& b) { accumulate_product(a, b, true); }

void Rational::accumulate_product(const Rational& a, const Rational& b, bool subtract) {
  if (a.is_zero() || b.is_zero()) return;
  if (big_ == nullptr && a.big_ == nullptr && b.big_ == nullptr) {
    std::int64_t n, m;
    // multiply_small never yields INT64_MIN, so -n cannot overflow.
    if (multiply_small(a.num_, a.den_, b.num_, b.den_, n, m) && add_small(num_, den_, subtract ? -n : n, m, num_, den_))
      return;
  }
  mpq_ptr product = product_scratch();
  {
    const MpqView x(a), y(b);
    mpq_mul(product, x.get(), y.get());
  }
  mpq_ptr result = result_scratch();
  {
    const MpqView self(*this);
    (subtract ? mpq_sub : mpq_add)(result, self.get(), product);
  }
  take_mpq(result);
}

bool Rational::is_integer() const { return big_ == nullptr ? den_ == 1 : mpz_cmp_ui(mpq_denref(big(big_)), 1) == 0; }

Rational Rational::abs() const { return sign() < 0 ? -*this : *this; }

Rational Rational::numerator() const {
  if (big_ == nullptr) return Rational(num_);
  mpq_ptr q = result_scratch();
  mpq_set_z(q, mpq_numref(big(big_)));
  return rational_from_mpq(q);
}

Rational Rational::denominator() const {
  if (big_ == nullptr) return Rational(den_);
  mpq_ptr q = result_scratch();
  mpq_set_z(q, mpq_denref(big(big_)));
  return rational_from_mpq(q);
}

std::size_t Rational::bit_size() const {
  if (big_ == nullptr) return bits_of(magnitude(num_)) + bits_of(static_cast<std::uint64_t>(den_));
  return mpz_sizeinbase(mpq_numref(big(big_)), 2) + mpz_sizeinbase(mpq_denref(big(big_)), 2);
}

int compare(const Rational& a, const Rational& b) {
  if (a.big_ == nullptr && b.big_ == nullptr) {
    if (a.den_ == b.den_) return (a.num_ > b.num_) - (a.num_ < b.num_);
    const Wide left = Wide(a.num_) * b.den_, right = Wide(b.num_) * a.den_;
    return (left > right) - (left < right);
  }
  const MpqView x(a), y(b);
  const int c = mpq_cmp(x.get(), y.get());
  return (c > 0) - (c < 0);
}

std::string Rational::to_string() const {
  if (big_ == nullptr) return den_ == 1 ? std::to_string(num_) : std::to_string(num_) + "/" + std::to_string(den_);
  char* text = mpq_get_str(nullptr, 10, big(big_));
  std::string result(text);
  void (*free_function)(void*, size_t) = nullptr;
  mp_get_memory_functions(nullptr, nullptr, &free_function);
  free_function(text, result.size() + 1);
  return result;
}

double Rational::to_double() const {
  // Integers below 2^53 convert exactly, and then one correctly rounded
  // division is faithful; otherwise GMP's truncation is.
  constexpr std::int64_t kExact = std::int64_t(1) << 53;
  if (big_ == nullptr && num_ >= -kExact && num_ <= kExact && den_ <= kExact)
    return static_cast<double>(num_) / static_cast<double>(den_);
  const MpqView view(*this);
  return mpq_get_d(view.get());
}

std::size_t Rational::hash() const {
  // The form is canonical, so equal values hash equally.
  std::size_t h = 1469598103934665603ull;
  if (big_ == nullptr) {
    for (const std::uint64_t word : {static_cast<std::uint64_t>(num_), static_cast<std::uint64_t>(den_)}) {
      h ^= word;
      h *= 1099511628211ull;
    }
    return h;
  }
  const auto mix = [&h](mpz_srcptr z) {
    h ^= static_cast<std::size_t>(mpz_sgn(z) + 1);
    for (std::size_t i = 0, n = mpz_size(z); i < n; ++i) {
      h ^= static_cast<std::size_t>(mpz_getlimbn(z, static_cast<mp_size_t>(i)));
      h *= 1099511628211ull;
    }
  };
  mix(mpq_numref(big(big_)));
  mix(mpq_denref(big(big_)));
  return h;
}

Rational Rational::gcd(const Rational& a, const Rational& b) {
  if (!a.is_integer() || !b.is_integer()) throw std::invalid_argument("gcd of non-integers");
  if (a.big_ == nullptr && b.big_ == nullptr)
    return Rational(static_cast<long>(gcd64(magnitude(a.num_), magnitude(b.num_))));
  const MpqView x(a), y(b);
  mpq_ptr q = result_scratch();
  mpz_gcd(mpq_numref(q), mpq_numref(x.get()), mpq_numref(y.get()));
  mpz_set_ui(mpq_denref(q), 1);
  return rational_from_mpq(q);
}

Rational Rational::lcm(const Rational& a, const Rational& b) {
  if (!a.is_integer() || !b.is_integer()) throw std::invalid_argument("lcm of non-integers");
  if (a.big_ == nullptr && b.big_ == nullptr) {
    if (a.num_ == 0 || b.num_ == 0) return Rational(0);
    const std::uint64_t x = magnitude(a.num_), y = magnitude(b.num_);
    const UWide l = UWide(x / gcd64(x, y)) * y;
    if (l <= static_cast<UWide>(kSmallMax)) return Rational(static_cast<long>(l));
  }
  const MpqView x(a), y(b);
  mpq_ptr q = result_scratch();
  mpz_lcm(mpq_numref(q), mpq_numref(x.get()), mpq_numref(y.get()));
  mpz_set_ui(mpq_denref(q), 1);
  return rational_from_mpq(q);
}

std::ostream& operator<<(std::ostream& out, const Rational& value) { return out << value.to_string(); }

}  // namespace interlock

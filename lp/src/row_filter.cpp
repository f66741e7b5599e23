#include "interlock/lp/row_filter.h"

#include <algorithm>
#include <cmath>

#include "interlock/kernel/rational_gmp.h"
#include "machine_integers.h"

namespace interlock {
namespace {

// |v| in [2^-400, 2^400] or v == 0: products of two such values and sums of a
// few of them neither overflow nor underflow, so every rounding error is
// relative.
bool in_range(double v) {
  const double m = std::fabs(v);
  return v == 0 || (m >= 0x1p-400 && m <= 0x1p400);
}

// Converts exactly-zero rationals to 0.0 and others with relative error
// below 2^-52 (GMP truncates); flags values out of range.
double convert(const Rational& r, bool& usable) {
  const double v = r.to_double();
  if (!in_range(v) || (v == 0 && !r.is_zero())) usable = false;
  return v;
}

constexpr int kIntegerBits = 62;

// x = N / D with D the lcm of the denominators, if all fit in kIntegerBits.
void set_integer_form(const Vector& x, ApproxPoint& p) {
  mpz_t lcm, n;
  mpz_init_set_ui(lcm, 1);
  mpz_init(n);
  bool fits = true;
  for (const Rational& r : x) mpz_lcm(lcm, lcm, mpq_denref(MpqView(r).get()));
  fits = mpz_sizeinbase(lcm, 2) <= kIntegerBits;
  for (std::size_t j = 0; j < x.size() && fits; ++j) {
    const MpqView entry(x[j]);
    mpz_divexact(n, lcm, mpq_denref(entry.get()));
    mpz_mul(n, n, mpq_numref(entry.get()));
    fits = mpz_sizeinbase(n, 2) <= kIntegerBits;
    if (fits) p.numerators.push_back(mpz_get_si(n));
  }
  if (fits) {
    p.denominator = mpz_get_si(lcm);
    p.bits = bit_length(p.denominator);
    for (std::int64_t v : p.numerators) p.bits = std::max(p.bits, bit_length(v));
  } else {
    p.numerators.clear();
  }
  mpz_clear(n);
  mpz_clear(lcm);
}

}  // namespace

RowFilter::IntegerRow RowFilter::integer_row(const Halfspace& h) {
  IntegerRow row;
  bool fits = true;
  const auto take = [&fits, &row](const Rational& r) {
    std::int64_t v = 0;
    fits = fits && r.to_int64(v) && bit_length(v) <= kIntegerBits;
    row.bits = std::max(row.bits, bit_length(v));
    return v;
  };
  for (const Rational& x : h.a) row.a.push_back(take(x));
  row.b = take(h.b);
  if (!fits) row.bits = -1;
  return row;
}

ApproxPoint approximate(const Vector& x) {
  ApproxPoint p;
  p.usable = true;
  p.value.reserve(x.size());
  for (const Rational& r : x) p.value.push_back(convert(r, p.usable));
  set_integer_form(x, p);
  return p;
}

RowFilter::RowFilter(const std::vector<Halfspace>& table) : table_(&table) { sync(); }

void RowFilter::sync() {
  for (std::size_t i = rows_.size(); i < table_->size(); ++i) {
    const Halfspace& h = (*table_)[i];
    ApproximateRow row;
    row.usable = true;
    for (const Rational& x : h.a) {
      row.a.push_back(convert(x, row.usable));
      row.norm += std::fabs(row.a.back());
    }
    row.b = convert(h.b, row.usable);
    rows_.push_back(std::move(row));
    integer_rows_.push_back(integer_row(h));
  }
}

int RowFilter::excess_sign(std::size_t i, const Vector& x, const ApproxPoint& approx) const {
  const ApproximateRow& row = rows_[i];
  if (row.usable && approx.usable) {
    double sum = -row.b, magnitude = std::fabs(row.b);
    for (std::size_t j = 0; j < row.a.size(); ++j) {
      const double term = row.a[j] * approx.value[j];
      sum += term;
      magnitude += std::fabs(term);
    }
    // Each input carries relative error < 2^-52, each product and sum adds
    // 2^-53: the total is below (n + 4) 2^-52 * magnitude; doubled for margin.
    const double bound = 2.0 * static_cast<double>(row.a.size() + 4) * 0x1p-52 * magnitude;
    if (sum > bound) return 1;
    if (sum < -bound) return -1;
  }
  // sign(a . N - b D) = sign(a . x - b), D > 0; d + 1 products of at most
  // `bits` bits each sum to less than 2^126.
  const IntegerRow& integer = integer_rows_[i];
  if (integer.bits >= 0 && approx.denominator > 0 &&
      integer.bits + approx.bits + bit_length(static_cast<std::int64_t>(integer.a.size() + 1)) <= 126) {
    Wide sum = -static_cast<Wide>(integer.b) * approx.denominator;
    for (std::size_t j = 0; j < integer.a.size(); ++j) sum += static_cast<Wide>(integer.a[j]) * approx.numerators[j];
    return (sum > 0) - (sum < 0);
  }
  return excess((*table_)[i], x).sign();
}

double RowFilter::approximate_score(std::size_t i, const Vector& x, const ApproxPoint& approx) const {
  const ApproximateRow& row = rows_[i];
  double value;
  if (row.usable && approx.usable) {
    value = -row.b;
    for (std::size_t j = 0; j < row.a.size(); ++j) value += row.a[j] * approx.value[j];
  } else {
    value = excess((*table_)[i], x).to_double();
  }
  return row.norm > 0 ? value / row.norm : value;
}

bool RowFilter::all_contain(std::size_t begin, std::size_t end, const Vector& x, const ApproxPoint& approx) const {
  for (std::size_t i = begin; i < end; ++i)
    if (excess_sign(i, x, approx) > 0) return false;
  return true;
}

}  // namespace interlock

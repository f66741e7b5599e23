#include "interlock/lp/row_filter.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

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
  const std::size_t rows = table_->size();
  if (rows == scalars_.size()) return;
  if (scalars_.empty()) width_ = table_->front().a.size();
  // Exactly the table's size when the filter first sees it (a search table
  // is built whole), doubling when rows come a few at a time.
  const std::size_t capacity = std::max(rows, 2 * scalars_.size());
  scalars_.reserve(capacity);
  approximate_entries_.reserve(capacity * width_);
  integer_entries_.reserve(capacity * width_);
  for (std::size_t i = scalars_.size(); i < rows; ++i) append((*table_)[i]);
}

void RowFilter::append(const Halfspace& h) {
  if (h.a.size() != width_) throw std::invalid_argument("RowFilter: rows of different lengths");
  Scalars row;
  row.usable = true;
  bool integral = true;
  const auto take_integer = [&](const Rational& r) {
    std::int64_t v = 0;
    integral = integral && r.to_int64(v) && bit_length(v) <= kIntegerBits;
    row.integer_bits = std::max(row.integer_bits, bit_length(v));
    return v;
  };
  for (const Rational& x : h.a) {
    approximate_entries_.push_back(convert(x, row.usable));
    row.norm += std::fabs(approximate_entries_.back());
    integer_entries_.push_back(take_integer(x));
  }
  row.b = convert(h.b, row.usable);
  row.integer_b = take_integer(h.b);
  if (!integral) row.integer_bits = -1;
  scalars_.push_back(row);
}

int RowFilter::excess_sign(std::size_t i, const Vector& x, const ApproxPoint& approx) const {
  const Scalars& row = scalars_[i];
  const double* a = approximate_entries_.data() + i * width_;
  if (row.usable && approx.usable) {
    double sum = -row.b, magnitude = std::fabs(row.b);
    for (std::size_t j = 0; j < width_; ++j) {
      const double term = a[j] * approx.value[j];
      sum += term;
      magnitude += std::fabs(term);
    }
    // Each input carries relative error < 2^-52, each product and sum adds
    // 2^-53: the total is below (n + 4) 2^-52 * magnitude; doubled for margin.
    const double bound = 2.0 * static_cast<double>(width_ + 4) * 0x1p-52 * magnitude;
    if (sum > bound) return 1;
    if (sum < -bound) return -1;
  }
  // sign(a . N - b D) = sign(a . x - b), D > 0; d + 1 products of at most
  // `bits` bits each sum to less than 2^126.
  if (row.integer_bits >= 0 && approx.denominator > 0 &&
      row.integer_bits + approx.bits + bit_length(static_cast<std::int64_t>(width_ + 1)) <= 126) {
    const std::int64_t* integer = integer_entries_.data() + i * width_;
    Wide sum = -static_cast<Wide>(row.integer_b) * approx.denominator;
    for (std::size_t j = 0; j < width_; ++j) sum += static_cast<Wide>(integer[j]) * approx.numerators[j];
    return (sum > 0) - (sum < 0);
  }
  return excess((*table_)[i], x).sign();
}

double RowFilter::approximate_score(std::size_t i, const Vector& x, const ApproxPoint& approx) const {
  const ApproximateRow row = approximate_row(i);
  double value;
  if (row.usable && approx.usable) {
    value = -row.b;
    for (std::size_t j = 0; j < width_; ++j) value += row.a[j] * approx.value[j];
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

// A certified floating-point filter for the sign of a . x - b.
//
// The sign is decided in double precision when the rounding-error bound
// proves it, and exactly otherwise: in 128-bit integers when the row is
// integral and the point has a common denominator, all small enough that no
// sum can overflow, else in rationals. Every answer is exact. Values whose
// magnitude lies outside [2^-400, 2^400] (where the error model could
// underflow or overflow) always take an exact path.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "interlock/lp/halfspace.h"

namespace interlock {

struct ApproxPoint {
  std::vector<double> value;
  bool usable = false;  // false: coordinates out of the filter's range
  // x = numerators / denominator exactly, when all of them fit in 62 bits
  // (denominator 0 otherwise); bits: the largest bit length among them.
  std::vector<std::int64_t> numerators;
  std::int64_t denominator = 0;
  int bits = 0;
};

ApproxPoint approximate(const Vector& x);

// A table row in doubles (each entry within 2^-52 relative of the exact one):
// a view into the filter's storage, valid until the next sync().
struct ApproximateRow {
  const double* a = nullptr;  // the row's d entries
  double b = 0;
  double norm = 0;      // |a|_1
  bool usable = false;  // false: some entry out of the filter's range
};

class RowFilter {
 public:
  // Keeps a reference to `table`; rows appended to it later are picked up by
  // sync(). Rows must not change once the filter has seen them, and all
  // have the same length (else std::invalid_argument).
  explicit RowFilter(const std::vector<Halfspace>& table);

  void sync();

  // Exact sign of a_i . x - b_i; `approx` must be approximate(x).
  int excess_sign(std::size_t i, const Vector& x, const ApproxPoint& approx) const;

  // (a_i . x - b_i) / |a_i|_1 approximately, for ranking violated rows only.
  double approximate_score(std::size_t i, const Vector& x, const ApproxPoint& approx) const;

  bool all_contain(std::size_t begin, std::size_t end, const Vector& x, const ApproxPoint& approx) const;

  const std::vector<Halfspace>& table() const { return *table_; }
  // Row i as seen so far by sync().
  ApproximateRow approximate_row(std::size_t i) const {
    const Scalars& row = scalars_[i];
    return {approximate_entries_.data() + i * width_, row.b, row.norm, row.usable};
  }

 private:
  // Per row: b and |a|_1 in doubles; the row in integers when every entry
  // has at most 62 bits (integer_bits: the largest bit length; < 0: not).
  struct Scalars {
    double b = 0;
    double norm = 0;
    std::int64_t integer_b = 0;
    int integer_bits = -1;
    bool usable = false;
  };
  void append(const Halfspace& h);

  const std::vector<Halfspace>* table_;
  // Entries of row i at [i * width_, (i + 1) * width_): one allocation for
  // all rows, not one per row (search tables hold hundreds of thousands).
  std::size_t width_ = 0;
  std::vector<double> approximate_entries_;
  std::vector<std::int64_t> integer_entries_;
  std::vector<Scalars> scalars_;
};

}  // namespace interlock

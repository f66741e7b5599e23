// Exact reading of numbers as they are written in input files.
//
// Accepted spellings (optional leading sign everywhere):
//   integers        12, -7, +3
//   fractions       3/7, -10/4        (denominator digits, nonzero)
//   decimals        0.1, .5, 5., 1.25e-3, 1E400
// "0.1" is exactly 1/10: no binary floating point is involved.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

#include "interlock/kernel/rational.h"

namespace interlock {

// Thrown for text that is not a number in the grammar above; what() says why.
class NumberSyntaxError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Largest accepted |exponent| in decimal notation: 10^100000 already has
// 332 193 bits; larger ones would only exhaust memory.
inline constexpr long kMaxDecimalExponent = 100000;

Rational parse_number(std::string_view text);

}  // namespace interlock

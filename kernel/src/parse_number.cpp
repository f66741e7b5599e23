#include "interlock/kernel/parse_number.h"

#include <cctype>

namespace interlock {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

std::size_t count_digits(std::string_view text, std::size_t from) {
  std::size_t end = from;
  while (end < text.size() && is_digit(text[end])) ++end;
  return end - from;
}

[[noreturn]] void fail(std::string_view text, const std::string& why) {
  throw NumberSyntaxError("malformed number \"" + std::string(text) + "\": " + why);
}

}  // namespace

Rational parse_number(std::string_view text) {
  if (text.empty()) fail(text, "empty");
  std::size_t pos = 0;
  bool negative = false;
  if (text[0] == '+' || text[0] == '-') {
    negative = text[0] == '-';
    pos = 1;
  }
  const std::size_t int_digits = count_digits(text, pos);
  const std::string int_part(text.substr(pos, int_digits));
  pos += int_digits;

  Rational value;
  if (pos < text.size() && text[pos] == '/') {
    if (int_digits == 0) fail(text, "fraction without numerator");
    const std::size_t den_digits = count_digits(text, pos + 1);
    if (den_digits == 0) fail(text, "fraction without denominator");
    if (pos + 1 + den_digits != text.size()) fail(text, "unexpected character after the denominator");
    const std::string den_part(text.substr(pos + 1, den_digits));
    if (den_part.find_first_not_of('0') == std::string::npos) fail(text, "zero denominator");
    value = Rational::from_canonical_string(int_part + "/" + den_part);
  } else {
    std::string frac_part;
    if (pos < text.size() && text[pos] == '.') {
      const std::size_t frac_digits = count_digits(text, pos + 1);
      frac_part = std::string(text.substr(pos + 1, frac_digits));
      pos += 1 + frac_digits;
    }
    if (int_digits == 0 && frac_part.empty()) fail(text, "no digits");
    long exponent = 0;
    if (pos < text.size() && (text[pos] == 'e' || text[pos] == 'E')) {
      ++pos;
      bool exp_negative = false;
      if (pos < text.size() && (text[pos] == '+' || text[pos] == '-')) {
        exp_negative = text[pos] == '-';
        ++pos;
      }
      const std::size_t exp_digits = count_digits(text, pos);
      if (exp_digits == 0) fail(text, "exponent without digits");
      for (std::size_t i = pos; i < pos + exp_digits; ++i) {
        exponent = exponent * 10 + (text[i] - '0');
        if (exponent > kMaxDecimalExponent) fail(text, "exponent beyond +-" + std::to_string(kMaxDecimalExponent));
      }
      if (exp_negative) exponent = -exponent;
      pos += exp_digits;
    }
    if (pos != text.size()) fail(text, "unexpected character '" + std::string(1, text[pos]) + "'");
    // value = (int_part frac_part) * 10^(exponent - |frac_part|)
    std::string digits = int_part + frac_part;
    if (digits.empty()) digits = "0";
    value = Rational::from_canonical_string(digits);
    const long shift = exponent - static_cast<long>(frac_part.size());
    if (shift > 0) value *= Rational::power_of_ten(static_cast<unsigned long>(shift));
    if (shift < 0) value /= Rational::power_of_ten(static_cast<unsigned long>(-shift));
  }
  return negative ? -value : value;
}

}  // namespace interlock

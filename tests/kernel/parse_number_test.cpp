#include "interlock/kernel/parse_number.h"

#include <gtest/gtest.h>

namespace interlock {
namespace {

TEST(ParseNumber, IntegersFractionsDecimals) {
  EXPECT_EQ(parse_number("12"), Rational(12));
  EXPECT_EQ(parse_number("-7"), Rational(-7));
  EXPECT_EQ(parse_number("+3"), Rational(3));
  EXPECT_EQ(parse_number("3/7"), Rational(3, 7));
  EXPECT_EQ(parse_number("-10/4"), Rational(-5, 2));
  EXPECT_EQ(parse_number("0.1"), Rational(1, 10));
  EXPECT_EQ(parse_number(".5"), Rational(1, 2));
  EXPECT_EQ(parse_number("5."), Rational(5));
  EXPECT_EQ(parse_number("1.25e-3"), Rational(1, 800));
  EXPECT_EQ(parse_number("-2E2"), Rational(-200));
  EXPECT_EQ(parse_number("0"), Rational(0));
  EXPECT_EQ(parse_number("-0.0"), Rational(0));
}

TEST(ParseNumber, DecimalIsNotBinary) {
  // 0.1 + 0.2 == 0.3 exactly, unlike doubles.
  EXPECT_EQ(parse_number("0.1") + parse_number("0.2"), parse_number("0.3"));
}

TEST(ParseNumber, HugeValuesAreExact) {
  const Rational big = parse_number("1e400");
  EXPECT_EQ(big, Rational::power_of_ten(400));
  EXPECT_EQ(parse_number("1e-400") * big, Rational(1));
  const std::string digits(500, '9');
  const Rational n = parse_number(digits);
  EXPECT_EQ(n + Rational(1), Rational::power_of_ten(500));
  EXPECT_EQ(n.to_string(), digits);
}

TEST(ParseNumber, MalformedTextIsRejected) {
  for (const char* bad : {"",   "1.2.3", "1/0",   "nan",   "inf", "-",  "+",    ".",   "e5",  "1e",    "1e+",
                          "1/", "/2",    "1/2/3", "1.5/2", " 1",  "1 ", "0x10", "1,5", "--1", "1e5.5", "3/-4"}) {
    EXPECT_THROW(parse_number(bad), NumberSyntaxError) << bad;
  }
}

TEST(ParseNumber, ErrorMessageQuotesTheText) {
  try {
    parse_number("1.2.3");
    FAIL();
  } catch (const NumberSyntaxError& e) {
    EXPECT_NE(std::string(e.what()).find("\"1.2.3\""), std::string::npos);
  }
}

TEST(ParseNumber, AbsurdExponentIsAnErrorNotAHang) {
  EXPECT_THROW(parse_number("1e999999999999"), NumberSyntaxError);
  EXPECT_NO_THROW(parse_number("1e100000"));
}

}  // namespace
}  // namespace interlock

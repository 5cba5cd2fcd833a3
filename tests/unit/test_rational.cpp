// Exact parsing of numbers: num/den and decimal notation, and the limits that keep hostile
// tokens from costing unbounded memory or time.
#include <gtest/gtest.h>

#include <optional>
#include <random>
#include <string>

#include "flexhex/core/rational.hpp"

namespace {

using flexhex::core::isIntegerOrFractionSyntax;
using flexhex::core::parseRational;
using flexhex::core::Rational;
using flexhex::core::RationalParseError;
using flexhex::core::RationalParseLimits;

Rational q(long num, long den = 1) {
  Rational r(num, den);
  r.canonicalize();
  return r;
}

/// The error parseRational reports for `token`, or nullopt if it parses.
std::optional<RationalParseError> errorOf(const std::string& token,
                                          const RationalParseLimits& limits = {}) {
  RationalParseError error{};
  if (parseRational(token, &error, limits)) return std::nullopt;
  return error;
}

TEST(Rational, Integers) {
  EXPECT_EQ(*parseRational("0"), q(0));
  EXPECT_EQ(*parseRational("42"), q(42));
  EXPECT_EQ(*parseRational("-42"), q(-42));
  EXPECT_EQ(*parseRational("+42"), q(42));
  EXPECT_EQ(*parseRational("007"), q(7));
  const std::string big = "123456789012345678901234567890";
  EXPECT_EQ(*parseRational(big), Rational(mpz_class(big)));
}

TEST(Rational, Fractions) {
  EXPECT_EQ(*parseRational("1/2"), q(1, 2));
  EXPECT_EQ(*parseRational("+1/2"), q(1, 2));
  EXPECT_EQ(*parseRational("-1/2"), q(-1, 2));
  // Canonicalised: equal values compare equal whatever their spelling.
  const Rational r = *parseRational("6/4");
  EXPECT_EQ(r, q(3, 2));
  EXPECT_EQ(r.get_num(), 3);
  EXPECT_EQ(r.get_den(), 2);
  EXPECT_EQ(*parseRational("-10/5"), q(-2));
  EXPECT_EQ(*parseRational("0/5"), q(0));
  EXPECT_EQ(parseRational("0/5")->get_den(), 1);
  // A sample-file-sized fraction.
  EXPECT_EQ(*parseRational("-4981016887320067/2251799813685248"),
            Rational(mpz_class("-4981016887320067"), mpz_class("2251799813685248")));
}

TEST(Rational, FractionsOfUpTo38DigitsMatchGmp) {
  // Read on 128-bit integers with a binary gcd below 39 digits (the non-dyadic parameters of
  // the samples have ~27); the results must equal GMP's canonical form, at the limit too.
  std::mt19937_64 rng(12);
  const auto digits = [&](std::size_t n) {
    std::string d(1, static_cast<char>('1' + rng() % 9));
    while (d.size() < n) d += static_cast<char>('0' + rng() % 10);
    return d;
  };
  for (int i = 0; i < 2000; ++i) {
    const std::size_t nd = 19 + rng() % 21, dd = 1 + rng() % 39;  // up to 39: both paths
    // A shared factor half of the time, so that the gcd has work to do.
    const mpz_class common = i % 2 == 0 ? mpz_class(1) : mpz_class(digits(1 + rng() % 12));
    mpz_class num(digits(nd)), den(digits(dd));
    if (mpz_class(num * common).get_str().size() <= 39) num *= common;
    if (mpz_class(den * common).get_str().size() <= 39) den *= common;
    const std::string token = (i % 3 == 0 ? "-" : "") + num.get_str() + "/" + den.get_str();
    Rational expected(mpz_class(i % 3 == 0 ? -num : num), den);
    expected.canonicalize();
    const auto r = parseRational(token);
    ASSERT_TRUE(r) << token;
    EXPECT_EQ(*r, expected) << token;
    EXPECT_EQ(r->get_den(), expected.get_den()) << token;
  }
  const std::string max38(38, '9');
  EXPECT_EQ(*parseRational(max38 + "/" + max38), q(1));
  EXPECT_EQ(*parseRational("-0/" + max38), q(0));
  EXPECT_FALSE(parseRational("5/" + std::string(30, '0')));
  EXPECT_EQ(*parseRational("340282366920938463463374607431768211456/2"),  // 2^128 (39 digits)
            Rational(mpz_class("170141183460469231731687303715884105728")));
}

TEST(Rational, NegativeZero) {
  for (const char* token : {"-0", "-0.0", "-0/3", "-0e7", "-.0", "+0", "-0.000e-5"}) {
    const auto r = parseRational(token);
    ASSERT_TRUE(r) << token;
    EXPECT_EQ(*r, 0) << token;
    EXPECT_EQ(sgn(*r), 0) << token;
  }
}

TEST(Rational, DecimalsAreExact) {
  EXPECT_EQ(*parseRational("0.1"), q(1, 10));  // not the double nearest to 0.1
  EXPECT_NE(*parseRational("0.1"), Rational(0.1));
  EXPECT_EQ(*parseRational("1e-3"), q(1, 1000));
  EXPECT_EQ(*parseRational("1E-3"), q(1, 1000));
  EXPECT_EQ(*parseRational("1.5e2"), q(150));
  EXPECT_EQ(*parseRational("-2.5E-1"), q(-1, 4));
  EXPECT_EQ(*parseRational("2.5e+1"), q(25));
  EXPECT_EQ(*parseRational(".5"), q(1, 2));
  EXPECT_EQ(*parseRational("5."), q(5));
  EXPECT_EQ(*parseRational("1.0"), q(1));
  // The samples write doubles exactly in decimal: this one is 1867140614112093 / 2^51.
  EXPECT_EQ(*parseRational("0.829177000000000052892801249981857836246490478515625"),
            Rational(mpz_class("1867140614112093"), mpz_class(2251799813685248L)));
  EXPECT_EQ(*parseRational("0.829177000000000052892801249981857836246490478515625"),
            Rational(0.829177));
}

TEST(Rational, ExponentLeadingZeros) {
  // Only significant digits count against the exponent limit.
  EXPECT_EQ(*parseRational("1e0000000003"), q(1000));
  EXPECT_EQ(*parseRational("1e-00000000000000000002"), q(1, 100));
  EXPECT_EQ(*parseRational("7e0000000000"), q(7));
}

TEST(Rational, ExponentLimits) {
  const auto atLimit = parseRational("1e4096");
  ASSERT_TRUE(atLimit);
  EXPECT_EQ(*atLimit, Rational(mpz_class("1" + std::string(4096, '0'))));
  EXPECT_TRUE(parseRational("1e-4096"));
  EXPECT_EQ(errorOf("1e4097"), RationalParseError::kExponentTooLarge);
  EXPECT_EQ(errorOf("1e-4097"), RationalParseError::kExponentTooLarge);
  EXPECT_EQ(errorOf("1e9999999999"), RationalParseError::kExponentTooLarge);
  EXPECT_EQ(errorOf("1e99999999999999999999999999999"), RationalParseError::kExponentTooLarge);
  RationalParseLimits tight;
  tight.maxDecimalExponent = 10;
  EXPECT_TRUE(parseRational("1e10", nullptr, tight));
  EXPECT_EQ(errorOf("1e11", tight), RationalParseError::kExponentTooLarge);
}

TEST(Rational, DigitLimits) {
  const std::string limit(4096, '9');
  const std::string over(4097, '9');
  EXPECT_TRUE(parseRational(limit));
  EXPECT_EQ(errorOf(over), RationalParseError::kTooLong);
  EXPECT_EQ(errorOf("-" + over), RationalParseError::kTooLong);
  EXPECT_EQ(errorOf(over + "/3"), RationalParseError::kTooLong);
  EXPECT_EQ(errorOf("3/" + over), RationalParseError::kTooLong);
  EXPECT_EQ(errorOf("0." + over), RationalParseError::kTooLong);
  EXPECT_EQ(errorOf(over + ".5"), RationalParseError::kTooLong);
  EXPECT_TRUE(parseRational(limit + "." + limit + "e-4096"));
  RationalParseLimits tight;
  tight.maxDigits = 3;
  EXPECT_TRUE(parseRational("999/999", nullptr, tight));
  EXPECT_EQ(errorOf("1000", tight), RationalParseError::kTooLong);
  EXPECT_EQ(errorOf("1/1000", tight), RationalParseError::kTooLong);
}

TEST(Rational, HugeTokensAreRejectedQuickly) {
  // A megabyte of digits: rejected by length, without building a megabyte integer.
  const std::string huge(1 << 20, '7');
  EXPECT_EQ(errorOf(huge), RationalParseError::kTooLong);
  EXPECT_EQ(errorOf("1/" + huge), RationalParseError::kTooLong);
  EXPECT_EQ(errorOf("1e" + huge), RationalParseError::kExponentTooLarge);
}

TEST(Rational, SyntaxErrors) {
  for (const char* token :
       {"+",     "-",     ".",     "e5",   "1e",       "1e+",  "1e-", "1/",   "/2",
        "1/2/3", "1.5/2", "1/2e3", "1/-2", "1/+2",     "--1",  "+-1", "1..2", "1.2.3",
        "0x10",  "inf",   "-inf",  "nan",  "NaN",      "1,5",  " 1",  "1 ",   "1f",
        "1e5.0", "e",     "E",     "1ee5", "\xd9\xa1", "1/2 ", "1\t", "1_000"}) {
    EXPECT_EQ(errorOf(token), RationalParseError::kSyntax) << "'" << token << "'";
  }
  EXPECT_EQ(errorOf(std::string("1\0", 2)), RationalParseError::kSyntax);
  EXPECT_EQ(errorOf(std::string("\0"
                                "1",
                                2)),
            RationalParseError::kSyntax);
}

TEST(Rational, EmptyAndZeroDenominator) {
  EXPECT_EQ(errorOf(""), RationalParseError::kEmpty);
  EXPECT_EQ(errorOf("1/0"), RationalParseError::kZeroDenominator);
  EXPECT_EQ(errorOf("0/0"), RationalParseError::kZeroDenominator);
  EXPECT_EQ(errorOf("-5/000"), RationalParseError::kZeroDenominator);
  EXPECT_EQ(errorOf("+5/0"), RationalParseError::kZeroDenominator);
}

TEST(Rational, NullErrorPointerIsAllowed) {
  EXPECT_FALSE(parseRational("abc", nullptr));
  EXPECT_FALSE(parseRational("1/0"));
}

TEST(Rational, DescribeNamesEveryError) {
  for (RationalParseError e : {RationalParseError::kEmpty, RationalParseError::kSyntax,
                               RationalParseError::kZeroDenominator, RationalParseError::kTooLong,
                               RationalParseError::kExponentTooLarge}) {
    EXPECT_FALSE(flexhex::core::describe(e).empty());
  }
  EXPECT_EQ(flexhex::core::describe(RationalParseError::kZeroDenominator), "zero denominator");
}

TEST(Rational, IntegerOrFractionSyntax) {
  EXPECT_TRUE(isIntegerOrFractionSyntax("12"));
  EXPECT_TRUE(isIntegerOrFractionSyntax("-3/4"));
  EXPECT_TRUE(isIntegerOrFractionSyntax("+1/2"));
  EXPECT_FALSE(isIntegerOrFractionSyntax("1.0"));
  EXPECT_FALSE(isIntegerOrFractionSyntax("1e3"));
  EXPECT_FALSE(isIntegerOrFractionSyntax("1E3"));
  EXPECT_FALSE(isIntegerOrFractionSyntax(".5"));
}

TEST(Rational, ToStringRoundTrips) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 200; ++i) {
    const long num = static_cast<long>(rng() % 2000001) - 1000000;
    const long den = static_cast<long>(rng() % 1000) + 1;
    const Rational r = q(num, den);
    const std::string s = flexhex::core::toString(r);
    const auto back = parseRational(s);
    ASSERT_TRUE(back) << s;
    EXPECT_EQ(*back, r) << s;
  }
}

TEST(Rational, DoubleConversions) {
  EXPECT_EQ(flexhex::core::toDouble(q(1, 4)), 0.25);
  EXPECT_EQ(flexhex::core::fromDouble(0.1), Rational(0.1));
  EXPECT_NE(flexhex::core::fromDouble(0.1), q(1, 10));
  const flexhex::core::Vec3Q v(q(1, 2), q(-3), q(0));
  const flexhex::core::Vec3d d = flexhex::core::toDouble(v);
  EXPECT_EQ(d[0], 0.5);
  EXPECT_EQ(d[1], -3.0);
  EXPECT_EQ(d[2], 0.0);
}

}  // namespace

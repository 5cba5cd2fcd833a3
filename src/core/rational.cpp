#include "flexhex/core/rational.hpp"

#include <cctype>
#include <cstdint>
#include <numeric>
#include <string>
#include <utility>

namespace flexhex::core {
namespace {

bool isDigit(char c) {
  return c >= '0' && c <= '9';
}

/// Reads a run of digits starting at `pos`; returns its length.
std::size_t digitRun(std::string_view s, std::size_t pos) {
  std::size_t n = 0;
  while (pos + n < s.size() && isDigit(s[pos + n])) ++n;
  return n;
}

std::optional<Rational> fail(RationalParseError* error, RationalParseError what) {
  if (error != nullptr) *error = what;
  return std::nullopt;
}

mpz_class digitsToInteger(std::string_view digits) {
  mpz_class z;
  if (digits.empty()) return z;
  // mpz_set_str needs a NUL-terminated string; the digits were validated before.
  z.set_str(std::string(digits), 10);
  return z;
}

/// Up to 18 decimal digits always fit an int64 (10^18 < 2^63).
constexpr std::size_t kMachineDigits = 18;

std::uint64_t smallDigits(std::string_view digits) {
  std::uint64_t v = 0;
  for (char c : digits) v = v * 10 + static_cast<std::uint64_t>(c - '0');
  return v;
}

/// num/den, already in lowest terms with den > 0, without GMP's string conversion and gcd
/// (the common case of .hexex parameters: 47–50-bit dyadic fractions).
Rational fromCanonicalSmall(bool negative, std::uint64_t num, std::uint64_t den) {
  Rational q;
  mpz_set_ui(q.get_num_mpz_t(), static_cast<unsigned long>(num));
  if (negative) mpz_neg(q.get_num_mpz_t(), q.get_num_mpz_t());
  mpz_set_ui(q.get_den_mpz_t(), static_cast<unsigned long>(den));
  return q;
}

Rational fromSmallFraction(bool negative, std::uint64_t num, std::uint64_t den) {
  const std::uint64_t g = num == 0 ? den : std::gcd(num, den);
  return fromCanonicalSmall(negative && num != 0, num / g, den / g);
}

/// Up to 38 decimal digits fit an unsigned __int128 (10^38 < 2^127): the ~27-digit
/// numerators and denominators of non-dyadic parameters are read without GMP's string
/// conversion, and brought to lowest terms with a binary gcd instead of mpq_canonicalize.
constexpr std::size_t kTwoLimbDigits = 38;
__extension__ using U128 = unsigned __int128;

U128 digits128(std::string_view digits) {
  U128 v = 0;
  for (char c : digits) v = v * 10 + static_cast<unsigned>(c - '0');
  return v;
}

int trailingZeros(U128 x) {  // x != 0
  const auto lo = static_cast<std::uint64_t>(x);
  return lo != 0 ? __builtin_ctzll(lo) : 64 + __builtin_ctzll(static_cast<std::uint64_t>(x >> 64));
}

U128 gcd128(U128 a, U128 b) {
  if (a == 0) return b;
  if (b == 0) return a;
  const int shift = trailingZeros(a | b);
  a >>= trailingZeros(a);
  while (b != 0) {
    b >>= trailingZeros(b);
    if (a > b) std::swap(a, b);
    b -= a;
  }
  return a << shift;
}

void setU128(mpz_ptr z, U128 v) {
  const std::uint64_t limbs[2] = {static_cast<std::uint64_t>(v),
                                  static_cast<std::uint64_t>(v >> 64)};
  mpz_import(z, 2, -1, sizeof(std::uint64_t), 0, 0, limbs);
}

Rational fromFraction128(bool negative, U128 num, U128 den) {
  const U128 g = gcd128(num, den);
  Rational q;
  setU128(q.get_num_mpz_t(), num / g);
  if (negative) mpz_neg(q.get_num_mpz_t(), q.get_num_mpz_t());
  setU128(q.get_den_mpz_t(), den / g);
  return q;
}

}  // namespace

bool isIntegerOrFractionSyntax(std::string_view token) {
  // A plain loop: find_first_of over a set is a generic search, ~5% of reading a large file.
  for (const char c : token)
    if (c == '.' || c == 'e' || c == 'E') return false;
  return true;
}

std::optional<Rational> parseRational(std::string_view s, RationalParseError* error,
                                      const RationalParseLimits& limits) {
  if (s.empty()) return fail(error, RationalParseError::kEmpty);
  std::size_t pos = 0;
  bool negative = false;
  if (s[pos] == '+' || s[pos] == '-') {
    negative = s[pos] == '-';
    ++pos;
  }
  const std::size_t intLen = digitRun(s, pos);
  const std::string_view intDigits = s.substr(pos, intLen);
  pos += intLen;
  if (intLen > limits.maxDigits) return fail(error, RationalParseError::kTooLong);

  if (pos < s.size() && s[pos] == '/') {
    // num/den
    if (intLen == 0) return fail(error, RationalParseError::kSyntax);
    ++pos;
    const std::size_t denLen = digitRun(s, pos);
    if (denLen == 0 || pos + denLen != s.size()) return fail(error, RationalParseError::kSyntax);
    if (denLen > limits.maxDigits) return fail(error, RationalParseError::kTooLong);
    if (intLen <= kMachineDigits && denLen <= kMachineDigits) {
      const std::uint64_t den = smallDigits(s.substr(pos, denLen));
      if (den == 0) return fail(error, RationalParseError::kZeroDenominator);
      return fromSmallFraction(negative, smallDigits(intDigits), den);
    }
    if (intLen <= kTwoLimbDigits && denLen <= kTwoLimbDigits) {
      const U128 den = digits128(s.substr(pos, denLen));
      if (den == 0) return fail(error, RationalParseError::kZeroDenominator);
      return fromFraction128(negative, digits128(intDigits), den);
    }
    mpz_class den = digitsToInteger(s.substr(pos, denLen));
    if (den == 0) return fail(error, RationalParseError::kZeroDenominator);
    mpz_class num = digitsToInteger(intDigits);
    if (negative) num = -num;
    Rational q(num, den);
    q.canonicalize();
    return q;
  }

  std::string_view fracDigits;
  if (pos < s.size() && s[pos] == '.') {
    ++pos;
    const std::size_t fracLen = digitRun(s, pos);
    fracDigits = s.substr(pos, fracLen);
    pos += fracLen;
    if (fracLen > limits.maxDigits) return fail(error, RationalParseError::kTooLong);
  }
  if (intLen == 0 && fracDigits.empty()) return fail(error, RationalParseError::kSyntax);

  long exponent = 0;
  if (pos < s.size() && (s[pos] == 'e' || s[pos] == 'E')) {
    ++pos;
    bool expNegative = false;
    if (pos < s.size() && (s[pos] == '+' || s[pos] == '-')) {
      expNegative = s[pos] == '-';
      ++pos;
    }
    const std::size_t expLen = digitRun(s, pos);
    if (expLen == 0) return fail(error, RationalParseError::kSyntax);
    // Leading zeros do not make an exponent large ("1e0000000003" is 1000).
    std::size_t expStart = 0;
    while (expStart + 1 < expLen && s[pos + expStart] == '0') ++expStart;
    if (expLen - expStart > 9) return fail(error, RationalParseError::kExponentTooLarge);
    for (std::size_t i = expStart; i < expLen; ++i) exponent = exponent * 10 + (s[pos + i] - '0');
    if (exponent > limits.maxDecimalExponent)
      return fail(error, RationalParseError::kExponentTooLarge);
    if (expNegative) exponent = -exponent;
    pos += expLen;
  }
  if (pos != s.size()) return fail(error, RationalParseError::kSyntax);

  // Fast path: the whole mantissa and the power of ten fit 64 bits.
  const long scale0 = exponent - static_cast<long>(fracDigits.size());
  if (intLen + fracDigits.size() <= kMachineDigits && scale0 <= 0 &&
      -scale0 <= static_cast<long>(kMachineDigits)) {
    std::uint64_t num = smallDigits(intDigits);
    for (char c : fracDigits) num = num * 10 + static_cast<std::uint64_t>(c - '0');
    std::uint64_t den = 1;
    for (long i = 0; i < -scale0; ++i) den *= 10;
    return fromSmallFraction(negative, num, den);
  }

  std::string mantissa;
  mantissa.reserve(intDigits.size() + fracDigits.size());
  mantissa.append(intDigits);
  mantissa.append(fracDigits);
  mpz_class num = digitsToInteger(mantissa);
  if (negative) num = -num;
  const long scale = exponent - static_cast<long>(fracDigits.size());
  mpz_class pow10;
  mpz_ui_pow_ui(pow10.get_mpz_t(), 10, static_cast<unsigned long>(scale < 0 ? -scale : scale));
  Rational q;
  if (scale >= 0) {
    q = Rational(num * pow10);
  } else {
    q = Rational(num, pow10);
    q.canonicalize();
  }
  return q;
}

std::string_view describe(RationalParseError error) {
  switch (error) {
    case RationalParseError::kEmpty:
      return "empty number";
    case RationalParseError::kSyntax:
      return "not a number";
    case RationalParseError::kZeroDenominator:
      return "zero denominator";
    case RationalParseError::kTooLong:
      return "number has too many digits";
    case RationalParseError::kExponentTooLarge:
      return "decimal exponent too large";
  }
  return "invalid number";
}

std::string toString(const Rational& q) {
  return q.get_str();
}

}  // namespace flexhex::core

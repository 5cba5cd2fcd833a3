#pragma once
/// Exact rational arithmetic (GMP), used for parameters, transitions and T-mesh geometry.

#include <gmpxx.h>

#include <optional>
#include <string>
#include <string_view>

#include "flexhex/core/vec3.hpp"

namespace flexhex::core {

using Rational = mpq_class;
using Vec3Q = Vec3<Rational>;

/// Limits that keep a hostile token from exhausting memory or time.
struct RationalParseLimits {
  std::size_t maxDigits = 4096;    ///< digits in numerator, denominator or mantissa
  long maxDecimalExponent = 4096;  ///< |e| in decimal scientific notation
};

/// Why a token is not a rational number.
enum class RationalParseError { kEmpty, kSyntax, kZeroDenominator, kTooLong, kExponentTooLarge };

/// Parses `[+-]digits[/digits]` or a decimal `[+-]digits[.digits][(e|E)[+-]digits]` exactly
/// (a decimal string is a rational: "0.1" is 1/10, not the double nearest to it).
/// On failure returns std::nullopt and sets `*error` if given.
std::optional<Rational> parseRational(std::string_view token, RationalParseError* error = nullptr,
                                      const RationalParseLimits& limits = {});

/// Human-readable reason for a parse error.
std::string_view describe(RationalParseError error);

/// Whether the token uses the exact `num/den` syntax or an integer (no decimal point/exponent).
bool isIntegerOrFractionSyntax(std::string_view token);

inline double toDouble(const Rational& q) {
  return q.get_d();
}
inline Vec3d toDouble(const Vec3Q& v) {
  return Vec3d(v[0].get_d(), v[1].get_d(), v[2].get_d());
}

/// Exact conversion of a finite double to a rational.
inline Rational fromDouble(double d) {
  return Rational(d);
}

std::string toString(const Rational& q);

}  // namespace flexhex::core

#pragma once
/// Machine-integer views of small dyadic rationals (n / 2^s), the numbers nearly every
/// seamless map is made of (47–50-bit numerators over 2^42–2^46): exact fast paths for hot
/// predicates read the GMP value once, compute in int64 / __int128 and fall back to Rational
/// arithmetic whenever a value does not fit. No rounding anywhere: a fast path either gives
/// the exact result or declines.

#include <cstddef>
#include <cstdint>
#include <span>

#include "flexhex/core/rational.hpp"

namespace flexhex::core {

/// Largest magnitude (exclusive) of a scaled numerator: differences of two stay in int64.
inline constexpr std::int64_t kDyadicLimit = std::int64_t{1} << 62;

/// If q = num / 2^shift with |num| < 2^62 and 0 <= shift <= 62, sets both and returns true
/// (q in lowest terms, as GMP keeps it). Reads the limbs only: no allocation.
bool readSmallDyadic(const Rational& q, std::int64_t& num, int& shift);

/// Writes values[i] = out[i] / 2^shift for a common shift (the largest of the values), every
/// |out[i]| < 2^62. False if some value is not a small dyadic or does not fit at that shift.
bool toCommonShift(std::span<const Rational* const> values, std::span<std::int64_t> out,
                   int& shift);

/// The rational num / 2^shift in lowest terms (shift >= 0).
Rational dyadicToRational(std::int64_t num, int shift);

/// Exact triple product (a × b) · c of integer vectors with |entries| < 2^63, divided by
/// 2^shift, as a rational in lowest terms (the product needs up to ~190 bits).
Rational tripleProductOverPow2(const std::int64_t* a, const std::int64_t* b, const std::int64_t* c,
                               int shift);

}  // namespace flexhex::core

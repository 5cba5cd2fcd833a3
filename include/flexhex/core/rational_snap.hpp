#pragma once
/// The simplest dyadic in an interval: what sanitization rounds free values to, so that values
/// equal before noise was added round alike and stay small (issue #9, docs/design.md).

#include <optional>

#include "flexhex/core/rational.hpp"

namespace flexhex::core {

/// The dyadic n / 2^k in [lo, hi] (finite doubles, lo <= hi) with the smallest k >= 0, and of
/// those the smallest magnitude (0 if the interval holds 0); std::nullopt if none has
/// k <= maxBits. Dyadics, unlike general simplest rationals (Stern–Brocot), keep the exact
/// fast paths of core/dyadic.hpp usable. Throws core::Error (kInternal) on a bad interval.
std::optional<Rational> coarsestDyadicIn(double lo, double hi, int maxBits);

}  // namespace flexhex::core

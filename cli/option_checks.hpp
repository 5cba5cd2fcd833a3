#pragma once
// The one validator for numeric options of every command: NaN and infinity are refused (CLI11's
// PositiveNumber and Range let "nan" through, and print DBL_MAX with 300 digits in messages),
// and so are values outside a meaningful range.

#include <CLI/CLI.hpp>
#include <limits>

namespace flexhex::cli {

/// A finite number in [low, high] (or (low, high] if `lowExclusive`). Messages print bounds
/// compactly (%g). Works for integer options too (the value is checked as a double first,
/// CLI11 then converts it).
CLI::Validator finiteNumber(double low = -std::numeric_limits<double>::max(),
                            double high = std::numeric_limits<double>::max(),
                            bool lowExclusive = false);

/// finiteNumber(0, max, exclusive): seconds, scales, hex counts.
CLI::Validator positiveNumber();
/// finiteNumber(0, max): tolerances, counts.
CLI::Validator nonNegativeNumber();

/// A `bench --targets` entry: "coarsest" or a positive finite number.
CLI::Validator targetValue();

}  // namespace flexhex::cli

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

/// `-o,--output FILE`, the one spelling of a command's output file. `deprecated` (optional): an
/// old spelling kept as a hidden alias (not in --help, not in README). A required output is
/// checked once the command's options are parsed, so the alias satisfies it too.
CLI::Option* addOutputOption(CLI::App* cmd, std::string& path, const std::string& help,
                             bool required, const char* deprecated = nullptr);

/// `--tolerance EPS` on every command that reads a map: a seam residual up to EPS (parameter
/// units) is rounding, not an error. `how` says what the command does with such faces. A
/// negative value (the default, not shown) means not given.
CLI::Option* addToleranceOption(CLI::App* cmd, double& tolerance, const std::string& how);

}  // namespace flexhex::cli

// Numeric option validation shared by every command (option_checks.hpp).
#include "option_checks.hpp"

#include "flexhex/core/format.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace flexhex::cli {
namespace {

constexpr double kMax = std::numeric_limits<double>::max();

std::string g(double v) {
  return core::formatNumber(v);
}

/// The whole of `text` as a double; false if it is not a number (strtod also accepts "nan",
/// "inf" and hex floats; those are caught by the finiteness check).
bool parseNumber(const std::string& text, double& value) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size()) return false;
  if (errno == ERANGE && std::isfinite(value)) value = 0;  // underflow: as good as 0
  return true;
}

std::string rangeText(double low, double high, bool lowExclusive) {
  if (high == kMax) {
    if (low == -kMax) return "a finite number";
    if (low == 0) return lowExclusive ? "a positive number" : "a non-negative number";
    return std::string("a number ") + (lowExclusive ? "above " : "at least ") + g(low);
  }
  return std::string("a number in ") + (lowExclusive ? "(" : "[") + g(low) + ", " + g(high) + "]";
}

/// The short form shown in --help next to the option.
std::string helpText(double low, double high, bool lowExclusive) {
  if (high == kMax && low == -kMax) return "FINITE";
  if (high == kMax && low == 0) return lowExclusive ? "POSITIVE" : "NONNEGATIVE";
  if (high == kMax) return (lowExclusive ? "> " : ">= ") + g(low);
  return (lowExclusive ? "(" : "[") + g(low) + ", " + g(high) + "]";
}

}  // namespace

CLI::Validator finiteNumber(double low, double high, bool lowExclusive) {
  const std::string wanted = rangeText(low, high, lowExclusive);
  return CLI::Validator(
      [low, high, lowExclusive, wanted](std::string& input) -> std::string {
        double v = 0;
        if (!parseNumber(input, v)) return "'" + input + "' is not a number";
        if (!std::isfinite(v))
          return "'" + input + "' is not a finite number (expected " + wanted + ")";
        const bool aboveLow = lowExclusive ? v > low : v >= low;
        if (!aboveLow || v > high) return input + " is out of range: expected " + wanted;
        return {};
      },
      helpText(low, high, lowExclusive));
}

CLI::Validator positiveNumber() {
  return finiteNumber(0, kMax, true);
}

CLI::Validator nonNegativeNumber() {
  return finiteNumber(0, kMax, false);
}

CLI::Validator targetValue() {
  const CLI::Validator positive = positiveNumber();
  return CLI::Validator(
      [positive](std::string& input) -> std::string {
        if (input == "coarsest") return {};
        std::string copy = input;
        return positive(copy);
      },
      "coarsest|POSITIVE");
}

CLI::Option* addOutputOption(CLI::App* cmd, std::string& path, const std::string& help,
                             bool required, const char* deprecated) {
  CLI::Option* option = cmd->add_option("-o,--output", path, help)->default_str("");
  if (deprecated == nullptr) return required ? option->required() : option;
  // Hidden (group ""); not `excludes`, whose help text would name the hidden option.
  cmd->add_option(deprecated, path, "deprecated: -o/--output")->group("");
  if (required) {
    option->description(help + " (required)");
    cmd->parse_complete_callback([&path] {
      if (path.empty()) throw CLI::RequiredError("-o,--output");
    });
  }
  return option;
}

CLI::Option* addToleranceOption(CLI::App* cmd, double& tolerance, const std::string& how) {
  return cmd
      ->add_option("--tolerance", tolerance,
                   "a seam residual up to EPS (parameter units) is rounding: " + how)
      ->type_name("EPS")
      ->default_str("")
      ->check(nonNegativeNumber());
}

}  // namespace flexhex::cli

#pragma once
/// The one exception type of the library: a code, a message and where it happened.
/// The CLI maps codes to documented exit codes (README, "Exit codes").

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace flexhex::core {

enum class ErrorCode {
  kInvalidArgument,   ///< caller passed something unusable (bad option value, …)
  kIo,                ///< file could not be opened, read or written
  kParse,             ///< input text is malformed (syntax, counts, numbers, truncation)
  kInvalidInput,      ///< input parses but violates a mesh/map precondition
  kNotSeamless,       ///< a face transition is not in Oct × translation exactly
  kNotAligned,        ///< a singular or feature element is not parametric-axis aligned
  kInvalidStructure,  ///< a stage's output failed its own validation (a bug or unsupported case)
  kUnsupported,       ///< input is valid but uses something not implemented yet
  kInternal,          ///< invariant broken inside the library
};

std::string_view toString(ErrorCode code);

/// Location of a problem in an input file; line 0 means "whole file".
struct SourceLocation {
  std::string file;
  std::size_t line = 0;
};

class Error : public std::runtime_error {
 public:
  Error(ErrorCode code, std::string message, SourceLocation where = {});

  [[nodiscard]] ErrorCode code() const { return code_; }
  /// The message without the location prefix.
  [[nodiscard]] const std::string& message() const { return message_; }
  [[nodiscard]] const SourceLocation& where() const { return where_; }

 private:
  ErrorCode code_;
  std::string message_;
  SourceLocation where_;
};

/// Throws Error(kInternal) if `condition` is false. For invariants that must hold in release
/// builds too (cheap checks on stage outputs).
void require(bool condition, std::string_view what);

}  // namespace flexhex::core

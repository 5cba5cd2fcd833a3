#include "flexhex/core/error.hpp"

#include <string>

namespace flexhex::core {
namespace {

std::string formatWhat(ErrorCode code, const std::string& message, const SourceLocation& where) {
  std::string s;
  if (!where.file.empty()) {
    s += where.file;
    if (where.line > 0) s += ":" + std::to_string(where.line);
    s += ": ";
  }
  s += toString(code);
  s += ": ";
  s += message;
  return s;
}

}  // namespace

std::string_view toString(ErrorCode code) {
  switch (code) {
    case ErrorCode::kInvalidArgument:
      return "invalid argument";
    case ErrorCode::kIo:
      return "I/O error";
    case ErrorCode::kParse:
      return "parse error";
    case ErrorCode::kInvalidInput:
      return "invalid input";
    case ErrorCode::kNotSeamless:
      return "map not seamless";
    case ErrorCode::kNotAligned:
      return "map not aligned";
    case ErrorCode::kInvalidStructure:
      return "validation failed";
    case ErrorCode::kUnsupported:
      return "unsupported";
    case ErrorCode::kInternal:
      return "internal error";
  }
  return "error";
}

Error::Error(ErrorCode code, std::string message, SourceLocation where)
    : std::runtime_error(formatWhat(code, message, where)),
      code_(code),
      message_(std::move(message)),
      where_(std::move(where)) {}

void require(bool condition, std::string_view what) {
  if (!condition) throw Error(ErrorCode::kInternal, std::string(what));
}

}  // namespace flexhex::core

#include "flexhex/core/log.hpp"

#include <utility>

namespace flexhex::core {
namespace {
LogSink& sink() {
  static LogSink s;
  return s;
}
}  // namespace

void setLogSink(LogSink s) {
  sink() = std::move(s);
}

void log(LogLevel level, std::string_view message) {
  if (sink()) sink()(level, message);
}

}  // namespace flexhex::core

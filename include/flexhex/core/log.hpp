#pragma once
/// Logging through a sink the caller sets. The library never prints on its own.

#include <functional>
#include <string_view>

namespace flexhex::core {

enum class LogLevel { kDebug, kInfo, kWarning };

using LogSink = std::function<void(LogLevel, std::string_view)>;

/// Install a sink (nullptr: discard everything, the default). Not thread-safe: set it once at
/// start-up.
void setLogSink(LogSink sink);
void log(LogLevel level, std::string_view message);

}  // namespace flexhex::core

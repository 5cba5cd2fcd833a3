#include "flexhex/core/stopwatch.hpp"

#include <sys/resource.h>

namespace flexhex::core {

std::size_t peakMemoryBytes() {
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0) return 0;
  return static_cast<std::size_t>(usage.ru_maxrss) * 1024;  // Linux reports KiB
}

}  // namespace flexhex::core

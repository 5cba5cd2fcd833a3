#pragma once
/// Wall-clock timing of stages and the process's peak memory, for reports and benchmarks.

#include <chrono>
#include <cstddef>

namespace flexhex::core {

class Stopwatch {
 public:
  Stopwatch() : start_(Clock::now()) {}
  void restart() { start_ = Clock::now(); }
  [[nodiscard]] double seconds() const {
    return std::chrono::duration<double>(Clock::now() - start_).count();
  }

 private:
  using Clock = std::chrono::steady_clock;
  Clock::time_point start_;
};

/// Peak resident set size of this process in bytes (0 if unknown).
std::size_t peakMemoryBytes();

}  // namespace flexhex::core

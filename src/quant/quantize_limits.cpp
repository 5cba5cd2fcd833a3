// Option validation of the quantization (quantize_limits.hpp).
#include "flexhex/quant/quantize_limits.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "flexhex/core/error.hpp"
#include "flexhex/core/format.hpp"
#include "flexhex/core/memory.hpp"

namespace flexhex::quant {
namespace {

using core::Error;
using core::ErrorCode;

std::string g(double v) {
  return core::formatNumber(v);
}

std::string memoryNote(double hexes, double bytesPerHex, const char* job) {
  return std::string(job) + " it would need about " +
         core::formatBytes(estimatedBytes(hexes, bytesPerHex)) + " of memory (≈ " + g(bytesPerHex) +
         " bytes per hex, measured)";
}

}  // namespace

double estimatedBytes(double hexes, double bytesPerHex) {
  return hexes * bytesPerHex;
}

void checkTarget(double targetHexes, double maxHexes, double bytesPerHex,
                 std::size_t availableBytes, const char* job) {
  if (!std::isfinite(maxHexes) || !(maxHexes >= 1) || maxHexes > kMaxHexesCeiling) {
    throw Error(ErrorCode::kInvalidArgument,
                "the hex limit (maxHexes, --max-hexes) must be a finite number from 1 to " +
                    g(kMaxHexesCeiling) + ", not " + g(maxHexes));
  }
  if (!std::isfinite(targetHexes) || !(targetHexes > 0)) {
    throw Error(ErrorCode::kInvalidArgument,
                "the target hex count must be a finite positive number, not " + g(targetHexes));
  }
  if (targetHexes > maxHexes) {
    throw Error(ErrorCode::kInvalidArgument,
                "the target of " + g(targetHexes) + " hexes exceeds the limit of " + g(maxHexes) +
                    " (maxHexes, --max-hexes); " + memoryNote(targetHexes, bytesPerHex, job));
  }
  if (availableBytes > 0 &&
      estimatedBytes(targetHexes, bytesPerHex) > static_cast<double>(availableBytes)) {
    throw Error(ErrorCode::kInvalidArgument,
                "the target of " + g(targetHexes) + " hexes does not fit into memory: " +
                    memoryNote(targetHexes, bytesPerHex, job) + ", but only " +
                    core::formatBytes(static_cast<double>(availableBytes)) +
                    " are available (physical memory, ulimit or cgroup limit)");
  }
}

void checkQuantizeOptions(const QuantizeOptions& options) {
  checkTarget(options.targetHexes, options.maxHexes, kQuantizeBytesPerHex,
              core::availableMemoryBytes());
  if (!std::isfinite(options.timeLimitSeconds) || !(options.timeLimitSeconds > 0)) {
    throw Error(ErrorCode::kInvalidArgument,
                "the time limit must be a finite positive number of seconds, not " +
                    g(options.timeLimitSeconds));
  }
  if (options.indexLow > options.indexHigh) {
    throw Error(ErrorCode::kInvalidArgument, "the lower index bound exceeds the upper one");
  }
  if (options.maxIterations < 1) {
    throw Error(ErrorCode::kInvalidArgument, "the iteration limit must be at least 1");
  }
  // The CLI's ranges, for callers of the library and the Python module.
  if (options.relaxTrials < 0 || options.relaxTrials > kMaxRetrials) {
    throw Error(ErrorCode::kInvalidArgument, "the relax trials must be 0 … " +
                                                 std::to_string(kMaxRetrials) + ", not " +
                                                 std::to_string(options.relaxTrials));
  }
  if (options.clusterBranches < -1 || options.clusterBranches > kMaxRetrials) {
    throw Error(ErrorCode::kInvalidArgument, "the cluster branches must be −1 (default) … " +
                                                 std::to_string(kMaxRetrials) + ", not " +
                                                 std::to_string(options.clusterBranches));
  }
  if (options.coarsestRestarts < -1 || options.coarsestRestarts > kMaxRetrials) {
    throw Error(ErrorCode::kInvalidArgument, "the coarsest restarts must be −1 (default) … " +
                                                 std::to_string(kMaxRetrials) + ", not " +
                                                 std::to_string(options.coarsestRestarts));
  }
}

}  // namespace flexhex::quant

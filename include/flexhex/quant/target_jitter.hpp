#pragma once
/// Jittered arc targets (QuantizeOptions::targetJitter, coarsest restarts): a pseudo-random
/// factor per arc that changes which path the arc objective leads the lazy loop along.
#include <cstdint>

namespace flexhex::quant {

/// The largest |log| of a jitter factor: factors lie in [e^−kTargetJitterLog, e^kTargetJitterLog].
inline constexpr double kTargetJitterLog = 1.5;

/// The factor for one arc: e^{kTargetJitterLog (2u − 1)}, u uniform in [0, 1) from splitmix64
/// of (seed, arc) — the same on every platform, unlike <random>'s distributions.
double targetJitterFactor(std::uint64_t seed, std::uint32_t arc);

}  // namespace flexhex::quant

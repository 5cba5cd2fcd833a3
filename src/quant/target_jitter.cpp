#include "flexhex/quant/target_jitter.hpp"

#include <cmath>

namespace flexhex::quant {

double targetJitterFactor(std::uint64_t seed, std::uint32_t arc) {
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ULL + arc + 1;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  const double u = static_cast<double>(z >> 11) * 0x1.0p-53;  // 53 random bits in [0, 1)
  return std::exp(kTargetJitterLog * (2 * u - 1));
}

}  // namespace flexhex::quant

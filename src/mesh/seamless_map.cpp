#include "flexhex/mesh/seamless_map.hpp"

#include <array>
#include <cstdint>

#include "flexhex/core/dyadic.hpp"

namespace flexhex::mesh {

Rational parametricVolume6(const SeamlessMap& map, TetId t) {
  const TetParams& p = map.params[t];
  // Fast path: all twelve parameters as int64 numerators over one power of two (exact; the
  // usual case), else rational arithmetic.
  std::array<const Rational*, 12> values{};
  for (int c = 0; c < 4; ++c)
    for (int k = 0; k < 3; ++k) values[static_cast<std::size_t>(3 * c + k)] = &p[c][k];
  std::array<std::int64_t, 12> n{};
  int shift = 0;
  if (core::toCommonShift(values, n, shift)) {
    std::array<std::array<std::int64_t, 3>, 3> e{};
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t k = 0; k < 3; ++k) e[i][k] = n[3 * (i + 1) + k] - n[k];
    return core::tripleProductOverPow2(e[0].data(), e[1].data(), e[2].data(), 3 * shift);
  }
  return core::tripleProduct(p[1] - p[0], p[2] - p[0], p[3] - p[0]);
}

void refreshDoubleParams(SeamlessMap& map) {
  map.paramsD.resize(map.params.size());
  for (TetId t : map.params.ids())
    for (int c = 0; c < 4; ++c) map.paramsD[t][c] = core::toDouble(map.params[t][c]);
}

}  // namespace flexhex::mesh

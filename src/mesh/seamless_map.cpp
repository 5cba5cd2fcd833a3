#include "flexhex/mesh/seamless_map.hpp"

namespace flexhex::mesh {

Rational parametricVolume6(const SeamlessMap& map, TetId t) {
  const TetParams& p = map.params[t];
  return core::tripleProduct(p[1] - p[0], p[2] - p[0], p[3] - p[0]);
}

void refreshDoubleParams(SeamlessMap& map) {
  map.paramsD.resize(map.params.size());
  for (TetId t : map.params.ids())
    for (int c = 0; c < 4; ++c) map.paramsD[t][c] = core::toDouble(map.params[t][c]);
}

}  // namespace flexhex::mesh

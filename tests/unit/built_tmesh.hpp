#pragma once
// A map with its analysis and T-mesh, for tests that quantize synthetic inputs.

#include <vector>

#include "flexhex/analysis/map_analysis.hpp"
#include "flexhex/generate/shapes.hpp"
#include "flexhex/quant/quantization.hpp"
#include "flexhex/tmesh/build_from_walls.hpp"

namespace flexhex::testing {

struct Built {
  mesh::SeamlessMap map;
  analysis::MapAnalysis analysis;
  tmesh::TMesh tm;
};

inline Built build(mesh::SeamlessMap map) {
  Built b{std::move(map), {}, {}};
  b.analysis = analysis::analyzeMap(b.map);
  b.tm = tmesh::buildFromWalls(b.map, b.analysis);
  return b;
}

/// An nx × ny × nz box with walls on its unit grid (and on u = each of planesU) and its
/// boundary marked as features.
inline Built featureBox(int nx, int ny, int nz, std::vector<int> planesU = {}) {
  generate::BoxOptions o;
  o.nx = nx;
  o.ny = ny;
  o.nz = nz;
  o.withWalls = true;
  o.withFeatures = true;
  o.wallPlanesU = std::move(planesU);
  return build(generate::box(o));
}

/// The generated singular prism of the given valence, with walls and features.
inline Built featurePrism(int valence) {
  generate::PrismOptions o;
  o.valence = valence;
  o.withWalls = true;
  o.withFeatures = true;
  return build(generate::singularPrism(o));
}

/// The exact seamless arc lengths as a quantization (for maps whose lengths are integers).
inline quant::Quantization seamlessLengths(const tmesh::TMesh& tm) {
  quant::Quantization q;
  for (const tmesh::Arc& a : tm.arcs) q.push_back(a.length.get_num().get_si());
  return q;
}

}  // namespace flexhex::testing

#pragma once
/// The figures `flexhex tmesh` reports about a T-mesh.

#include <map>

#include "flexhex/tmesh/tmesh.hpp"

namespace flexhex::tmesh {

struct TMeshSummary {
  std::size_t nodes = 0, arcs = 0, patches = 0, blocks = 0;
  std::size_t toroidalBlocks = 0, selfAdjacentBlocks = 0, closedArcsSplit = 0;
  std::map<int, std::size_t> singularArcs;  ///< by index (quarter turns)
  std::size_t featureArcs = 0, featurePatches = 0, boundaryPatches = 0;
  std::size_t featureNodes = 0, singularNodes = 0, tJunctionNodes = 0;
  /// Arc lengths ℓ × scale.
  double minLength = 0, medianLength = 0, maxLength = 0;
  std::size_t slimArcs = 0;  ///< ℓ × scale < slimThreshold
};

/// `scale` multiplies every exact arc length; arcs shorter than `slimThreshold` after scaling
/// are slim (paper §3.3: ℓ < 0.5 is where q = 0 becomes attractive).
TMeshSummary summarize(const TMesh& tm, double scale = 1.0, double slimThreshold = 0.5);

}  // namespace flexhex::tmesh

#pragma once
/// T-mesh construction from given wall facets (DESIGN §3.3): blocks are the tet components
/// separated by walls and the boundary, made transition-free; patches, arcs and nodes follow
/// from how the wall sheets meet. All geometry is exact.

#include "flexhex/analysis/map_analysis.hpp"
#include "flexhex/tmesh/tmesh.hpp"

namespace flexhex::tmesh {

struct BuildOptions {
  /// Messages list at most this many problems.
  std::size_t maxReported = 10;
};

/// Builds the complex. Throws core::Error: kInvalidInput if the walls do not form a
/// motorcycle complex (a wall that ends inside the volume, a wall facet that is not axis
/// planar, a block that is not a box, a singular edge inside a block, ...), kUnsupported for a
/// toroidal block (a block without a transition-free chart; the diagnostics name it).
/// The result satisfies validate() (tmesh/validate.hpp) — builders check it cheaply.
TMesh buildFromWalls(const mesh::SeamlessMap& map, const analysis::MapAnalysis& analysis,
                     const BuildOptions& options = {});

}  // namespace flexhex::tmesh

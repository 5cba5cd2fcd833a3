#pragma once
/// Maximal chains of marked edges between break vertices — the shape shared by singular
/// curves and feature curves (and T-mesh arcs).

#include <cstdint>
#include <vector>

#include "flexhex/mesh/tet_mesh.hpp"

namespace flexhex::analysis {

struct EdgeChain {
  std::vector<core::EdgeId> edges;
  /// edges.size() + 1 vertices in chain order; front() == back() for a closed chain.
  std::vector<core::VertexId> vertices;
  bool closed = false;
};

/// Splits `edges` into chains. `incident[v]` lists the marked edges at v; every vertex that is
/// not a break has exactly two. Chains start at break vertices; what remains are closed loops,
/// started at their first edge's first vertex. `chainOf[e]` receives each edge's chain index.
std::vector<EdgeChain> traceEdgeChains(
    const mesh::TetMesh& mesh, const std::vector<core::EdgeId>& edges,
    const core::IdVector<core::VertexId, std::vector<core::EdgeId>>& incident,
    const core::IdVector<core::VertexId, std::uint8_t>& isBreak,
    core::IdVector<core::EdgeId, std::uint32_t>& chainOf);

inline constexpr std::uint32_t kNoChain = UINT32_MAX;

}  // namespace flexhex::analysis

#pragma once
/// Hex-mesh connectivity implied by a quantization (DESIGN §3.5 step 1): the explicit,
/// unbundled integer grid of every block, with grid points identified across blocks when they
/// are the same point of a T-mesh element (node, arc interior, patch interior). Zero elements
/// collapse here, exactly. Every block with positive extents contributes its unit cells.
///
/// This is built without the search code of the lazy loop, so that it can independently
/// verify a quantization (hex/verify.hpp) and be the first half of hex-mesh generation.

#include <array>
#include <cstdint>
#include <vector>

#include "flexhex/quant/quantization.hpp"
#include "flexhex/tmesh/tmesh.hpp"

namespace flexhex::hex {

// Hex-mesh elements (DESIGN §2: one id kind per element kind, as for the tet mesh and the
// T-mesh). Their indices are those of the mesh::HexMesh that placement builds.
struct HexVertexTag {};
struct HexTag {};
using HexVertexId = core::Id<HexVertexTag>;
using HexId = core::Id<HexTag>;
using Hex = std::array<HexVertexId, 8>;  ///< VTK order: (0,0,0) (1,0,0) (1,1,0) (0,1,0), then z+1

/// Where a hex vertex comes from: the lowest-dimensional T-mesh element it lies on.
enum class VertexOrigin : std::uint8_t { kNode, kArc, kPatch, kBlockInterior };

struct HexConnectivity {
  std::size_t numVertices = 0;
  core::IdVector<HexId, Hex> hexes;
  core::IdVector<HexId, core::BlockId> hexBlock;  ///< the block each hex lies in
  core::IdVector<HexId, core::Vec3i> hexCell;     ///< each hex's min corner in its block's grid
  core::IdVector<HexVertexId, VertexOrigin> vertexOrigin;
  /// Grid points of T-mesh elements (resolution 1, element-local order) → hex vertex.
  /// Node n: nodeVertex[n]. Arc a: arcVertices[a] lists t = 1 … q−1. Patch p: patchVertices[p]
  /// lists (s, t) ∈ [1, W−1] × [1, H−1], s fastest.
  core::IdVector<core::NodeId, HexVertexId> nodeVertex;
  core::IdVector<core::ArcId, std::vector<HexVertexId>> arcVertices;
  core::IdVector<core::PatchId, std::vector<HexVertexId>> patchVertices;
  /// Hex vertices of arc a from its from-node to its to-node (q + 1 entries).
  [[nodiscard]] std::vector<HexVertexId> arcChain(const tmesh::TMesh& tm, core::ArcId a) const;
  /// Vertex at patch-local grid point (s, t) ∈ [0, W] × [0, H] (boundary points included).
  [[nodiscard]] HexVertexId patchPoint(const tmesh::TMesh& tm, const quant::Quantization& q,
                                       core::PatchId p, long s, long t) const;
};

/// Builds the connectivity. Throws core::Error(kInvalidArgument) for an inconsistent or
/// negative q, kInternal if a block boundary point lies on no element.
HexConnectivity buildHexConnectivity(const tmesh::TMesh& tm, const quant::Quantization& q);

}  // namespace flexhex::hex

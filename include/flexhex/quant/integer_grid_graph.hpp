#pragma once
/// The bundled integer-grid graph of a quantization (paper §4.1.1, §4.1.3; DESIGN §3.4).
///
/// Grid points live on T-mesh elements: one on each node, and at resolution R the points
/// t = 1 … R·q − 1 inside an arc and (s, t) ∈ [1, R·W − 1] × [1, R·H − 1] inside a patch of
/// quantized size W × H. Points of one element form a *bundle* (an integer box in the element's
/// local coordinates). Each block places the elements on its boundary in its own integer
/// coordinates (from the quantized arc lengths); two grid points are *linked* when some block
/// places them at the same integer coordinates — they become the same hex vertex (R = 1) or
/// hex vertex/edge/face midpoint (R = 2). Links are stored bundled, as box intersections
/// between the incidences of one block, so the graph's size is proportional to the T-mesh,
/// not to the hex count. Every transition to a neighbour is used: an element is placed by
/// every block incidence it has, including several in one self-adjacent block.

#include <cstdint>
#include <span>
#include <vector>

#include "flexhex/quant/grid_box.hpp"
#include "flexhex/quant/quantization.hpp"
#include "flexhex/tmesh/tmesh.hpp"

namespace flexhex::quant {

/// An element of the T-mesh as one flat index: nodes first, then arcs, then patches.
using ElementIndex = std::uint32_t;

enum class ElementKind : std::uint8_t { kNode, kArc, kPatch };

/// One element as placed by one block.
struct Incidence {
  BlockId block;
  ElementIndex element = 0;
  /// Index of the element in the block's nodes / arcs / patches list.
  std::uint32_t local = 0;
  Placement placement;
  Box3 box;  ///< the element's interior grid points, in block coordinates
  /// Seamless-chart centre of the element in the block (for distances), parametric units.
  core::Vec3d seamlessCentre;
};

/// A bundle of links from one incidence to another of the same block.
struct Link {
  std::uint32_t to = 0;  ///< incidence index
  Box3 overlap;          ///< common grid points, block coordinates
};

class IntegerGridGraph {
 public:
  /// Builds the graph for arc lengths q (q[a] ≥ 0, consistent) at resolution R (1 or 2).
  /// Throws core::Error(kInvalidArgument) if q is inconsistent (node coordinates in a block
  /// disagree along different arc paths) or negative.
  IntegerGridGraph(const tmesh::TMesh& tm, const Quantization& q, long resolution = 2);

  [[nodiscard]] long resolution() const { return resolution_; }
  /// The quantization the graph was built for.
  [[nodiscard]] const Quantization& q() const { return q_; }
  [[nodiscard]] std::size_t numElements() const { return interior_.size(); }
  [[nodiscard]] ElementKind kind(ElementIndex e) const;
  [[nodiscard]] ElementIndex nodeElement(NodeId n) const { return n.index(); }
  [[nodiscard]] ElementIndex arcElement(ArcId a) const { return numNodes_ + a.index(); }
  [[nodiscard]] ElementIndex patchElement(PatchId p) const {
    return numNodes_ + numArcs_ + p.index();
  }
  [[nodiscard]] NodeId node(ElementIndex e) const { return NodeId(e); }
  [[nodiscard]] ArcId arc(ElementIndex e) const { return ArcId(e - numNodes_); }
  [[nodiscard]] PatchId patch(ElementIndex e) const { return PatchId(e - numNodes_ - numArcs_); }

  /// All interior grid points of an element (empty box for zero arcs / degenerate patches).
  [[nodiscard]] const LocalBox& interior(ElementIndex e) const { return interior_[e]; }
  [[nodiscard]] std::span<const std::uint32_t> incidencesOf(ElementIndex e) const;
  [[nodiscard]] const Incidence& incidence(std::uint32_t i) const { return incidences_[i]; }
  [[nodiscard]] std::size_t numIncidences() const { return incidences_.size(); }
  [[nodiscard]] std::span<const Link> links(std::uint32_t incidence) const;
  [[nodiscard]] std::size_t numLinkBundles() const { return links_.size(); }

  /// Integer coordinates of node incidence k of block b (at this resolution).
  [[nodiscard]] const Vec3i& nodeCoords(BlockId b, std::uint32_t k) const {
    return nodeCoords_[b][k];
  }
  /// Quantized patch size (W, H) at resolution 1.
  [[nodiscard]] std::pair<long, long> patchSize(PatchId p) const { return patchSize_[p]; }
  /// Incidence index of block b's node/arc/patch incidence k.
  [[nodiscard]] std::uint32_t nodeIncidence(BlockId b, std::uint32_t k) const {
    return blockNodeInc_[b][k];
  }
  [[nodiscard]] std::uint32_t arcIncidence(BlockId b, std::uint32_t k) const {
    return blockArcInc_[b][k];
  }
  [[nodiscard]] std::uint32_t patchIncidence(BlockId b, std::uint32_t k) const {
    return blockPatchInc_[b][k];
  }

 private:
  long resolution_;
  Quantization q_;
  std::uint32_t numNodes_ = 0, numArcs_ = 0;
  std::vector<LocalBox> interior_;
  std::vector<Incidence> incidences_;
  std::vector<std::uint32_t> elementIncOffsets_, elementIncList_;
  std::vector<std::uint32_t> linkOffsets_;
  std::vector<Link> links_;
  core::IdVector<BlockId, std::vector<Vec3i>> nodeCoords_;
  core::IdVector<PatchId, std::pair<long, long>> patchSize_;
  core::IdVector<BlockId, std::vector<std::uint32_t>> blockNodeInc_, blockArcInc_, blockPatchInc_;
};

/// Block-local integer coordinates (at resolution R) of every node incidence of block b,
/// from the quantized arc lengths; origin at the block's min corner. Throws if inconsistent.
std::vector<Vec3i> blockNodeCoordinates(const tmesh::TMesh& tm, BlockId b, const Quantization& q,
                                        long resolution);

/// Quantized extents of a block (resolution 1): the sums of q along box edges 0, 4, 8.
Vec3i blockExtent(const tmesh::TMesh& tm, BlockId b, const Quantization& q);

/// V_q = Σ over blocks of the product of their quantized extents.
long long hexCount(const tmesh::TMesh& tm, const Quantization& q);

}  // namespace flexhex::quant

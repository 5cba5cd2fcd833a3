#pragma once
/// From a path of links in the integer-grid graph to a homotopic path of T-mesh arcs
/// (paper §4.1.4): per link, the parametrically shortest arc path inside the link's block
/// between the nodes nearest to the linked points; stitched over the whole link path. Links
/// are handled one by one, so the arc path is homotopic to the link path even when it visits
/// a block twice.

#include <optional>
#include <vector>

#include "flexhex/quant/bundle_search.hpp"

namespace flexhex::quant {

/// The T-mesh node of element e closest to the centre of `box` (element-local coordinates).
NodeId nearestNode(const tmesh::TMesh& tm, const IntegerGridGraph& graph, ElementIndex e,
                   const LocalBox& box);

/// The incidence (index into Block::nodes) of node n on the closure of element incidence i.
std::uint32_t nodeOnIncidence(const tmesh::TMesh& tm, const IntegerGridGraph& graph,
                              std::uint32_t incidence, NodeId n);

/// Parametrically shortest path of arcs of block b between two of its node incidences.
std::vector<ArcId> shortestArcPathInBlock(const tmesh::TMesh& tm, BlockId b, std::uint32_t fromNode,
                                          std::uint32_t toNode);

/// The same path through arcs not along `avoid` only (so both ends have the same `avoid`
/// coordinate); nullopt if there is none.
std::optional<std::vector<ArcId>> shortestArcPathInBlockAvoiding(const tmesh::TMesh& tm,
                                                                 const tmesh::Block& block,
                                                                 std::uint32_t fromNode,
                                                                 std::uint32_t toNode,
                                                                 std::optional<core::Axis> avoid);

/// One link of a link path: from a box of one element incidence to a box of another
/// incidence of the same block.
struct LinkStep {
  std::uint32_t fromIncidence = 0, toIncidence = 0;
  ElementIndex fromElement = 0, toElement = 0;
  LocalBox fromBox, toBox;
};

/// Arcs of a chain of link steps (step m's toElement is step m+1's fromElement, possibly seen
/// from another block): per step, the shortest arc path in its block between the anchor nodes
/// (nearest nodes) of the linked boxes.
std::vector<ArcId> arcPathOfLinkSteps(const tmesh::TMesh& tm, const IntegerGridGraph& graph,
                                      const std::vector<LinkStep>& steps);

/// The link steps along a search path (from BundleSearch::pathTo).
std::vector<LinkStep> linkStepsOf(const BundleSearch& search,
                                  const std::vector<std::int32_t>& states);

/// The arcs of the search path `states` (from BundleSearch::pathTo).
std::vector<ArcId> arcPathOfSearchPath(const tmesh::TMesh& tm, const IntegerGridGraph& graph,
                                       const BundleSearch& search,
                                       const std::vector<std::int32_t>& states);

/// The support of a lazy row on an arc path: the arcs of `path` that q sets to zero, and the
/// arcs of `also` (arcs the row must lengthen although they are not zero), sorted, each once.
std::vector<ArcId> zeroArcsOn(const std::vector<ArcId>& path, const Quantization& q,
                              const std::vector<ArcId>& also = {});

}  // namespace flexhex::quant

#pragma once
/// From a path of links in the integer-grid graph to a homotopic path of T-mesh arcs
/// (paper §4.1.4): per link, the parametrically shortest arc path inside the link's block
/// between the nodes nearest to the linked points; stitched over the whole link path. Links
/// are handled one by one, so the arc path is homotopic to the link path even when it visits
/// a block twice.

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

/// The arcs of the search path `states` (from BundleSearch::pathTo).
std::vector<ArcId> arcPathOfSearchPath(const tmesh::TMesh& tm, const IntegerGridGraph& graph,
                                       const BundleSearch& search,
                                       const std::vector<std::int32_t>& states);

}  // namespace flexhex::quant

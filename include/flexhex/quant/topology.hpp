#pragma once
/// Topology preservation (paper §4.3.1): a zero region of the integer-grid graph (grid points
/// that become one hex vertex) must not contain a loop that is incontractible in
/// M′ = M ∖ feature surfaces.
///
/// A cut surface of the T-mesh makes M′ a ball: all patches, minus a spanning tree of the
/// block dual graph, minus dead ends (patches with an arc no other cut patch touches),
/// minus boundary and feature patches. Searching each zero region from grid points on the cut,
/// every path carries the word of cut patches it crosses (signed by the side crossed from);
/// a path crosses from one block to another only around the element it stands on, through the
/// element's star in M′ (never through a feature patch). When a second path reaches the same
/// grid points, the two close a loop; the loop is contractible if its word reduces to the
/// empty word (in particular if it stays in one block), otherwise its zero arcs are
/// constrained. Words are compared by free reduction only, so loops that are contractible by
/// virtue of relations around cut arcs are constrained too — conservative, like the paper.

#include <vector>

#include "flexhex/quant/structure_check.hpp"

namespace flexhex::quant {

/// Patches of the cut surface (1 = cut).
core::IdVector<PatchId, std::uint8_t> cutSurface(const tmesh::TMesh& tm);

std::vector<StructureViolation> findTopologyViolations(const mesh::SeamlessMap& map,
                                                       const tmesh::TMesh& tm,
                                                       const IntegerGridGraph& graph);

}  // namespace flexhex::quant

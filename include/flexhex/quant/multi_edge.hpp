#pragma once
/// Multi-edge rule (ours, not in the paper; docs/design.md "Structure checks"): two distinct
/// hex edges may not join the same two hex vertices.
///
/// Without any zero arc, a ring of blocks around a hole (or a block chain that closes on
/// itself) whose length quantizes to 2 puts two different T-mesh arcs of length 1 between the
/// same two hex vertices: a loop of two hex edges. The hex mesh the IGM implies then has two
/// hexes on the same 8 vertices, quads in 3 hexes and a non-manifold boundary
/// (hexalab/2019_double-torus at target 0.01). The paper's checks all look at zero regions
/// (grid points that merge) and cannot see it, since nothing merges: the loop is too short,
/// not collapsed. The check is run on the resolution-2 integer-grid graph: arcs of length 1
/// whose end nodes fall into the same two zero regions but whose midpoints do not (so they
/// are not one hex edge seen twice) form a loop that must get longer: Σ q ≥ 3 over the two
/// arcs and the zero arcs of the paths joining their ends. Likewise a unit arc whose two ends
/// fall into one zero region (a loop of one hex edge: a ring of blocks quantized to length
/// 1, `generate ring` at target 0.01) gets Σ q ≥ 3 over itself and that zero path, and so
/// does an arc of length 2 whose ends fall into one zero region (a loop of two hex edges on
/// one arc). Longer arcs and loops of two edges through patch interiors are not checked.
/// Conservative: it may also cut off a layout where a different collapse would have merged the two
/// edges instead.

#include <vector>

#include "flexhex/quant/structure_check.hpp"

namespace flexhex::quant {

/// Multi-edge violations of the quantization in `graph` (resolution 2). Each violation's
/// zeroArcs is the constraint's support and rhs is 3.
std::vector<StructureViolation> findMultiEdgeViolations(const tmesh::TMesh& tm,
                                                        const IntegerGridGraph& graph);

}  // namespace flexhex::quant

#pragma once
/// Structure checks that only flexible singularities need (paper §4.3.2, §6.1).

#include <vector>

#include "flexhex/quant/object_angles.hpp"
#include "flexhex/quant/quantization.hpp"
#include "flexhex/quant/structure_check.hpp"

namespace flexhex::quant {

/// Singularity index bounds (§4.3.2). On the double-resolution grid, points with one odd and
/// two even block coordinates are hex-edge midpoints; the integer-grid component of such a
/// point on a singular arc is a *singular cluster*: all singular arcs that coincide along that
/// hex edge. Its index is the sum of its members' indices (quarter turns, boundary arcs in the
/// boundary convention). A cluster outside [low, high] is split by constraining — over their
/// zero arcs — exactly the cluster chains (tree paths of links between two members) whose
/// removal brings the worse sub-cluster strictly closer to the bounds (the ΔI rule). A lone
/// singular point (no link) is left alone: out of bounds only where the input already is,
/// which the paper allows to remain (its ΔI cannot be improved by a split).
std::vector<StructureViolation> findIndexViolations(const tmesh::TMesh& tm,
                                                    const IntegerGridGraph& graph, int low,
                                                    int high);

/// Padding preservation (§6.1, Fig. 10): interior singular curves stay inside. No grid point
/// inside an interior singular arc, on an interior singular node or on a node an interior
/// curve passes through may coincide with a point of the domain boundary — except nodes that
/// the curve's own zero arcs pull onto its boundary end (the curve only gets shorter there) —
/// and no curve with a boundary end may collapse entirely (it would vanish into the boundary;
/// constrained as Σ q ≥ 1 over its arcs). Reports the nearest boundary point reached from
/// every interior singularity.
std::vector<StructureViolation> findPaddingViolations(const tmesh::TMesh& tm,
                                                      const IntegerGridGraph& graph);

/// Vertex rule (our extension of §4.3.2 to vertices, docs/design.md): the grid points that
/// become one hex vertex must keep more hex corners around it than Ω / 2π, Ω the smallest
/// object solid angle among them — otherwise its hexes are degenerate there (e.g. an interior
/// singular node dragged onto a flat boundary point with a single hex corner). A violating
/// vertex is split by constraining the link paths from its most constrained point to the
/// points of larger solid angle merged into it.
std::vector<StructureViolation> findVertexViolations(const tmesh::TMesh& tm,
                                                     const IntegerGridGraph& graph,
                                                     const ObjectAngles& angles);

/// Feature-surface collapse (§4.2): a feature surface all of whose patches have zero area
/// under q. The paper relies on the topology and index constraints to prevent this; they do
/// not when a closed surface shrinks to a point (no singular curves meet along an edge then),
/// so it is checked directly: the surface's largest patch (in the seamless map) gets its
/// zero sides constrained to length ≥ 1.
std::vector<StructureViolation> findCollapsedSurfaces(const tmesh::TMesh& tm,
                                                      const CriticalEntities& entities,
                                                      const Quantization& q);

}  // namespace flexhex::quant

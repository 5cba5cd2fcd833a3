#pragma once
/// Structure checks that only flexible singularities need (paper §4.3.2, §6.1).

#include <vector>

#include "flexhex/quant/structure_check.hpp"

namespace flexhex::quant {

/// Singularity index bounds (§4.3.2). On the double-resolution grid, points with one odd and
/// two even block coordinates are hex-edge midpoints; the integer-grid component of such a
/// point on a singular arc is a *singular cluster*: all singular arcs that coincide along that
/// hex edge. Its index is the sum of its members' indices (quarter turns, boundary arcs in the
/// boundary convention). A cluster outside [low, high] is split by constraining — over their
/// zero arcs — exactly the cluster chains (tree paths of links between two members) whose
/// removal brings the worse sub-cluster strictly closer to the bounds (the ΔI rule).
std::vector<StructureViolation> findIndexViolations(const tmesh::TMesh& tm,
                                                    const IntegerGridGraph& graph, int low,
                                                    int high);

/// Padding preservation (§6.1, Fig. 10): no grid point inside an interior singular arc (or on
/// an interior singular node) may coincide with a point of the domain boundary. Reports the
/// nearest boundary point reached from every interior singularity.
std::vector<StructureViolation> findPaddingViolations(const tmesh::TMesh& tm,
                                                      const IntegerGridGraph& graph);

}  // namespace flexhex::quant

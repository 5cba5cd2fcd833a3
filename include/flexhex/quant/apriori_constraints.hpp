#pragma once
/// Constraints known before solving: consistency (2 per patch), and the a-priori structure
/// constraints C₀ — every critical curve keeps length ≥ 1 (paper §4.2).
///
/// Non-negativity of arcs is a variable bound of the integer program; block extents are sums
/// of arcs along box edges and so are non-negative whenever the arcs are — no rows are added
/// for them.

#include <vector>

#include "flexhex/quant/constraint.hpp"
#include "flexhex/quant/critical_entities.hpp"

namespace flexhex::quant {

/// Σ side0 − Σ side2 = 0 and Σ side1 − Σ side3 = 0 for every patch (rows that cancel to
/// nothing are dropped).
std::vector<Constraint> consistencyConstraints(const tmesh::TMesh& tm);

/// Σ_{arcs of c} q ≥ 1 for every critical curve c.
std::vector<Constraint> curveLengthConstraints(const CriticalEntities& entities);

/// For every patch with the same block on both sides (a block glued to itself, which the
/// T-mesh keeps instead of splitting): the block's extent across the patch ≥ 3. With 1 the
/// hexes there would have coincident corners, with 2 two hexes would share all 8 vertices.
std::vector<Constraint> selfAdjacencyConstraints(const tmesh::TMesh& tm);

}  // namespace flexhex::quant

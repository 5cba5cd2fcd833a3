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

#include "flexhex/mesh/tet_mesh.hpp"

namespace flexhex::quant {

/// Σ side0 − Σ side2 = 0 and Σ side1 − Σ side3 = 0 for every patch (rows that cancel to
/// nothing are dropped).
std::vector<Constraint> consistencyConstraints(const tmesh::TMesh& tm);

/// Σ_{arcs of c} q ≥ 1 for every critical curve c.
std::vector<Constraint> curveLengthConstraints(const CriticalEntities& entities);

/// Smallest chord-to-length ratio of a hex edge along a curved critical curve: a hex edge is
/// a chord, and across a bend of ≈ 150° or more (0.7; a semicircle is 2/π ≈ 0.64) the hexes on
/// it turn flat. 0.8 (≈ 128°) was tried first: it cost coarseness on models whose coarsest
/// meshes were valid (n12c flexible 1 → 3 hexes, 2019_fandisk 53 → 57).
inline constexpr double kMinChordRatio = 0.7;

/// Σ_{arcs of c} q ≥ k(c) for every critical curve c (feature or singular) that bends too much
/// for fewer hex edges (ours, geometry rules, docs/design.md): k(c) is the smallest k ≤ 8 for
/// which cutting c's polyline into k pieces of equal length gives every piece a chord at least
/// kMinChordRatio of its length (a closed circle: 3). Only k ≥ 2 yields
/// a row. Curves whose arcs do not form one chain are skipped.
std::vector<Constraint> curvedCurveConstraints(const mesh::TetMesh& mesh, const tmesh::TMesh& tm,
                                               const CriticalEntities& entities);

/// For every patch with the same block on both sides (a block glued to itself, which the
/// T-mesh keeps instead of splitting): the block's extent across the patch ≥ 3. With 1 the
/// hexes there would have coincident corners, with 2 two hexes would share all 8 vertices.
std::vector<Constraint> selfAdjacencyConstraints(const tmesh::TMesh& tm);

}  // namespace flexhex::quant

#pragma once
/// Sheets of a conforming hex mesh and the fine quantization of a collapsed layout
/// (issue #11 item 3, paper §6 "Block structuring"; derivation in docs/design.md
/// "Block-structured meshes").
///
/// The coarse quantization's hex connectivity, with its zero elements collapsed, is a
/// conforming hex mesh: its blocks are the coarse hexes and its arcs the coarse hex edges.
/// The consistency constraints of a quantization of *that* layout say that opposite edges of
/// every quad carry the same integer, so all edges of one sheet — the classes of coarse edges
/// linked through opposite edges of coarse hexes — carry one integer n_s. A strictly positive
/// quantization collapses nothing, so every choice n_s ≥ 1 is structurally valid, and the
/// objective Σ_edges (n_s − λ ℓ_e)² decouples per sheet: n_s = max(1, round(λ · mean ℓ_e)).

#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "flexhex/core/vec3.hpp"
#include "flexhex/hex/hex_connectivity.hpp"
#include "flexhex/mesh/seamless_map.hpp"
#include "flexhex/quant/quantization.hpp"

namespace flexhex::hex {

struct SheetTag {};
using SheetId = core::Id<SheetTag>;
/// One integer per sheet (the fine edge count n_s along it).
using SheetCountVector = core::IdVector<SheetId, long>;

struct SheetDecomposition {
  std::size_t numSheets = 0;
  std::size_t numEdges = 0;
  /// Per coarse hex: the sheet of its edges along its local axes 0, 1, 2 (= its block's chart
  /// axes u, v, w).
  core::IdVector<HexId, std::array<SheetId, 3>> hexSheet;
  /// Per sheet: the mean length of its edges, in parametric units: an edge's length in the
  /// placed (and improved) layout, times the map's scale in the block of each hex that holds
  /// it (∛(parametric / object volume)), averaged over those hexes; an arc edge in no hex is
  /// ℓ_arc / q_arc long. (The layout's object-space length, not a parametric length in one
  /// chart: a coarse edge that absorbed collapsed zero arcs spans more than its own block's
  /// box — docs/design.md "Block-structured meshes".)
  core::IdVector<SheetId, double> length;
  /// Per sheet: its number of coarse edges (the weight of its term in the objective).
  core::IdVector<SheetId, std::size_t> edges;
  /// Sheet of the coarse edge between two vertices (either order); throws
  /// core::Error(kInternal) if they span no coarse edge.
  [[nodiscard]] SheetId sheetOf(HexVertexId a, HexVertexId b) const;

  std::unordered_map<std::uint64_t, SheetId> edgeSheet;  ///< edge key → sheet
};

/// The sheets of the coarse connectivity of q (coarse = buildHexConnectivity(tm, q)): hex
/// edges linked through opposite hex edges; an arc's grid edge in no hex is a sheet of its own.
/// layoutPositions: the layout's vertex positions (one per coarse vertex), for the lengths.
SheetDecomposition findSheets(const mesh::SeamlessMap& map, const tmesh::TMesh& tm,
                              const quant::Quantization& q, const HexConnectivity& coarse,
                              const std::vector<core::Vec3d>& layoutPositions);

struct SheetCounts {
  SheetCountVector n;   ///< ≥ 1
  double scale = 0;     ///< λ
  long long hexes = 0;  ///< Σ over coarse hexes of n_u n_v n_w
};

/// The per-sheet integers n_s = max(1, round(λ · length_s)) with λ chosen by bisection so that
/// the fine hex count is as close to targetHexes as one scale allows, then sheets rounded the
/// other way (n_s stays ⌊λ·length_s⌋ or ⌈λ·length_s⌉), cheapest first in the objective, while
/// that brings the count nearer the target. At least one fine hex per coarse hex: a target
/// below the coarse count gives all n_s = 1.
SheetCounts chooseSheetCounts(const SheetDecomposition& sheets, double targetHexes);

/// Fine hexes for the counts n (Σ_h Π_a n[hexSheet[h][a]]).
long long refinedHexCount(const SheetDecomposition& sheets, const SheetCountVector& n);

}  // namespace flexhex::hex

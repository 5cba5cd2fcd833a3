#pragma once
/// Tracing the motorcycle complex from scratch (DESIGN §3.3 "From scratch", paper §3.2 and
/// [BBC22]): walls are grown as iso-surfaces of the seamless map from every singular edge,
/// every feature curve and every isolated feature vertex, with the boundary and explicit
/// feature faces as walls from the start. Fronts are processed in the order of the parametric
/// distance they have travelled; a front stops where it meets a wall that passes through its
/// edge (the motorcycle rule), merges where its plane is already a wall, and never crosses
/// singular or feature edges or the boundary. Tets are split exactly (edge splits at rational
/// points) where a wall cuts them, so the refined map is exactly the input map. Blocks that
/// come out toroidal get an extra traced wall across them; then walls between two blocks whose
/// union is a box are removed (a greedy reduction, not a minimal complex). The result carries the
/// walls and the refined explicit features and feeds tmesh::buildFromWalls.
///
/// Exact: every parameter and split point is rational; only the front order uses doubles.

#include <cstddef>

#include "flexhex/analysis/map_analysis.hpp"
#include "flexhex/mesh/seamless_map.hpp"

namespace flexhex::trace {

struct TraceOptions {
  /// Extra walls tried to split toroidal blocks before giving up.
  std::size_t maxToroidalCuts = 256;
  /// Refuse (kUnsupported) if refinement would grow the mesh beyond this many tets per input
  /// tet (a guard against runaway spirals of walls; never reached on the samples).
  double maxRefinementFactor = 200;
  /// Remove traced walls between two blocks whose union is a box (greedy, repeated).
  bool reduce = true;
};

struct TraceReport {
  std::size_t inputTets = 0;
  std::size_t refinedTets = 0;
  std::size_t edgeSplits = 0;
  std::size_t seedFaces = 0;      ///< wall faces placed at the seeds (distance 0)
  std::size_t wallFaces = 0;      ///< all wall faces, boundary included
  std::size_t frontsPopped = 0;   ///< front steps processed
  std::size_t frontsStopped = 0;  ///< fronts stopped by a wall through their edge
  std::size_t toroidalCuts = 0;   ///< extra walls that split toroidal blocks
  std::size_t mergedBlocks = 0;   ///< block pairs merged by the reduction
  std::size_t blocks = 0;         ///< blocks of the traced walls (after the reduction)
  double seconds = 0;
};

struct TraceResult {
  mesh::SeamlessMap map;  ///< refined mesh, exact map, walls with distances, explicit features
  TraceReport report;
};

/// Traces the motorcycle complex of an exactly seamless, aligned map (`analysis` is its
/// analysis). The input's own walls are ignored. Throws core::Error: kNotAligned if a
/// singular/feature edge is not axis-aligned, kUnsupported if a toroidal block cannot be
/// split within the options' limits, kInternal on a broken invariant.
TraceResult traceMotorcycleComplex(const mesh::SeamlessMap& map,
                                   const analysis::MapAnalysis& analysis,
                                   const TraceOptions& options = {});

}  // namespace flexhex::trace

#pragma once
/// Invariants of a T-mesh (DESIGN §3.3), checked from the finished data structure — mostly
/// independently of how the builder derived it:
///  - blocks partition the tets and are transition-free parametric boxes in their charts;
///  - every patch is a rectangle whose 4 sides are chains of collinear arcs, opposite sides of
///    exactly equal parametric length, one transition between its two block charts whose
///    inverse is the transition seen from the other side;
///  - every singular and feature edge lies on an arc with one index / one feature curve;
///  - no patch contains a singular or feature edge inside, or crosses a feature-surface border;
///  - the embedding maps (vertex↔node, edge↔arc, face↔patch, tet↔block) agree both ways;
///  - each block's incidences are consistent: arcs straight between their nodes, 8 corners at
///    the box corners, box edges covered by arcs.

#include <string>
#include <vector>

#include "flexhex/analysis/map_analysis.hpp"
#include "flexhex/tmesh/tmesh.hpp"

namespace flexhex::tmesh {

struct ValidationReport {
  std::vector<std::string> problems;  ///< at most maxProblems are kept
  std::size_t count = 0;              ///< total number of problems found
  [[nodiscard]] bool ok() const { return count == 0; }
};

ValidationReport validate(const mesh::SeamlessMap& map, const analysis::MapAnalysis& analysis,
                          const TMesh& tmesh, std::size_t maxProblems = 20);

/// validate(), throwing core::Error(kInvalidStructure) listing the problems if any.
void validateOrThrow(const mesh::SeamlessMap& map, const analysis::MapAnalysis& analysis,
                     const TMesh& tmesh);

}  // namespace flexhex::tmesh

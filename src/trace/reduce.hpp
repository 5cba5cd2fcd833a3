#pragma once
// Internal to trace/: block charting of traced walls and the greedy wall reduction.

#include <vector>

#include "refinable_mesh.hpp"

namespace flexhex::trace::detail {

/// Blocks of a RefinableMesh: the block of every live tet and its chart → block-chart map.
struct BlockCharting {
  std::vector<Index> blockOf;
  std::vector<core::Transition> toBlock;
  std::size_t blocks = 0;
};

/// A tet of a block whose charts disagree, and the axis (in that tet's chart) along which the
/// block wraps around.
struct ToroidalWitness {
  Index tet = kNone;
  int axis = 0;
};

/// Removes the walls between pairs of blocks whose union is one box in a common chart: the
/// two boxes share a whole side, every wall face between them lies on it (one transition),
/// and none of those faces is an explicit feature or has a singular/feature edge. One round:
/// each block merges at most once (the caller recharts and repeats). `charting` must be of
/// the current walls, with no toroidal block. Returns the number of merges.
std::size_t mergeBoxPairs(RefinableMesh& mesh, const BlockCharting& charting);

}  // namespace flexhex::trace::detail

#pragma once
// Internal to trace/: block charting of traced walls and the greedy wall reduction.

#include <vector>

#include "flexhex/core/transition_table.hpp"
#include "refinable_mesh.hpp"

namespace flexhex::trace::detail {

/// Blocks of a RefinableMesh: the block of every live tet and its chart → block-chart map
/// (stored compactly: tets of one block mostly share a few transitions, and a Transition per
/// tet would cost three rationals each on 10^6-tet inputs).
struct BlockCharting {
  std::vector<Index> blockOf;
  core::TransitionTable<core::TetId> toBlock;  ///< indexed by refined tet
  std::size_t blocks = 0;

  [[nodiscard]] core::Transition toBlockOf(Index t) const { return toBlock[core::TetId(t)]; }
  [[nodiscard]] Vec3Q apply(Index t, const Vec3Q& p) const {
    return toBlock.apply(core::TetId(t), p);
  }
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

#pragma once
/// The feature-based objective (paper §5): distortion of the spacing between features, on a
/// network of arc paths between neighbouring features.
///
/// Seeds are the feature nodes, plus greedily placed pseudo seeds (maximally distant nodes) on
/// feature curves with ≤ 2 feature nodes and feature surfaces with ≤ 4. A multi-source
/// Dijkstra on the node–arc graph (weights ℓ) colours nodes by their nearest seed; arcs whose
/// ends have different colours are interface arcs, grouped into interfaces (connected through
/// common patches, one colour pair). Per interface, the shortest seed-to-seed arc path through
/// it is a path e; each of its arcs gets a sign per axis relative to the path's first arc,
/// directions being carried from block to block through patch transitions around each node
/// (fewest patch crossings: the path passes a singularity on one side). With A_e the dual
/// area of the interface (per interface arc and incident block: the quad of the arc midpoint,
/// the two adjacent patch midpoints and the block midpoint),
///   d_feature = Σ_e w_e Σ_dir (Σ_i s_e,i,dir (q_i − ℓ_i))²,   w_e = A_e / (3 ‖e_ℓ‖),
/// plus the same sum over thickness paths (straight walks between opposite feature surfaces,
/// detail/feature_columns.hpp: our addition, the node-to-node paths miss them),
/// and the solver minimises d_feature + λ Σ (q − ℓ)² (eq. 10) with λ = 10⁻³ V_ℓ^{1/3}: the
/// paper suggests 10⁻³ V_ℓ, which lets the regulariser dominate at fine targets since w_e
/// grows only like V_ℓ^{1/3} (docs/design.md "Objectives").

#include <array>
#include <vector>

#include "flexhex/quant/quantization.hpp"
#include "flexhex/solve/integer_program.hpp"
#include "flexhex/tmesh/tmesh.hpp"

namespace flexhex::quant {

using core::ArcId;
using core::BlockId;
using core::NodeId;
using core::PatchId;

struct FeaturePath {
  /// Arcs of the path with their sign per axis (u, v, w) relative to the path frame.
  std::vector<std::pair<ArcId, std::array<std::int8_t, 3>>> arcs;
  double weight = 0;
  NodeId from, to;
};

struct FeatureObjective {
  std::vector<FeaturePath> paths;
  /// Paths across the volume between opposite feature surfaces (detail/feature_columns.hpp);
  /// from/to are invalid. They enter d_feature like `paths`.
  std::vector<FeaturePath> thickness;
  double lambda = 0;
  std::size_t seeds = 0, pseudoSeeds = 0, interfaces = 0;
};

/// Builds the path network for target lengths ℓ (scaled, per arc) and target hex count V_ℓ.
FeatureObjective buildFeatureObjective(const tmesh::TMesh& tm, const ArcLengths& ell,
                                       double targetHexes);

/// The squared forms of d_feature + λ d_arc (one form per path and axis, one per arc).
std::vector<solve::SquaredForm> featureForms(const FeatureObjective& objective,
                                             const ArcLengths& ell);

/// d_feature(q, ℓ) (without the regulariser).
double featureDistortion(const FeatureObjective& objective, const ArcLengths& ell,
                         const Quantization& q);

/// d_arc(q, ℓ) = Σ (q − ℓ)².
double arcDistortion(const ArcLengths& ell, const Quantization& q);

}  // namespace flexhex::quant

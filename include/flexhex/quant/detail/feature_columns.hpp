#pragma once
/// Thickness paths for the feature objective (docs/design.md "Objectives"): from the centre
/// of every feature-surface patch straight into the volume, block by block, to the next
/// feature surface. Each block crossed contributes its extent along the walk (the arcs of one
/// of its box edges along that axis: consistency makes all four equal), so a path measures
/// the spacing between a surface and the surface opposite it, which the node-seeded Voronoi
/// network misses where the surfaces' only nodes lie on their rims (2012_ellipsoid-b).

#include <vector>

#include "flexhex/quant/feature_objective.hpp"

namespace flexhex::quant {

/// One path per distinct set of arcs crossed (a column walked from both ends is one path),
/// sign +1 along axis u for every arc; its weight is Σ A_P / (2 L) over the start patches P
/// with that set (A_P the patch's scaled parametric area, L the set's scaled length: a column
/// of volume A_P L, counted from both ends). Walks that revisit a block or hit no patch are
/// dropped.
std::vector<FeaturePath> thicknessPaths(const tmesh::TMesh& tm, const ArcLengths& ell,
                                        double scale);

}  // namespace flexhex::quant

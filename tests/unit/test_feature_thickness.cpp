// Thickness paths of the feature objective (detail/feature_columns.hpp, issue #13): straight
// walks from each feature-surface patch through the blocks to the opposite feature surface.
#include <gtest/gtest.h>

#include <algorithm>

#include "built_tmesh.hpp"
#include "feature_objective_check.hpp"
#include "flexhex/quant/detail/feature_columns.hpp"
#include "flexhex/quant/feature_objective.hpp"
#include "flexhex/quant/quantize.hpp"

namespace {

using namespace flexhex;
using core::ArcId;
using core::BlockId;

// A 2×1×1 box cut at u = 1 into blocks of 1×1×1 (scale 1 at V_ℓ = 2): one column through both
// blocks along u (length 2, walked from both unit end faces: w = 2 · 1/(2·2)) and one column
// per block along v and along w (length 1, w = 2 · 1/(2·1)).
TEST(FeatureThickness, BoxColumnsAndWeights) {
  const flexhex::testing::Built b = flexhex::testing::featureBox(2, 1, 1, {1});
  ASSERT_EQ(b.tm.blocks.size(), 2u);
  const quant::ArcLengths ell = quant::targetLengths(b.tm, 2.0);
  const std::vector<quant::FeaturePath> paths = quant::thicknessPaths(b.tm, ell, 1.0);
  ASSERT_EQ(paths.size(), 5u);
  std::vector<std::pair<std::size_t, double>> shape;  // (arcs, weight) per path
  for (const quant::FeaturePath& p : paths) {
    shape.emplace_back(p.arcs.size(), p.weight);
    for (const auto& [a, s] : p.arcs) EXPECT_EQ(s, (std::array<std::int8_t, 3>{1, 0, 0}));
  }
  std::sort(shape.begin(), shape.end());
  const std::vector<std::pair<std::size_t, double>> expected{
      {1, 1.0}, {1, 1.0}, {1, 1.0}, {1, 1.0}, {2, 0.5}};
  EXPECT_EQ(shape, expected);
}

// The objective sees a block's extent between two feature surfaces: stretching block 1 along
// u by one unit costs the u-column's weight, and d_feature stays the forms' value.
TEST(FeatureThickness, StretchingABlockCostsItsColumn) {
  const flexhex::testing::Built b = flexhex::testing::featureBox(2, 1, 1, {1});
  const quant::ArcLengths ell = quant::targetLengths(b.tm, 2.0);
  const quant::FeatureObjective fo = quant::buildFeatureObjective(b.tm, ell, 2.0);
  ASSERT_FALSE(fo.thickness.empty());
  quant::FeatureObjective onlyThickness;
  onlyThickness.thickness = fo.thickness;
  quant::Quantization q = flexhex::testing::seamlessLengths(b.tm);
  EXPECT_NEAR(quant::featureDistortion(fo, ell, q), 0.0, 1e-12);
  const tmesh::Block& block = b.tm.blocks[BlockId(1)];
  for (const tmesh::BlockArc& ba : block.arcs)
    if (ba.direction.axis() == core::Axis::kU) q[ba.arc] = 2;
  EXPECT_NEAR(quant::featureDistortion(onlyThickness, ell, q), 0.5, 1e-12);
  testsupport::expectFormsReproduceObjective(fo, ell, q);
}

}  // namespace

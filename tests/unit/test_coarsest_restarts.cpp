// Coarsest restarts and jittered arc targets (QuantizeOptions::coarsestRestarts,
// ::targetJitter; issue #13): a restart only ever lowers the coarsest count, with a layout the
// checks and the verifier accept, and the jitter changes the objective's targets only.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "built_tmesh.hpp"
#include "flexhex/core/error.hpp"
#include "flexhex/hex/verify.hpp"
#include "flexhex/quant/quantize.hpp"
#include "flexhex/quant/target_jitter.hpp"

namespace {

using namespace flexhex;
using flexhex::testing::Built;

bool verified(const Built& b, const quant::Quantization& q) {
  hex::VerifyOptions vo;
  vo.mode = quant::SingularityMode::kFlexible;
  return hex::verifyQuantization(b.map, b.tm, q, vo).ok();
}

quant::QuantizeOptions coarsestOptions(const Built& b, int restarts) {
  quant::QuantizeOptions o;
  o.mode = quant::SingularityMode::kFlexible;
  o.coarsest = true;
  o.objective = quant::ObjectiveKind::kFeature;
  o.coarsestRestarts = restarts;
  o.accept = [&b](const mesh::SeamlessMap&, const tmesh::TMesh&, const quant::Quantization& q) {
    return verified(b, q);
  };
  return o;
}

TEST(QuantTargetJitter, FactorsAreInRangeDeterministicAndSpread) {
  const double lo = std::exp(-quant::kTargetJitterLog), hi = std::exp(quant::kTargetJitterLog);
  int below = 0, above = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    for (std::uint32_t arc = 0; arc < 500; ++arc) {
      const double f = quant::targetJitterFactor(seed, arc);
      ASSERT_GE(f, lo);
      ASSERT_LE(f, hi);
      ASSERT_EQ(f, quant::targetJitterFactor(seed, arc));
      below += f < 1;
      above += f > 1;
    }
  }
  // Symmetric in the log: about half on each side of 1 (4000 draws).
  EXPECT_GT(below, 1800);
  EXPECT_GT(above, 1800);
  EXPECT_NE(quant::targetJitterFactor(1, 0), quant::targetJitterFactor(2, 0));
}

TEST(QuantTargetJitter, ChangesTheObjectiveOnlyAndIsDeterministic) {
  const Built b = flexhex::testing::featurePrism(5);
  quant::QuantizeOptions o;
  o.mode = quant::SingularityMode::kFlexible;
  o.targetHexes = 20;
  const quant::QuantizationResult plain = quant::quantize(b.map, b.tm, o);
  bool someDiffer = false;
  for (std::uint64_t seed : {1U, 2U, 3U, 4U}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    o.targetJitter = seed;
    const quant::QuantizationResult r = quant::quantize(b.map, b.tm, o);
    EXPECT_EQ(r.q, quant::quantize(b.map, b.tm, o).q);  // same seed, same layout
    EXPECT_TRUE(verified(b, r.q));
    // Reported at the true targets: the objective is d_arc there, not the jittered value.
    EXPECT_DOUBLE_EQ(r.objective, r.arcDistortion);
    someDiffer = someDiffer || r.q != plain.q;
  }
  EXPECT_TRUE(someDiffer);  // factors up to e^±1.5 move some arc's rounding at 20 hexes
}

TEST(QuantCoarsestRestarts, NeverRaiseTheCountAndKeepOnlyAcceptedLayouts) {
  for (int valence : {3, 5}) {
    SCOPED_TRACE("valence " + std::to_string(valence));
    const Built b = flexhex::testing::featurePrism(valence);
    const quant::QuantizationResult off = quant::quantize(b.map, b.tm, coarsestOptions(b, 0));
    EXPECT_EQ(off.coarsestRestarts, 0);
    if (valence == 5) {
      ASSERT_GT(off.hexes, 1);  // so that the restarts run there
    }
    EXPECT_EQ(off.coarsestRestartTaken, 0U);
    const quant::QuantizationResult on = quant::quantize(b.map, b.tm, coarsestOptions(b, 6));
    // None runs once the sweep has one hex (nothing below it to find).
    EXPECT_EQ(on.coarsestRestarts,
              off.hexes > 1 ? 6 * static_cast<int>(quant::kCoarsestRestartTargets.size()) : 0);
    EXPECT_LE(on.hexes, off.hexes);
    EXPECT_TRUE(verified(b, on.q));
    if (on.coarsestRestartTaken != 0) {
      EXPECT_LT(on.hexes, off.hexes);  // taken only with strictly fewer hexes
    } else {
      EXPECT_EQ(on.q, off.q);  // otherwise the sweep's layout, untouched
    }
  }
}

TEST(QuantCoarsestRestarts, RelaxationInCoarsestModeNeverRaisesTheCount) {
  // In coarsest mode a relax trial is kept only with fewer accepted hexes (or as many at a
  // lower objective); before, a lower objective alone replaced the target's result.
  const Built b = flexhex::testing::featurePrism(5);
  quant::QuantizeOptions o = coarsestOptions(b, 0);
  const long long without = quant::quantize(b.map, b.tm, o).hexes;
  o.relaxTrials = 8;
  const quant::QuantizationResult r = quant::quantize(b.map, b.tm, o);
  EXPECT_LE(r.hexes, without);
  EXPECT_TRUE(verified(b, r.q));
}

TEST(QuantCoarsestRestarts, RefusesAnOutOfRangeCount) {
  const Built b = flexhex::testing::featurePrism(3);
  quant::QuantizeOptions o = coarsestOptions(b, -2);
  EXPECT_THROW((void)quant::quantize(b.map, b.tm, o), core::Error);
}

}  // namespace

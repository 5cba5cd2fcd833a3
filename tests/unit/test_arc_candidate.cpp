// The arc candidate (QuantizeOptions::arcCandidate, issue #13 item 2): with the feature
// objective, the result is never worse on that objective than the arc objective's layout, nor
// than the feature loop without the candidate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "built_tmesh.hpp"
#include "flexhex/quant/quantize.hpp"

namespace {

using namespace flexhex;
using flexhex::testing::Built;

quant::QuantizationResult run(const Built& b, quant::SingularityMode mode, double target,
                              quant::ObjectiveKind objective, bool candidate) {
  quant::QuantizeOptions o;
  o.mode = mode;
  o.targetHexes = target;
  o.objective = objective;
  o.arcCandidate = candidate;
  return quant::quantize(b.map, b.tm, o);
}

double tolerance(double v) {
  return 1e-9 * std::max(1.0, std::abs(v));
}

TEST(QuantArcCandidate, FeatureResultNeverLosesToTheArcLayout) {
  const Built b = flexhex::testing::featurePrism(5);
  for (quant::SingularityMode mode :
       {quant::SingularityMode::kFixed, quant::SingularityMode::kFlexible}) {
    for (double target : {0.3, 1.0, 5.0, 40.0}) {
      SCOPED_TRACE(std::string(quant::toString(mode)) + " at " + std::to_string(target));
      const auto arc = run(b, mode, target, quant::ObjectiveKind::kArc, true);
      const auto alone = run(b, mode, target, quant::ObjectiveKind::kFeature, false);
      const auto with = run(b, mode, target, quant::ObjectiveKind::kFeature, true);
      // The arc objective never runs a candidate; the feature objective does when asked.
      EXPECT_FALSE(arc.arcCandidateRun);
      EXPECT_FALSE(alone.arcCandidateRun);
      EXPECT_TRUE(with.arcCandidateRun);
      // featureObjective is the solver's objective when the feature objective drove it.
      EXPECT_NEAR(alone.featureObjective, alone.objective, 1e-6 * std::max(1.0, alone.objective));
      EXPECT_LE(with.objective, alone.objective + tolerance(alone.objective));
      EXPECT_LE(with.objective, arc.featureObjective + tolerance(arc.featureObjective));
      if (with.arcCandidateTaken) {
        EXPECT_EQ(with.q, arc.q);  // the arc loop is deterministic: its very layout
        EXPECT_NEAR(with.objective, arc.featureObjective, tolerance(arc.featureObjective));
      } else {
        EXPECT_EQ(with.q, alone.q);
      }
    }
  }
}

TEST(QuantArcCandidate, CoarsestPrefersFewerHexes) {
  const Built b = flexhex::testing::featurePrism(3);
  quant::QuantizeOptions o;
  o.mode = quant::SingularityMode::kFlexible;
  o.coarsest = true;
  o.objective = quant::ObjectiveKind::kArc;
  const long long arcHexes = quant::quantize(b.map, b.tm, o).hexes;
  o.objective = quant::ObjectiveKind::kFeature;
  const quant::QuantizationResult feature = quant::quantize(b.map, b.tm, o);
  EXPECT_TRUE(feature.arcCandidateRun);
  EXPECT_LE(feature.hexes, arcHexes);
}

}  // namespace

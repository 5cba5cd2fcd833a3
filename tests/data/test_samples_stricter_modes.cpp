// Issue #13: no mode's result is worse, in its own objective, than a verified layout of a
// stricter mode (a padded or fixed layout is a flexible one; a fixed layout is a padded one).
// Every sample at V_ℓ = 1 and 10, feature objective (where the issue found the loop's rows
// over-cutting: n08c_pentapyr, flexible 20 hexes at 11.3 vs padded 6 at 4.4, before the
// λ change), quantized in all three modes and verified. Labelled `slow` (the name carries
// "Slow"; ≈ 20 min on the loaded 2-core machine).
#include <gtest/gtest.h>

#include <cmath>
#include <tuple>

#include "flexhex/analysis/map_analysis.hpp"
#include "flexhex/hex/verify.hpp"
#include "flexhex/io/hexex_reader.hpp"
#include "flexhex/quant/quantize.hpp"
#include "flexhex/tmesh/build_from_walls.hpp"
#include "sample_files.hpp"

namespace {

using namespace flexhex;
using quant::SingularityMode;

class SlowStricterModes : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (!testdata::haveSamples()) GTEST_SKIP() << "no shared data at " << testdata::dataDir();
  }
};

TEST_P(SlowStricterModes, NoModeLosesToAStricterOne) {
  const mesh::SeamlessMap map = io::readHexex(testdata::dataDir() / "samples" / GetParam());
  const analysis::MapAnalysis a = analysis::analyzeMap(map);
  const tmesh::TMesh tm = tmesh::buildFromWalls(map, a);
  for (double target : {1.0, 10.0}) {
    std::map<SingularityMode, quant::QuantizationResult> results;
    for (SingularityMode mode :
         {SingularityMode::kFixed, SingularityMode::kPadded, SingularityMode::kFlexible}) {
      quant::QuantizeOptions o;
      o.targetHexes = target;
      o.mode = mode;
      o.objective = quant::ObjectiveKind::kFeature;
      o.timeLimitSeconds = 300;
      quant::QuantizationResult r = quant::quantize(map, tm, o);
      hex::VerifyOptions vo;
      vo.mode = mode;
      ASSERT_TRUE(hex::verifyQuantization(map, tm, r.q, vo).ok())
          << quant::toString(mode) << " at " << target;
      results.emplace(mode, std::move(r));
    }
    auto objective = [&](SingularityMode m) { return results.at(m).objective; };
    const double tol = 1e-9 * std::max(1.0, std::abs(objective(SingularityMode::kFixed)));
    EXPECT_LE(objective(SingularityMode::kPadded), objective(SingularityMode::kFixed) + tol)
        << "padded vs fixed at " << target;
    EXPECT_LE(objective(SingularityMode::kFlexible), objective(SingularityMode::kPadded) + tol)
        << "flexible vs padded at " << target;
    EXPECT_LE(objective(SingularityMode::kFlexible), objective(SingularityMode::kFixed) + tol)
        << "flexible vs fixed at " << target;
  }
}

INSTANTIATE_TEST_SUITE_P(Samples, SlowStricterModes, ::testing::ValuesIn(testdata::sampleNames()),
                         [](const ::testing::TestParamInfo<std::string>& p) {
                           return testdata::testName(p.param);
                         });

}  // namespace

// Every sample quantized at the paper's coarsest setting (1), below it (10^-2, 10^-4: `slow`)
// and at 10^2, 10^4, 10^6 target hexes: the
// result must be consistent, non-negative, free of structure violations, and pass the
// independent hex-connectivity verification.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <tuple>

#include "flexhex/analysis/map_analysis.hpp"
#include "flexhex/hex/verify.hpp"
#include "flexhex/io/hexex_reader.hpp"
#include "flexhex/quant/apriori_constraints.hpp"
#include "flexhex/quant/integer_grid_graph.hpp"
#include "flexhex/quant/quantize.hpp"
#include "flexhex/quant/structure_check.hpp"
#include "flexhex/quant/topology.hpp"
#include "flexhex/tmesh/build_from_walls.hpp"
#include "sample_files.hpp"

namespace {

using namespace flexhex;

using Param = std::tuple<std::string, double, quant::SingularityMode>;

class QuantizeSample : public ::testing::TestWithParam<Param> {
 protected:
  void SetUp() override {
    if (!testdata::haveSamples()) GTEST_SKIP() << "no shared data at " << testdata::dataDir();
  }
};

TEST_P(QuantizeSample, ValidAndVerified) {
  const auto& [file, target, mode] = GetParam();
  const mesh::SeamlessMap map = io::readHexex(testdata::dataDir() / "samples" / file);
  const analysis::MapAnalysis a = analysis::analyzeMap(map);
  const tmesh::TMesh tm = tmesh::buildFromWalls(map, a);
  quant::QuantizeOptions o;
  o.targetHexes = target;
  o.mode = mode;
  o.timeLimitSeconds = 300;
  const quant::QuantizationResult r = quant::quantize(map, tm, o);

  ASSERT_EQ(r.q.size(), tm.arcs.size());
  for (long v : r.q) ASSERT_GE(v, 0);
  for (const quant::Constraint& c : quant::consistencyConstraints(tm))
    ASSERT_TRUE(c.isSatisfied(r.q));
  const quant::CriticalEntities ce = quant::findCriticalEntities(tm, mode);
  for (const quant::Constraint& c : quant::curveLengthConstraints(ce))
    ASSERT_TRUE(c.isSatisfied(r.q));
  const quant::IntegerGridGraph graph(tm, r.q, 2);
  EXPECT_TRUE(quant::findSeparationViolations(tm, ce, graph).empty());
  EXPECT_TRUE(quant::findTopologyViolations(map, tm, graph).empty());
  EXPECT_EQ(r.hexes, quant::hexCount(tm, r.q));
  EXPECT_GT(r.hexes, 0);

  hex::VerifyOptions vo;
  vo.mode = mode;
  const hex::HexVerification v = hex::verifyQuantization(map, tm, r.q, vo);
  EXPECT_TRUE(v.ok()) << v.count
                      << " problem(s), first: " << (v.problems.empty() ? "" : v.problems.front());
  EXPECT_EQ(v.hexes, static_cast<std::size_t>(r.hexes));
}

std::vector<Param> params(const std::vector<double>& targets, quant::SingularityMode mode) {
  std::vector<Param> out;
  for (const std::string& f : testdata::sampleNames())
    for (double t : targets) out.emplace_back(f, t, mode);
  return out;
}

std::string name(const ::testing::TestParamInfo<Param>& info) {
  const auto& [file, target, mode] = info.param;
  // Targets below 1 by their exponent: 0.01 → "_tm2".
  if (target < 1)
    return testdata::testName(file) + "_tm" +
           std::to_string(static_cast<long long>(std::lround(-std::log10(target))));
  return testdata::testName(file) + "_t" + std::to_string(static_cast<long long>(target));
}

// The tetrahedron of issue #5: four valence-3 curves meet at an interior node. Coarse targets
// make a single hex attractive; the paper's rules (index clusters along hex edges) do not
// forbid it — one curve collapses to nothing and the node lands on a flat face with a single
// hex corner, a degenerate hex. The vertex rule keeps 4 hexes.
TEST(QuantizeTetrahedron, VertexRuleKeepsTheNodeInside) {
  if (!testdata::haveSamples()) GTEST_SKIP() << "no shared data";
  const mesh::SeamlessMap map =
      io::readHexex(testdata::dataDir() / "samples" / "hexme/s04c_tetrahedron.hexex");
  const analysis::MapAnalysis a = analysis::analyzeMap(map);
  const tmesh::TMesh tm = tmesh::buildFromWalls(map, a);
  quant::QuantizeOptions o;
  o.mode = quant::SingularityMode::kFlexible;
  o.targetHexes = 0.01;
  hex::VerifyOptions vo;
  vo.mode = o.mode;
  o.vertexRule = false;
  o.geometryRules = false;  // the paper's rule set alone (the geometry rules forbid it too)
  const quant::QuantizationResult paperRules = quant::quantize(map, tm, o);
  EXPECT_EQ(paperRules.hexes, 1);
  const hex::HexVerification bad = hex::verifyQuantization(map, tm, paperRules.q, vo);
  EXPECT_FALSE(bad.ok());
  o.vertexRule = true;
  const quant::QuantizationResult ours = quant::quantize(map, tm, o);
  EXPECT_EQ(ours.hexes, 4);
  EXPECT_TRUE(hex::verifyQuantization(map, tm, ours.q, vo).ok());
}

// Index bounds 0 … 2 (issue #10): every convex edge and valence-3 curve is out of bounds by
// itself and may stay (paper §4.3.2: never worse). The verifier refused every layout of these
// (exit 5); each mode's loop must now end verified, with such edges accepted as the input's.
TEST(QuantizeIndexBounds, OutOfBoundsInputSingularitiesMayStay) {
  if (!testdata::haveSamples()) GTEST_SKIP() << "no shared data";
  for (const char* file : {"hexme/s01c_cube.hexex", "hexme/s04c_tetrahedron.hexex",
                           "hexme/s07c_notch.hexex", "hexalab/2017_femur-shell0.hexex"}) {
    const mesh::SeamlessMap map = io::readHexex(testdata::dataDir() / "samples" / file);
    const tmesh::TMesh tm = tmesh::buildFromWalls(map, analysis::analyzeMap(map));
    for (quant::SingularityMode mode :
         {quant::SingularityMode::kFixed, quant::SingularityMode::kFlexible,
          quant::SingularityMode::kPadded}) {
      SCOPED_TRACE(std::string(file) + " mode " + std::to_string(static_cast<int>(mode)));
      quant::QuantizeOptions o;
      o.mode = mode;
      o.indexLow = 0;
      o.indexHigh = 2;
      o.coarsest = true;
      hex::VerifyOptions vo;
      vo.mode = mode;
      vo.indexLow = 0;
      vo.indexHigh = 2;
      o.accept = [&vo](const mesh::SeamlessMap& m, const tmesh::TMesh& t,
                       const quant::Quantization& q) {
        return hex::verifyQuantization(m, t, q, vo).ok();
      };
      const quant::QuantizationResult r = quant::quantize(map, tm, o);
      const hex::HexVerification v = hex::verifyQuantization(map, tm, r.q, vo);
      EXPECT_TRUE(v.ok()) << (v.problems.empty() ? "" : v.problems.front());
      EXPECT_GT(v.inputOutOfBoundsEdges, 0u);
    }
  }
}

// 2019_fandisk (issue #10): one of its crease curves is broken only where an interior
// singular edge touches it. Kept as a feature node with two curves of length ≥ 1 each, the
// flexible layout at the paper's setting had 19 hexes (coarsest 18; the paper: 14); joined
// into one curve in flexible modes, where that singularity may move, it has the paper's 14.
TEST(QuantizeFandisk, SingularBreakIsNoFeatureNodeWhenFlexible) {
  if (!testdata::haveSamples()) GTEST_SKIP() << "no shared data";
  const mesh::SeamlessMap map =
      io::readHexex(testdata::dataDir() / "samples" / "hexalab/2019_fandisk.hexex");
  const analysis::MapAnalysis a = analysis::analyzeMap(map);
  EXPECT_EQ(std::count(a.features.isSingularBreak.begin(), a.features.isSingularBreak.end(), 1), 1);
  const tmesh::TMesh tm = tmesh::buildFromWalls(map, a);
  quant::QuantizeOptions o;
  o.mode = quant::SingularityMode::kFlexible;
  o.targetHexes = 1;
  const quant::QuantizationResult r = quant::quantize(map, tm, o);
  EXPECT_EQ(r.hexes, 14);
  hex::VerifyOptions vo;
  vo.mode = o.mode;
  const hex::HexVerification v = hex::verifyQuantization(map, tm, r.q, vo);
  EXPECT_TRUE(v.ok()) << (v.problems.empty() ? "" : v.problems.front());
}

// Issue #13: on 2012_ellipsoid-b at V_ℓ = 1 the fixed layout has 7 hexes (a core and six
// slabs, 3 hexes across the middle) and the flexible one 1 hex; the seamless map is 0.68
// across. The Voronoi network's paths run only along the rim, whose arcs are 1 in both, so
// d_feature was 0.2531 for both; the thickness paths see the slabs.
TEST(FeatureObjectiveSample, EllipsoidThicknessSeparatesTheLayouts) {
  if (!testdata::haveSamples()) GTEST_SKIP() << "no shared data";
  const mesh::SeamlessMap map =
      io::readHexex(testdata::dataDir() / "samples" / "hexalab/2012_ellipsoid-b.hexex");
  const analysis::MapAnalysis a = analysis::analyzeMap(map);
  const tmesh::TMesh tm = tmesh::buildFromWalls(map, a);
  quant::QuantizeOptions o;
  o.targetHexes = 1;
  o.objective = quant::ObjectiveKind::kFeature;
  o.mode = quant::SingularityMode::kFixed;
  const quant::QuantizationResult fixed = quant::quantize(map, tm, o);
  o.mode = quant::SingularityMode::kFlexible;
  const quant::QuantizationResult flexible = quant::quantize(map, tm, o);
  ASSERT_EQ(fixed.hexes, 7);
  ASSERT_EQ(flexible.hexes, 1);
  EXPECT_GT(fixed.thicknessPaths, 0u);
  EXPECT_GT(fixed.featureDistortion, 5 * flexible.featureDistortion);
}

// Issue #13 item 2, the lazy rows over-cutting: on n02c_skijump (flexible, V_ℓ = 10⁴) the
// feature loop's rows cut off the arc objective's layout (valid, feature objective 77.3) and
// the loop ends at 105.0. The arc candidate takes the arc layout back.
TEST(FeatureObjectiveSample, ArcCandidateUndoesOverCutting) {
  if (!testdata::haveSamples()) GTEST_SKIP() << "no shared data";
  const mesh::SeamlessMap map =
      io::readHexex(testdata::dataDir() / "samples" / "hexme/n02c_skijump_anti_box_cyl.hexex");
  const analysis::MapAnalysis a = analysis::analyzeMap(map);
  const tmesh::TMesh tm = tmesh::buildFromWalls(map, a);
  quant::QuantizeOptions o;
  o.targetHexes = 10000;
  o.mode = quant::SingularityMode::kFlexible;
  const quant::QuantizationResult arc = quant::quantize(map, tm, o);
  o.objective = quant::ObjectiveKind::kFeature;
  o.arcCandidate = false;
  const quant::QuantizationResult alone = quant::quantize(map, tm, o);
  o.arcCandidate = true;
  const quant::QuantizationResult with = quant::quantize(map, tm, o);
  EXPECT_LE(with.objective, alone.objective + 1e-9 * alone.objective);
  EXPECT_LE(with.objective, arc.featureObjective + 1e-9 * arc.featureObjective);
  hex::VerifyOptions vo;
  vo.mode = o.mode;
  EXPECT_TRUE(hex::verifyQuantization(map, tm, with.q, vo).ok());
  // Where the loop alone over-cuts (it did when this test was written), the candidate is taken.
  if (alone.objective > arc.featureObjective) {
    EXPECT_TRUE(with.arcCandidateTaken);
  }
}

INSTANTIATE_TEST_SUITE_P(Fixed, QuantizeSample,
                         ::testing::ValuesIn(params({1, 100, 10000},
                                                    quant::SingularityMode::kFixed)),
                         name);
INSTANTIATE_TEST_SUITE_P(Flexible, QuantizeSample,
                         ::testing::ValuesIn(params({1, 10, 100, 1000, 10000},
                                                    quant::SingularityMode::kFlexible)),
                         name);
INSTANTIATE_TEST_SUITE_P(Padded, QuantizeSample,
                         ::testing::ValuesIn(params({1, 100}, quant::SingularityMode::kPadded)),
                         name);
// Coarser than the paper's lowest setting (issue #10): ℓ ≈ 0 makes every collapse the
// checks allow attractive, which is where the lazy checks used to let invalid layouts through
// (hexalab/2019_double-torus: two hexes on the same 8 vertices, now the multi-edge rule).
// 47 × 3 modes × 2 targets take several minutes: labelled `slow` (tests/CMakeLists.txt).
INSTANTIATE_TEST_SUITE_P(FixedCoarse, QuantizeSample,
                         ::testing::ValuesIn(params({0.01, 0.0001},
                                                    quant::SingularityMode::kFixed)),
                         name);
INSTANTIATE_TEST_SUITE_P(FlexibleCoarse, QuantizeSample,
                         ::testing::ValuesIn(params({0.01, 0.0001},
                                                    quant::SingularityMode::kFlexible)),
                         name);
INSTANTIATE_TEST_SUITE_P(PaddedCoarse, QuantizeSample,
                         ::testing::ValuesIn(params({0.01, 0.0001},
                                                    quant::SingularityMode::kPadded)),
                         name);
// The finest targets are the slowest part of the suite; ctest labels them `slow`
// (tests/CMakeLists.txt).
INSTANTIATE_TEST_SUITE_P(FixedFine, QuantizeSample,
                         ::testing::ValuesIn(params({1000000}, quant::SingularityMode::kFixed)),
                         name);
INSTANTIATE_TEST_SUITE_P(FlexibleFine, QuantizeSample,
                         ::testing::ValuesIn(params({100000, 1000000},
                                                    quant::SingularityMode::kFlexible)),
                         name);

}  // namespace

// Relaxation (QuantizeOptions::relaxTrials, issue #13): the rows the lazy loop collects can cut
// off better layouts. On s05c_cube_sphere (flexible, target 0.01) dropping one of them and
// re-running reaches a lower objective with fewer hexes; the result still verifies, and the
// objective never goes up.
TEST(QuantizeRelax, DroppingAnOverCuttingRowFindsALowerObjective) {
  if (!testdata::haveSamples()) GTEST_SKIP() << "no shared data";
  const mesh::SeamlessMap map =
      io::readHexex(testdata::dataDir() / "samples" / "hexme/s05c_cube_sphere.hexex");
  const analysis::MapAnalysis a = analysis::analyzeMap(map);
  const tmesh::TMesh tm = tmesh::buildFromWalls(map, a);
  quant::QuantizeOptions o;
  o.mode = quant::SingularityMode::kFlexible;
  o.targetHexes = 0.01;
  const quant::QuantizationResult plain = quant::quantize(map, tm, o);
  o.relaxTrials = 30;
  const quant::QuantizationResult relaxed = quant::quantize(map, tm, o);
  EXPECT_EQ(relaxed.objectiveBeforeRelax, plain.objective);
  EXPECT_LT(relaxed.objective, plain.objective);
  EXPECT_GT(relaxed.relaxDropped, 0);
  EXPECT_LE(relaxed.relaxTrials, 30);
  hex::VerifyOptions vo;
  vo.mode = o.mode;
  EXPECT_TRUE(hex::verifyQuantization(map, tm, relaxed.q, vo).ok());
}

// Cluster branches (QuantizeOptions::clusterBranches, docs/design.md "Non-greedy index
// clusters"): on femur-shell1 (flexible, coarsest) keeping a −2 cluster merged and laying a
// +1 curve onto it gives 10 hexes where the greedy split gave 13, with fewer singular curves;
// the result is verified like every other.
TEST(QuantizeClusterBranches, ExtendingAClusterBeatsSplittingIt) {
  if (!testdata::haveSamples()) GTEST_SKIP() << "no shared data";
  const mesh::SeamlessMap map =
      io::readHexex(testdata::dataDir() / "samples" / "hexalab/2017_femur-shell1.hexex");
  const analysis::MapAnalysis a = analysis::analyzeMap(map);
  const tmesh::TMesh tm = tmesh::buildFromWalls(map, a);
  quant::QuantizeOptions o;
  o.mode = quant::SingularityMode::kFlexible;
  o.coarsest = true;
  hex::VerifyOptions vo;
  vo.mode = o.mode;
  o.accept = [&vo](const mesh::SeamlessMap& m, const tmesh::TMesh& t,
                   const quant::Quantization& q) {
    return hex::verifyQuantization(m, t, q, vo).ok();
  };
  o.clusterBranches = 0;  // off: the greedy loop alone
  const quant::QuantizationResult plain = quant::quantize(map, tm, o);
  EXPECT_EQ(plain.clusterBranches, 0);
  o.clusterBranches = -1;  // the default: kCoarsestClusterBranches in coarsest mode
  const quant::QuantizationResult branched = quant::quantize(map, tm, o);
  EXPECT_GT(branched.clusterBranchesKept, 0);
  EXPECT_LE(branched.clusterBranches, quant::kCoarsestClusterBranches);
  EXPECT_LT(branched.hexes, plain.hexes);
  const hex::HexVerification v = hex::verifyQuantization(map, tm, branched.q, vo);
  EXPECT_TRUE(v.ok());
  EXPECT_LT(v.singularCurves, hex::verifyQuantization(map, tm, plain.q, vo).singularCurves);
}

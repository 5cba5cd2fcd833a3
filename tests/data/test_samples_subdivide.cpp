// Small samples subdivided 1:8 (mesh::subdivide): the result is exactly seamless with the same
// singular and feature structure and the same T-mesh from its split walls — what the scale
// benchmarks (scripts/scale_bench.sh, docs/results/scale.md) rely on.
#include <gtest/gtest.h>

#include "flexhex/analysis/map_analysis.hpp"
#include "flexhex/analysis/map_summary.hpp"
#include "flexhex/io/hexex_reader.hpp"
#include "flexhex/mesh/subdivide.hpp"
#include "flexhex/tmesh/build_from_walls.hpp"
#include "flexhex/tmesh/tmesh_summary.hpp"
#include "flexhex/tmesh/validate.hpp"
#include "sample_files.hpp"

namespace {

using namespace flexhex;

class SubdivideSampleTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (!testdata::haveSamples()) GTEST_SKIP() << "no shared data at " << testdata::dataDir();
  }
};

TEST_P(SubdivideSampleTest, SameStructureOnEightTimesTheTets) {
  const mesh::SeamlessMap coarse = io::readHexex(testdata::dataDir() / "samples" / GetParam());
  const mesh::SeamlessMap fine = mesh::subdivide(coarse);
  ASSERT_EQ(fine.mesh.numTets(), 8 * coarse.mesh.numTets());
  ASSERT_EQ(fine.walls.size(), 4 * coarse.walls.size());

  const analysis::MapAnalysis ca = analysis::analyzeMap(coarse);
  const analysis::MapAnalysis fa = analysis::analyzeMap(fine);  // throws unless exact
  const analysis::MapSummary cs = analysis::summarize(coarse, ca);
  const analysis::MapSummary fs = analysis::summarize(fine, fa);
  EXPECT_EQ(fs.paramVolume, cs.paramVolume);
  EXPECT_EQ(fs.singularCurves, cs.singularCurves);
  EXPECT_EQ(fs.singularNodes, cs.singularNodes);
  for (const auto& [index, n] : cs.singularInterior)
    EXPECT_EQ(fs.singularInterior.at(index), 2 * n);
  for (const auto& [index, n] : cs.singularBoundary)
    EXPECT_EQ(fs.singularBoundary.at(index), 2 * n);
  EXPECT_EQ(fs.singularInterior.size(), cs.singularInterior.size());
  EXPECT_EQ(fs.singularBoundary.size(), cs.singularBoundary.size());
  EXPECT_EQ(fs.featureCurves, cs.featureCurves);
  EXPECT_EQ(fs.featureSurfaces, cs.featureSurfaces);
  EXPECT_EQ(fs.blocksFromWalls, cs.blocksFromWalls);

  const tmesh::TMesh ct = tmesh::buildFromWalls(coarse, ca);
  const tmesh::TMesh ft = tmesh::buildFromWalls(fine, fa);
  const tmesh::ValidationReport v = tmesh::validate(fine, fa, ft);
  EXPECT_TRUE(v.ok()) << (v.problems.empty() ? "" : v.problems.front());
  const tmesh::TMeshSummary cts = tmesh::summarize(ct);
  const tmesh::TMeshSummary fts = tmesh::summarize(ft);
  EXPECT_EQ(fts.blocks, cts.blocks);
  EXPECT_EQ(fts.patches, cts.patches);
  EXPECT_EQ(fts.arcs, cts.arcs);
  EXPECT_EQ(fts.nodes, cts.nodes);
  EXPECT_EQ(fts.singularArcs, cts.singularArcs);
  EXPECT_EQ(fts.featureArcs, cts.featureArcs);
}

// A feature sample (HexMe), a HexaLab sample without features and the smallest sample.
INSTANTIATE_TEST_SUITE_P(Samples, SubdivideSampleTest,
                         ::testing::Values("hexme/s02c_prism.hexex",
                                           "hexalab/2017_femur-shell0.hexex",
                                           "hexalab/2017_cylinder-grid.hexex"),
                         [](const auto& p) { return testdata::testName(p.param); });

}  // namespace

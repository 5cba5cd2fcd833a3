// Every sample retraced from scratch (its walls ignored): the traced walls must form a valid
// T-mesh of the same map, with the same singularities, and a block count near the file's.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "flexhex/analysis/map_analysis.hpp"
#include "flexhex/io/hexex_reader.hpp"
#include "flexhex/pipeline/hex_mesh_job.hpp"
#include "flexhex/tmesh/validate.hpp"
#include "sample_files.hpp"

namespace {

using namespace flexhex;

class RetraceTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (!testdata::haveSamples()) GTEST_SKIP() << "no shared data at " << testdata::dataDir();
  }
};

/// Singular edges by (index, boundary), weighted by parametric length: splitting edges keeps it.
std::map<std::pair<int, bool>, double> singularLength(const mesh::SeamlessMap& map,
                                                      const analysis::MapAnalysis& a) {
  std::map<std::pair<int, bool>, double> out;
  for (core::EdgeId e : a.singularities.edges) {
    const auto v = map.mesh.edgeVertices(e);
    const core::TetId t = map.mesh.edgeFan(e).front();
    const core::Vec3d d = core::toDouble(core::Vec3Q(map.param(t, v[1]) - map.param(t, v[0])));
    out[{a.singularities.index[e], map.mesh.isBoundary(e)}] += std::sqrt(core::dot(d, d));
  }
  return out;
}

TEST_P(RetraceTest, TracedWallsFormAValidTMesh) {
  const std::filesystem::path file = testdata::dataDir() / "samples" / GetParam();
  const pipeline::Prepared fromFile = pipeline::prepare(file);
  pipeline::PrepareOptions o;
  o.retrace = true;
  const pipeline::Prepared traced = pipeline::prepare(file, o);
  ASSERT_TRUE(traced.report.traced);
  const tmesh::ValidationReport v = tmesh::validate(traced.map, traced.analysis, traced.tm);
  EXPECT_TRUE(v.ok()) << (v.problems.empty() ? "" : v.problems.front());
  EXPECT_EQ(traced.report.trace.toroidalCuts, 0u);  // no sample has a toroidal block

  // The refined map is the same map: same volume, same singular curves and their lengths.
  EXPECT_EQ(traced.analysis.singularities.curves.size(),
            fromFile.analysis.singularities.curves.size());
  const auto before = singularLength(fromFile.map, fromFile.analysis);
  const auto after = singularLength(traced.map, traced.analysis);
  ASSERT_EQ(before.size(), after.size());
  for (const auto& [key, length] : before) EXPECT_NEAR(after.at(key), length, 1e-9 * length);
  EXPECT_EQ(traced.analysis.features.curves.size(), fromFile.analysis.features.curves.size());
  // Block counts (docs/results/trace.md): within 1.25× the file's walls (issue #9's bound;
  // the greedy reduction gives at most 1.1× on the 47 samples, fewer blocks on 13).
  RecordProperty("file_blocks", static_cast<int>(fromFile.tm.blocks.size()));
  RecordProperty("traced_blocks", static_cast<int>(traced.tm.blocks.size()));
  EXPECT_LE(4 * traced.tm.blocks.size(), 5 * fromFile.tm.blocks.size());
}

INSTANTIATE_TEST_SUITE_P(Samples, RetraceTest, ::testing::ValuesIn(testdata::sampleNames()),
                         [](const auto& param) { return testdata::testName(param.param); });

}  // namespace

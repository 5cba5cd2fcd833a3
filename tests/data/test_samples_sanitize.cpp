// Every sample perturbed as scripts/perturb_hexex.py does (relative noise 1e-9, 17 digits,
// walls dropped), then sanitized: exact, aligned, the same singular edges as the original.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "flexhex/analysis/map_analysis.hpp"
#include "flexhex/io/hexex_reader.hpp"
#include "flexhex/io/hexex_writer.hpp"
#include "flexhex/sanitize/sanitize.hpp"
#include "sample_files.hpp"

namespace {

using namespace flexhex;

class SanitizeSample : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (!testdata::haveSamples()) GTEST_SKIP() << "no shared data at " << testdata::dataDir();
  }
};

/// p·(1 + e), e uniform in [−noise, noise], printed with 17 significant digits and read back
/// exactly as the decimal it is (what the reader does with the script's output).
mesh::SeamlessMap perturbed(const mesh::SeamlessMap& exact, double noise, unsigned seed) {
  mesh::SeamlessMap m = exact;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-noise, noise);
  char buf[64];
  for (core::TetId t : m.mesh.tets()) {
    for (int c = 0; c < 4; ++c) {
      for (int i = 0; i < 3; ++i) {
        double p = m.params[t][c][i].get_d();
        if (p != 0) p *= 1.0 + unit(rng);
        std::snprintf(buf, sizeof buf, "%.17g", p);
        m.params[t][c][i] = core::parseRational(buf).value();
      }
    }
  }
  mesh::refreshDoubleParams(m);
  m.walls.clear();
  m.exactSyntax = false;
  return m;
}

TEST_P(SanitizeSample, ExactSampleIsUnchanged) {
  const mesh::SeamlessMap map = io::readHexex(testdata::dataDir() / "samples" / GetParam());
  const sanitize::SanitizeResult r = sanitize::sanitizeMap(map);
  EXPECT_FALSE(r.report.changed);
  EXPECT_EQ(io::formatHexex(r.map), io::formatHexex(map));
}

TEST_P(SanitizeSample, PerturbedSampleSanitizesToTheSameSingularities) {
  const mesh::SeamlessMap exact = io::readHexex(testdata::dataDir() / "samples" / GetParam());
  const analysis::MapAnalysis a = analysis::analyzeMap(exact);
  const mesh::SeamlessMap in = perturbed(exact, 1e-9, 1);
  const sanitize::SanitizeResult r = sanitize::sanitizeMap(in);
  EXPECT_TRUE(r.report.changed);
  analysis::MapAnalysis b;
  ASSERT_NO_THROW(b = analysis::analyzeMap(r.map));  // exact, alignment required
  for (core::TetId t : r.map.mesh.tets()) ASSERT_GT(sgn(mesh::parametricVolume6(r.map, t)), 0);
  EXPECT_EQ(a.singularities.edges, b.singularities.edges);
  std::size_t differ = 0;
  for (core::EdgeId e : exact.mesh.edges())
    differ += a.singularities.index[e] != b.singularities.index[e];
  EXPECT_EQ(differ, 0u);
  EXPECT_EQ(a.features.edges, b.features.edges);
  EXPECT_EQ(a.features.faces, b.features.faces);
  EXPECT_LT(r.report.maxDisplacement, 1e-5);
  RecordProperty("seconds", std::to_string(r.report.seconds));
  std::printf("%s: %zu tets, residual %.3g -> 0, %zu seam faces, %zu unknowns (rank %zu), %.3f s\n",
              GetParam().c_str(), exact.mesh.numTets(), r.report.residualBefore, r.report.seamFaces,
              r.report.unknowns, r.report.rank, r.report.seconds);
}

INSTANTIATE_TEST_SUITE_P(Samples, SanitizeSample, ::testing::ValuesIn(testdata::sampleNames()),
                         [](const auto& param) { return testdata::testName(param.param); });

}  // namespace

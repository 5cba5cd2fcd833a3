// Every sample perturbed as scripts/perturb_hexex.py does (relative noise 1e-9, 17 digits,
// walls dropped), then sanitized: exact, aligned, the same singular edges as the original.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "flexhex/analysis/map_analysis.hpp"
#include "flexhex/io/hexex_reader.hpp"
#include "flexhex/io/hexex_writer.hpp"
#include "flexhex/pipeline/hex_mesh_job.hpp"
#include "flexhex/sanitize/sanitize.hpp"
#include "flexhex/tmesh/validate.hpp"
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
        double p = m.params.value(t, c, i).get_d();
        if (p != 0) p *= 1.0 + unit(rng);
        std::snprintf(buf, sizeof buf, "%.17g", p);
        m.params.set(t, c, i, core::parseRational(buf).value());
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
  // Snapping moves values by up to a few 1e-8 of the parameter scale (largest |parameter|).
  double scale = 1;
  for (core::TetId t : exact.mesh.tets())
    for (const core::Vec3d& p : exact.paramsD[t])
      scale = std::max({scale, std::abs(p[0]), std::abs(p[1]), std::abs(p[2])});
  EXPECT_LT(r.report.maxDisplacement, 5e-8 * scale);
  EXPECT_GT(r.report.coincidences, 0u);
  RecordProperty("seconds", std::to_string(r.report.seconds));
  RecordProperty("snap_exempt_tets", static_cast<int>(r.report.snapExemptTets));
  std::printf("%s: %zu tets, residual %.3g -> 0, %zu seam faces, %zu unknowns (rank %zu), %.3f s\n",
              GetParam().c_str(), exact.mesh.numTets(), r.report.residualBefore, r.report.seamFaces,
              r.report.unknowns, r.report.rank, r.report.seconds);
}

class PerturbedTrace : public SanitizeSample {};

TEST_P(PerturbedTrace, RefinesAboutAsLittleAsTheExactOriginal) {
  // Sanitization equates coordinates equal up to the noise, so the traced walls pass through
  // the vertices they passed through in the original: the refinement stays near the exact
  // retrace's (docs/results/trace.md, "Cost"; n08c: 102 100 tets with the plain 2^−40 grid, 15 722
  // exact).
  const std::filesystem::path file = testdata::dataDir() / "samples" / GetParam();
  pipeline::PrepareOptions retrace;
  retrace.retrace = true;
  const pipeline::Prepared exact = pipeline::prepare(file, retrace);
  const pipeline::Prepared noisy = pipeline::prepare(perturbed(io::readHexex(file), 1e-9, 1));
  ASSERT_TRUE(noisy.report.sanitized);
  ASSERT_TRUE(noisy.report.traced);
  EXPECT_TRUE(tmesh::validate(noisy.map, noisy.analysis, noisy.tm).ok());
  EXPECT_EQ(noisy.tm.blocks.size(), exact.tm.blocks.size());
  EXPECT_LE(noisy.report.refinedTets, 11 * exact.report.refinedTets / 10);
  std::printf("%s: refined tets %zu perturbed vs %zu exact retrace (%zu input)\n",
              GetParam().c_str(), noisy.report.refinedTets, exact.report.refinedTets,
              exact.report.inputTets);
}

// The samples whose perturbed copies refined most with the plain grid (n08c, s06c,
// n02c, 2019_fandisk), and one that the snapping leaves exactly as the original (s12c).
INSTANTIATE_TEST_SUITE_P(Samples, PerturbedTrace,
                         ::testing::Values("hexme/n08c_pentapyr.hexex",
                                           "hexme/s06c_dodecahedron.hexex",
                                           "hexme/n02c_skijump_anti_box_cyl.hexex",
                                           "hexalab/2019_fandisk.hexex",
                                           "hexme/s12c_cube_rounded_1.hexex"),
                         [](const auto& param) { return testdata::testName(param.param); });

INSTANTIATE_TEST_SUITE_P(Samples, SanitizeSample, ::testing::ValuesIn(testdata::sampleNames()),
                         [](const auto& param) { return testdata::testName(param.param); });

}  // namespace

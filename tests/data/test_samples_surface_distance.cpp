// Surface fidelity on shared samples (issue #11 item 6): the two-sided distance between the
// hex mesh's boundary and the input surface at a target of 10⁴ hexes stays below a bound
// measured on this code (docs/results/surface.md, with some margin), and the surface-fitting
// pass lowers it where the faceted input has convex vertices no hex vertex sits on.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <tuple>

#include "flexhex/pipeline/hex_mesh_job.hpp"
#include "sample_files.hpp"

namespace {

using namespace flexhex;

/// File, mode, bound on the Hausdorff estimate relative to the bounding-box diagonal.
using Param = std::tuple<std::string, quant::SingularityMode, double>;

pipeline::HexMeshResult meshAt1e4(const pipeline::Prepared& in, quant::SingularityMode mode,
                                  bool fit) {
  pipeline::HexMeshOptions o;
  o.quantize.mode = mode;
  o.quantize.targetHexes = 10000;
  o.fitSurface = fit;
  return pipeline::makeHexMesh(in, o);
}

class SurfaceDistanceSample : public ::testing::TestWithParam<Param> {
 protected:
  void SetUp() override {
    if (!testdata::haveSamples()) GTEST_SKIP() << "no shared data at " << testdata::dataDir();
  }
};

TEST_P(SurfaceDistanceSample, BelowTheMeasuredBoundAtTenThousandHexes) {
  const auto& [file, mode, bound] = GetParam();
  const pipeline::Prepared in = pipeline::prepare(testdata::dataDir() / "samples" / file);
  const pipeline::HexMeshResult r = meshAt1e4(in, mode, true);
  ASSERT_TRUE(r.valid());
  const hex::SurfaceDistance& d = r.surfaceDistance;
  EXPECT_GT(d.inToOut.samples, d.inputTriangles);
  EXPECT_GT(d.outToIn.samples, d.outputQuads);
  EXPECT_GT(d.diagonal, 0);
  EXPECT_LT(d.relative(d.hausdorff()), bound)
      << "in → out " << d.relative(d.inToOut.max) << ", out → in " << d.relative(d.outToIn.max);
  EXPECT_LE(d.mean(), d.hausdorff());
}

INSTANTIATE_TEST_SUITE_P(
    Samples, SurfaceDistanceSample,
    ::testing::Values(
        Param{"hexme/s12c_cube_rounded_1.hexex", quant::SingularityMode::kFixed, 0.0075},
        Param{"hexme/n02c_skijump_anti_box_cyl.hexex", quant::SingularityMode::kFixed, 0.0016},
        Param{"hexalab/2012_fandisk.hexex", quant::SingularityMode::kFlexible, 0.0036}),
    [](const auto& p) {
      std::string n = std::get<0>(p.param);
      n = n.substr(n.find('/') + 1);
      n = n.substr(0, n.find('_', 4));
      for (char& c : n)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return n + (std::get<1>(p.param) == quant::SingularityMode::kFixed ? "_fixed" : "_flexible");
    });

// The rounded cube's sphere corners are coarse facets of the decimated input: its convex
// vertices stick out of the hex boundary until the fitting pass pulls hex vertices onto them.
TEST(SurfaceFitSample, LowersTheRoundedCubesDistanceAndKeepsTheMeshValid) {
  if (!testdata::haveSamples()) GTEST_SKIP() << "no shared data";
  const pipeline::Prepared in =
      pipeline::prepare(testdata::dataDir() / "samples" / "hexme/s12c_cube_rounded_1.hexex");
  const pipeline::HexMeshResult off = meshAt1e4(in, quant::SingularityMode::kFixed, false);
  const pipeline::HexMeshResult on = meshAt1e4(in, quant::SingularityMode::kFixed, true);
  ASSERT_TRUE(off.valid());
  ASSERT_TRUE(on.valid());
  EXPECT_EQ(off.surfaceFit.moved, 0u);
  EXPECT_GT(on.surfaceFit.moved, 0u);
  EXPECT_FALSE(on.surfaceFit.reverted);
  EXPECT_LT(on.surfaceDistance.inToOut.max, 0.9 * off.surfaceDistance.inToOut.max);
  EXPECT_LE(on.surfaceDistance.hausdorff(), off.surfaceDistance.hausdorff());
  EXPECT_GE(on.quality.minScaledJacobian, std::min(off.quality.minScaledJacobian,
                                                   hex::SurfaceFitOptions{}.keepMinScaledJacobian));
}

}  // namespace

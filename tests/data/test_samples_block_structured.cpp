// Block-structured meshes on the shared samples (issue #11 item 3): flexible layouts at target
// 1, refined to a fine target. On every sample the fine quantization passes the independent
// verifier and the block structure holds (block ids = the layout's hexes, each a structured
// n_u × n_v × n_w grid); validity is asserted where the layout is meshable (results and the
// failures explained in docs/results/block-structured.md).
#include <gtest/gtest.h>

#include <cmath>

#include "flexhex/pipeline/block_structured.hpp"
#include "sample_files.hpp"
#include "unit/block_structure_check.hpp"

namespace {

using namespace flexhex;

/// Valid meshes out of 47 at --block-structured 1 --target 10000, flexible, when measured
/// (docs/results/block-structured.md): a floor against regressions, not the goal (95%).
// Measured on main after the global untangler and the certificate were merged (2026-12-16):
// 35 of 47; 40 by the corner-and-centre scaled Jacobian alone — the certificate finds hexes
// inverted inside on n08c, s06c, s17c, 2012_ellipsoid-c and 2017_femur-shell1.
constexpr std::size_t kMeasuredValid = 35;

pipeline::BlockStructuredResult run(const std::string& file, double fineTarget) {
  const pipeline::Prepared p = pipeline::prepare(testdata::dataDir() / "samples" / file);
  pipeline::BlockStructuredOptions o;
  o.layout.quantize.mode = quant::SingularityMode::kFlexible;
  o.layout.quantize.targetHexes = 1;
  o.targetHexes = fineTarget;
  return pipeline::makeBlockStructuredMesh(p, o);
}

class BlockStructuredSample : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (!testdata::haveSamples()) GTEST_SKIP() << "no shared data at " << testdata::dataDir();
  }
};

// A few samples whose flexible layouts at target 1 are meshable (measured): valid meshes with
// the block structure, near the target.
TEST_P(BlockStructuredSample, FlexibleLayoutRefined) {
  const pipeline::BlockStructuredResult r = run(GetParam(), 3000);
  EXPECT_TRUE(r.fineVerification.ok());
  testsupport::expectBlockStructure(r);
  EXPECT_NEAR(static_cast<double>(r.mesh.mesh.numHexes()), 3000, 0.2 * 3000);
  EXPECT_TRUE(r.layoutValid());
  EXPECT_TRUE(r.valid()) << "min scaled Jacobian " << r.quality.minScaledJacobian;
  EXPECT_FALSE(r.fellBack());  // meshed at the layout asked for
}

INSTANTIATE_TEST_SUITE_P(Samples, BlockStructuredSample,
                         ::testing::Values("hexme/s01c_cube.hexex", "hexme/s03c_pentagon.hexex",
                                           "hexme/s04c_tetrahedron.hexex",
                                           "hexme/n02c_skijump_anti_box_cyl.hexex"),
                         [](const auto& p) {
                           std::string n = p.param;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

// s10c_cyl_cutsphere's flexible layout at target 1 (7 blocks) has a layout edge whose two
// boundary faces lie on one smooth surface: its fine hexes there are flat (scaled Jacobian
// ~1e-16), and so are those of the layout at 10 (11 blocks). The fallback ladder meshes it
// with the layout at 100 and says so in the attempts (docs/design.md "Block-structured").
TEST(BlockStructuredFallback, LadderMeshesAFlatLayoutEdge) {
  if (!testdata::haveSamples()) GTEST_SKIP() << "no shared data at " << testdata::dataDir();
  const pipeline::BlockStructuredResult r = run("hexme/s10c_cyl_cutsphere.hexex", 3000);
  ASSERT_EQ(r.attempts.size(), 3u);
  EXPECT_TRUE(r.fellBack());
  EXPECT_DOUBLE_EQ(r.attempts[0].layoutTarget, 1);
  EXPECT_FALSE(r.attempts[0].valid);
  EXPECT_NE(r.attempts[0].refusal, "");
  EXPECT_FALSE(r.attempts[1].valid);
  EXPECT_DOUBLE_EQ(r.attempts[2].layoutTarget, 100);
  EXPECT_TRUE(r.valid()) << r.quality.minScaledJacobian;
  EXPECT_EQ(r.attempts[2].layoutBlocks, r.layoutBlocks());
  testsupport::expectBlockStructure(r);
}

// All samples at the measured setting (--block-structured 1 --target 10000, flexible): the
// structure on every one, and at least as many valid meshes as measured when this was written
// (docs/results/block-structured.md; the refused ones have a layout hex with a flat corner).
// Several minutes: label slow (the name has "Fine").
TEST(BlockStructuredFine, AllSamplesAtTenThousand) {
  if (!testdata::haveSamples()) GTEST_SKIP() << "no shared data at " << testdata::dataDir();
  std::size_t valid = 0, total = 0;
  for (const testdata::SampleEntry& e : testdata::sampleEntries()) {
    SCOPED_TRACE(e.file);
    const pipeline::BlockStructuredResult r = run(e.file, 10000);
    ++total;
    EXPECT_TRUE(r.fineVerification.ok());
    testsupport::expectBlockStructure(r);
    if (r.valid()) ++valid;
  }
  EXPECT_GE(valid, kMeasuredValid) << valid << " of " << total << " valid";
}

}  // namespace

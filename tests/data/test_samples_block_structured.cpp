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

/// Valid meshes out of 47 at --block-structured 1 --target 10000, flexible, with the library's
/// fallback ladder (docs/results/block-structured.md): a floor against regressions.
// Measured on branch bs (2026-12-22): 47 of 47, 38 at the layout asked for (3 of them after
// the 27-point re-run of the untangler), 9 by the fallback ladder (8 at layout target 10, one
// at 100). The floor is the acceptance line (>= 95%), not 47: the layout's auto solver has a
// time budget, so a loaded machine can give another layout. Before (main 04e139d, no ladder,
// 9-point energy only): 35.
constexpr std::size_t kMeasuredValid = 45;
/// Of them at the first attempt (no fallback), with the refinable-layout rules (branch
/// layout, 2026-12-22, `--layout-retries 0` sweep: 42; chord rules: 38). The floor leaves 2
/// for the auto solver's time budget on a loaded machine.
constexpr std::size_t kMeasuredValidAtLayout = 40;
/// Of them at the layout target asked for, the same-target rungs (padded, meshability cuts,
/// fixed) included: the acceptance line (>= 95%, 45). Measured on branch bsrung (2026-12-25):
/// 47 with the default 3 cuts (46 with 2: 2017_femur-shell1 meshes at the third cut;
/// docs/results/block-structured.md).
constexpr std::size_t kMeasuredValidAtTarget = 45;

pipeline::BlockStructuredResult run(const std::string& file, double fineTarget,
                                    bool refinableLayout = true, int layoutRetries = 2,
                                    bool sameTargetRungs = true, bool untanglerEscape = true) {
  const pipeline::Prepared p = pipeline::prepare(testdata::dataDir() / "samples" / file);
  pipeline::BlockStructuredOptions o;
  o.layout.quantize.mode = quant::SingularityMode::kFlexible;
  o.layout.quantize.targetHexes = 1;
  o.targetHexes = fineTarget;
  o.refinableLayout = refinableLayout;
  o.layoutRetries = layoutRetries;
  if (!sameTargetRungs) {
    o.layoutCuts = 0;
    o.stricterModes = false;
  }
  if (!untanglerEscape) o.layout.improveOptions.escapeRounds = 0;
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

// s10c_cyl_cutsphere's flexible layout at target 1 under the plain (chord) rules (7 blocks)
// has layout edges with one hex around them on its smooth side-and-cap surface: its fine hexes
// there are flat (scaled Jacobian ~1e-16), and so are those of the layout at 10 (11 blocks). The
// fallback ladder alone (no same-target rungs) meshes it with the layout at 100 and says so in
// the attempts (docs/design.md "Block-structured"). With the same-target rungs, padded mode at
// layout 1 meshes it (24 blocks, measured on branch bsrung: min scaled Jacobian 0.76).
TEST(BlockStructuredFallback, LadderMeshesAFlatLayoutEdge) {
  if (!testdata::haveSamples()) GTEST_SKIP() << "no shared data at " << testdata::dataDir();
  const pipeline::BlockStructuredResult padded = run("hexme/s10c_cyl_cutsphere.hexex", 3000, false);
  ASSERT_EQ(padded.attempts.size(), 2u);
  EXPECT_FALSE(padded.attempts[0].valid);
  EXPECT_EQ(padded.attempts[1].kind, pipeline::AttemptKind::kStricterMode);
  EXPECT_EQ(padded.attempts[1].mode, quant::SingularityMode::kPadded);
  EXPECT_TRUE(padded.valid()) << padded.quality.minScaledJacobian;
  EXPECT_TRUE(padded.atRequestedTarget());
  testsupport::expectBlockStructure(padded);

  const pipeline::BlockStructuredResult r =
      run("hexme/s10c_cyl_cutsphere.hexex", 3000, false, 2, false);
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

// The same sample with the refinable-layout rules (the default, QuantizeOptions::
// refinableLayout): the layout at target 1 keeps two hexes around every layout edge on that surface
// (24 blocks, measured) and its refinement is valid without any fallback.
TEST(BlockStructuredRefinable, LayoutEdgesOnTheSmoothCapMeshAtTargetOne) {
  if (!testdata::haveSamples()) GTEST_SKIP() << "no shared data at " << testdata::dataDir();
  const pipeline::BlockStructuredResult r = run("hexme/s10c_cyl_cutsphere.hexex", 3000, true, 0);
  ASSERT_EQ(r.attempts.size(), 1u);
  EXPECT_TRUE(r.layoutValid());
  EXPECT_TRUE(r.valid()) << r.quality.minScaledJacobian;
  EXPECT_GT(r.quality.minScaledJacobian, 0.3);
  EXPECT_GT(r.layoutBlocks(), 7u);  // more than the chord rules' layout
  testsupport::expectBlockStructure(r);
}

// The same-target rungs (BlockStructuredOptions::stricterModes, layoutCuts; docs/design.md
// "Block-structured meshes"). n09c_pyramid's flexible layout at target 1 (8 blocks) is
// refused: 2 fine hexes stay inverted after untangling. Padded mode at target 1 gives an
// 8-block layout that is refused too; the first meshability cut (Σ q ≥ 1 over the zero arcs
// in the refused blocks' corners) gives a 15-block flexible layout at target 1 whose mesh is
// valid (measured on branch bsrung: min scaled Jacobian 0.113; the ladder's layout 10 has 40
// blocks, fixed mode at 1 48). No ladder here: the mesh must come from layout target 1.
// About 20 s CPU.
TEST(BlockStructuredRungs, ACutMeshesThePyramidAtLayoutTargetOne) {
  if (!testdata::haveSamples()) GTEST_SKIP() << "no shared data at " << testdata::dataDir();
  // Without the untangler's local escape (which since meshes n09c's first attempt, 0.047 min
  // scaled Jacobian): the rungs are what this test is about.
  const pipeline::BlockStructuredResult r =
      run("hexme/n09c_pyramid.hexex", 10000, true, 0, true, /*untanglerEscape=*/false);
  ASSERT_GE(r.attempts.size(), 2u);
  EXPECT_FALSE(r.attempts.front().valid);
  EXPECT_NE(r.attempts.front().refusal, "");
  for (const pipeline::LayoutAttempt& a : r.attempts) EXPECT_DOUBLE_EQ(a.layoutTarget, 1);
  EXPECT_TRUE(r.valid()) << r.quality.minScaledJacobian;
  EXPECT_TRUE(r.atRequestedTarget());
  EXPECT_EQ(r.attempts.back().kind, pipeline::AttemptKind::kCut);
  EXPECT_EQ(r.attempts.back().mode, quant::SingularityMode::kFlexible);
  EXPECT_GT(r.attempts.back().cutRows, 0u);
  // The cut rows are in the kept layout's quantization, and the layout is the kept one.
  const auto& byKind = r.layout.quantization.constraintsByKind;
  ASSERT_TRUE(byKind.contains(quant::ConstraintKind::kMeshability));
  EXPECT_EQ(byKind.at(quant::ConstraintKind::kMeshability), r.attempts.back().cutRows);
  EXPECT_EQ(r.attempts.back().layoutBlocks, r.layoutBlocks());
  EXPECT_TRUE(r.fineVerification.ok());
  testsupport::expectBlockStructure(r);
}

// All samples at the measured setting (--block-structured 1 --target 10000, flexible): the
// structure on every one, the ladder's attempts consistent, and at least kMeasuredValid valid
// meshes (docs/results/block-structured.md; causes of the fallbacks there).
// Several minutes: label slow (the name has "Fine").
TEST(BlockStructuredFine, AllSamplesAtTenThousand) {
  if (!testdata::haveSamples()) GTEST_SKIP() << "no shared data at " << testdata::dataDir();
  std::size_t valid = 0, total = 0, fellBack = 0, validAtLayout = 0, validAtTarget = 0;
  for (const testdata::SampleEntry& e : testdata::sampleEntries()) {
    SCOPED_TRACE(e.file);
    const pipeline::BlockStructuredResult r = run(e.file, 10000);
    ++total;
    EXPECT_TRUE(r.fineVerification.ok());
    testsupport::expectBlockStructure(r);
    // The ladder stops at the first valid attempt, and reports every refused one.
    ASSERT_FALSE(r.attempts.empty());
    for (std::size_t k = 0; k + 1 < r.attempts.size(); ++k) {
      EXPECT_FALSE(r.attempts[k].valid);
      EXPECT_NE(r.attempts[k].refusal, "");
    }
    EXPECT_EQ(r.attempts.back().valid, r.valid());
    if (r.valid()) ++valid;
    if (r.fellBack()) ++fellBack;
    if (r.valid() && !r.fellBack()) ++validAtLayout;
    if (r.valid() && r.atRequestedTarget()) ++validAtTarget;
  }
  EXPECT_GE(valid, kMeasuredValid)
      << valid << " of " << total << " valid, " << fellBack << " of them after a fallback";
  EXPECT_GE(validAtLayout, kMeasuredValidAtLayout)
      << validAtLayout << " of " << total << " valid at the layout asked for";
  EXPECT_GE(validAtTarget, kMeasuredValidAtTarget)
      << validAtTarget << " of " << total << " valid at layout target 1 (same-target rungs too)";
}

}  // namespace

// Block-structured meshes: sheets, the per-sheet fine quantization, the refined placement and
// the whole job (hex/sheets.hpp, hex/grid_refinement.hpp, pipeline/block_structured.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include <map>
#include <set>

#include "flexhex/core/error.hpp"
#include "flexhex/generate/quad_layout.hpp"
#include "flexhex/generate/shapes.hpp"
#include "flexhex/pipeline/block_structured.hpp"
#include "flexhex/pipeline/meshability_cut.hpp"
#include "flexhex/quant/quantize.hpp"
#include "unit/block_structure_check.hpp"

namespace {

using namespace flexhex;

pipeline::Prepared box(int nx, std::vector<int> planesU) {
  generate::BoxOptions o;
  o.nx = nx;
  o.ny = 2;
  o.nz = 2;
  o.withWalls = true;
  o.withFeatures = true;
  o.wallPlanesU = std::move(planesU);
  return pipeline::prepare(generate::box(o));
}

pipeline::Prepared prism(int valence) {
  generate::PrismOptions o;
  o.valence = valence;
  o.withWalls = true;
  o.withFeatures = true;
  return pipeline::prepare(generate::singularPrism(o));
}

pipeline::BlockStructuredOptions options(quant::SingularityMode mode, double layoutTarget,
                                         double fineTarget) {
  pipeline::BlockStructuredOptions o;
  o.layout.quantize.mode = mode;
  o.layout.quantize.targetHexes = layoutTarget;
  o.targetHexes = fineTarget;
  return o;
}

TEST(BlockStructured, RefinedFractionFollowsTheCoarseCells) {
  const std::vector<long> breaks{0, 2, 5};  // two coarse cells, refined by 2 and 3
  EXPECT_DOUBLE_EQ(hex::refinedFraction(breaks, 0), 0.0);
  EXPECT_DOUBLE_EQ(hex::refinedFraction(breaks, 1), 0.25);
  EXPECT_DOUBLE_EQ(hex::refinedFraction(breaks, 2), 0.5);
  EXPECT_DOUBLE_EQ(hex::refinedFraction(breaks, 3), (1 + 1.0 / 3) / 2);
  EXPECT_DOUBLE_EQ(hex::refinedFraction(breaks, 5), 1.0);
}

TEST(BlockStructured, SheetsOfAStructuredBoxLayout) {
  // Three blocks along u (walls at u = 1 and 2 of a 3×2×2 box) at layout target 12 (its
  // volume: every ℓ an integer): the layout is the 3×2×2 unit grid, whose sheets are its
  // grid slabs: 3 across u, 2 across v, 2 across w.
  const pipeline::Prepared p = box(3, {1, 2});
  const pipeline::BlockStructuredResult r =
      pipeline::makeBlockStructuredMesh(p, options(quant::SingularityMode::kFixed, 12, 1500));
  ASSERT_EQ(r.layoutBlocks(), 12u);
  EXPECT_EQ(r.sheets.numSheets, 7u);
  // Every sheet has unit length, so all get the same count: 12 n³ ≈ 1500 → n = 5.
  for (long n : r.counts.n) EXPECT_EQ(n, 5);
  EXPECT_EQ(r.counts.hexes, 1500);
  EXPECT_TRUE(r.fineVerification.ok());
  EXPECT_TRUE(r.valid());
  EXPECT_GT(r.quality.minScaledJacobian, 0.99);  // a box: every fine hex a cube
  testsupport::expectBlockStructure(r);
}

TEST(BlockStructured, EqualSheetsRoundApartToReachTheTarget) {
  // A 5×5×5 layout (walls at every unit plane, layout target 125): 15 sheets of equal length.
  // One scale moves them together: 4³·125 = 8000 or 5³·125 = 15 625 for a target of 10 000.
  // Rounding some sheets up instead (each n_s stays ⌊λℓ⌋ or ⌈λℓ⌉) gets within a few percent.
  generate::BoxOptions b;
  b.nx = b.ny = b.nz = 5;
  b.withWalls = true;
  b.withFeatures = true;
  b.wallPlanesU = b.wallPlanesV = b.wallPlanesW = {1, 2, 3, 4};
  const pipeline::Prepared p = pipeline::prepare(generate::box(b));
  const pipeline::BlockStructuredResult r =
      pipeline::makeBlockStructuredMesh(p, options(quant::SingularityMode::kFixed, 125, 10000));
  ASSERT_EQ(r.layoutBlocks(), 125u);
  ASSERT_EQ(r.sheets.numSheets, 15u);
  EXPECT_NEAR(static_cast<double>(r.counts.hexes), 10000, 0.05 * 10000);
  for (long n : r.counts.n) {
    EXPECT_GE(n, 4);
    EXPECT_LE(n, 5);
  }
  EXPECT_TRUE(r.valid());
  testsupport::expectBlockStructure(r);
}

TEST(BlockStructured, CollapsedWallsAndTargetBelowTheLayout) {
  // At layout target 1 the walls collapse (fixed mode keeps only critical entities): one
  // layout hex, 3 sheets. A fine target below the layout's hex count keeps every sheet at
  // one fine edge (the second quantization is strictly positive): the fine mesh is the layout.
  const pipeline::Prepared p = box(3, {1, 2});
  const pipeline::BlockStructuredResult one =
      pipeline::makeBlockStructuredMesh(p, options(quant::SingularityMode::kFixed, 1, 0.5));
  ASSERT_EQ(one.layoutBlocks(), 1u);
  EXPECT_EQ(one.sheets.numSheets, 3u);
  EXPECT_EQ(one.counts.hexes, 1);
  for (long n : one.counts.n) EXPECT_EQ(n, 1);
  testsupport::expectBlockStructure(one);
  // The same layout at 600: the sheet along u is 1.5 times as long as the others (3 vs 2),
  // so its count is about 1.5 times theirs.
  const pipeline::BlockStructuredResult fine =
      pipeline::makeBlockStructuredMesh(p, options(quant::SingularityMode::kFixed, 1, 600));
  const auto& s = fine.sheets.hexSheet[hex::HexId(0)];
  EXPECT_NEAR(static_cast<double>(fine.counts.n[s[0]]) / static_cast<double>(fine.counts.n[s[1]]),
              1.5, 0.15);
  EXPECT_NEAR(static_cast<double>(fine.counts.hexes), 600, 0.15 * 600);
  EXPECT_TRUE(fine.valid());
  testsupport::expectBlockStructure(fine);
}

TEST(BlockStructured, FlexiblePrismLayoutIsRefinedAroundItsBlocks) {
  // The valence-3 prism in flexible mode: the layout merges the three sectors (fewer hexes
  // than the fixed layout's three), and the fine mesh subdivides each layout hex.
  const pipeline::Prepared p = prism(3);
  const pipeline::BlockStructuredResult r =
      pipeline::makeBlockStructuredMesh(p, options(quant::SingularityMode::kFlexible, 1, 2000));
  EXPECT_GE(r.layoutBlocks(), 1u);
  EXPECT_NEAR(static_cast<double>(r.counts.hexes), 2000, 0.15 * 2000);
  EXPECT_TRUE(r.fineVerification.ok());
  EXPECT_TRUE(r.valid()) << r.quality.minScaledJacobian;
  testsupport::expectBlockStructure(r);
}

TEST(BlockStructured, FixedPrismAndPairLayouts) {
  for (int valence : {3, 5}) {
    const pipeline::Prepared p = prism(valence);
    const pipeline::BlockStructuredResult r =
        pipeline::makeBlockStructuredMesh(p, options(quant::SingularityMode::kFixed, 1, 1000));
    EXPECT_EQ(r.layoutBlocks(), static_cast<std::size_t>(r.layout.quantization.hexes));
    EXPECT_NEAR(static_cast<double>(r.counts.hexes), 1000, 0.15 * 1000) << valence;
    EXPECT_TRUE(r.valid()) << valence << ": " << r.quality.minScaledJacobian;
    testsupport::expectBlockStructure(r);
  }
  generate::ExtrusionOptions e;
  e.withWalls = true;
  const pipeline::Prepared pair =
      pipeline::prepare(generate::extrudeQuadLayout(generate::singularPairLayout(3, 5), e));
  const pipeline::BlockStructuredResult r =
      pipeline::makeBlockStructuredMesh(pair, options(quant::SingularityMode::kFlexible, 1, 3000));
  EXPECT_TRUE(r.fineVerification.ok());
  EXPECT_TRUE(r.valid()) << r.quality.minScaledJacobian;
  testsupport::expectBlockStructure(r);
}

/// Largest distance between a coarse grid point of an arc or patch, placed in the coarse
/// mesh, and the same point of the refined mesh (fine index = the refinement's breakpoint).
double coarsePointsMoved(const pipeline::Prepared& p, const quant::Quantization& q,
                         const hex::HexConnectivity& coarse, const hex::PlacedHexMesh& coarseMesh,
                         const hex::RefinedQuantization& refined, const hex::HexConnectivity& fine,
                         const hex::PlacedHexMesh& fineMesh) {
  double worst = 0;
  auto compare = [&](hex::HexVertexId c, hex::HexVertexId f) {
    const core::Vec3d d = coarseMesh.mesh.positions[c.index()] - fineMesh.mesh.positions[f.index()];
    worst = std::max(worst, std::sqrt(core::dot(d, d)));
  };
  for (core::ArcId a : p.tm.arcs.ids()) {
    const auto& breaks = refined.refinement.arc[a];
    for (long t = 1; t < q[a]; ++t)
      compare(
          coarse.arcVertices[a][static_cast<std::size_t>(t - 1)],
          fine.arcVertices[a][static_cast<std::size_t>(breaks[static_cast<std::size_t>(t)] - 1)]);
  }
  for (core::PatchId pa : p.tm.patches.ids()) {
    const auto& bs = refined.refinement.patch[pa][0];
    const auto& bt = refined.refinement.patch[pa][1];
    for (std::size_t s = 0; s < bs.size(); ++s)
      for (std::size_t t = 0; t < bt.size(); ++t)
        compare(coarse.patchPoint(p.tm, q, pa, static_cast<long>(s), static_cast<long>(t)),
                fine.patchPoint(p.tm, refined.q, pa, bs[s], bt[t]));
  }
  return worst;
}

TEST(BlockStructured, FineVerticesAtCoarsePointsStayWhereTheLayoutHasThem) {
  // The 3×2×2 unit layout of the three-block box, refined by different counts per sheet
  // (1, 2, 3, 1, …): with the refinement, every coarse grid point of an arc or patch is placed
  // exactly where the layout has it (a fine vertex at coarse cell + i/n); placed uniformly
  // along each element instead (X/q′), the points of arcs with q = 2 whose two sheets differ
  // move.
  const pipeline::Prepared p = box(3, {1, 2});
  quant::QuantizeOptions qo;
  qo.targetHexes = 12;
  const quant::Quantization q = quant::quantize(p.map, p.tm, qo).q;
  const hex::HexConnectivity coarse = hex::buildHexConnectivity(p.tm, q);
  ASSERT_EQ(coarse.hexes.size(), 12u);
  const hex::PlacedHexMesh coarseMesh = hex::placeHexMesh(p.map, p.tm, q, coarse);
  const hex::SheetDecomposition sheets =
      hex::findSheets(p.map, p.tm, q, coarse, coarseMesh.mesh.positions);
  hex::SheetCountVector n(sheets.numSheets);
  for (hex::SheetId s : n.ids()) n[s] = 1 + static_cast<long>(s.index() % 3);
  const hex::RefinedQuantization refined = hex::refineQuantization(p.tm, q, coarse, sheets, n);
  const hex::HexConnectivity fine = hex::buildHexConnectivity(p.tm, refined.q);
  EXPECT_EQ(static_cast<long long>(fine.hexes.size()), hex::refinedHexCount(sheets, n));
  const hex::PlacedHexMesh fractional =
      hex::placeHexMesh(p.map, p.tm, refined.q, fine, &refined.refinement);
  const hex::PlacedHexMesh uniform = hex::placeHexMesh(p.map, p.tm, refined.q, fine);
  EXPECT_LT(coarsePointsMoved(p, q, coarse, coarseMesh, refined, fine, fractional), 1e-9);
  EXPECT_GT(coarsePointsMoved(p, q, coarse, coarseMesh, refined, fine, uniform), 0.1);
}

TEST(BlockStructured, ZeroCountsAreRefused) {
  const pipeline::Prepared p = box(2, {1});
  const quant::Quantization q = quant::quantize(p.map, p.tm, {}).q;
  const hex::HexConnectivity coarse = hex::buildHexConnectivity(p.tm, q);
  const hex::PlacedHexMesh layout = hex::placeHexMesh(p.map, p.tm, q, coarse);
  const hex::SheetDecomposition sheets =
      hex::findSheets(p.map, p.tm, q, coarse, layout.mesh.positions);
  hex::SheetCountVector n(sheets.numSheets, 1);
  EXPECT_NO_THROW(hex::refineQuantization(p.tm, q, coarse, sheets, n));
  n[hex::SheetId(0)] = 0;
  try {
    hex::refineQuantization(p.tm, q, coarse, sheets, n);
    FAIL() << "a zero sheet count was accepted";
  } catch (const core::Error& e) {
    EXPECT_EQ(e.code(), core::ErrorCode::kInvalidArgument);
  }
  EXPECT_THROW(hex::chooseSheetCounts(sheets, 0), core::Error);
}

}  // namespace

namespace {

// The fallback ladder (BlockStructuredOptions::layoutRetries). The flexible layout of the
// valence-3/5 pair at target 1 is one block (its fine mesh's minimum scaled Jacobian about
// 0.64), at target 10 eight (about 0.87). With a --min-quality between the two minima the
// first attempt is refused and the second (layout target 10) kept; the attempts say so.
// Without retries the same job is refused. The same-target rungs are off here (the ladder
// alone; they are tested below).
pipeline::Prepared singularPair() {
  generate::ExtrusionOptions e;
  e.withWalls = true;
  return pipeline::prepare(generate::extrudeQuadLayout(generate::singularPairLayout(3, 5), e));
}

TEST(BlockStructured, FallbackLadderRetriesAFinerLayoutAndSaysSo) {
  const pipeline::Prepared p = singularPair();
  pipeline::BlockStructuredOptions o = options(quant::SingularityMode::kFlexible, 1, 800);
  o.layoutCuts = 0;
  o.stricterModes = false;
  o.layoutRetries = 0;
  const pipeline::BlockStructuredResult at1 = pipeline::makeBlockStructuredMesh(p, o);
  ASSERT_EQ(at1.attempts.size(), 1u);
  EXPECT_FALSE(at1.fellBack());
  EXPECT_TRUE(at1.valid());
  EXPECT_EQ(at1.attempts[0].refusal, "");
  o.layout.quantize.targetHexes = 10;
  const pipeline::BlockStructuredResult at10 = pipeline::makeBlockStructuredMesh(p, o);
  const double q1 = at1.quality.minScaledJacobian, q10 = at10.quality.minScaledJacobian;
  ASSERT_GT(q10, q1 + 0.02) << "layout 1: " << q1 << ", layout 10: " << q10;

  o.layout.quantize.targetHexes = 1;
  o.layout.minQuality = 0.5 * (q1 + q10);
  const pipeline::BlockStructuredResult refused = pipeline::makeBlockStructuredMesh(p, o);
  EXPECT_FALSE(refused.valid());
  ASSERT_EQ(refused.attempts.size(), 1u);
  EXPECT_NE(refused.attempts[0].refusal.find("fine hex(es) below"), std::string::npos);

  o.layoutRetries = 2;
  const pipeline::BlockStructuredResult r = pipeline::makeBlockStructuredMesh(p, o);
  EXPECT_TRUE(r.valid());
  EXPECT_TRUE(r.fellBack());
  ASSERT_EQ(r.attempts.size(), 2u);  // stops at the first valid attempt
  EXPECT_DOUBLE_EQ(r.attempts[0].layoutTarget, 1);
  EXPECT_FALSE(r.attempts[0].valid);
  EXPECT_DOUBLE_EQ(r.attempts[1].layoutTarget, 10);
  EXPECT_TRUE(r.attempts[1].valid);
  EXPECT_EQ(r.attempts[1].layoutBlocks, r.layoutBlocks());
  EXPECT_DOUBLE_EQ(r.layout.quantization.target, 10);
  testsupport::expectBlockStructure(r);

  // Nothing reaches an impossible threshold: every rung is tried, the last result returned.
  o.layout.minQuality = 0.999;
  const pipeline::BlockStructuredResult none = pipeline::makeBlockStructuredMesh(p, o);
  EXPECT_FALSE(none.valid());
  ASSERT_EQ(none.attempts.size(), 3u);
  EXPECT_DOUBLE_EQ(none.attempts[2].layoutTarget, 100);
  o.layoutRetryFactor = 1;
  EXPECT_THROW((void)pipeline::makeBlockStructuredMesh(p, o), core::Error);
}

}  // namespace

namespace {

// Meshability cuts (pipeline/meshability_cut.hpp) on the refused one-block layout of the pair
// above: the refused blocks are layout blocks, every cut row is violated by the refused
// layout's q (all its arcs are zero there), so the next quantization must change the layout.
TEST(BlockStructured, MeshabilityCutsForbidTheRefusedLayoutsCollapse) {
  const pipeline::Prepared p = singularPair();
  pipeline::BlockStructuredOptions o = options(quant::SingularityMode::kFlexible, 1, 800);
  o.layoutCuts = 0;
  o.stricterModes = false;
  o.layoutRetries = 0;
  const double q1 = pipeline::makeBlockStructuredMesh(p, o).quality.minScaledJacobian;
  o.layout.minQuality = q1 + 0.01;  // refuses the layout-1 mesh
  const pipeline::BlockStructuredResult refused = pipeline::makeBlockStructuredMesh(p, o);
  ASSERT_FALSE(refused.valid());
  const std::vector<hex::HexId> blocks = pipeline::refusedBlocks(refused, o.layout.minQuality);
  ASSERT_FALSE(blocks.empty());
  for (hex::HexId b : blocks) EXPECT_LT(b.index(), refused.layoutBlocks());
  const quant::Quantization& q = refused.layout.quantization.q;
  const std::vector<quant::Constraint> cuts = pipeline::meshabilityCuts(p.tm, q, blocks);
  ASSERT_FALSE(cuts.empty());
  for (const quant::Constraint& c : cuts) {
    EXPECT_EQ(c.kind, quant::ConstraintKind::kMeshability);
    EXPECT_FALSE(c.isSatisfied(q));
    for (const quant::ArcTerm& t : c.terms) EXPECT_EQ(q[t.arc], 0);
  }
  // At the threshold of the valid mesh nothing is refused, so there is nothing to cut.
  o.layout.minQuality = pipeline::HexMeshOptions{}.minQuality;
  const pipeline::BlockStructuredResult valid = pipeline::makeBlockStructuredMesh(p, o);
  ASSERT_TRUE(valid.valid());
  EXPECT_TRUE(pipeline::refusedBlocks(valid, o.layout.minQuality).empty());
  EXPECT_THROW(
      (void)pipeline::meshabilityCuts(p.tm, q, {hex::HexId::fromIndex(refused.layoutBlocks())}),
      core::Error);
  // The rows go to the quantizer as given rows; one naming an arc the T-mesh lacks is refused.
  quant::QuantizeOptions bad = o.layout.quantize;
  bad.extraRows = {quant::atLeastOne({core::ArcId::fromIndex(p.tm.arcs.size())},
                                     quant::ConstraintKind::kMeshability)};
  try {
    (void)quant::quantize(p.map, p.tm, bad);
    ADD_FAILURE() << "no error";
  } catch (const core::Error& e) {
    EXPECT_EQ(e.code(), core::ErrorCode::kInvalidArgument);
  }
}

// The same-target rungs (BlockStructuredOptions::layoutCuts, stricterModes) on the refused
// layout-1 job of the pair: every attempt is at layout target 1 and in the documented order
// (padded, the cuts in flexible mode, fixed); the job stops at the first valid one, whose cut
// rows are in its quantization.
TEST(BlockStructured, SameTargetRungsComeBeforeTheLadder) {
  const pipeline::Prepared p = singularPair();
  pipeline::BlockStructuredOptions o = options(quant::SingularityMode::kFlexible, 1, 800);
  o.layoutRetries = 0;
  o.layoutCuts = 0;
  o.stricterModes = false;
  const double q1 = pipeline::makeBlockStructuredMesh(p, o).quality.minScaledJacobian;
  o.layout.minQuality = q1 + 0.01;
  o.layoutCuts = 2;
  o.stricterModes = true;
  const pipeline::BlockStructuredResult r = pipeline::makeBlockStructuredMesh(p, o);
  ASSERT_GE(r.attempts.size(), 2u);
  EXPECT_EQ(r.attempts[0].kind, pipeline::AttemptKind::kRequested);
  EXPECT_EQ(r.attempts[1].kind, pipeline::AttemptKind::kStricterMode);
  EXPECT_EQ(r.attempts[1].mode, quant::SingularityMode::kPadded);
  int cutAttempts = 0;
  for (std::size_t k = 0; k < r.attempts.size(); ++k) {
    const pipeline::LayoutAttempt& a = r.attempts[k];
    SCOPED_TRACE(k);
    EXPECT_DOUBLE_EQ(a.layoutTarget, 1);
    if (k + 1 < r.attempts.size()) {
      EXPECT_FALSE(a.valid);
    }
    if (a.kind == pipeline::AttemptKind::kCut) {
      ++cutAttempts;
      EXPECT_EQ(a.mode, quant::SingularityMode::kFlexible);
      EXPECT_GT(a.cutRows, 0u);
      EXPECT_GT(a.cutRows, k > 2 ? r.attempts[k - 1].cutRows : 0u);
    } else {
      EXPECT_EQ(a.cutRows, 0u);
    }
  }
  EXPECT_LE(cutAttempts, 2);
  EXPECT_TRUE(r.atRequestedTarget());
  const auto& byKind = r.layout.quantization.constraintsByKind;
  const auto it = byKind.find(quant::ConstraintKind::kMeshability);
  EXPECT_EQ(it == byKind.end() ? 0u : it->second, r.attempts.back().cutRows);
  if (r.valid()) testsupport::expectBlockStructure(r);

  // Without the stricter modes the cut rung comes second, in flexible mode (measured: two cut
  // rungs, each another one-block layout, both refused).
  o.stricterModes = false;
  const pipeline::BlockStructuredResult c = pipeline::makeBlockStructuredMesh(p, o);
  ASSERT_GE(c.attempts.size(), 2u);
  EXPECT_EQ(c.attempts[1].kind, pipeline::AttemptKind::kCut);
  EXPECT_EQ(c.attempts[1].mode, quant::SingularityMode::kFlexible);
}

}  // namespace

// The geometry rules of the lazy loop (quant/dihedral_rule.hpp, quant/feature_corner_rule.hpp)
// on the samples where the paper's rule set admits coarse flexible layouts that no placement
// can make valid (docs/results/hexmesh.md "Degenerate by layout"): each rule must fire on the
// layout found without it, and the layout found with it must mesh validly. A curved surface
// keeps its one-hex layout (the rules must not fire where hex edges are chords).
#include <gtest/gtest.h>

#include "flexhex/pipeline/hex_mesh_job.hpp"
#include "flexhex/quant/dihedral_rule.hpp"
#include "flexhex/quant/feature_corner_rule.hpp"
#include "flexhex/quant/flexible_checks.hpp"
#include "flexhex/quant/integer_grid_graph.hpp"
#include "flexhex/quant/quantize.hpp"
#include "sample_files.hpp"

namespace {

using namespace flexhex;

struct Outcome {
  long long hexes = 0;
  std::size_t dihedral = 0, straight = 0;  ///< violations of the two rules in the result
  bool meshValid = false;
  double minQuality = 0;
};

Outcome run(const pipeline::Prepared& in, double target, bool geometryRules) {
  pipeline::HexMeshOptions o;
  o.quantize.mode = quant::SingularityMode::kFlexible;
  o.quantize.targetHexes = target;
  o.quantize.geometryRules = geometryRules;
  o.meshabilityRetries = 0;  // the rules' own effect on the layout
  const pipeline::HexMeshResult r = pipeline::makeHexMesh(in, o);
  const quant::IntegerGridGraph graph(in.tm, r.quantization.q, 2);
  const quant::ObjectAngles angles = quant::computeObjectAngles(in.map, in.tm);
  Outcome out;
  out.hexes = r.quantization.hexes;
  out.dihedral = quant::findDihedralViolations(in.tm, graph, angles).size();
  out.straight = quant::findStraightFeatureCorners(in.map, in.tm, graph).size();
  out.meshValid = r.valid();
  out.minQuality = r.quality.minScaledJacobian;
  return out;
}

pipeline::Prepared load(const std::string& file) {
  return pipeline::prepare(testdata::dataDir() / "samples" / file);
}

// One hex for the triangular prism: the central singularity merges into an edge midpoint of
// the triangle, and the hex spans the flat side face's 180° there.
TEST(GeometryRules, DihedralRuleFiresOnTheOneHexPrism) {
  if (!testdata::haveSamples()) GTEST_SKIP() << "no shared data";
  const pipeline::Prepared in = load("hexme/s02c_prism.hexex");
  const Outcome paper = run(in, 1, false);
  EXPECT_GT(paper.dihedral, 0u);
  EXPECT_FALSE(paper.meshValid);
  const Outcome ours = run(in, 1, true);
  EXPECT_EQ(ours.dihedral, 0u);
  EXPECT_EQ(ours.straight, 0u);
  EXPECT_TRUE(ours.meshValid) << "min scaled Jacobian " << ours.minQuality;
  EXPECT_GT(ours.hexes, paper.hexes);
}

// The pyramid's straight lateral feature edges carry 180° quad corners where singular curves
// merged into them.
TEST(GeometryRules, StraightFeatureRuleFiresOnThePyramid) {
  if (!testdata::haveSamples()) GTEST_SKIP() << "no shared data";
  const pipeline::Prepared in = load("hexme/n09c_pyramid.hexex");
  const Outcome paper = run(in, 1, false);
  EXPECT_GT(paper.straight, 0u);
  EXPECT_FALSE(paper.meshValid);
  const Outcome ours = run(in, 1, true);
  EXPECT_EQ(ours.dihedral, 0u);
  EXPECT_EQ(ours.straight, 0u);
  EXPECT_TRUE(ours.meshValid) << "min scaled Jacobian " << ours.minQuality;
}

// A one-hex ellipsoid is a valid mesh (its edges are chords of a curved surface): the rules
// must leave it alone.
TEST(GeometryRules, CurvedSurfaceKeepsItsOneHexLayout) {
  if (!testdata::haveSamples()) GTEST_SKIP() << "no shared data";
  const pipeline::Prepared in = load("hexalab/2012_ellipsoid-b.hexex");
  const Outcome paper = run(in, 1, false);
  const Outcome ours = run(in, 1, true);
  EXPECT_EQ(ours.hexes, paper.hexes);
  EXPECT_EQ(ours.dihedral, 0u);
  EXPECT_EQ(ours.straight, 0u);
  EXPECT_TRUE(ours.meshValid);
}

// Refinable-layout rules (QuantizeOptions::refinableLayout): violations of the refinable
// variants in a flexible quantization at target 1.
struct RefinableCount {
  long long hexes = 0;
  std::size_t dihedral = 0, vertex = 0, straight = 0;  ///< refinable-variant violations
  std::size_t chordStraight = 0;                       ///< the plain straight-feature rule's
};

RefinableCount refinableViolations(const pipeline::Prepared& in, bool refinable) {
  quant::QuantizeOptions o;
  o.mode = quant::SingularityMode::kFlexible;
  o.targetHexes = 1;
  o.refinableLayout = refinable;
  const quant::QuantizationResult r = quant::quantize(in.map, in.tm, o);
  const quant::IntegerGridGraph graph(in.tm, r.q, 2);
  const quant::ObjectAngles angles = quant::computeObjectAngles(in.map, in.tm, true);
  RefinableCount out;
  out.hexes = r.hexes;
  out.dihedral = quant::findDihedralViolations(in.tm, graph, angles).size();
  out.vertex = quant::findVertexViolations(in.tm, graph, angles).size();
  out.straight = quant::findStraightFeatureCorners(in.map, in.tm, graph, true).size();
  out.chordStraight = quant::findStraightFeatureCorners(in.map, in.tm, graph).size();
  return out;
}

// The one-hex ellipsoid above is a valid mesh but no refinable layout: its 8 corners sit alone
// on the smooth surface (and its 12 edges, one hex each). The refinable rules fire on it, and
// their own layout passes them.
TEST(RefinableRules, OneHexEllipsoidIsNoRefinableLayout) {
  if (!testdata::haveSamples()) GTEST_SKIP() << "no shared data";
  const pipeline::Prepared in = load("hexalab/2012_ellipsoid-b.hexex");
  const RefinableCount chords = refinableViolations(in, false);
  EXPECT_EQ(chords.hexes, 1);
  EXPECT_GT(chords.vertex + chords.dihedral, 0u);
  const RefinableCount refinable = refinableViolations(in, true);
  EXPECT_GT(refinable.hexes, 1);
  EXPECT_EQ(refinable.vertex + refinable.dihedral + refinable.straight, 0u);
}

// s13u_cube_rounded_2: the chord layout (9 blocks) has quad corners with both edges along one
// of the curved feature curves where the flat faces meet the roundings — chord angles below
// 170°, so the plain rule accepts them, but on a smooth stretch of the curve, where the
// refined mesh's quads have 180° corners (its block-structured mesh had 6 flat hexes there).
// The tangent variant fires, and the refinable layout passes it (measured: 81 blocks).
TEST(RefinableRules, TangentVariantFiresOnSmoothFeatureCurves) {
  if (!testdata::haveSamples()) GTEST_SKIP() << "no shared data";
  const pipeline::Prepared in = load("hexme/s13u_cube_rounded_2.hexex");
  const RefinableCount chords = refinableViolations(in, false);
  EXPECT_EQ(chords.chordStraight, 0u);
  EXPECT_GT(chords.straight, 0u);
  const RefinableCount refinable = refinableViolations(in, true);
  EXPECT_GT(refinable.hexes, chords.hexes);
  EXPECT_EQ(refinable.vertex + refinable.dihedral + refinable.straight, 0u);
}

}  // namespace

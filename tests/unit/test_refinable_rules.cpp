// Refinable-layout variant of the geometry rules (QuantizeOptions::refinableLayout, issue #11
// items 1 and 3): a layout that is then refined must not put a hex edge with one hex around it,
// or a hex corner alone, on smooth curved boundary — the layout's own hex sees a chord there,
// its fine hexes see the surface's 180°.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "built_tmesh.hpp"
#include "flexhex/generate/shapes.hpp"
#include "flexhex/quant/dihedral_rule.hpp"
#include "flexhex/quant/flexible_checks.hpp"
#include "flexhex/quant/integer_grid_graph.hpp"
#include "flexhex/quant/object_angles.hpp"
#include "flexhex/quant/quantize.hpp"
#include "flexhex/quant/structure_check.hpp"

namespace {

using namespace flexhex;
using flexhex::testing::build;
using flexhex::testing::Built;

constexpr double kPi = std::numbers::pi;

/// A 3 × 3 × 1 block layout (walls at u, v = 1, 2) whose square cross-section is mapped onto a
/// disk by the elliptical map (X, Y) ↦ (X √(1 − Y²/2), Y √(1 − X²/2)): a solid cylinder whose
/// side is one smooth surface, tessellated finely enough (18 cells per side) that its polyline
/// turns by less than kCreaseAngle at every vertex, also at the square's corners.
Built cylinderOfBlocks() {
  generate::BoxOptions bo;
  bo.nx = bo.ny = 18;
  bo.nz = 6;
  bo.scale = core::Rational(1, 6);
  bo.withWalls = true;
  bo.wallPlanesU = bo.wallPlanesV = {6, 12};
  mesh::SeamlessMap map = generate::box(bo);
  core::IdVector<core::VertexId, core::Vec3d> positions = map.mesh.positions();
  for (core::Vec3d& x : positions) {
    const double X = x[0] / 9 - 1, Y = x[1] / 9 - 1;
    x = core::Vec3d(9 * X * std::sqrt(1 - Y * Y / 2), 9 * Y * std::sqrt(1 - X * X / 2), x[2]);
  }
  core::IdVector<core::TetId, mesh::TetVertices> tets;
  for (core::TetId t : map.mesh.tets()) tets.push_back(map.mesh.tetVertices(t));
  map.mesh = mesh::TetMesh(std::move(positions), std::move(tets));
  return build(std::move(map));
}

/// Seamless lengths (every block 1 × 1 × 1) with the blocks of the first column (u ∈ [0, 1])
/// collapsed: their arcs along u are 0, so the cylinder's side there merges into the wall u = 1.
quant::Quantization firstColumnCollapsed(const tmesh::TMesh& tm) {
  quant::Quantization q = flexhex::testing::seamlessLengths(tm);
  for (const tmesh::Block& b : tm.blocks)
    for (const tmesh::BlockArc& ba : b.arcs) {
      if (core::axisIndex(ba.direction.axis()) != 0) continue;
      const core::Vec3Q& from = b.nodes[ba.direction.isPositive() ? ba.from : ba.to].position;
      if (from[0] == 0) q[ba.arc] = 0;
    }
  return q;
}

TEST(RefinableRules, CurvedBoundaryDemandsLikeAFlatFace) {
  const Built c = cylinderOfBlocks();
  const quant::ObjectAngles plain = quant::computeObjectAngles(c.map, c.tm);
  const quant::ObjectAngles refined = quant::computeObjectAngles(c.map, c.tm, true);
  std::size_t curved = 0, smoothArcs = 0;
  for (core::PatchId p : c.tm.patches.ids()) {
    if (!c.tm.patches[p].isBoundary()) {
      EXPECT_DOUBLE_EQ(refined.patchEdge[p], 2 * kPi);
      continue;
    }
    EXPECT_DOUBLE_EQ(refined.patchEdge[p], kPi);  // flat (top, bottom) and curved (side) alike
    if (plain.patchEdge[p] == 0) ++curved;
  }
  EXPECT_EQ(curved, 12u);  // the side: 4 sides × 3 blocks
  for (core::ArcId a : c.tm.arcs.ids()) {
    const tmesh::Arc& arc = c.tm.arcs[a];
    const double dihedral = plain.arc[a] / 2;
    if (!arc.onBoundary || std::abs(dihedral - kPi) >= quant::kCreaseAngle) {
      EXPECT_DOUBLE_EQ(refined.arcEdge[a], plain.arcEdge[a]);  // inside, and the rims' 90°
      continue;
    }
    // Smooth: π as the refined mesh sees it, solid angle 2π; as chords no demand on the side.
    EXPECT_DOUBLE_EQ(refined.arcEdge[a], kPi);
    EXPECT_DOUBLE_EQ(refined.arc[a], 2 * kPi);
    bool onSide = false;
    for (core::PatchId p : arc.patches)
      onSide = onSide || (c.tm.patches[p].isBoundary() && plain.patchEdge[p] == 0);
    EXPECT_DOUBLE_EQ(plain.arcEdge[a], onSide ? 0 : kPi);
    if (onSide) ++smoothArcs;
  }
  // Side arcs: the 4 square corners and the 8 wall traces, vertical, 1 block high each.
  EXPECT_EQ(smoothArcs, 12u);
}

TEST(RefinableRules, FiresOnAHexEdgeAloneOnTheSmoothSideOnlyWhenRefinable) {
  const Built c = cylinderOfBlocks();
  const quant::ObjectAngles plain = quant::computeObjectAngles(c.map, c.tm);
  const quant::ObjectAngles refined = quant::computeObjectAngles(c.map, c.tm, true);

  // Must not fire: the seamless lengths (at every merged edge on the side two hexes meet).
  const quant::IntegerGridGraph seamless(c.tm, flexhex::testing::seamlessLengths(c.tm), 2);
  EXPECT_TRUE(quant::findDihedralViolations(c.tm, seamless, refined).empty());
  EXPECT_TRUE(quant::findVertexViolations(c.tm, seamless, refined).empty());

  // The collapsed column merges the square's corner edges (u = 0) with the wall traces at
  // u = 1 on the side: one hex (of the block at u ∈ [1, 2]) around each merged edge. As a
  // chord that is the hex's ~90° corner; its refinement meets the side at 180°.
  const quant::Quantization q = firstColumnCollapsed(c.tm);
  const quant::IntegerGridGraph g(c.tm, q, 2);
  EXPECT_TRUE(quant::findDihedralViolations(c.tm, g, plain).empty());
  const auto found = quant::findDihedralViolations(c.tm, g, refined);
  ASSERT_FALSE(found.empty());
  for (const auto& v : found) {
    EXPECT_FALSE(quant::constraintFor(v).isSatisfied(q));
    for (core::ArcId a : v.zeroArcs) EXPECT_EQ(q[a], 0);
  }
}

TEST(RefinableRules, QuantizeKeepsTheSideMeshableWhenRefinable) {
  const Built c = cylinderOfBlocks();
  quant::QuantizeOptions o;
  o.mode = quant::SingularityMode::kFlexible;
  o.targetHexes = 1;
  const quant::QuantizationResult chords = quant::quantize(c.map, c.tm, o);
  o.refinableLayout = true;
  const quant::QuantizationResult r = quant::quantize(c.map, c.tm, o);
  // As chords the cylinder is one hex (its 4 vertical edges on the smooth side, a valid mesh
  // at its own resolution); the refinable rules see those 4 edges (8 merged edge points with
  // one hex each) and keep the 3 × 3 columns.
  EXPECT_EQ(chords.hexes, 1);
  const quant::ObjectAngles refined = quant::computeObjectAngles(c.map, c.tm, true);
  EXPECT_FALSE(
      quant::findDihedralViolations(c.tm, quant::IntegerGridGraph(c.tm, chords.q, 2), refined)
          .empty());
  EXPECT_EQ(r.hexes, 9);
  const quant::IntegerGridGraph g(c.tm, r.q, 2);
  EXPECT_TRUE(quant::findDihedralViolations(c.tm, g, refined).empty());
  EXPECT_TRUE(quant::findVertexViolations(c.tm, g, refined).empty());
}

}  // namespace

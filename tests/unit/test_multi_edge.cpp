// The multi-edge rule (quant/multi_edge.hpp, ours) on generated rings and tunnels, and the
// coarsest mode of the lazy loop (QuantizeOptions::coarsest).
#include <gtest/gtest.h>

#include <cmath>

#include "built_tmesh.hpp"
#include "flexhex/core/error.hpp"
#include "flexhex/generate/quad_layout.hpp"
#include "flexhex/hex/verify.hpp"
#include "flexhex/mesh/components.hpp"
#include "flexhex/quant/apriori_constraints.hpp"
#include "flexhex/quant/critical_entities.hpp"
#include "flexhex/quant/integer_grid_graph.hpp"
#include "flexhex/quant/multi_edge.hpp"
#include "flexhex/quant/quantize.hpp"

namespace {

using namespace flexhex;
using core::ArcId;
using flexhex::testing::build;
using flexhex::testing::Built;

Built extruded(const generate::QuadLayout& layout, bool rows = false) {
  generate::ExtrusionOptions e;
  e.side = 1;
  e.height = 1;
  e.withWalls = true;
  e.wallsAtConstU = !rows;
  return build(generate::extrudeQuadLayout(layout, e));
}

hex::HexVerification verifyAs(const Built& b, const quant::Quantization& q,
                              quant::SingularityMode mode) {
  hex::VerifyOptions o;
  o.mode = mode;
  return hex::verifyQuantization(b.map, b.tm, q, o);
}

/// Object-space direction of an arc (first to last vertex).
core::Vec3d arcDirection(const Built& b, ArcId a) {
  const auto& v = b.tm.arcs[a].vertices;
  return b.map.mesh.position(v.back()) - b.map.mesh.position(v.front());
}

/// q for the ring (side 1: every arc has length 1) with the ring-direction arcs of the listed
/// blocks set to 0. The ring arcs are the horizontal arcs along x or y (radial arcs are
/// diagonal, vertical ones along z); a block is named by the side of the ring it lies on.
enum class RingSide { kBottom, kRight, kTop, kLeft };
quant::Quantization ringLengths(const Built& b, std::initializer_list<RingSide> collapsed) {
  quant::Quantization q(b.tm.arcs.size(), 1);
  for (ArcId a : b.tm.arcs.ids()) {
    const core::Vec3d d = arcDirection(b, a);
    const core::Vec3d p = b.map.mesh.position(b.tm.arcs[a].vertices.front());
    const bool alongX = std::abs(d[0]) > 0.5 && std::abs(d[1]) < 1e-9 && std::abs(d[2]) < 1e-9;
    const bool alongY = std::abs(d[1]) > 0.5 && std::abs(d[0]) < 1e-9 && std::abs(d[2]) < 1e-9;
    for (RingSide s : collapsed) {
      if ((s == RingSide::kBottom && alongX && p[1] < 0) ||
          (s == RingSide::kTop && alongX && p[1] > 0) ||
          (s == RingSide::kLeft && alongY && p[0] < 0) ||
          (s == RingSide::kRight && alongY && p[0] > 0))
        q[a] = 0;
    }
  }
  return q;
}

std::vector<quant::StructureViolation> multiEdges(const Built& b, const quant::Quantization& q) {
  return quant::findMultiEdgeViolations(b.tm, quant::IntegerGridGraph(b.tm, q, 2));
}

constexpr std::array<quant::SingularityMode, 3> kModes{quant::SingularityMode::kFixed,
                                                       quant::SingularityMode::kFlexible,
                                                       quant::SingularityMode::kPadded};

TEST(MultiEdge, RingOfTwoHexesFiresAndTheVerifierAgrees) {
  const Built b = extruded(generate::ringLayout());
  ASSERT_EQ(b.tm.blocks.size(), 4u);
  const quant::Quantization q = ringLengths(b, {RingSide::kBottom, RingSide::kTop});
  ASSERT_EQ(quant::hexCount(b.tm, q), 2);
  const auto found = multiEdges(b, q);
  ASSERT_FALSE(found.empty());
  for (const quant::StructureViolation& v : found) {
    EXPECT_EQ(v.kind, quant::ConstraintKind::kMultiEdge);
    EXPECT_EQ(v.rhs, 3);
    const quant::Constraint c = quant::constraintFor(v);
    EXPECT_FALSE(c.isSatisfied(q)) << v.description;  // the row cuts the current q off
  }
  // Nothing merges (the collapsed blocks are ring segments of length 0, a valid collapse), yet
  // the two remaining hexes share all 8 vertices.
  EXPECT_FALSE(verifyAs(b, q, quant::SingularityMode::kFlexible).ok());
}

TEST(MultiEdge, RingOfOneHexFires) {
  const Built b = extruded(generate::ringLayout());
  const quant::Quantization q =
      ringLengths(b, {RingSide::kBottom, RingSide::kTop, RingSide::kLeft});
  ASSERT_EQ(quant::hexCount(b.tm, q), 1);
  const auto found = multiEdges(b, q);
  ASSERT_FALSE(found.empty());
  for (const quant::StructureViolation& v : found)
    EXPECT_FALSE(quant::constraintFor(v).isSatisfied(q)) << v.description;
  EXPECT_FALSE(verifyAs(b, q, quant::SingularityMode::kFlexible).ok());
}

TEST(MultiEdge, RingOfOneBlockOfLengthTwoFires) {
  const Built b = extruded(generate::ringLayout());
  quant::Quantization q = ringLengths(b, {RingSide::kBottom, RingSide::kTop, RingSide::kLeft});
  const quant::Quantization one = q;
  // The right block's ring arcs (the only ones still 1) become 2: the ring is one block of
  // length 2, its two ends merged.
  for (ArcId a : b.tm.arcs.ids()) {
    const core::Vec3d d = arcDirection(b, a);
    if (one[a] == 1 && std::abs(d[1]) > 0.5 && std::abs(d[0]) < 1e-9 && std::abs(d[2]) < 1e-9)
      q[a] = 2;
  }
  ASSERT_EQ(quant::hexCount(b.tm, q), 2);
  const auto found = multiEdges(b, q);
  ASSERT_FALSE(found.empty());
  for (const quant::StructureViolation& v : found)
    EXPECT_FALSE(quant::constraintFor(v).isSatisfied(q)) << v.description;
  EXPECT_FALSE(verifyAs(b, q, quant::SingularityMode::kFlexible).ok());
}

TEST(MultiEdge, RingsOfThreeOrFourHexesDoNotFire) {
  const Built b = extruded(generate::ringLayout());
  for (const quant::Quantization& q : {ringLengths(b, {}), ringLengths(b, {RingSide::kBottom}),
                                       ringLengths(b, {RingSide::kRight})}) {
    EXPECT_TRUE(multiEdges(b, q).empty());
    EXPECT_TRUE(verifyAs(b, q, quant::SingularityMode::kFlexible).ok());
  }
}

TEST(MultiEdge, LazyLoopStopsTheRingAtThreeHexesInEveryMode) {
  const Built b = extruded(generate::ringLayout());
  for (quant::SingularityMode mode : kModes) {
    quant::QuantizeOptions o;
    o.mode = mode;
    o.targetHexes = 0.01;  // ℓ ≈ 0: the objective alone would shrink the ring to 1 hex
    // The rule alone, and then with the geometry rules (which ask for 2 hex edges along the
    // square loops a priori, curvedCurveConstraints, and leave the rest to the rule): the same
    // count.
    o.geometryRules = false;
    const quant::QuantizationResult r = quant::quantize(b.map, b.tm, o);
    EXPECT_EQ(r.hexes, 3);
    EXPECT_GT(r.constraintsByKind.count(quant::ConstraintKind::kMultiEdge), 0u);
    const hex::HexVerification v = verifyAs(b, r.q, mode);
    EXPECT_TRUE(v.ok()) << (v.problems.empty() ? "" : v.problems.front());
    o.geometryRules = true;
    const quant::QuantizationResult g = quant::quantize(b.map, b.tm, o);
    EXPECT_EQ(g.hexes, 3);
    EXPECT_TRUE(verifyAs(b, g.q, mode).ok());
  }
}

TEST(MultiEdge, TunnelsAndBentBarsNeedNoMultiEdgeRow) {
  // Tunnels and the C-shaped bar whose ends nearly touch: the feature curves around the
  // holes keep every loop long, so the rule must stay silent; the layouts verify.
  for (const generate::QuadLayout& layout :
       {generate::tunnelsLayout(1), generate::tunnelsLayout(2), generate::bentBarLayout(3)}) {
    for (bool rows : {false, true}) {
      const Built b = extruded(layout, rows);
      for (quant::SingularityMode mode : kModes) {
        quant::QuantizeOptions o;
        o.mode = mode;
        o.targetHexes = 0.01;
        const quant::QuantizationResult r = quant::quantize(b.map, b.tm, o);
        EXPECT_EQ(r.constraintsByKind.count(quant::ConstraintKind::kMultiEdge), 0u) << layout.name;
        const hex::HexVerification v = verifyAs(b, r.q, mode);
        EXPECT_TRUE(v.ok()) << layout.name << ": " << (v.problems.empty() ? "" : v.problems[0]);
      }
    }
  }
}

TEST(GenerateGrid, TunnelsHaveTheirGenusAndBadHolesAreRejected) {
  const Built two = extruded(generate::tunnelsLayout(2), true);
  EXPECT_EQ(mesh::boundaryComponents(two.map.mesh).eulerCharacteristic, std::vector<long>{-2});
  EXPECT_EQ(two.tm.blocks.size(), 5u);  // rows: the bottom and top rows, three pillars
  // The verifier counts the genus of a valid coarse layout right (issue #10 asked whether it
  // miscounts: a genus-2 boundary must come out as χ = −2).
  quant::QuantizeOptions o;
  o.mode = quant::SingularityMode::kFlexible;
  o.targetHexes = 0.01;
  const hex::HexVerification v =
      verifyAs(two, quant::quantize(two.map, two.tm, o).q, quant::SingularityMode::kFlexible);
  EXPECT_TRUE(v.ok());
  EXPECT_EQ(v.boundaryEuler, std::vector<long>{-2});
  EXPECT_THROW((void)generate::gridLayout(3, 3, {{0, 0}, {1, 1}}), core::Error);  // corner
  EXPECT_THROW((void)generate::gridLayout(2, 2, {{2, 0}}), core::Error);          // outside
  EXPECT_THROW((void)generate::tunnelsLayout(0), core::Error);
  EXPECT_NO_THROW((void)generate::gridLayout(3, 3, {{1, 1}}));
}

// Curved critical curves need enough hex edges (geometry rules): a closed loop as one hex edge
// has a chord of 0; the square loops, cut into 2 halves from a corner node, have chords of √2
// over 2 sides (0.707 ≥ 0.7), so they need 2; the straight curves of a bar need none beyond
// the paper's 1.
TEST(CurvedCurves, LoopsNeedTwoHexEdgesStraightCurvesNone) {
  const Built ring = extruded(generate::ringLayout());
  const auto ringRows = quant::curvedCurveConstraints(
      ring.map.mesh, ring.tm,
      quant::findCriticalEntities(ring.tm, quant::SingularityMode::kFlexible));
  ASSERT_FALSE(ringRows.empty());
  for (const quant::Constraint& c : ringRows) EXPECT_EQ(c.rhs, 2);
  const Built bar = extruded(generate::bentBarLayout(3));
  const auto entities = quant::findCriticalEntities(bar.tm, quant::SingularityMode::kFlexible);
  std::size_t straight = 0;
  for (const quant::CriticalEntity& e : entities.entities) straight += e.isCurve();
  const auto barRows = quant::curvedCurveConstraints(bar.map.mesh, bar.tm, entities);
  // The C-shaped bar's long outline curves bend twice by 90°; its short straight curves
  // (the vertical edges) get no row.
  EXPECT_LT(barRows.size(), straight);
  for (const quant::Constraint& c : barRows) EXPECT_GE(c.rhs, 2);
}

TEST(QuantCoarsest, TakesTheFewestAcceptedHexesOverTheTargets) {
  const Built b = extruded(generate::ringLayout());
  quant::QuantizeOptions o;
  o.mode = quant::SingularityMode::kFlexible;
  o.geometryRules = false;  // with them the ring's loops need 3 hex edges a priori
  const long long atOne = quant::quantize(b.map, b.tm, o).hexes;
  o.coarsest = true;
  o.accept = [](const mesh::SeamlessMap& map, const tmesh::TMesh& tm,
                const quant::Quantization& q) {
    hex::VerifyOptions vo;
    vo.mode = quant::SingularityMode::kFlexible;
    return hex::verifyQuantization(map, tm, q, vo).ok();
  };
  const quant::QuantizationResult r = quant::quantize(b.map, b.tm, o);
  EXPECT_EQ(r.coarsestRuns.size(), quant::kCoarsestTargets.size());
  EXPECT_EQ(atOne, 4);
  EXPECT_EQ(r.hexes, 3);
  EXPECT_LT(r.target, 1.0);  // found below the paper's setting
  // Nothing accepted: an error, not a silently invalid layout.
  o.accept = [](const mesh::SeamlessMap&, const tmesh::TMesh&, const quant::Quantization&) {
    return false;
  };
  EXPECT_THROW((void)quant::quantize(b.map, b.tm, o), core::Error);
}

}  // namespace

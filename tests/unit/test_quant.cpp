// Quantization building blocks on small synthetic T-meshes: constraints, the bundled
// integer-grid graph, the separation and topology checks, the lazy loop.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "built_tmesh.hpp"
#include "feature_objective_check.hpp"
#include "flexhex/analysis/map_analysis.hpp"
#include "flexhex/core/error.hpp"
#include "flexhex/generate/shapes.hpp"
#include "flexhex/quant/apriori_constraints.hpp"
#include "flexhex/quant/feature_objective.hpp"
#include "flexhex/quant/integer_grid_graph.hpp"
#include "flexhex/quant/quantize.hpp"
#include "flexhex/quant/structure_check.hpp"
#include "flexhex/quant/topology.hpp"
#include "flexhex/tmesh/build_from_walls.hpp"
#include "synthetic_maps.hpp"

namespace {

using namespace flexhex;
using core::ArcId;
using core::Direction;
namespace syn = flexhex::synthetic;

using flexhex::testing::build;
using flexhex::testing::Built;

/// A box of nx×ny×nz unit cells with wall planes through every interior cell layer along u.
Built slicedBox(int nx, int ny, int nz) {
  generate::BoxOptions o;
  o.nx = nx;
  o.ny = ny;
  o.nz = nz;
  o.withWalls = true;
  for (int c = 1; c < nx; ++c) o.wallPlanesU.push_back(c);
  return build(generate::box(o));
}

/// Axis of an arc in the block chart of its first incidence.
int arcAxis(const tmesh::TMesh& tm, ArcId a) {
  for (const tmesh::Block& b : tm.blocks)
    for (const tmesh::BlockArc& ba : b.arcs)
      if (ba.arc == a) return core::axisIndex(ba.direction.axis());
  return -1;
}

/// q with a given value per axis, and optional per-arc overrides along u by the arc's u-start.
quant::Quantization byAxis(const tmesh::TMesh& tm, long u, long v, long w) {
  quant::Quantization q(tm.arcs.size());
  for (ArcId a : tm.arcs.ids()) {
    const int axis = arcAxis(tm, a);
    q[a] = axis == 0 ? u : axis == 1 ? v : w;
  }
  return q;
}

/// u-start (block chart of the arc's first incidence) of an arc along u.
core::Rational uStart(const tmesh::TMesh& tm, ArcId a) {
  for (const tmesh::Block& b : tm.blocks)
    for (const tmesh::BlockArc& ba : b.arcs)
      if (ba.arc == a) return b.nodes[ba.direction.isPositive() ? ba.from : ba.to].position[0];
  return -1;
}

TEST(QuantConstraints, ConsistencyTwoPerPatchAndCurveLengths) {
  const Built b = slicedBox(3, 1, 1);
  const std::vector<quant::Constraint> cons = quant::consistencyConstraints(b.tm);
  // A patch whose opposite sides are single arcs of their own gives one row per side pair;
  // rows never cancel here (no arc lies on two opposite sides of one patch).
  EXPECT_EQ(cons.size(), 2 * b.tm.patches.size());
  for (const quant::Constraint& c : cons) {
    EXPECT_EQ(c.sense, quant::ConstraintSense::kEqual);
    EXPECT_EQ(c.rhs, 0);
    long sum = 0;
    for (const quant::ArcTerm& t : c.terms) sum += t.coeff;
    EXPECT_EQ(sum, 0);  // as many +1 as −1: opposite sides
  }
  // The seamless lengths satisfy every consistency row exactly (they are a witness).
  quant::Quantization q(b.tm.arcs.size());
  for (ArcId a : b.tm.arcs.ids()) q[a] = b.tm.arcs[a].length.get_num().get_si();
  for (const quant::Constraint& c : cons) EXPECT_TRUE(c.isSatisfied(q));
  // Breaking one arc breaks a row.
  q[ArcId(0)] += 1;
  EXPECT_FALSE(std::all_of(cons.begin(), cons.end(),
                           [&](const quant::Constraint& c) { return c.isSatisfied(q); }));

  // Feature curves: the 12 box edges (sharp boundary singularities), each ≥ 1.
  const quant::CriticalEntities fixed =
      quant::findCriticalEntities(b.tm, quant::SingularityMode::kFixed);
  const std::vector<quant::Constraint> c0 = quant::curveLengthConstraints(fixed);
  EXPECT_EQ(c0.size(), 12u);
  std::size_t alongU = 0;
  for (const quant::Constraint& c : c0) {
    EXPECT_EQ(c.kind, quant::ConstraintKind::kCurveLength);
    EXPECT_EQ(c.rhs, 1);
    if (c.terms.size() == 3) ++alongU;  // the 4 edges along u cross the 2 wall planes
  }
  EXPECT_EQ(alongU, 4u);
}

TEST(QuantConstraints, MakeConstraintMergesAndDropsZeros) {
  const quant::Constraint c = quant::makeConstraint(
      {{ArcId(3), 1}, {ArcId(1), 2}, {ArcId(3), -1}, {ArcId(1), 1}},
      quant::ConstraintSense::kGreaterEqual, 2, quant::ConstraintKind::kSeparation);
  ASSERT_EQ(c.terms.size(), 1u);
  EXPECT_EQ(c.terms[0].arc, ArcId(1));
  EXPECT_EQ(c.terms[0].coeff, 3);
  EXPECT_TRUE(c.isSatisfied(quant::toQuantization({0, 1, 0, 0})));
  EXPECT_FALSE(c.isSatisfied(quant::toQuantization({0, 0, 0, 7})));
}

TEST(QuantGrid, BlockCoordinatesAndHexCount) {
  const Built b = slicedBox(3, 2, 1);
  const quant::Quantization q = byAxis(b.tm, 2, 3, 1);
  // Every block is a 2×3×1 box of hexes: V_q = 3 · 6.
  EXPECT_EQ(quant::hexCount(b.tm, q), 18);
  for (core::BlockId bl : b.tm.blocks.ids()) {
    const auto coords = quant::blockNodeCoordinates(b.tm, bl, q, 2);
    const auto& block = b.tm.blocks[bl];
    EXPECT_EQ(coords[block.corners[7]], core::Vec3i(4, 6, 2));  // max corner at resolution 2
  }
  quant::Quantization bad = q;
  bad[ArcId(0)] += 1;  // breaks consistency
  EXPECT_THROW(quant::blockNodeCoordinates(b.tm, core::BlockId(0), bad, 1), core::Error);
}

TEST(QuantGrid, CoincidentPatchesAreLinkedOnlyWhenTheBlockBetweenCollapses) {
  const Built b = slicedBox(3, 1, 1);
  // The two interior patches lie on the planes u = 1 and u = 2.
  std::vector<core::PatchId> inner;
  for (core::PatchId p : b.tm.patches.ids())
    if (!b.tm.patches[p].isBoundary()) inner.push_back(p);
  ASSERT_EQ(inner.size(), 2u);
  auto linked = [&](const quant::Quantization& q) {
    const quant::IntegerGridGraph g(b.tm, q, 2);
    const quant::ElementIndex e0 = g.patchElement(inner[0]), e1 = g.patchElement(inner[1]);
    for (std::uint32_t i : g.incidencesOf(e0))
      for (const quant::Link& l : g.links(i))
        if (g.incidence(l.to).element == e1) return true;
    return false;
  };
  quant::Quantization q = byAxis(b.tm, 1, 1, 1);
  EXPECT_FALSE(linked(q));
  // Middle block of width 0: the two planes become one layer of hex vertices.
  for (ArcId a : b.tm.arcs.ids())
    if (arcAxis(b.tm, a) == 0 && uStart(b.tm, a) == 1) q[a] = 0;
  EXPECT_TRUE(linked(q));
  // The linked points are exactly the patch interiors (1×1 patches → one interior point at
  // resolution 2): boxes [1,1]×[1,1].
  const quant::IntegerGridGraph g(b.tm, q, 2);
  EXPECT_EQ(g.interior(g.patchElement(inner[0])).count(), 1);
}

TEST(QuantSeparation, FiresWhenOppositeFacesMergeAndNotOtherwise) {
  const Built b = slicedBox(3, 1, 1);
  const quant::CriticalEntities ce =
      quant::findCriticalEntities(b.tm, quant::SingularityMode::kFixed);
  // Entities: 8 corners, 12 edges, 6 faces.
  EXPECT_EQ(ce.entities.size(), 26u);
  quant::Quantization q = byAxis(b.tm, 1, 1, 1);
  EXPECT_TRUE(
      quant::findSeparationViolations(b.tm, ce, quant::IntegerGridGraph(b.tm, q, 2)).empty());
  // A zero middle block is fine: the faces u = 0 and u = 3 stay 2 apart.
  for (ArcId a : b.tm.arcs.ids())
    if (arcAxis(b.tm, a) == 0 && uStart(b.tm, a) == 1) q[a] = 0;
  EXPECT_TRUE(
      quant::findSeparationViolations(b.tm, ce, quant::IntegerGridGraph(b.tm, q, 2)).empty());
  // All of u zero (forbidden a priori by the curve lengths, but the check must see it too):
  // the faces u = 0 and u = 3 merge; they are not adjacent.
  q = byAxis(b.tm, 0, 1, 1);
  const auto found = quant::findSeparationViolations(b.tm, ce, quant::IntegerGridGraph(b.tm, q, 2));
  ASSERT_FALSE(found.empty());
  bool facesMerge = false;
  for (const auto& v : found) {
    EXPECT_FALSE(v.zeroArcs.empty()) << v.description;
    for (ArcId a : v.zeroArcs) EXPECT_EQ(arcAxis(b.tm, a), 0);  // only u arcs are zero
    const auto& A = ce.entities[static_cast<std::size_t>(v.entityA)];
    const auto& B = ce.entities[static_cast<std::size_t>(v.entityB)];
    if (A.kind == quant::EntityKind::kFeatureSurface &&
        B.kind == quant::EntityKind::kFeatureSurface)
      facesMerge = true;
    EXPECT_FALSE(ce.areAdjacent(v.entityA, v.entityB) && v.entityA == v.entityB);
  }
  EXPECT_TRUE(facesMerge);
  // Its constraint cuts the current q off.
  EXPECT_FALSE(quant::constraintFor(found.front()).isSatisfied(q));
}

/// A square ring of 8 unit cells around a hole (a solid torus), walls on x, y ∈ {1, 2}.
Built frame() {
  std::vector<syn::GridPoint> cells;
  for (int x = 0; x < 3; ++x)
    for (int y = 0; y < 3; ++y)
      if (x != 1 || y != 1) cells.push_back({x, y, 0});
  mesh::SeamlessMap map = syn::cellUnion(cells);
  std::vector<core::FaceId> walls;
  for (int axis = 0; axis < 2; ++axis)
    for (double c : {1.0, 2.0})
      for (core::FaceId f : syn::planeFaces(map.mesh, axis, c))
        if (!map.mesh.isBoundary(f)) walls.push_back(f);
  syn::setWalls(map, walls);
  return build(std::move(map));
}

TEST(QuantTopology, CutSurfaceOfARingIsNonEmptyAndOfABoxEmpty) {
  const Built ring = frame();
  EXPECT_EQ(ring.tm.blocks.size(), 8u);
  const auto cut = quant::cutSurface(ring.tm);
  const auto cutCount = std::count(cut.begin(), cut.end(), 1);
  // The 8 interior patches join the 8 blocks in a cycle: a spanning tree takes 7 of them and
  // the eighth stays cut. Pruning keeps it: all its arcs lie on the boundary, where the
  // boundary patches (still in the cut while pruning) touch them.
  EXPECT_EQ(cutCount, 1);
  const Built box = slicedBox(3, 1, 1);
  const auto boxCut = quant::cutSurface(box.tm);
  EXPECT_EQ(std::count(boxCut.begin(), boxCut.end(), 1), 0);
}

TEST(QuantTopology, CollapsedRingLoopIsFoundAndAHealthyRingIsNot) {
  const Built ring = frame();
  // Healthy: every arc 1.
  const quant::Quantization ones(ring.tm.arcs.size(), 1);
  EXPECT_TRUE(
      quant::findTopologyViolations(ring.map, ring.tm, quant::IntegerGridGraph(ring.tm, ones, 2))
          .empty());
  // Collapse u and v: the whole ring becomes one vertical segment; the bottom layer is one
  // hex vertex containing the loop around the hole.
  const quant::Quantization q = byAxis(ring.tm, 0, 0, 1);
  const auto found =
      quant::findTopologyViolations(ring.map, ring.tm, quant::IntegerGridGraph(ring.tm, q, 2));
  ASSERT_FALSE(found.empty());
  for (const auto& v : found) {
    EXPECT_EQ(v.kind, quant::ConstraintKind::kTopology);
    // A loop around the hole passes at least four horizontal arcs (a square around it).
    EXPECT_GE(v.zeroArcs.size(), 4u);
    EXPECT_FALSE(v.zeroArcs.empty());
    for (ArcId a : v.zeroArcs) EXPECT_NE(arcAxis(ring.tm, a), 2);  // horizontal arcs only
    EXPECT_FALSE(quant::constraintFor(v).isSatisfied(q));
  }
  // The same collapse of a box without a hole closes no incontractible loop.
  const Built box = slicedBox(3, 3, 1);
  const quant::Quantization qb = byAxis(box.tm, 0, 0, 1);
  EXPECT_TRUE(quant::findTopologyViolations(box.map, box.tm, quant::IntegerGridGraph(box.tm, qb, 2))
                  .empty());
}

TEST(QuantLazyLoop, FixedModeCoarsestOnGeneratedShapes) {
  // A unit box at target 1: one hex.
  {
    const Built b = slicedBox(1, 1, 1);
    quant::QuantizeOptions o;
    o.targetHexes = 1;
    const auto r = quant::quantize(b.map, b.tm, o);
    EXPECT_EQ(r.hexes, 1);
  }
  // A 3-block slab at target 1: the u-curves need length ≥ 1, so the coarsest is 1 hex.
  {
    const Built b = slicedBox(3, 1, 1);
    quant::QuantizeOptions o;
    o.targetHexes = 1;
    const auto r = quant::quantize(b.map, b.tm, o);
    EXPECT_GE(r.hexes, 1);
    const std::vector<quant::Constraint> cons = quant::consistencyConstraints(b.tm);
    for (const auto& c : cons) EXPECT_TRUE(c.isSatisfied(r.q));
    const quant::CriticalEntities ce =
        quant::findCriticalEntities(b.tm, quant::SingularityMode::kFixed);
    EXPECT_TRUE(
        quant::findSeparationViolations(b.tm, ce, quant::IntegerGridGraph(b.tm, r.q, 2)).empty());
  }
  // Valence-3 prism (3 blocks, one interior singular curve of index −1), scaled so that the
  // seamless map has 3·2·2·2 = 24 units of volume: at its own resolution the exact solution
  // is the seamless one, q = ℓ.
  {
    generate::PrismOptions p;
    p.valence = 3;
    p.withWalls = true;
    p.withFeatures = true;
    const Built b = build(generate::singularPrism(p));
    quant::QuantizeOptions o;
    o.targetHexes = 24;
    const auto r = quant::quantize(b.map, b.tm, o);
    EXPECT_EQ(r.hexes, 24);
    EXPECT_NEAR(r.objective, 0.0, 1e-9);
    // Coarsest: every block keeps ≥ 1 in each direction (the singular curve and the feature
    // curves are critical in fixed mode) → 3 hexes.
    o.targetHexes = 1;
    EXPECT_EQ(quant::quantize(b.map, b.tm, o).hexes, 3);
  }
}

}  // namespace

namespace {

TEST(QuantFeatureObjective, BoxPathsJoinNeighbouringCorners) {
  generate::BoxOptions o;
  o.nx = 2;
  o.ny = 1;
  o.nz = 1;
  o.withWalls = true;
  o.withFeatures = true;
  o.wallPlanesU = {1};
  const Built b = build(generate::box(o));
  const quant::ArcLengths ell = quant::targetLengths(b.tm, 2.0);  // scale 1: ℓ = seamless lengths
  const quant::FeatureObjective fo = quant::buildFeatureObjective(b.tm, ell, 2.0);
  EXPECT_GE(fo.seeds, 8u);  // the 8 box corners are feature nodes
  ASSERT_FALSE(fo.paths.empty());
  for (const quant::FeaturePath& p : fo.paths) {
    EXPECT_GT(p.weight, 0);
    EXPECT_NE(p.from, p.to);
    for (const auto& [a, s] : p.arcs) {
      int nonzero = 0;
      for (std::int8_t v : s) nonzero += v != 0;
      EXPECT_EQ(nonzero, 1);  // every arc runs along exactly one axis of the path frame
    }
  }
  // At q = ℓ (integral here) the distortion vanishes; stretching an arc increases it.
  quant::Quantization q;
  for (double l : ell) q.push_back(std::lround(l));
  EXPECT_NEAR(quant::featureDistortion(fo, ell, q), 0.0, 1e-12);
  EXPECT_NEAR(quant::arcDistortion(ell, q), 0.0, 1e-12);
  q[ArcId(0)] += 1;
  EXPECT_GT(quant::arcDistortion(ell, q), 0.0);
  bool used = false;
  for (const quant::FeaturePath& p : fo.paths)
    for (const auto& [a, s] : p.arcs) used = used || a == ArcId(0);
  if (used) {
    EXPECT_GT(quant::featureDistortion(fo, ell, q), 0.0);
  }
  // The forms reproduce d_feature + λ d_arc.
  testsupport::expectFormsReproduceObjective(fo, ell, q);
}

TEST(QuantFeatureObjective, DrivesTheLazyLoop) {
  const Built b = slicedBox(3, 1, 1);
  quant::QuantizeOptions o;
  o.targetHexes = 3;
  o.objective = quant::ObjectiveKind::kFeature;
  const quant::QuantizationResult r = quant::quantize(b.map, b.tm, o);
  EXPECT_EQ(r.hexes, 3);  // the seamless lengths are integral: the optimum is q = ℓ
  EXPECT_NEAR(r.featureDistortion, 0.0, 1e-9);
}

}  // namespace

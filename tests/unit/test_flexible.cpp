// Structure checks for flexible singularities (issue #5), each with a case that must fire and
// one that must not, on small synthetic inputs with hand-made quantizations.
#include <gtest/gtest.h>

#include <algorithm>
#include <deque>
#include <set>
#include <tuple>
#include <utility>

#include "built_tmesh.hpp"
#include "flexhex/analysis/map_analysis.hpp"
#include "flexhex/generate/quad_layout.hpp"
#include "flexhex/generate/shapes.hpp"
#include "flexhex/hex/verify.hpp"
#include "flexhex/quant/cluster_branches.hpp"
#include "flexhex/quant/dihedral_rule.hpp"
#include "flexhex/quant/feature_corner_rule.hpp"
#include "flexhex/quant/flexible_checks.hpp"
#include "flexhex/quant/integer_grid_graph.hpp"
#include "flexhex/quant/quantize.hpp"
#include "flexhex/quant/structure_check.hpp"
#include "flexhex/tmesh/build_from_walls.hpp"
#include "flexhex/tmesh/singular_curves.hpp"
#include "synthetic_maps.hpp"

namespace {

using namespace flexhex;
using core::ArcId;
namespace syn = flexhex::synthetic;

using flexhex::testing::build;
using flexhex::testing::Built;
using flexhex::testing::featureBox;

/// The block-chart direction axis of an arc and its start point (first incidence).
struct ArcPlace {
  int axis = -1;
  core::Vec3Q start;
};

ArcPlace placeOf(const tmesh::TMesh& tm, ArcId a) {
  for (const tmesh::Block& b : tm.blocks)
    for (const tmesh::BlockArc& ba : b.arcs)
      if (ba.arc == a) {
        const core::Vec3Q& p = b.nodes[ba.direction.isPositive() ? ba.from : ba.to].position;
        return {core::axisIndex(ba.direction.axis()), p};
      }
  return {};
}

quant::Quantization seamless(const tmesh::TMesh& tm) {
  return flexhex::testing::seamlessLengths(tm);
}

/// q = seamless lengths with the arcs along `axis` whose start satisfies `pick` set to 0.
quant::Quantization collapse(const tmesh::TMesh& tm, int axis,
                             const std::function<bool(const core::Vec3Q&)>& pick) {
  quant::Quantization q = seamless(tm);
  for (ArcId a : tm.arcs.ids()) {
    const ArcPlace p = placeOf(tm, a);
    if (p.axis == axis && pick(p.start)) q[a] = 0;
  }
  return q;
}

/// An L-shaped slab (cells (0,0), (1,0), (0,1), one layer) with walls x = 1 and y = 1: a
/// concave boundary edge of index +1 at (1,1) and convex edges of index −1.
Built lShape() {
  mesh::SeamlessMap map = syn::cellUnion({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  std::vector<core::FaceId> walls;
  for (int axis : {0, 1})
    for (core::FaceId f : syn::planeFaces(map.mesh, axis, 1.0))
      if (!map.mesh.isBoundary(f)) walls.push_back(f);
  syn::setWalls(map, walls);
  return build(std::move(map));
}

TEST(FlexibleIndex, ConcaveAndConvexEdgesMayMerge) {
  const Built b = lShape();
  // Collapse the x-width of cell (1,0): the concave edge at (1,1) lands on the convex edge at
  // (2,1): index +1 − 1 = 0, inside the bounds.
  const quant::Quantization q = collapse(b.tm, 0, [](const core::Vec3Q& p) { return p[0] == 1; });
  EXPECT_TRUE(quant::findIndexViolations(b.tm, quant::IntegerGridGraph(b.tm, q, 2), -1, 2).empty());
}

TEST(FlexibleIndex, TwoConvexEdgesMustNotMerge) {
  const Built b = lShape();
  // Collapse the y-height of the bottom row: the convex edges at (2,0) and (2,1) coincide,
  // index −2 < −1.
  const quant::Quantization q = collapse(b.tm, 1, [](const core::Vec3Q& p) { return p[1] == 0; });
  const auto found = quant::findIndexViolations(b.tm, quant::IntegerGridGraph(b.tm, q, 2), -1, 2);
  ASSERT_FALSE(found.empty());
  for (const auto& v : found) {
    EXPECT_EQ(v.kind, quant::ConstraintKind::kSingularIndex);
    EXPECT_FALSE(v.zeroArcs.empty());
    for (ArcId a : v.zeroArcs) EXPECT_EQ(placeOf(b.tm, a).axis, 1);  // only the collapsed height
    EXPECT_FALSE(quant::constraintFor(v).isSatisfied(q));
  }
  // With wider bounds the same merge is allowed.
  EXPECT_TRUE(quant::findIndexViolations(b.tm, quant::IntegerGridGraph(b.tm, q, 2), -2, 2).empty());
}

// Non-greedy clusters (cluster_branches.hpp): the −2 cluster of the two convex edges can also
// be repaired by laying the concave +1 edge at (1,1) onto it — the x-width of cell (1,0) at
// y = 1 collapsing — which is the only arc that brings it closer to the bounds.
TEST(FlexibleIndex, ConvexPairCanBeExtendedByTheConcaveEdge) {
  const Built b = lShape();
  const quant::Quantization q = collapse(b.tm, 1, [](const core::Vec3Q& p) { return p[1] == 0; });
  const auto found = quant::findIndexViolations(b.tm, quant::IntegerGridGraph(b.tm, q, 2), -1, 2);
  // Clusters: the vertical convex edges at x = 2 and, on the top and bottom faces, the convex
  // edges along x at y = 0 and y = 1; only a vertical arc can lengthen the vertical cluster.
  std::set<std::int32_t> clusters;
  const quant::StructureViolation* vertical = nullptr;
  for (const auto& f : found) {
    clusters.insert(f.cluster);
    EXPECT_EQ(f.clusterIndex, -2);
    ASSERT_EQ(f.clusterArcs.size(), 2u);
    const int axis = placeOf(b.tm, f.clusterArcs.front()).axis;
    EXPECT_EQ(placeOf(b.tm, f.clusterArcs.back()).axis, axis);
    if (axis == 2) vertical = &f;
    if (axis != 2) {  // along x: there is no +1 arc along x to lay onto them
      EXPECT_TRUE(quant::clusterExtensions(b.tm, -2, f.clusterArcs, -1, 2).empty());
    }
  }
  EXPECT_EQ(clusters.size(), 3u);
  ASSERT_NE(vertical, nullptr);
  const quant::StructureViolation& v = *vertical;
  for (ArcId a : v.clusterArcs) EXPECT_EQ(placeOf(b.tm, a).start[0], core::Rational(2));
  const std::vector<quant::Constraint> ext =
      quant::clusterExtensions(b.tm, v.clusterIndex, v.clusterArcs, -1, 2);
  ASSERT_FALSE(ext.empty());
  bool widthAtY1 = false;  // the row that lays (1,1) onto (2,1): the two x-arcs of cell (1,0)
  for (const quant::Constraint& c : ext) {
    EXPECT_EQ(c.sense, quant::ConstraintSense::kEqual);
    EXPECT_EQ(c.rhs, 0);
    bool onlyWidth = c.terms.size() == 2;
    for (const quant::ArcTerm& t : c.terms) {
      const ArcPlace p = placeOf(b.tm, t.arc);
      EXPECT_NE(p.axis, 2);  // transverse arcs only
      onlyWidth = onlyWidth && p.axis == 0 && p.start[0] == 1 && p.start[1] == 1;
    }
    widthAtY1 = widthAtY1 || onlyWidth;
  }
  EXPECT_TRUE(widthAtY1);
  // Inside the bounds there is nothing to repair.
  EXPECT_TRUE(quant::clusterExtensions(b.tm, v.clusterIndex, v.clusterArcs, -2, 2).empty());
  // Too high instead (bounds −4 … −3): only negative arcs could help, and the convex edges of
  // the L's other corners do (they are −1) — but never the +1 concave edge.
  for (const quant::Constraint& c :
       quant::clusterExtensions(b.tm, v.clusterIndex, v.clusterArcs, -4, -3)) {
    for (const quant::ArcTerm& t : c.terms) EXPECT_NE(placeOf(b.tm, t.arc).axis, 2);
  }
}

// ---- interior singularity pairs -------------------------------------------------------

using LayoutEdge = std::pair<int, int>;  // (lo, hi) layout point indices

LayoutEdge layoutEdge(int a, int b) {
  return {std::min(a, b), std::max(a, b)};
}

/// Two polygons of valences A and B glued along an edge (generate::singularPairLayout),
/// quads 2×2, one layer: the polygon centres are interior singular curves two units apart,
/// through the shared edge's midpoint M.
struct Pair {
  generate::QuadLayout layout;
  Built b;
  int midpoint = -1;               // M, the layout point at (0, 0)
  int centreA = -1, centreB = -1;  // the centres left and right of the shared edge
};

Pair singularPair(int valenceA, int valenceB) {
  Pair p;
  p.layout = generate::singularPairLayout(valenceA, valenceB);
  generate::ExtrusionOptions o;
  o.side = 2;
  o.height = 1;
  o.withWalls = true;
  p.b = build(generate::extrudeQuadLayout(p.layout, o));
  for (std::size_t i = 0; i < p.layout.points.size(); ++i)
    if (p.layout.points[i] == std::array<double, 2>{0.0, 0.0}) p.midpoint = static_cast<int>(i);
  // Quads are (corner, midpoint, centre, midpoint): corner 2 of a quad at M is a centre.
  for (const auto& quad : p.layout.quads) {
    if (quad[1] != p.midpoint && quad[3] != p.midpoint) continue;
    (p.layout.points[static_cast<std::size_t>(quad[2])][0] < 0 ? p.centreA : p.centreB) = quad[2];
  }
  return p;
}

/// The layout edges of the chord through `start`: the edge and, in every quad it reaches, the
/// opposite side, until the boundary. Collapsing them all is a consistent quantization.
std::set<LayoutEdge> chord(const generate::QuadLayout& layout, LayoutEdge start) {
  std::set<LayoutEdge> found{start};
  std::deque<LayoutEdge> todo{start};
  while (!todo.empty()) {
    const LayoutEdge e = todo.front();
    todo.pop_front();
    for (const auto& quad : layout.quads) {
      for (std::size_t i = 0; i < 4; ++i) {
        if (layoutEdge(quad[i], quad[(i + 1) % 4]) != e) continue;
        const LayoutEdge opposite = layoutEdge(quad[(i + 2) % 4], quad[(i + 3) % 4]);
        if (found.insert(opposite).second) todo.push_back(opposite);
      }
    }
  }
  return found;
}

/// q = seamless lengths with the horizontal arcs over `edges` set to 0; `zeroed` gets them.
quant::Quantization collapseLayoutEdges(const Pair& p, const std::set<LayoutEdge>& edges,
                                        std::set<ArcId>* zeroed = nullptr) {
  quant::Quantization q = seamless(p.b.tm);
  auto layoutPoint = [&](core::NodeId n) {
    const core::Vec3d x = p.b.map.mesh.position(p.b.tm.nodes[n].vertex);
    for (std::size_t i = 0; i < p.layout.points.size(); ++i)
      if (p.layout.points[i] == std::array<double, 2>{x[0], x[1]}) return static_cast<int>(i);
    return -1;
  };
  for (ArcId a : p.b.tm.arcs.ids()) {
    const tmesh::Arc& arc = p.b.tm.arcs[a];
    const core::Vec3d from = p.b.map.mesh.position(p.b.tm.nodes[arc.from].vertex);
    const core::Vec3d to = p.b.map.mesh.position(p.b.tm.nodes[arc.to].vertex);
    if (from[2] != to[2]) continue;  // vertical
    if (!edges.contains(layoutEdge(layoutPoint(arc.from), layoutPoint(arc.to)))) continue;
    q[a] = 0;
    if (zeroed) zeroed->insert(a);
  }
  return q;
}

std::set<LayoutEdge> bothInnerChords(const Pair& p) {
  std::set<LayoutEdge> edges = chord(p.layout, layoutEdge(p.midpoint, p.centreA));
  edges.merge(chord(p.layout, layoutEdge(p.midpoint, p.centreB)));
  return edges;
}

hex::HexVerification verifyAs(const Built& b, const quant::Quantization& q,
                              quant::SingularityMode mode) {
  hex::VerifyOptions vo;
  vo.mode = mode;
  return hex::verifyQuantization(b.map, b.tm, q, vo);
}

TEST(FlexibleIndex, InteriorValenceThreeAndFiveMayMerge) {
  const Pair p = singularPair(3, 5);
  ASSERT_GE(p.midpoint, 0);
  ASSERT_GE(p.centreA, 0);
  ASSERT_GE(p.centreB, 0);
  // Collapsing the two chords through M moves both centres onto M: index −1 + 1 = 0 there.
  std::set<ArcId> zeroed;
  const quant::Quantization q = collapseLayoutEdges(p, bothInnerChords(p), &zeroed);
  EXPECT_EQ(zeroed.size(), 2u * 6u);  // 3 layout edges per chord, top and bottom
  EXPECT_TRUE(
      quant::findIndexViolations(p.b.tm, quant::IntegerGridGraph(p.b.tm, q, 2), -1, 2).empty());
  // They really cancel: the hex connectivity is valid in flexible mode and has no interior
  // singular edge left, which fixed mode (singular curves kept as they are) rejects.
  const hex::HexVerification flex = verifyAs(p.b, q, quant::SingularityMode::kFlexible);
  EXPECT_TRUE(flex.ok()) << (flex.problems.empty() ? "" : flex.problems.front());
  EXPECT_EQ(flex.interiorValence, (std::map<int, std::size_t>{{4, flex.interiorValence.at(4)}}));
  EXPECT_FALSE(verifyAs(p.b, q, quant::SingularityMode::kFixed).ok());
}

TEST(FlexibleIndex, TwoInteriorValenceThreeMustNotMerge) {
  const Pair p = singularPair(3, 3);
  // One chord: the left centre moves onto M, a regular point; nothing merges.
  const quant::Quantization one =
      collapseLayoutEdges(p, chord(p.layout, layoutEdge(p.midpoint, p.centreA)));
  EXPECT_TRUE(
      quant::findIndexViolations(p.b.tm, quant::IntegerGridGraph(p.b.tm, one, 2), -1, 2).empty());
  EXPECT_TRUE(verifyAs(p.b, one, quant::SingularityMode::kFlexible).ok());
  // Both chords: the two valence-3 curves coincide on M, a valence-2 edge of index −2.
  std::set<ArcId> zeroed;
  const quant::Quantization q = collapseLayoutEdges(p, bothInnerChords(p), &zeroed);
  const auto found =
      quant::findIndexViolations(p.b.tm, quant::IntegerGridGraph(p.b.tm, q, 2), -1, 2);
  ASSERT_FALSE(found.empty());
  // The arcs over the two edges from M to the centres: the chain between the pair.
  std::set<ArcId> between;
  (void)collapseLayoutEdges(
      p, {layoutEdge(p.midpoint, p.centreA), layoutEdge(p.midpoint, p.centreB)}, &between);
  bool splitsThePair = false;  // some constraint asks exactly for that chain to reopen
  for (const auto& v : found) {
    EXPECT_EQ(v.kind, quant::ConstraintKind::kSingularIndex);
    EXPECT_FALSE(v.zeroArcs.empty());
    bool onChain = true;
    for (ArcId a : v.zeroArcs) {
      EXPECT_TRUE(zeroed.contains(a));
      onChain = onChain && between.contains(a);
    }
    splitsThePair = splitsThePair || onChain;
    EXPECT_FALSE(quant::constraintFor(v).isSatisfied(q));
  }
  EXPECT_TRUE(splitsThePair) << found.front().description;
  EXPECT_TRUE(
      quant::findIndexViolations(p.b.tm, quant::IntegerGridGraph(p.b.tm, q, 2), -2, 2).empty());
  // The independent verifier sees the valence-2 hex edge too.
  const hex::HexVerification v = verifyAs(p.b, q, quant::SingularityMode::kFlexible);
  EXPECT_FALSE(v.ok());
  EXPECT_GT(v.interiorValence.count(2), 0u);
}

// The −2 cluster of two valence-3 curves has no extension: the only other singular arcs are
// the convex boundary edges (−1), which would take it further out. The cluster branches then
// try nothing and the loop's result is the greedy one.
TEST(FlexibleIndex, ValenceThreePairHasNoExtension) {
  const Pair p = singularPair(3, 3);
  const quant::Quantization q = collapseLayoutEdges(p, bothInnerChords(p));
  const auto found =
      quant::findIndexViolations(p.b.tm, quant::IntegerGridGraph(p.b.tm, q, 2), -1, 2);
  ASSERT_FALSE(found.empty());
  EXPECT_EQ(found.front().clusterIndex, -2);
  EXPECT_TRUE(quant::clusterExtensions(p.b.tm, -2, found.front().clusterArcs, -1, 2).empty());
  quant::QuantizeOptions o;
  o.mode = quant::SingularityMode::kFlexible;
  o.targetHexes = 0.01;
  const quant::QuantizationResult plain = quant::quantize(p.b.map, p.b.tm, o);
  o.clusterBranches = 8;
  const quant::QuantizationResult branched = quant::quantize(p.b.map, p.b.tm, o);
  EXPECT_EQ(branched.clusterBranches, 0);
  EXPECT_EQ(branched.q, plain.q);
}

// Bounds that the input itself breaks (issue #10 leftover): with 0 … 2 every valence-3 curve
// and convex edge (−1) is out of bounds on its own. A lone one cannot be split, so the paper
// lets it stay (§4.3.2: such singularities never get worse) — the loop adds nothing and the
// verifier accepts it, where it used to refuse every layout (exit 5) — but two of them merging
// (−2) is worse, and both the index rule and the verifier still catch that. Likewise two
// valence-6 curves (+2 each, bounds −1 … 1).
TEST(FlexibleIndex, OutOfBoundsInputsMayStayButNotWorsen) {
  for (const auto& [valence, low, high] : {std::tuple{3, 0, 2}, std::tuple{6, -1, 1}}) {
    SCOPED_TRACE(valence);
    const Pair p = singularPair(valence, valence);
    hex::VerifyOptions vo;
    vo.mode = quant::SingularityMode::kFlexible;
    vo.indexLow = low;
    vo.indexHigh = high;
    const std::set<LayoutEdge> one = chord(p.layout, layoutEdge(p.midpoint, p.centreA));
    for (const quant::Quantization& lone : {seamless(p.b.tm), collapseLayoutEdges(p, one)}) {
      EXPECT_TRUE(
          quant::findIndexViolations(p.b.tm, quant::IntegerGridGraph(p.b.tm, lone, 2), low, high)
              .empty());
      const hex::HexVerification v = hex::verifyQuantization(p.b.map, p.b.tm, lone, vo);
      EXPECT_TRUE(v.ok()) << (v.problems.empty() ? "" : v.problems.front());
      EXPECT_GT(v.inputOutOfBoundsEdges, 0u);
    }
    const quant::Quantization merged = collapseLayoutEdges(p, bothInnerChords(p));
    const auto found =
        quant::findIndexViolations(p.b.tm, quant::IntegerGridGraph(p.b.tm, merged, 2), low, high);
    ASSERT_FALSE(found.empty());
    EXPECT_EQ(found.front().clusterIndex, -2 * (4 - valence));
    const hex::HexVerification v = hex::verifyQuantization(p.b.map, p.b.tm, merged, vo);
    EXPECT_FALSE(v.ok());
    EXPECT_GT(v.interiorValence.count(2 * valence - 4), 0u);
    // The whole loop ends on a layout the verifier accepts.
    quant::QuantizeOptions o;
    o.mode = quant::SingularityMode::kFlexible;
    o.indexLow = low;
    o.indexHigh = high;
    o.targetHexes = 0.01;
    const quant::QuantizationResult r = quant::quantize(p.b.map, p.b.tm, o);
    const hex::HexVerification rv = hex::verifyQuantization(p.b.map, p.b.tm, r.q, vo);
    EXPECT_TRUE(rv.ok()) << (rv.problems.empty() ? "" : rv.problems.front());
  }
}

TEST(FlexibleModes, PairOfValenceThreeAndFiveCancelsOnlyWhenFlexible) {
  const Pair p = singularPair(3, 5);
  quant::QuantizeOptions o;
  o.targetHexes = 0.01;  // coarse: every collapse that is allowed pays off
  std::map<quant::SingularityMode, long long> hexes;
  for (quant::SingularityMode mode :
       {quant::SingularityMode::kFixed, quant::SingularityMode::kFlexible,
        quant::SingularityMode::kPadded}) {
    o.mode = mode;
    const quant::QuantizationResult r = quant::quantize(p.b.map, p.b.tm, o);
    const hex::HexVerification v = verifyAs(p.b, r.q, mode);
    EXPECT_TRUE(v.ok()) << (v.problems.empty() ? "" : v.problems.front());
    hexes[mode] = r.hexes;
  }
  // Flexible: the pair cancels and the 4-corner domain is one box.
  EXPECT_EQ(hexes[quant::SingularityMode::kFlexible], 1);
  // Padded: the cancelled pair must stay off the boundary, on an interior hex edge of one
  // layer, which takes 2×2 hexes at least — and 2×2 is enough.
  EXPECT_EQ(hexes[quant::SingularityMode::kPadded], 4);
  // Fixed: the valence-5 curve stays, with its 5 hexes around it.
  EXPECT_GE(hexes[quant::SingularityMode::kFixed], 5);
}

TEST(FlexibleSeparation, ParallelFeatureCurvesOnAThinSlabMustStayApart) {
  // Slab 3×3×1: the box edges along x at y = 0, z = 0 and y = 0, z = 1 are parallel feature
  // curves one unit apart. A zero height makes them overlap away from any common node.
  const Built b = featureBox(3, 3, 1);
  const quant::CriticalEntities ce =
      quant::findCriticalEntities(b.tm, quant::SingularityMode::kFlexible);
  const quant::Quantization ok = seamless(b.tm);
  EXPECT_TRUE(
      quant::findSeparationViolations(b.tm, ce, quant::IntegerGridGraph(b.tm, ok, 2)).empty());
  const quant::Quantization flat = collapse(b.tm, 2, [](const core::Vec3Q&) { return true; });
  const auto found =
      quant::findSeparationViolations(b.tm, ce, quant::IntegerGridGraph(b.tm, flat, 2));
  bool curvesMerge = false;
  for (const auto& v : found) {
    const auto& A = ce.entities[static_cast<std::size_t>(v.entityA)];
    const auto& B = ce.entities[static_cast<std::size_t>(v.entityB)];
    if (A.kind == quant::EntityKind::kFeatureCurve && B.kind == quant::EntityKind::kFeatureCurve)
      curvesMerge = true;
    EXPECT_FALSE(quant::constraintFor(v).isSatisfied(flat));
  }
  EXPECT_TRUE(curvesMerge);
}

TEST(FlexibleSurfaces, CollapsedFeatureSurfaceIsFound) {
  const Built b = featureBox(2, 2, 2);
  const quant::CriticalEntities ce =
      quant::findCriticalEntities(b.tm, quant::SingularityMode::kFlexible);
  EXPECT_TRUE(quant::findCollapsedSurfaces(b.tm, ce, seamless(b.tm)).empty());
  // Zero extent along x: the faces y = 0, y = 2, z = 0, z = 2 lose their area.
  const quant::Quantization q = collapse(b.tm, 0, [](const core::Vec3Q&) { return true; });
  const auto found = quant::findCollapsedSurfaces(b.tm, ce, q);
  EXPECT_EQ(found.size(), 4u);  // one side of the largest patch of each of the four faces
  for (const auto& v : found) {
    for (ArcId a : v.zeroArcs) EXPECT_EQ(placeOf(b.tm, a).axis, 0);
    EXPECT_FALSE(quant::constraintFor(v).isSatisfied(q));
  }
}

Built prism(int valence) {
  generate::PrismOptions p;
  p.valence = valence;
  p.withWalls = true;
  p.withFeatures = true;
  return build(generate::singularPrism(p));
}

TEST(FlexiblePadding, PaddedKeepsTheSingularityInsideFlexibleMayMergeIt) {
  const Built b = prism(3);
  quant::QuantizeOptions o;
  o.targetHexes = 0.01;  // coarse enough that collapsing the sectors pays off
  o.mode = quant::SingularityMode::kFlexible;
  const quant::QuantizationResult flex = quant::quantize(b.map, b.tm, o);
  o.mode = quant::SingularityMode::kPadded;
  const quant::QuantizationResult pad = quant::quantize(b.map, b.tm, o);
  // Flexible: the valence-3 curve may go to the boundary; a triangular prism then fits in one
  // hex (the paper's s02c_prism). Padded keeps it inside: every sector keeps its block.
  EXPECT_EQ(flex.hexes, 1);
  EXPECT_EQ(pad.hexes, 3);
  EXPECT_FALSE(
      quant::findPaddingViolations(b.tm, quant::IntegerGridGraph(b.tm, flex.q, 2)).empty());
  EXPECT_TRUE(quant::findPaddingViolations(b.tm, quant::IntegerGridGraph(b.tm, pad.q, 2)).empty());
  for (quant::SingularityMode mode :
       {quant::SingularityMode::kFlexible, quant::SingularityMode::kPadded}) {
    hex::VerifyOptions vo;
    vo.mode = mode;
    const auto& q = mode == quant::SingularityMode::kFlexible ? flex.q : pad.q;
    const hex::HexVerification v = hex::verifyQuantization(b.map, b.tm, q, vo);
    EXPECT_TRUE(v.ok()) << (v.problems.empty() ? "" : v.problems.front());
  }
  // The flexible result, checked as if padded, is rejected by the verifier too.
  hex::VerifyOptions padded;
  padded.mode = quant::SingularityMode::kPadded;
  EXPECT_FALSE(hex::verifyQuantization(b.map, b.tm, flex.q, padded).ok());
}

TEST(FlexiblePadding, AnInteriorCurveMayNotVanishIntoTheBoundary) {
  // The valence-3 prism's central curve runs from the bottom face to the top face: one chain
  // of interior singular arcs with both ends on the boundary.
  const Built b = prism(3);
  const std::vector<tmesh::ArcCurve> curves = tmesh::interiorSingularCurves(b.tm);
  ASSERT_EQ(curves.size(), 1u);
  const tmesh::ArcCurve& axis = curves.front();
  EXPECT_FALSE(axis.closed);
  for (core::NodeId n : {axis.nodes.front(), axis.nodes.back()})
    EXPECT_TRUE(b.tm.nodes[n].flags & tmesh::kNodeBoundary);
  EXPECT_TRUE(
      quant::findPaddingViolations(b.tm, quant::IntegerGridGraph(b.tm, seamless(b.tm), 2)).empty());
  // Zero height: the curve has no grid point left inside any arc, so only the whole-curve
  // rule sees that it has collapsed onto a boundary point.
  const quant::Quantization flat = collapse(b.tm, 2, [](const core::Vec3Q&) { return true; });
  const auto found = quant::findPaddingViolations(b.tm, quant::IntegerGridGraph(b.tm, flat, 2));
  std::vector<ArcId> axisArcs = axis.arcs;
  std::sort(axisArcs.begin(), axisArcs.end());
  bool collapsed = false;
  for (const auto& v : found) {
    EXPECT_FALSE(quant::constraintFor(v).isSatisfied(flat));
    if (v.zeroArcs == axisArcs) collapsed = true;
  }
  EXPECT_TRUE(collapsed);
}

TEST(FlexibleVertexRule, CornerCountsFollowTheSolidAngle) {
  // (The firing case — an interior singular node dragged onto a flat face, the one-hex
  // tetrahedron — is a data test: tests/data/test_samples_flexible.cpp.)
  const Built b = prism(5);
  const quant::ObjectAngles angles = quant::computeObjectAngles(b.map, b.tm);
  EXPECT_TRUE(
      quant::findVertexViolations(b.tm, quant::IntegerGridGraph(b.tm, seamless(b.tm), 2), angles)
          .empty());
  // Interior vertices need at least 3 corners, flat boundary points 2, 90° edges 1.
  EXPECT_EQ(quant::minimumHexCorners(4 * std::numbers::pi), 3);
  EXPECT_EQ(quant::minimumHexCorners(2 * std::numbers::pi), 2);
  EXPECT_EQ(quant::minimumHexCorners(2 * std::numbers::pi - 1e-3), 1);
  EXPECT_EQ(quant::minimumHexCorners(std::numbers::pi), 1);
}

}  // namespace

namespace {

// Geometry rules (issue #11): the edge demands follow the object's shape — 2π inside, π on a
// flat face, the crease angle on a box edge, 0 (no demand) on a curved face — and neither rule
// fires on the seamless lengths. (The firing cases, a singularity merged into a flat face or a
// straight feature edge, are data tests: tests/data/test_samples_geometry_rules.cpp.)
TEST(FlexibleGeometryRules, EdgeDemandsFollowTheShape) {
  EXPECT_EQ(quant::minimumHexesAroundEdge(2 * std::numbers::pi), 3);
  EXPECT_EQ(quant::minimumHexesAroundEdge(std::numbers::pi), 2);
  EXPECT_EQ(quant::minimumHexesAroundEdge(std::numbers::pi * 175 / 180), 2);
  EXPECT_EQ(quant::minimumHexesAroundEdge(std::numbers::pi * 3 / 2), 2);
  EXPECT_EQ(quant::minimumHexesAroundEdge(std::numbers::pi / 2), 1);
  EXPECT_EQ(quant::minimumHexesAroundEdge(0), 1);

  generate::BoxOptions bo;
  bo.nx = bo.ny = bo.nz = 2;
  bo.withWalls = true;
  bo.wallPlanesU = bo.wallPlanesV = bo.wallPlanesW = {1};
  const Built box = build(generate::box(bo));
  const quant::ObjectAngles a = quant::computeObjectAngles(box.map, box.tm);
  for (core::PatchId p : box.tm.patches.ids())
    EXPECT_DOUBLE_EQ(a.patchEdge[p],
                     box.tm.patches[p].isBoundary() ? std::numbers::pi : 2 * std::numbers::pi);
  for (core::ArcId e : box.tm.arcs.ids()) {
    const tmesh::Arc& arc = box.tm.arcs[e];
    const bool crease = arc.onBoundary && arc.patches.size() == 2;  // a box edge
    const double expected = !arc.onBoundary ? 2 * std::numbers::pi
                            : crease        ? std::numbers::pi / 2
                                            : std::numbers::pi;
    EXPECT_NEAR(a.arcEdge[e], expected, 1e-9);
  }
  const quant::IntegerGridGraph g(box.tm, seamless(box.tm), 2);
  EXPECT_TRUE(quant::findDihedralViolations(box.tm, g, a).empty());
  EXPECT_TRUE(quant::findStraightFeatureCorners(box.map, box.tm, g).empty());

  // The polar prism's outer faces are curved: no demand there.
  const Built p = prism(5);
  const quant::ObjectAngles pa = quant::computeObjectAngles(p.map, p.tm);
  std::size_t curved = 0;
  for (core::PatchId f : p.tm.patches.ids())
    if (p.tm.patches[f].isBoundary() && pa.patchEdge[f] == 0) ++curved;
  EXPECT_GT(curved, 0u);
  const quant::IntegerGridGraph pg(p.tm, seamless(p.tm), 2);
  EXPECT_TRUE(quant::findDihedralViolations(p.tm, pg, pa).empty());
  EXPECT_TRUE(quant::findStraightFeatureCorners(p.map, p.tm, pg).empty());
}

// Collapsing a whole slab of a box (every arc along x in x ∈ [1, 2]) merges its far face into
// the wall: the merged edges lie on box edges (90°) or flat faces with the two hexes beside
// them, so the one-slab box stays valid and the rule must not fire.
TEST(FlexibleGeometryRules, CollapsedSlabIsNoViolation) {
  generate::BoxOptions bo;
  bo.nx = bo.ny = 2;
  bo.withWalls = true;
  bo.wallPlanesU = bo.wallPlanesV = {1};
  const Built box = build(generate::box(bo));
  const quant::Quantization q =
      collapse(box.tm, 0, [](const core::Vec3Q& start) { return start[0] == core::Rational(1); });
  const quant::IntegerGridGraph g(box.tm, q, 2);
  const quant::ObjectAngles a = quant::computeObjectAngles(box.map, box.tm);
  EXPECT_TRUE(quant::findDihedralViolations(box.tm, g, a).empty());
}

}  // namespace

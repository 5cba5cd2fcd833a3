// Hex connectivity from a quantization and its independent verification.
#include <gtest/gtest.h>

#include <algorithm>

#include "built_tmesh.hpp"
#include "flexhex/analysis/map_analysis.hpp"
#include "flexhex/generate/shapes.hpp"
#include "flexhex/hex/verify.hpp"
#include "flexhex/quant/critical_entities.hpp"
#include "flexhex/quant/integer_grid_graph.hpp"
#include "flexhex/quant/structure_check.hpp"
#include "flexhex/tmesh/build_from_walls.hpp"
#include "synthetic_maps.hpp"

namespace {

using namespace flexhex;
using core::ArcId;
namespace syn = flexhex::synthetic;

using flexhex::testing::build;
using flexhex::testing::Built;

Built box(int nx, int ny, int nz, std::vector<int> planesU, std::vector<int> planesV = {},
          std::vector<int> planesW = {}) {
  generate::BoxOptions o;
  o.nx = nx;
  o.ny = ny;
  o.nz = nz;
  o.withWalls = true;
  o.wallPlanesU = std::move(planesU);
  o.wallPlanesV = std::move(planesV);
  o.wallPlanesW = std::move(planesW);
  return build(generate::box(o));
}

/// Seamless lengths as q (exact integers for these maps).
quant::Quantization seamless(const tmesh::TMesh& tm) {
  return flexhex::testing::seamlessLengths(tm);
}

/// For an arc along u: its u-start in the chart of its first block incidence; −1 otherwise.
long uStartAlongU(const tmesh::TMesh& tm, ArcId a) {
  for (const tmesh::Block& b : tm.blocks)
    for (const tmesh::BlockArc& ba : b.arcs)
      if (ba.arc == a) {
        if (ba.direction.axis() != core::Axis::kU) return -1;
        return b.nodes[ba.direction.isPositive() ? ba.from : ba.to].position[0].get_num().get_si();
      }
  return -1;
}

TEST(HexVerify, GridOfBoxesIsAValidHexMesh) {
  const Built b = box(2, 2, 2, {1}, {1}, {1});
  const quant::Quantization q = seamless(b.tm);
  const hex::HexConnectivity c = hex::buildHexConnectivity(b.tm, q);
  EXPECT_EQ(c.hexes.size(), 8u);
  EXPECT_EQ(c.numVertices, 27u);  // the 3×3×3 grid points, each exactly once
  const hex::HexVerification v = hex::verifyQuantization(b.map, b.tm, q);
  EXPECT_TRUE(v.ok()) << (v.problems.empty() ? "" : v.problems.front());
  EXPECT_EQ(v.boundaryEuler, std::vector<long>{2});
  EXPECT_EQ(v.volumeEuler, 1);
  // The 6 edges at the centre are the only interior edges; all regular.
  EXPECT_EQ(v.interiorValence, (std::map<int, std::size_t>{{4, 6}}));
  // Boundary: 12 box edges of 2 hex edges each are convex (valence 1), the rest flat.
  EXPECT_EQ(v.boundaryValence.at(1), 24u);
  // The 12 box edges are the singular curves (chains of 2, broken at the 8 corners).
  EXPECT_EQ(v.singularCurves, 12u);
  EXPECT_EQ(v.interiorSingularCurves, 0u);
}

TEST(HexVerify, ZeroBlockCollapsesExactly) {
  const Built b = box(3, 1, 1, {1, 2});
  quant::Quantization q = seamless(b.tm);
  for (ArcId a : b.tm.arcs.ids())
    if (uStartAlongU(b.tm, a) == 1) q[a] = 0;  // the middle block has width 0
  const hex::HexConnectivity c = hex::buildHexConnectivity(b.tm, q);
  EXPECT_EQ(c.hexes.size(), 2u);
  EXPECT_EQ(c.numVertices, 12u);  // a 2×1×1 grid of hexes
  const hex::HexVerification v = hex::verifyQuantization(b.map, b.tm, q);
  EXPECT_TRUE(v.ok()) << (v.problems.empty() ? "" : v.problems.front());
}

TEST(HexVerify, CollapsedDomainIsRejected) {
  const Built b = box(3, 1, 1, {1, 2});
  quant::Quantization q = seamless(b.tm);
  for (ArcId a : b.tm.arcs.ids())
    if (uStartAlongU(b.tm, a) >= 0) q[a] = 0;  // all of u: no volume left
  const hex::HexVerification v = hex::verifyQuantization(b.map, b.tm, q);
  EXPECT_FALSE(v.ok());
  EXPECT_EQ(v.hexes, 0u);
}

TEST(HexVerify, MergedParallelFeatureSurfacesAreRejected) {
  // Interior feature surfaces on the planes u = 1 and u = 2: collapsing the slab between them
  // makes two non-adjacent features share hex vertices.
  generate::BoxOptions o;
  o.nx = 3;
  o.withWalls = true;
  o.wallPlanesU = {1, 2};
  mesh::SeamlessMap map = generate::box(o);
  for (double c : {1.0, 2.0})
    for (core::FaceId f : syn::planeFaces(map.mesh, 0, c)) map.features.faces.push_back(f);
  syn::sortUnique(map.features.faces);
  const Built b = build(std::move(map));
  quant::Quantization q = seamless(b.tm);
  EXPECT_TRUE(hex::verifyQuantization(b.map, b.tm, q).ok());
  for (ArcId a : b.tm.arcs.ids())
    if (uStartAlongU(b.tm, a) == 1) q[a] = 0;
  const hex::HexVerification v = hex::verifyQuantization(b.map, b.tm, q);
  EXPECT_FALSE(v.ok());
  bool shareVertex = false;
  for (const std::string& p : v.problems)
    shareVertex = shareVertex || p.find("share hex vertex") != std::string::npos;
  EXPECT_TRUE(shareVertex);
  // The lazy loop's separation check agrees.
  const quant::CriticalEntities ce =
      quant::findCriticalEntities(b.tm, quant::SingularityMode::kFixed);
  EXPECT_FALSE(
      quant::findSeparationViolations(b.tm, ce, quant::IntegerGridGraph(b.tm, q, 2)).empty());
}

TEST(HexVerify, SingularPrismKeepsItsValence) {
  for (int k : {3, 5}) {
    generate::PrismOptions p;
    p.valence = k;
    p.withWalls = true;
    const Built b = build(generate::singularPrism(p));
    const quant::Quantization q = seamless(b.tm);
    const hex::HexVerification v = hex::verifyQuantization(b.map, b.tm, q);
    EXPECT_TRUE(v.ok()) << (v.problems.empty() ? "" : v.problems.front());
    // The central chain (height 2) becomes 2 interior hex edges of valence k.
    EXPECT_EQ(v.interiorValence.at(k), 2u) << "valence " << k;
    EXPECT_EQ(v.hexes, static_cast<std::size_t>(k * 2 * 2 * 2));
    // The seamless quantization keeps the singularity structure: the hex mesh has the input's
    // curves, counted the same way, one of them interior.
    EXPECT_EQ(v.interiorSingularCurves, 1u);
    EXPECT_EQ(v.singularCurves, b.analysis.singularities.curves.size());
  }
}

}  // namespace

namespace {

// A feature curve broken only where a non-feature singular edge touches it (seen on
// 2019_fandisk, docs/results/coarsest.md): in fixed mode the break node is a feature node and
// the two parts are two curves, each of length ≥ 1; in flexible and padded mode, where the
// touching singularity may move, they are one curve and the node lies inside it. Simulated on
// a feature box's edge through the node of a wall at u = 1.
TEST(CriticalEntities, SingularBreakJoinsTheCurveOnlyInFlexibleModes) {
  flexhex::testing::Built b = flexhex::testing::featureBox(2, 1, 1, {1});
  tmesh::TMesh& tm = b.tm;
  // A node inside a feature curve: two arcs of one curve meet there.
  core::NodeId middle;
  ArcId left, right;
  for (core::NodeId n : tm.nodes.ids()) {
    std::vector<ArcId> on;
    for (ArcId a : tm.nodes[n].arcs)
      if (tm.arcs[a].isFeature()) on.push_back(a);
    if (on.size() == 2 && tm.arcs[on[0]].featureCurve == tm.arcs[on[1]].featureCurve &&
        !(tm.nodes[n].flags & tmesh::kNodeFeature)) {
      middle = n;
      left = on[0];
      right = on[1];
      break;
    }
  }
  ASSERT_TRUE(left.isValid() && right.isValid());
  ASSERT_EQ(tm.arcs[left].featureCurve, tm.arcs[right].featureCurve);
  std::uint32_t unused = 0;
  for (const tmesh::Arc& a : tm.arcs)
    if (a.isFeature()) unused = std::max(unused, a.featureCurve.index() + 1);
  tm.arcs[right].featureCurve = core::FeatureCurveId(unused);
  tm.nodes[middle].flags |= tmesh::kNodeFeature | tmesh::kNodeSingularBreak;

  const quant::CriticalEntities fixed =
      quant::findCriticalEntities(tm, quant::SingularityMode::kFixed);
  EXPECT_NE(fixed.ownerOfArc[left], fixed.ownerOfArc[right]);
  ASSERT_NE(fixed.ownerOfNode[middle], quant::kNoEntity);
  EXPECT_EQ(fixed.entities[static_cast<std::size_t>(fixed.ownerOfNode[middle])].kind,
            quant::EntityKind::kFeatureNode);
  for (quant::SingularityMode mode :
       {quant::SingularityMode::kFlexible, quant::SingularityMode::kPadded}) {
    const quant::CriticalEntities ce = quant::findCriticalEntities(tm, mode);
    EXPECT_EQ(ce.ownerOfArc[left], ce.ownerOfArc[right]);
    EXPECT_EQ(ce.ownerOfNode[middle], ce.ownerOfArc[left]);
    EXPECT_EQ(ce.entities[static_cast<std::size_t>(ce.ownerOfArc[left])].kind,
              quant::EntityKind::kFeatureCurve);
    EXPECT_EQ(ce.entities.size() + 2, fixed.entities.size());  // no feature node, one curve
  }
}

}  // namespace

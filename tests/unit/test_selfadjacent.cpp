// A block glued to itself: a ring of 3 unit cells whose last face is identified with its
// first (a solid torus made of one box block). The T-mesh keys incidences by position, so
// the block simply meets the glued patch twice.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "flexhex/analysis/map_analysis.hpp"
#include "flexhex/core/error.hpp"
#include "flexhex/generate/shapes.hpp"
#include "flexhex/hex/verify.hpp"
#include "flexhex/mesh/components.hpp"
#include "flexhex/quant/quantize.hpp"
#include "flexhex/tmesh/build_from_walls.hpp"
#include "flexhex/tmesh/validate.hpp"

namespace {

using namespace flexhex;
using core::VertexId;

/// Box 3×1×1 with the vertices of x = 3 merged into those of x = 0; object space bent into a
/// ring, every tet keeping its box chart (so the glued faces carry the translation by 3).
mesh::SeamlessMap ring(bool withWall) {
  generate::BoxOptions o;
  o.nx = 3;
  const mesh::SeamlessMap box = generate::box(o);
  auto newId = [](const core::Vec3d& p) {
    const int i = static_cast<int>(std::lround(p[0])) % 3, j = static_cast<int>(std::lround(p[1])),
              k = static_cast<int>(std::lround(p[2]));
    return VertexId(static_cast<std::uint32_t>(i + 3 * (j + 2 * k)));
  };
  core::IdVector<VertexId, core::Vec3d> positions(12);
  for (VertexId v : box.mesh.vertices()) {
    const core::Vec3d& p = box.mesh.position(v);
    const double theta = -2 * std::numbers::pi * p[0] / 3, r = 3 + p[1];
    positions[newId(p)] = core::Vec3d(r * std::cos(theta), r * std::sin(theta), p[2]);
  }
  core::IdVector<core::TetId, mesh::TetVertices> tets;
  for (core::TetId t : box.mesh.tets()) {
    mesh::TetVertices tv;
    for (int c = 0; c < 4; ++c) tv[c] = newId(box.mesh.position(box.mesh.tetVertices(t)[c]));
    tets.push_back(tv);
  }
  mesh::SeamlessMap map;
  map.mesh = mesh::TetMesh(std::move(positions), std::move(tets));
  map.params = box.params;
  mesh::refreshDoubleParams(map);
  map.source = "test:ring";
  map.hasWallSection = true;
  for (core::FaceId f : map.mesh.faces()) {
    bool onGlue = true;
    for (VertexId v : map.mesh.faceVertices(f)) onGlue = onGlue && v.index() % 3 == 0;
    if (map.mesh.isBoundary(f) || (withWall && onGlue)) map.walls.push_back(f);
  }
  return map;
}

TEST(TMeshSelfAdjacent, RingOfOneBlockIsDetectedAndValid) {
  const mesh::SeamlessMap map = ring(true);
  // A solid torus: one boundary component of Euler characteristic 0.
  EXPECT_EQ(mesh::boundaryComponents(map.mesh).eulerCharacteristic, std::vector<long>{0});
  const analysis::MapAnalysis a = analysis::analyzeMap(map);
  // The glued faces carry a translation by ±3 along u, all others are identities.
  EXPECT_GT(a.transitions.numNonIdentity(), 0u);
  const tmesh::TMesh tm = tmesh::buildFromWalls(map, a);
  ASSERT_EQ(tm.blocks.size(), 1u);
  EXPECT_EQ(tm.diagnostics.selfAdjacentBlocks.size(), 1u);
  const tmesh::Block& block = tm.blocks[core::BlockId(0)];
  EXPECT_EQ(block.boxMax - block.boxMin, core::Vec3Q(3, 1, 1));
  // The glued patch has the block on both sides, at u = min and u = max.
  std::size_t selfPatches = 0;
  for (const tmesh::Patch& p : tm.patches) {
    if (p.isBoundary()) continue;
    ++selfPatches;
    EXPECT_EQ(p.blocks[0], p.blocks[1]);
    EXPECT_EQ(p.transition.rotation(), core::Rotation::identity());
    EXPECT_EQ(abs(p.transition.translation()[0]), 3);
    EXPECT_NE(block.patches[p.blockPatch[0]].side, block.patches[p.blockPatch[1]].side);
  }
  EXPECT_EQ(selfPatches, 1u);
  const tmesh::ValidationReport report = tmesh::validate(map, a, tm);
  EXPECT_TRUE(report.ok()) << (report.problems.empty() ? "" : report.problems.front());
}

TEST(TMeshSelfAdjacent, RingWithoutTheWallIsNotABox) {
  // Without a wall the block would have to wrap around: its chart is not transition-free.
  const mesh::SeamlessMap map = ring(false);
  const analysis::MapAnalysis a = analysis::analyzeMap(map);
  try {
    tmesh::buildFromWalls(map, a);
    FAIL() << "a ring without walls must be refused";
  } catch (const core::Error& e) {
    EXPECT_EQ(e.code(), core::ErrorCode::kUnsupported) << e.what();
  }
}

TEST(QuantSelfAdjacent, RingKeepsThreeHexesAroundIt) {
  const mesh::SeamlessMap map = ring(true);
  const analysis::MapAnalysis a = analysis::analyzeMap(map);
  const tmesh::TMesh tm = tmesh::buildFromWalls(map, a);
  for (quant::SingularityMode mode :
       {quant::SingularityMode::kFixed, quant::SingularityMode::kFlexible}) {
    quant::QuantizeOptions o;
    o.targetHexes = 1;
    o.mode = mode;
    const quant::QuantizationResult r = quant::quantize(map, tm, o);
    EXPECT_GE(r.hexes, 3);
    hex::VerifyOptions vo;
    vo.mode = mode;
    const hex::HexVerification v = hex::verifyQuantization(map, tm, r.q, vo);
    EXPECT_TRUE(v.ok()) << (v.problems.empty() ? "" : v.problems.front());
    EXPECT_EQ(v.volumeEuler, 0);  // still a solid torus
  }
  // One hex around the ring is degenerate and the verifier says so.
  quant::Quantization one(tm.arcs.size(), 1);
  EXPECT_FALSE(hex::verifyQuantization(map, tm, one).ok());
}

}  // namespace

// Tracing the motorcycle complex from scratch (trace/trace.hpp) on generated maps whose
// blocks are known in advance; every result goes through the T-mesh builder and validate().
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "flexhex/analysis/map_analysis.hpp"
#include "flexhex/core/error.hpp"
#include "flexhex/generate/quad_layout.hpp"
#include "flexhex/generate/shapes.hpp"
#include "flexhex/io/hexex_reader.hpp"
#include "flexhex/io/hexex_writer.hpp"
#include "flexhex/tmesh/build_from_walls.hpp"
#include "flexhex/tmesh/validate.hpp"
#include "flexhex/trace/trace.hpp"

namespace {

using namespace flexhex;

struct Traced {
  trace::TraceResult result;
  tmesh::TMesh tm;
  tmesh::ValidationReport validation;
};

/// Traces `map`, then builds and validates the T-mesh of the traced walls.
Traced traceAndBuild(const mesh::SeamlessMap& map) {
  const analysis::MapAnalysis a = analysis::analyzeMap(map);
  Traced t{trace::traceMotorcycleComplex(map, a), {}, {}};
  const analysis::MapAnalysis refined = analysis::analyzeMap(t.result.map);
  t.tm = tmesh::buildFromWalls(t.result.map, refined);
  t.validation = tmesh::validate(t.result.map, refined, t.tm);
  return t;
}

mesh::SeamlessMap prism(int valence, bool features) {
  generate::PrismOptions o;
  o.valence = valence;
  o.withFeatures = features;
  return generate::singularPrism(o);
}

TEST(Trace, BoxNeedsNoWallsBeyondItsBoundary) {
  generate::BoxOptions o;
  o.nx = 3;
  o.ny = 2;
  o.nz = 2;
  const mesh::SeamlessMap box = generate::box(o);
  const Traced t = traceAndBuild(box);
  EXPECT_TRUE(t.validation.ok());
  EXPECT_EQ(t.tm.blocks.size(), 1u);
  EXPECT_EQ(t.result.report.blocks, 1u);
  // Convex boundary edges spawn no interior wall: nothing is split.
  EXPECT_EQ(t.result.report.refinedTets, box.mesh.numTets());
  EXPECT_EQ(t.result.report.toroidalCuts, 0u);
}

TEST(Trace, SingularEdgeSpawnsOneWallPerSector) {
  // Around an interior edge of valence k the traced walls are the k sector sides: k blocks.
  for (int k : {3, 5, 6}) {
    SCOPED_TRACE(k);
    const Traced t = traceAndBuild(prism(k, false));
    EXPECT_TRUE(t.validation.ok())
        << (t.validation.problems.empty() ? "" : t.validation.problems[0]);
    EXPECT_EQ(t.tm.blocks.size(), static_cast<std::size_t>(k));
  }
  // Valence 4 is regular: one block.
  EXPECT_EQ(traceAndBuild(prism(4, false)).tm.blocks.size(), 1u);
}

TEST(Trace, WallsPassThroughTheSingularNodes) {
  // The central singular edge ends on the top and bottom faces in singular nodes; all k walls
  // through the edge pass through them, so each node joins the central arc and the k arcs where
  // the walls meet the face (a wall that stopped short would leave fewer, or an L-junction).
  for (int k : {3, 5}) {
    SCOPED_TRACE(k);
    const Traced t = traceAndBuild(prism(k, false));
    ASSERT_TRUE(t.validation.ok());
    std::size_t singularBoundaryNodes = 0;
    for (const tmesh::Node& n : t.tm.nodes) {
      if (!(n.flags & tmesh::kNodeSingular) || !(n.flags & tmesh::kNodeBoundary)) continue;
      std::size_t central = 0, onFace = 0;
      for (core::ArcId a : n.arcs)
        (t.tm.arcs[a].isSingular() && !t.tm.arcs[a].onBoundary ? central : onFace)++;
      if (central == 0) continue;  // an outer corner edge's end
      ++singularBoundaryNodes;
      EXPECT_EQ(central, 1u);
      EXPECT_EQ(onFace, static_cast<std::size_t>(k));
    }
    EXPECT_EQ(singularBoundaryNodes, 2u);
  }
}

TEST(Trace, WallsMeetWallsBetweenTwoSingularEdges) {
  // A triangle and a pentagon glued along an edge: two interior singular edges whose walls
  // run into each other (the motorcycle rule decides which one stops).
  generate::ExtrusionOptions e;
  e.side = 2;
  const mesh::SeamlessMap pair = generate::extrudeQuadLayout(generate::singularPairLayout(3, 5), e);
  const Traced t = traceAndBuild(pair);
  EXPECT_TRUE(t.validation.ok()) << (t.validation.problems.empty() ? "" : t.validation.problems[0]);
  EXPECT_GT(t.result.report.frontsStopped, 0u);
  // The 3 + 5 quads of the layout, except that the walls of the two centres meet at the glued
  // edge's midpoint and nothing cuts along the glued edge: the two triangle quads beside it
  // each form one box with the pentagon quad across it. 8 − 2 = 6 blocks.
  EXPECT_EQ(t.tm.blocks.size(), 6u);
}

TEST(Trace, FeaturesBecomeWallsAndRoundTripThroughTheFile) {
  const mesh::SeamlessMap in = prism(5, true);
  const Traced t = traceAndBuild(in);
  ASSERT_TRUE(t.validation.ok());
  // Explicit features are carried to the refined mesh: the corner vertices keep their ids.
  EXPECT_EQ(t.result.map.features.vertices, in.features.vertices);
  EXPECT_GE(t.result.map.features.edges.size(), in.features.edges.size());
  EXPECT_GE(t.result.map.features.faces.size(), in.features.faces.size());
  ASSERT_EQ(t.result.map.wallDistances.size(), t.result.map.walls.size());
  // Written and read back, the walls give the same T-mesh.
  const mesh::SeamlessMap back = io::parseHexex(io::formatHexex(t.result.map), "traced");
  EXPECT_EQ(back.walls, t.result.map.walls);
  const tmesh::TMesh tm = tmesh::buildFromWalls(back, analysis::analyzeMap(back));
  EXPECT_EQ(tm.blocks.size(), t.tm.blocks.size());
}

/// A box of n×1×1 cells bent into a ring, its two end faces glued: one chart per tet, the
/// seam a pure translation by n along u. One singularity-free block that is toroidal.
mesh::SeamlessMap ring(int n) {
  generate::BoxOptions o;
  o.nx = n;
  const mesh::SeamlessMap box = generate::box(o);
  const auto glued = [&](core::VertexId v) {
    const std::uint32_t i = v.index() % static_cast<std::uint32_t>(n + 1);
    return i == static_cast<std::uint32_t>(n)
               ? core::VertexId(v.index() - static_cast<std::uint32_t>(n))
               : v;
  };
  core::IdVector<core::VertexId, core::Vec3d> positions;
  for (core::VertexId v : box.mesh.vertices()) {
    const core::Vec3d p = box.mesh.position(v);
    const double angle = 2 * std::numbers::pi * p[0] / n, radius = 4 + p[1];
    positions.push_back(core::Vec3d(radius * std::cos(angle), radius * std::sin(angle), p[2]));
  }
  core::IdVector<core::TetId, mesh::TetVertices> tets;
  for (core::TetId t : box.mesh.tets()) {
    mesh::TetVertices tv = box.mesh.tetVertices(t);
    for (auto& v : tv) v = glued(v);
    tets.push_back(tv);
  }
  mesh::SeamlessMap out;
  out.mesh = mesh::TetMesh(std::move(positions), std::move(tets));
  out.params = box.params;
  mesh::refreshDoubleParams(out);
  out.source = "generated:ring";
  return out;
}

TEST(Trace, ToroidalBlockIsSplitByAnExtraWall) {
  const mesh::SeamlessMap r = ring(8);
  // Without tracing, the one block cannot be charted.
  mesh::SeamlessMap walled = r;
  walled.hasWallSection = true;
  EXPECT_THROW(tmesh::buildFromWalls(walled, analysis::analyzeMap(walled)), core::Error);
  const Traced t = traceAndBuild(r);
  EXPECT_TRUE(t.validation.ok()) << (t.validation.problems.empty() ? "" : t.validation.problems[0]);
  EXPECT_EQ(t.result.report.toroidalCuts, 1u);
  EXPECT_EQ(t.tm.blocks.size(), 1u);
}

TEST(Trace, RefusesAnInexactMap) {
  mesh::SeamlessMap m = prism(3, false);
  m.params.set(core::TetId(0), 0, 0,
               m.params.value(core::TetId(0), 0, 0) + core::Rational(1, 1000));
  analysis::AnalysisOptions o;
  o.transitions.tolerance = 1.0;
  o.requireAligned = false;
  const analysis::MapAnalysis a = analysis::analyzeMap(m, o);
  EXPECT_THROW(trace::traceMotorcycleComplex(m, a), core::Error);
}

}  // namespace

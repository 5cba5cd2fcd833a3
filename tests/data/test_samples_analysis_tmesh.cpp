// Every sample through reading, analysis and T-mesh construction, with invariants asserted.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "flexhex/analysis/map_analysis.hpp"
#include "flexhex/io/hexex_reader.hpp"
#include "flexhex/mesh/components.hpp"
#include "flexhex/tmesh/build_from_walls.hpp"
#include "flexhex/tmesh/validate.hpp"
#include "sample_files.hpp"

namespace {

using namespace flexhex;
using mesh::TetMesh;

class SampleTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (!testdata::haveSamples()) GTEST_SKIP() << "no shared data at " << testdata::dataDir();
  }
};

/// Transitions are exact: mapping tet A's corner parameters of a shared face through the
/// stored transition gives tet B's, and the two directions are inverse.
void expectTransitionsExact(const mesh::SeamlessMap& map, const analysis::FaceTransitions& tr) {
  const TetMesh& mesh = map.mesh;
  std::size_t checked = 0;
  for (core::FaceId f : mesh.faces()) {
    if (mesh.isBoundary(f)) continue;
    const auto& hf = mesh.faceHalfFaces(f);
    const core::TetId a = TetMesh::tetOf(hf[0]), b = TetMesh::tetOf(hf[1]);
    for (core::VertexId v : mesh.faceVertices(f)) {
      ASSERT_EQ(tr.across(hf[0]).apply(map.param(a, v)), map.param(b, v));
      ASSERT_EQ(tr.across(hf[1]).apply(map.param(b, v)), map.param(a, v));
    }
    ASSERT_TRUE(tr.across(hf[0]).then(tr.across(hf[1])).isIdentity());
    ++checked;
  }
  EXPECT_GT(checked, 0u);
}

/// Feature curves partition the feature edges into chains whose inner vertices are not break
/// points; surfaces partition the feature faces.
void expectFeatureGrouping(const mesh::SeamlessMap& map, const analysis::Features& feat) {
  const TetMesh& mesh = map.mesh;
  std::set<core::EdgeId> covered;
  for (const analysis::FeatureCurve& c : feat.curves) {
    ASSERT_FALSE(c.edges.empty());
    ASSERT_EQ(c.vertices.size(), c.edges.size() + 1);
    for (std::size_t k = 0; k < c.edges.size(); ++k) {
      const core::EdgeId e = c.edges[k];
      EXPECT_TRUE(feat.isFeature(e));
      EXPECT_TRUE(covered.insert(e).second) << "edge in two curves";
      const auto& ev = mesh.edgeVertices(e);
      const std::set<core::VertexId> ends{c.vertices[k], c.vertices[k + 1]};
      EXPECT_EQ(ends, (std::set<core::VertexId>{ev[0], ev[1]}));
      if (k > 0) {
        EXPECT_FALSE(feat.isCurveBreak[c.vertices[k]]) << "curve runs through a break point";
      }
    }
    if (c.closed) {
      EXPECT_EQ(c.vertices.front(), c.vertices.back());
    } else {
      EXPECT_TRUE(feat.isCurveBreak[c.vertices.front()]);
      EXPECT_TRUE(feat.isCurveBreak[c.vertices.back()]);
    }
  }
  EXPECT_EQ(covered.size(), feat.edges.size());
  std::size_t faces = 0;
  for (core::FeatureSurfaceId s : feat.surfaces.ids()) {
    for (core::FaceId f : feat.surfaces[s].faces) {
      EXPECT_EQ(feat.surfaceOfFace[f], s);
      ++faces;
    }
  }
  EXPECT_EQ(faces, feat.faces.size());
}

TEST_P(SampleTest, AnalysisAndTMeshInvariants) {
  const auto path = testdata::dataDir() / "samples" / GetParam();
  const mesh::SeamlessMap map = io::readHexex(path);
  const analysis::MapAnalysis a = analysis::analyzeMap(map);  // throws if not seamless/aligned

  expectTransitionsExact(map, a.transitions);
  EXPECT_TRUE(a.singularities.unaligned.empty());
  EXPECT_TRUE(a.singularities.holonomyMismatch.empty());
  for (core::EdgeId e : a.singularities.edges) {
    EXPECT_TRUE(analysis::edgeDirection(map, e, map.mesh.edgeFan(e).front()).has_value());
    if (!map.mesh.isBoundary(e)) {
      // Interior singular edges: the holonomy fixes the edge's axis.
      const auto dir = analysis::edgeDirection(map, e, map.mesh.edgeFan(e).front());
      EXPECT_TRUE(analysis::edgeHolonomy(map, a.transitions, e)
                      .rotation()
                      .quarterTurnsAbout(*dir)
                      .has_value());
    }
  }
  expectFeatureGrouping(map, a.features);

  const tmesh::TMesh tm = tmesh::buildFromWalls(map, a);
  const tmesh::ValidationReport report = tmesh::validate(map, a, tm);
  EXPECT_TRUE(report.ok()) << report.problems.front();

  // Blocks are exactly the tet components separated by walls.
  core::IdVector<core::FaceId, std::uint8_t> isWall(map.mesh.numFaces(), 0);
  for (core::FaceId f : map.walls) isWall[f] = 1;
  EXPECT_EQ(tm.blocks.size(), mesh::tetComponents(map.mesh, isWall).count);
  EXPECT_TRUE(tm.diagnostics.toroidalBlocks.empty());
}

INSTANTIATE_TEST_SUITE_P(Samples, SampleTest, ::testing::ValuesIn(testdata::sampleNames()),
                         [](const auto& param) { return testdata::testName(param.param); });

/// Counts the reference implementation (MC3D) reports for five samples (issue #3).
TEST(TMeshReferenceCounts, MatchReferenceImplementation) {
  if (!testdata::haveSamples()) GTEST_SKIP() << "no shared data";
  const std::map<std::string, std::array<std::size_t, 4>> expected{
      {"hexme/s01c_cube.hexex", {8, 12, 6, 1}},
      {"hexme/s02c_prism.hexex", {14, 25, 15, 3}},
      {"hexme/s04c_tetrahedron.hexex", {15, 28, 18, 4}},
      {"hexme/n04c_transition_prism.hexex", {24, 46, 29, 6}},
      {"hexme/n09c_pyramid.hexex", {81, 175, 121, 26}},
  };
  for (const auto& [file, counts] : expected) {
    const mesh::SeamlessMap map = io::readHexex(testdata::dataDir() / "samples" / file);
    const analysis::MapAnalysis a = analysis::analyzeMap(map);
    const tmesh::TMesh tm = tmesh::buildFromWalls(map, a);
    EXPECT_EQ(tm.nodes.size(), counts[0]) << file;
    EXPECT_EQ(tm.arcs.size(), counts[1]) << file;
    EXPECT_EQ(tm.patches.size(), counts[2]) << file;
    EXPECT_EQ(tm.blocks.size(), counts[3]) << file;
  }
}

}  // namespace

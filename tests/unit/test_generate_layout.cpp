// Extruded quad layouts (generate/quad_layout.hpp): exact seamlessness, the singular edges the
// layout implies, one block per quad, and clear errors for broken layouts.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "flexhex/analysis/map_analysis.hpp"
#include "flexhex/core/error.hpp"
#include "flexhex/generate/quad_layout.hpp"
#include "flexhex/io/hexex_reader.hpp"
#include "flexhex/io/hexex_writer.hpp"
#include "flexhex/tmesh/build_from_walls.hpp"
#include "flexhex/tmesh/validate.hpp"

namespace {

using namespace flexhex;
using generate::ExtrusionOptions;
using generate::QuadLayout;

/// Interior and boundary singular edge counts by index, from the analysis.
struct IndexCounts {
  std::map<int, int> interior, boundary;
};

IndexCounts countIndices(const mesh::SeamlessMap& map, const analysis::MapAnalysis& a) {
  IndexCounts c;
  for (core::EdgeId e : a.singularities.edges) {
    auto& m = map.mesh.isBoundary(e) ? c.boundary : c.interior;
    ++m[a.singularities.index[e]];
  }
  return c;
}

ExtrusionOptions walled(int side, int height, int subdivision) {
  ExtrusionOptions o;
  o.side = side;
  o.height = height;
  o.subdivision = subdivision;
  o.withWalls = true;
  o.withFeatures = true;
  return o;
}

TEST(GenerateLayout, PairOfValenceThreeAndFiveIsExactlySeamless) {
  const QuadLayout layout = generate::singularPairLayout(3, 5);
  EXPECT_EQ(layout.quads.size(), 8u);  // 3 + 5 quads
  const mesh::SeamlessMap map = generate::extrudeQuadLayout(layout, walled(2, 3, 1));
  // 8 quads of 2×2 cells, 3 layers, 6 tets per cell.
  EXPECT_EQ(map.mesh.numTets(), 8u * 4u * 3u * 6u);
  const analysis::MapAnalysis a = analysis::analyzeMap(map);  // throws if not exactly seamless
  EXPECT_GT(a.transitions.numNonIdentity(), 0u);
  const IndexCounts c = countIndices(map, a);
  // The two polygon centres: one vertical chain of 3 tet edges each.
  EXPECT_EQ(c.interior, (std::map<int, int>{{-1, 3}, {+1, 3}}));
  // Boundary: the 4 corner chains (3 edges each) and the top and bottom rims (2 rims × 6
  // polygon sides × 2 layout edges × 2 tet edges); no 270° edges.
  EXPECT_EQ(c.boundary, (std::map<int, int>{{-1, 4 * 3 + 2 * 6 * 2 * 2}}));
  core::Rational volume6(0);
  for (core::TetId t : map.mesh.tets()) volume6 += mesh::parametricVolume6(map, t);
  EXPECT_EQ(volume6, core::Rational(6 * 8 * 4 * 3));  // 8 quads of area 4, height 3
}

TEST(GenerateLayout, WallsCutOneBlockPerQuadAndTheTMeshValidates) {
  for (auto [a, b] : {std::pair{3, 5}, std::pair{3, 3}, std::pair{5, 5}, std::pair{4, 6}}) {
    const mesh::SeamlessMap map =
        generate::extrudeQuadLayout(generate::singularPairLayout(a, b), walled(1, 2, 2));
    const analysis::MapAnalysis an = analysis::analyzeMap(map);
    const tmesh::TMesh tm = tmesh::buildFromWalls(map, an);
    const tmesh::ValidationReport report = tmesh::validate(map, an, tm);
    EXPECT_TRUE(report.ok()) << a << "-" << b << ": "
                             << (report.problems.empty() ? "" : report.problems.front());
    EXPECT_EQ(tm.blocks.size(), static_cast<std::size_t>(a + b));
    int interiorMinus = 0, interiorPlus = 0;
    for (const tmesh::Arc& arc : tm.arcs) {
      if (arc.onBoundary) continue;
      if (arc.singularIndex < 0) interiorMinus -= arc.singularIndex;
      if (arc.singularIndex > 0) interiorPlus += arc.singularIndex;
    }
    EXPECT_EQ(interiorMinus - interiorPlus, (4 - a) + (4 - b)) << a << "-" << b;
  }
}

TEST(GenerateLayout, RoundTripsThroughTheHexexFormat) {
  const mesh::SeamlessMap map =
      generate::extrudeQuadLayout(generate::singularPairLayout(3, 3), walled(1, 1, 1));
  const mesh::SeamlessMap back = io::parseHexex(io::formatHexex(map), "pair.hexex");
  EXPECT_EQ(back.mesh.numTets(), map.mesh.numTets());
  EXPECT_EQ(back.params, map.params);
  EXPECT_EQ(back.walls, map.walls);
  EXPECT_EQ(back.features.edges, map.features.edges);
}

void expectInvalid(const QuadLayout& layout, const std::string& what) {
  try {
    (void)generate::extrudeQuadLayout(layout, ExtrusionOptions{});
    ADD_FAILURE() << "accepted a layout with " << what;
  } catch (const core::Error& e) {
    EXPECT_EQ(e.code(), core::ErrorCode::kInvalidArgument) << what;
  }
}

TEST(GenerateLayout, RejectsBrokenLayouts) {
  QuadLayout square;
  square.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {2, 0}, {2, 1}};
  square.quads = {{0, 1, 2, 3}};
  EXPECT_NO_THROW((void)generate::extrudeQuadLayout(square, ExtrusionOptions{}));

  QuadLayout clockwise = square;
  clockwise.quads = {{0, 3, 2, 1}};
  expectInvalid(clockwise, "a clockwise quad");
  QuadLayout missing = square;
  missing.quads = {{0, 1, 2, 9}};
  expectInvalid(missing, "a missing point");
  QuadLayout repeated = square;
  repeated.quads = {{0, 1, 1, 3}};
  expectInvalid(repeated, "a repeated point");
  QuadLayout overlapping = square;  // the second quad uses edge 1→2 in the same direction
  overlapping.points.push_back({2, 2});
  overlapping.quads = {{0, 1, 2, 3}, {1, 2, 6, 4}};
  expectInvalid(overlapping, "an inconsistently oriented edge");
  QuadLayout nonConvex = square;
  nonConvex.points[2] = {0.2, 0.2};
  expectInvalid(nonConvex, "a non-convex quad");
  QuadLayout empty;
  expectInvalid(empty, "no quads");
  QuadLayout nan = square;
  nan.points[0] = {std::nan(""), 0};
  expectInvalid(nan, "a NaN point");

  ExtrusionOptions zero;
  zero.height = 0;
  EXPECT_THROW((void)generate::extrudeQuadLayout(square, zero), core::Error);
  EXPECT_THROW((void)generate::singularPairLayout(2, 5), core::Error);
  EXPECT_THROW((void)generate::singularPairLayout(3, 7), core::Error);
}

}  // namespace

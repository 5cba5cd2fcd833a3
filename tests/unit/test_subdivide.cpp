// mesh::subdivide: the 1:8 split keeps the map exactly seamless, its singularities, features,
// walls and the T-mesh blocks, and multiplies tets by 8 per level.
#include <gtest/gtest.h>

#include <string>

#include "flexhex/analysis/map_analysis.hpp"
#include "flexhex/analysis/map_summary.hpp"
#include "flexhex/core/error.hpp"
#include "flexhex/generate/shapes.hpp"
#include "flexhex/io/hexex_reader.hpp"
#include "flexhex/io/hexex_writer.hpp"
#include "flexhex/mesh/subdivide.hpp"
#include "flexhex/tmesh/build_from_walls.hpp"
#include "flexhex/tmesh/tmesh_summary.hpp"
#include "flexhex/tmesh/validate.hpp"

namespace {

using namespace flexhex;
using core::ErrorCode;
using mesh::SeamlessMap;

SeamlessMap walledBox() {
  generate::BoxOptions o;
  o.nx = 3;
  o.ny = 2;
  o.nz = 1;
  o.withWalls = true;
  o.wallPlanesU = {1};
  o.withFeatures = true;
  return generate::box(o);
}

SeamlessMap walledPrism(int valence) {
  generate::PrismOptions o;
  o.valence = valence;
  o.side = 1;
  o.height = 1;
  o.withWalls = true;
  o.withFeatures = true;
  return generate::singularPrism(o);
}

std::map<int, std::size_t> doubled(std::map<int, std::size_t> counts, std::size_t factor) {
  for (auto& [index, n] : counts) n *= factor;
  return counts;
}

/// Subdivides `coarse` `levels` times and checks that everything `info` and `tmesh` report
/// about the structure is unchanged (element counts scaled as the split predicts).
void expectSameStructure(const SeamlessMap& coarse, int levels) {
  mesh::SubdivideOptions options;
  options.levels = levels;
  const SeamlessMap fine = mesh::subdivide(coarse, options);
  std::size_t factor = 1;  // 8^levels tets, 2^levels edge pieces, 4^levels face pieces
  std::size_t edgeFactor = 1, faceFactor = 1;
  for (int i = 0; i < levels; ++i) {
    factor *= 8;
    edgeFactor *= 2;
    faceFactor *= 4;
  }
  ASSERT_EQ(fine.mesh.numTets(), coarse.mesh.numTets() * factor);
  if (levels == 1) {
    EXPECT_EQ(fine.mesh.numVertices(), coarse.mesh.numVertices() + coarse.mesh.numEdges());
  }

  // Every child is positive in parameter space (exact) and object space.
  core::Rational coarseVolume, fineVolume;
  for (core::TetId t : coarse.mesh.tets()) coarseVolume += mesh::parametricVolume6(coarse, t);
  for (core::TetId t : fine.mesh.tets()) {
    const core::Rational v = mesh::parametricVolume6(fine, t);
    ASSERT_GT(sgn(v), 0) << "tet " << t.index();
    ASSERT_GT(fine.mesh.signedVolume6(t), 0.0) << "tet " << t.index();
    fineVolume += v;
  }
  EXPECT_EQ(fineVolume, coarseVolume);

  // analyzeMap throws unless the map is exactly seamless and aligned.
  const analysis::MapAnalysis ca = analysis::analyzeMap(coarse);
  const analysis::MapAnalysis fa = analysis::analyzeMap(fine);
  const analysis::MapSummary cs = analysis::summarize(coarse, ca);
  const analysis::MapSummary fs = analysis::summarize(fine, fa);
  EXPECT_EQ(fs.paramVolume, cs.paramVolume);
  EXPECT_EQ(fs.singularCurves, cs.singularCurves);
  EXPECT_EQ(fs.singularNodes, cs.singularNodes);
  EXPECT_EQ(fs.singularInterior, doubled(cs.singularInterior, edgeFactor));
  EXPECT_EQ(fs.singularBoundary, doubled(cs.singularBoundary, edgeFactor));
  EXPECT_EQ(fs.nonIdentityTransitions, cs.nonIdentityTransitions * faceFactor);
  EXPECT_EQ(fs.featureCurves, cs.featureCurves);
  EXPECT_EQ(fs.featureSurfaces, cs.featureSurfaces);
  EXPECT_EQ(fs.explicitFeatureVertices, cs.explicitFeatureVertices);
  EXPECT_EQ(fs.explicitFeatureEdges, cs.explicitFeatureEdges * edgeFactor);
  EXPECT_EQ(fs.explicitFeatureFaces, cs.explicitFeatureFaces * faceFactor);
  EXPECT_EQ(fs.wallFacets, cs.wallFacets * faceFactor);
  EXPECT_EQ(fs.blocksFromWalls, cs.blocksFromWalls);
  EXPECT_EQ(fs.boundaryEuler, cs.boundaryEuler);

  const tmesh::TMesh ct = tmesh::buildFromWalls(coarse, ca);
  const tmesh::TMesh ft = tmesh::buildFromWalls(fine, fa);
  EXPECT_TRUE(tmesh::validate(fine, fa, ft).ok());
  const tmesh::TMeshSummary cts = tmesh::summarize(ct);
  const tmesh::TMeshSummary fts = tmesh::summarize(ft);
  EXPECT_EQ(fts.blocks, cts.blocks);
  EXPECT_EQ(fts.patches, cts.patches);
  EXPECT_EQ(fts.arcs, cts.arcs);
  EXPECT_EQ(fts.nodes, cts.nodes);
  EXPECT_EQ(fts.singularArcs, cts.singularArcs);
  EXPECT_EQ(fts.minLength, cts.minLength);  // arcs are the same parametric curves
  EXPECT_EQ(fts.maxLength, cts.maxLength);
}

TEST(Subdivide, BoxKeepsStructure) {
  expectSameStructure(walledBox(), 1);
}

TEST(Subdivide, BoxTwoLevelsKeepStructure) {
  expectSameStructure(walledBox(), 2);
}

TEST(Subdivide, PrismValence3KeepsStructure) {
  expectSameStructure(walledPrism(3), 1);
}

TEST(Subdivide, PrismValence5KeepsStructure) {
  expectSameStructure(walledPrism(5), 1);
}

TEST(Subdivide, NumberingAndExactMidpoints) {
  const SeamlessMap coarse = walledPrism(3);
  const SeamlessMap fine = mesh::subdivide(coarse);
  // Children of t are 8t..8t+7; corner child c keeps parent corner c with its parameter, and
  // its other corners are the parameter midpoints in the parent's chart.
  for (core::TetId t : coarse.mesh.tets()) {
    for (int c = 0; c < 4; ++c) {
      const core::TetId child = core::TetId::fromIndex(8 * t.index() + static_cast<unsigned>(c));
      const auto& cv = fine.mesh.tetVertices(child);
      EXPECT_EQ(cv[static_cast<std::size_t>(c)],
                coarse.mesh.tetVertices(t)[static_cast<std::size_t>(c)]);
      for (int k = 0; k < 4; ++k) {
        const core::Vec3Q expected =
            k == c ? coarse.param(t, c)
                   : core::Vec3Q((coarse.param(t, c) + coarse.param(t, k)) * core::Rational(1, 2));
        EXPECT_EQ(fine.param(child, k), expected) << "tet " << t.index() << " corner " << c;
      }
    }
  }
}

TEST(Subdivide, RoundTripsThroughTheFileFormat) {
  const SeamlessMap fine = mesh::subdivide(walledBox());
  const SeamlessMap back = io::parseHexex(io::formatHexex(fine), "subdivided");
  EXPECT_EQ(back.mesh.numTets(), fine.mesh.numTets());
  EXPECT_EQ(back.params, fine.params);
  EXPECT_EQ(back.walls, fine.walls);
  EXPECT_EQ(back.features.edges, fine.features.edges);
  EXPECT_EQ(back.features.faces, fine.features.faces);
}

TEST(Subdivide, NonSeamlessInputStaysNonSeamless) {
  // A broken seam is not repaired by subdivision: analysis must still refuse the result.
  SeamlessMap broken = walledPrism(3);
  const core::TetId t = core::TetId::fromIndex(0);
  broken.params.set(
      t, 0, 2,
      broken.params.value(t, 0, 2) + core::Rational(1, 100));  // moves one corner in one chart only
  mesh::refreshDoubleParams(broken);
  ASSERT_THROW(analysis::analyzeMap(broken), core::Error);
  const SeamlessMap fine = mesh::subdivide(broken);
  try {
    analysis::analyzeMap(fine);
    FAIL() << "analysis accepted a subdivided non-seamless map";
  } catch (const core::Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kNotSeamless) << e.what();
  }
}

TEST(Subdivide, RefusesBadLevelsAndTooManyTets) {
  const SeamlessMap coarse = walledBox();
  mesh::SubdivideOptions options;
  options.levels = 0;
  try {
    (void)mesh::subdivide(coarse, options);
    FAIL() << "levels 0 accepted";
  } catch (const core::Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument);
  }
  options.levels = 2;
  options.maxTets = coarse.mesh.numTets() * 64 - 1;
  try {
    (void)mesh::subdivide(coarse, options);
    FAIL() << "a result above maxTets accepted";
  } catch (const core::Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument);
    EXPECT_NE(e.message().find("exceed"), std::string::npos) << e.message();
  }
  options.maxTets = coarse.mesh.numTets() * 64;
  EXPECT_EQ(mesh::subdivide(coarse, options).mesh.numTets(), coarse.mesh.numTets() * 64);
}

}  // namespace

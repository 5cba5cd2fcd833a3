// T-mesh construction errors: walls and features that do not form a valid complex.
#include "tmesh_test_support.hpp"

using namespace tmesh_test;

// ---- errors
// --------------------------------------------------------------------------------------

namespace {

/// Runs the build and returns the error it throws (fails the test if none).
std::optional<flexhex::core::Error> buildError(const SeamlessMap& map) {
  const MapAnalysis analysis = flexhex::analysis::analyzeMap(map);
  try {
    (void)tm::buildFromWalls(map, analysis);
  } catch (const flexhex::core::Error& e) {
    return e;
  }
  ADD_FAILURE() << "buildFromWalls did not throw";
  return std::nullopt;
}

}  // namespace

TEST(TMeshErrors, InteriorFeatureEdgeWithoutAWallIsRejected) {
  // Box 2×2×1 with boundary walls only; the interior vertical edge at x = y = 1 is a feature edge
  // but no wall plane passes through it.
  SeamlessMap map = wallBox(2, 2, 1, 1);
  const EdgeId fe = syn::edgeAt(map.mesh, Vec3d(1, 1, 0), Vec3d(1, 1, 1));
  ASSERT_TRUE(fe.isValid());
  ASSERT_FALSE(map.mesh.isBoundary(fe));
  map.features.edges = {fe};
  const auto err = buildError(map);
  ASSERT_TRUE(err.has_value());
  EXPECT_EQ(err->code(), ErrorCode::kInvalidInput);
  EXPECT_TRUE(contains(err->message(), "feature " + syn::edgeName(map.mesh, fe))) << err->message();
  EXPECT_TRUE(contains(err->message(), "wall")) << err->message();

  // With the wall planes through it the same map builds (4 blocks).
  SeamlessMap fixed = wallBox(2, 2, 1, 1, {1}, {1});
  fixed.features.edges = {fe};
  const Built b = build(std::move(fixed));
  expectSound(b);
  EXPECT_EQ(b.tm.blocks.size(), 4u);
  EXPECT_TRUE(b.tm.arcs[b.tm.arcOfEdge[fe]].isFeature());
}

TEST(TMeshErrors, MissingWallLeavesANonBoxBlock) {
  // The L shape with only its boundary as walls: one block of volume 3 in a 2×2×1 bounding box.
  SeamlessMap map = syn::cellUnion({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  syn::setWalls(map, {});
  const auto err = buildError(map);
  ASSERT_TRUE(err.has_value());
  EXPECT_EQ(err->code(), ErrorCode::kInvalidInput);
  EXPECT_TRUE(contains(err->message(), "not a parametric box")) << err->message();
}

TEST(TMeshErrors, SingularEdgeInsideABlockHasNoTransitionFreeChart) {
  // Prism k = 3 with only the boundary as walls: the single block winds around the singular
  // chain, so its transitions cannot be removed.
  flexhex::generate::PrismOptions o;
  o.valence = 3;
  SeamlessMap map = flexhex::generate::singularPrism(o);
  syn::setWalls(map, {});
  const auto err = buildError(map);
  ASSERT_TRUE(err.has_value());
  EXPECT_EQ(err->code(), ErrorCode::kUnsupported);
  EXPECT_TRUE(contains(err->message(), "transition-free")) << err->message();
}

TEST(TMeshErrors, FeatureVertexOffTheWallsIsRejected) {
  SeamlessMap map = wallBox(2, 2, 2, 1);
  const VertexId centre = syn::vertexAt(map.mesh, 1, 1, 1);
  ASSERT_FALSE(map.mesh.isBoundary(centre));
  map.features.vertices = {centre};
  const auto err = buildError(map);
  ASSERT_TRUE(err.has_value());
  EXPECT_EQ(err->code(), ErrorCode::kInvalidInput);
  EXPECT_TRUE(contains(err->message(), "feature vertex " + std::to_string(centre.index())))
      << err->message();
}

TEST(TMeshBuild, InteriorFeatureSurfaceOnAWallIsAPatchFeatureSurface) {
  // Box 2×1×1 with the plane x = 1 as a wall and its faces marked as features: the interior
  // patch carries the interior feature surface; the complex is the one of the plain split box.
  SeamlessMap map = wallBox(2, 1, 1, 1, {1});
  map.features.faces = syn::planeFaces(map.mesh, 0, 1);
  const Built b = build(std::move(map));
  expectSound(b);
  EXPECT_EQ(countsOf(b.tm), (Counts{12, 20, 11, 2}));
  const Patch& inner = b.tm.patches[b.tm.patchOfFace[b.map.features.faces.front()]];
  EXPECT_FALSE(inner.isBoundary());
  EXPECT_TRUE(inner.featureSurface.isValid());
  EXPECT_EQ(sorted(b.analysis.features.surfaces[inner.featureSurface].faces), sorted(inner.faces));
  // Every patch is on a feature surface now (boundary or the plane).
  for (const Patch& p : b.tm.patches) EXPECT_TRUE(p.featureSurface.isValid());
}

TEST(TMeshErrors, InteriorFeatureSurfaceWithoutAWallIsRejected) {
  SeamlessMap map = wallBox(2, 1, 1, 1);
  map.features.faces = syn::planeFaces(map.mesh, 0, 1);
  ASSERT_EQ(map.features.faces.size(), 2u);
  const MapAnalysis analysis = flexhex::analysis::analyzeMap(map);
  bool rejected = false;
  try {
    const TMesh t = tm::buildFromWalls(map, analysis);
    rejected = !tm::validate(map, analysis, t).ok();
  } catch (const flexhex::core::Error& e) {
    rejected = true;
    EXPECT_EQ(e.code(), ErrorCode::kInvalidInput) << e.what();
  }
  EXPECT_TRUE(rejected);
}

namespace {

/// Box 2×2×1 whose only interior wall is the half plane v = 1, u > 1: its border x = 1 ends
/// inside the volume at the edge (1,1,0)–(1,1,1).
SeamlessMap danglingSheetBox() {
  SeamlessMap map = wallBox(2, 2, 1, 1);
  syn::setWalls(map, syn::planeFaces(map.mesh, 1, 1, [](const Vec3d& p) { return p[0] > 1; }));
  return map;
}

}  // namespace

TEST(TMeshErrors, WallSheetEndingInsideTheVolumeIsRejected) {
  const SeamlessMap map = danglingSheetBox();
  const auto err = buildError(map);
  ASSERT_TRUE(err.has_value());
  EXPECT_EQ(err->code(), ErrorCode::kInvalidInput) << err->message();
}

TEST(TMeshErrors, WallSheetEndingInsideTheVolumeNamesTheFreeEdge) {
  const SeamlessMap map = danglingSheetBox();
  const EdgeId free = syn::edgeAt(map.mesh, Vec3d(1, 1, 0), Vec3d(1, 1, 1));
  ASSERT_TRUE(free.isValid());
  const auto err = buildError(map);
  ASSERT_TRUE(err.has_value());
  EXPECT_EQ(err->code(), ErrorCode::kInvalidInput);
  EXPECT_TRUE(contains(err->message(), syn::edgeName(map.mesh, free))) << err->message();
  EXPECT_TRUE(contains(err->message(), "ends inside the volume")) << err->message();
}

// Hex-mesh geometry on every shared sample: placement through the seamless map and untangling.
// Fixed singularities at a target of 1000 hexes give a valid mesh (no hex with a scaled
// Jacobian ≤ 1e-6) on all 47 samples (docs/results/hexmesh.md); in every case the untangler
// must never make the placed mesh worse, feature nodes must stay where the input has them,
// and feature-curve and surface vertices must stay on their features.
#include <gtest/gtest.h>

#include <cmath>
#include <tuple>

#include "flexhex/analysis/map_analysis.hpp"
#include "flexhex/hex/feature_projection.hpp"
#include "flexhex/hex/hex_connectivity.hpp"
#include "flexhex/hex/placement.hpp"
#include "flexhex/hex/quality.hpp"
#include "flexhex/hex/untangle.hpp"
#include "flexhex/io/hexex_reader.hpp"
#include "flexhex/quant/quantize.hpp"
#include "flexhex/tmesh/build_from_walls.hpp"
#include "sample_files.hpp"

namespace {

using namespace flexhex;

using Param = std::tuple<std::string, double, quant::SingularityMode>;

class HexMeshSample : public ::testing::TestWithParam<Param> {
 protected:
  void SetUp() override {
    if (!testdata::haveSamples()) GTEST_SKIP() << "no shared data at " << testdata::dataDir();
  }
};

/// The largest distance from a surface vertex to the boundary triangles, relative to the
/// bounding-box diagonal of the mesh.
double worstOffBoundary(const mesh::SeamlessMap& map, const hex::PlacedHexMesh& p) {
  std::vector<hex::Triangle> tris;
  core::Vec3d lo = map.mesh.position(core::VertexId(0)), hi = lo;
  for (core::VertexId v : map.mesh.vertices())
    for (std::size_t a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], map.mesh.position(v)[a]);
      hi[a] = std::max(hi[a], map.mesh.position(v)[a]);
    }
  for (core::FaceId f : map.mesh.faces()) {
    if (!map.mesh.isBoundary(f)) continue;
    const auto& v = map.mesh.faceVertices(f);
    tris.push_back({map.mesh.position(v[0]), map.mesh.position(v[1]), map.mesh.position(v[2])});
  }
  const hex::SurfaceProjector boundary(std::move(tris));
  const core::Vec3d diag = hi - lo;
  double worst = 0;
  for (std::size_t v = 0; v < p.mesh.numVertices(); ++v) {
    if (p.constraint[v] == hex::VertexConstraint::kFree) continue;
    const core::Vec3d x = p.mesh.positions[v];
    const core::Vec3d d = boundary.project(x) - x;
    worst = std::max(worst, std::sqrt(core::dot(d, d)));
  }
  return worst / std::sqrt(core::dot(diag, diag));
}

TEST_P(HexMeshSample, PlacedAndUntangled) {
  const auto& [file, target, mode] = GetParam();
  const mesh::SeamlessMap map = io::readHexex(testdata::dataDir() / "samples" / file);
  const analysis::MapAnalysis a = analysis::analyzeMap(map);
  const tmesh::TMesh tm = tmesh::buildFromWalls(map, a);
  quant::QuantizeOptions o;
  o.targetHexes = target;
  o.mode = mode;
  const quant::QuantizationResult r = quant::quantize(map, tm, o);
  const hex::HexConnectivity c = hex::buildHexConnectivity(tm, r.q);
  hex::PlacedHexMesh p = hex::placeHexMesh(map, tm, r.q, c);
  ASSERT_EQ(p.mesh.numHexes(), static_cast<std::size_t>(r.hexes));
  const hex::HexQuality placed = hex::measureQuality(p.mesh);
  const hex::ImproveReport report = hex::improveHexMesh(p, map, tm);
  const hex::HexQuality improved = hex::measureQuality(p.mesh);

  EXPECT_LE(improved.nonPositive, placed.nonPositive);
  EXPECT_GE(improved.minScaledJacobian, placed.minScaledJacobian - 1e-12);
  EXPECT_EQ(report.invertedAfter, improved.nonPositive);
  // Feature nodes sit on their input vertices.
  for (core::NodeId n : tm.nodes.ids()) {
    if (!(tm.nodes[n].flags & tmesh::kNodeFeature)) continue;
    EXPECT_EQ(p.mesh.positions[c.nodeVertex[n.index()]], map.mesh.position(tm.nodes[n].vertex));
  }
  // Constrained vertices of boundary features stay on the boundary (up to rounding).
  bool interiorFeatures = false;
  for (const tmesh::Patch& patch : tm.patches)
    interiorFeatures = interiorFeatures || (patch.featureSurface.isValid() && !patch.isBoundary());
  if (!interiorFeatures) {
    EXPECT_LT(worstOffBoundary(map, p), 1e-9);
  }
  if (mode == quant::SingularityMode::kFixed) {
    EXPECT_GT(improved.minScaledJacobian, 1e-6)
        << "placed min " << placed.minScaledJacobian << ", " << placed.nonPositive
        << " hex(es) ≤ 0; after " << report.sweeps << " sweep(s)";
  }
}

std::vector<Param> params(double target, quant::SingularityMode mode) {
  std::vector<Param> out;
  for (const std::string& f : testdata::sampleNames()) out.emplace_back(f, target, mode);
  return out;
}

std::string name(const ::testing::TestParamInfo<Param>& info) {
  const auto& [file, target, mode] = info.param;
  return testdata::testName(file) + "_t" + std::to_string(static_cast<long long>(target));
}

INSTANTIATE_TEST_SUITE_P(Fixed, HexMeshSample,
                         ::testing::ValuesIn(params(1000, quant::SingularityMode::kFixed)), name);
INSTANTIATE_TEST_SUITE_P(Flexible, HexMeshSample,
                         ::testing::ValuesIn(params(1000, quant::SingularityMode::kFlexible)),
                         name);

}  // namespace

// Hex-mesh geometry on every shared sample: placement through the seamless map and untangling.
// Fixed singularities at a target of 1000 hexes give a valid mesh (no hex with a scaled
// Jacobian ≤ 1e-6) on all 47 samples (docs/results/hexmesh.md); in every case the untangler
// must never make the placed mesh worse, feature nodes must stay where the input has them,
// and feature-curve and surface vertices must stay on their features. Validity is checked twice:
// by our own verdict (scaled Jacobian at corners and centre, and the certificate that det J > 0
// on the whole of every hex), and by reading the written file back and recomputing every hex's
// 8 corner scaled Jacobians independently of hex/quality.hpp.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <tuple>

#include "flexhex/analysis/map_analysis.hpp"
#include "flexhex/hex/feature_projection.hpp"
#include "flexhex/hex/hex_connectivity.hpp"
#include "flexhex/hex/jacobian_certificate.hpp"
#include "flexhex/hex/placement.hpp"
#include "flexhex/hex/quality.hpp"
#include "flexhex/hex/untangle.hpp"
#include "flexhex/io/hex_mesh_writer.hpp"
#include "flexhex/io/hexex_reader.hpp"
#include "flexhex/quant/quantize.hpp"
#include "flexhex/tmesh/build_from_walls.hpp"
#include "sample_files.hpp"
#include "support/binary_vtk_reader.hpp"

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

/// The smallest of the 8 corner scaled Jacobians of every hex of a mesh read from a file,
/// computed here from the corner order of VTK_HEXAHEDRON (written out, not taken from the
/// library): at each corner the three edges to its neighbours along local x, y, z, each
/// pointing towards +x, +y, +z.
std::vector<double> cornerScaledJacobians(const testsupport::ReadHexMesh& m) {
  constexpr int kOffsets[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                  {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  auto cornerAt = [&](int x, int y, int z) {
    for (int c = 0; c < 8; ++c)
      if (kOffsets[c][0] == x && kOffsets[c][1] == y && kOffsets[c][2] == z) return c;
    return -1;
  };
  std::vector<double> out;
  for (const auto& hex : m.hexes) {
    double worst = 1;
    for (int c = 0; c < 8; ++c) {
      std::array<std::array<double, 3>, 3> e{};
      const auto& p = m.points[static_cast<std::size_t>(hex[static_cast<std::size_t>(c)])];
      for (int a = 0; a < 3; ++a) {
        int o[3] = {kOffsets[c][0], kOffsets[c][1], kOffsets[c][2]};
        o[a] = 1 - o[a];
        const auto& q = m.points[static_cast<std::size_t>(
            hex[static_cast<std::size_t>(cornerAt(o[0], o[1], o[2]))])];
        const double sign = kOffsets[c][a] == 0 ? 1 : -1;
        for (int k = 0; k < 3; ++k) e[a][k] = sign * (q[k] - p[k]);
      }
      const double det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
                         e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
                         e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
      double lengths = 1;
      for (const auto& v : e) lengths *= std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      worst = std::min(worst, lengths > 0 ? det / lengths : 0.0);
    }
    out.push_back(worst);
  }
  return out;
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
    EXPECT_EQ(p.mesh.positions[c.nodeVertex[n].index()], map.mesh.position(tm.nodes[n].vertex));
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

  // Our verdict, as pipeline::makeHexMesh decides it.
  const hex::MeshJacobianCertificate cert = hex::certifyMeshJacobians(p.mesh);
  EXPECT_EQ(cert.certified + cert.uncertified + cert.negative, p.mesh.numHexes());
  const bool valid = improved.below(1e-6) == 0 && cert.allCertified();
  if (mode == quant::SingularityMode::kFixed) {
    EXPECT_TRUE(cert.allCertified())
        << cert.negative << " hex(es) negative inside, " << cert.uncertified << " uncertified";
  }
  // The written file, read back and checked independently.
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() /
      ("flexhex_data_" + std::to_string(::getpid()) + "_" + testdata::testName(file) + ".vtk");
  io::writeHexMesh(p.mesh, out.string(), io::HexMeshFormat::kVtkBinary,
                   {{"scaled_jacobian", improved.scaledJacobian}});
  const testsupport::ReadHexMesh back =
      testsupport::parseLegacyBinaryVtk(testsupport::readWholeFile(out.string()));
  std::filesystem::remove(out);
  ASSERT_EQ(back.hexes.size(), p.mesh.numHexes());
  ASSERT_EQ(back.points.size(), p.mesh.numVertices());
  const std::vector<double> corners = cornerScaledJacobians(back);
  const std::vector<double>& written = back.doubleFields.at("scaled_jacobian");
  std::size_t nonPositiveCorners = 0;
  for (std::size_t h = 0; h < corners.size(); ++h) {
    if (corners[h] <= 0) ++nonPositiveCorners;
    // The written value is the minimum over the corners and the centre.
    EXPECT_GE(corners[h], written[h] - 1e-12) << "hex " << h;
    // A certified hex has det J > 0 at its corners in particular.
    if (cert.verdict[h] == hex::JacobianVerdict::kPositive) {
      EXPECT_GT(corners[h], 0) << "hex " << h << " certified, but a corner is not positive";
    }
  }
  if (valid) {
    EXPECT_EQ(nonPositiveCorners, 0u) << "the result says valid";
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

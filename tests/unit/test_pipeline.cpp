// The whole job on generated inputs (pipeline/hex_mesh_job.hpp).
#include <gtest/gtest.h>

#include <random>

#include "flexhex/core/error.hpp"
#include "flexhex/generate/quad_layout.hpp"
#include "flexhex/generate/shapes.hpp"
#include "flexhex/pipeline/hex_mesh_job.hpp"

namespace {

using namespace flexhex;

mesh::SeamlessMap prism(int valence) {
  generate::PrismOptions o;
  o.valence = valence;
  o.withWalls = true;
  o.withFeatures = true;
  return generate::singularPrism(o);
}

TEST(Pipeline, FineFlexibleMeshOfAPairIsValid) {
  generate::ExtrusionOptions e;
  e.withWalls = true;
  const pipeline::Prepared p =
      pipeline::prepare(generate::extrudeQuadLayout(generate::singularPairLayout(3, 5), e));
  pipeline::HexMeshOptions o;
  o.quantize.mode = quant::SingularityMode::kFlexible;
  o.quantize.targetHexes = 1000;
  const pipeline::HexMeshResult r = pipeline::makeHexMesh(p, o);
  EXPECT_TRUE(r.verification.ok());
  EXPECT_EQ(r.mesh.mesh.numHexes(), static_cast<std::size_t>(r.quantization.hexes));
  EXPECT_TRUE(r.valid());
  EXPECT_TRUE(r.certificate.allCertified());
  EXPECT_EQ(r.certificate.certified, r.mesh.mesh.numHexes());
  EXPECT_GT(r.quality.minScaledJacobian, 0.1);
  EXPECT_GE(r.quality.minScaledJacobian, r.placedQuality.minScaledJacobian);
}

TEST(Pipeline, OneHexPrismAndTheQualityThreshold) {
  // Flexible mode lets the valence-3 curve go to the boundary: one hex for the prism (the
  // paper's s02c_prism count). Unlike s02c, whose cross-section is a true triangle (a flat hex
  // corner, refused: docs/results/hexmesh.md), the generated prism's outer sector points are
  // real corners in object space, so this hex is fine — but not above any threshold.
  const pipeline::Prepared p = pipeline::prepare(prism(3));
  pipeline::HexMeshOptions o;
  o.quantize.mode = quant::SingularityMode::kFlexible;
  o.quantize.targetHexes = 0.01;
  const pipeline::HexMeshResult r = pipeline::makeHexMesh(p, o);
  ASSERT_EQ(r.quantization.hexes, 1);
  EXPECT_TRUE(r.valid());
  EXPECT_GT(r.quality.minScaledJacobian, 0.3);
  o.minQuality = 0.9;
  o.meshabilityRetries = 0;  // the threshold alone (the retries: the next test)
  const pipeline::HexMeshResult strict = pipeline::makeHexMesh(p, o);
  EXPECT_FALSE(strict.valid());
  EXPECT_EQ(strict.belowMinQuality, 1u);
  // Fixed mode keeps the three sectors: three hexes, each a sector.
  o.quantize.mode = quant::SingularityMode::kFixed;
  o.minQuality = 1e-6;
  const pipeline::HexMeshResult fixed = pipeline::makeHexMesh(p, o);
  EXPECT_EQ(fixed.quantization.hexes, 3);
  EXPECT_TRUE(fixed.valid());
}

TEST(Pipeline, MeshabilityRetryCutsARefusedCollapse) {
  // At --min-quality 0.5 the prism's one-hex layout is refused (its hex is below 0.5, with the
  // valence-3 curve collapsed into its corner): the retries forbid that collapse, quantize
  // again at the same target and keep the first mesh that passes.
  const pipeline::Prepared p = pipeline::prepare(prism(3));
  pipeline::HexMeshOptions o;
  o.quantize.mode = quant::SingularityMode::kFlexible;
  o.quantize.targetHexes = 0.01;
  o.minQuality = 0.5;
  o.meshabilityRetries = 0;
  const pipeline::HexMeshResult refused = pipeline::makeHexMesh(p, o);
  ASSERT_EQ(refused.quantization.hexes, 1);
  EXPECT_FALSE(refused.valid());
  EXPECT_TRUE(refused.meshabilityRetries.empty());
  o.meshabilityRetries = 6;
  const pipeline::HexMeshResult r = pipeline::makeHexMesh(p, o);
  EXPECT_TRUE(r.valid()) << r.quality.minScaledJacobian;
  EXPECT_TRUE(r.meshabilityRetryKept);
  ASSERT_FALSE(r.meshabilityRetries.empty());
  EXPECT_TRUE(r.meshabilityRetries.back().valid);
  EXPECT_GT(r.quantization.hexes, 1);
  EXPECT_GE(r.quality.minScaledJacobian, 0.5);
  EXPECT_TRUE(r.verification.ok());
  // Each retry adds at least one row and every earlier attempt was refused.
  std::size_t rows = 0;
  for (std::size_t k = 0; k < r.meshabilityRetries.size(); ++k) {
    EXPECT_GT(r.meshabilityRetries[k].cutRows, rows);
    rows = r.meshabilityRetries[k].cutRows;
    if (k + 1 < r.meshabilityRetries.size()) {
      EXPECT_FALSE(r.meshabilityRetries[k].valid);
    }
  }
  // Too few retries: the first (refused) result comes back, with the retries listed.
  o.meshabilityRetries = 1;
  const pipeline::HexMeshResult one = pipeline::makeHexMesh(p, o);
  if (r.meshabilityRetries.size() > 1) {
    EXPECT_FALSE(one.valid());
    EXPECT_FALSE(one.meshabilityRetryKept);
    EXPECT_EQ(one.meshabilityRetries.size(), 1u);
    EXPECT_EQ(one.quantization.hexes, 1);
  }
  o.meshabilityRetries = -1;
  EXPECT_THROW(pipeline::makeHexMesh(p, o), core::Error);
}

TEST(Pipeline, MapWithoutWallsIsTracedAndMeshed) {
  // No walls: prepare traces them (three sector blocks around the valence-3 edge), and the
  // whole job meshes the result.
  const pipeline::Prepared p = pipeline::prepare(generate::singularPrism({}));
  EXPECT_TRUE(p.report.traced);
  EXPECT_EQ(p.tm.blocks.size(), 3u);
  pipeline::HexMeshOptions o;
  o.quantize.targetHexes = 200;
  const pipeline::HexMeshResult r = pipeline::makeHexMesh(p, o);
  EXPECT_TRUE(r.verification.ok());
  EXPECT_TRUE(r.valid());
  // A file with walls is not traced unless asked to.
  const pipeline::Prepared walled = pipeline::prepare(prism(3));
  EXPECT_FALSE(walled.report.traced);
  pipeline::PrepareOptions retrace;
  retrace.retrace = true;
  const pipeline::Prepared again = pipeline::prepare(prism(3), retrace);
  EXPECT_TRUE(again.report.traced);
  EXPECT_EQ(again.tm.blocks.size(), walled.tm.blocks.size());
}

TEST(Pipeline, PerturbedMapIsSanitizedTracedAndMeshed) {
  // What a floating-point parametrization tool writes: the prism with relative noise 1e-9
  // on every parameter and no walls. prepare sanitizes it, traces it and the job meshes it.
  mesh::SeamlessMap m = prism(3);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (core::TetId t : m.mesh.tets()) {
    m.params.update(t, [&](mesh::TetParams& p) {
      for (auto& corner : p)
        for (int i = 0; i < 3; ++i)
          corner[i] =
              core::fromDouble(corner[i].get_d() * (1 + 1e-9 * unit(rng)) + 1e-9 * unit(rng));
    });
  }
  mesh::refreshDoubleParams(m);
  m.walls.clear();
  pipeline::PrepareOptions refuse;
  refuse.sanitize = false;
  try {
    (void)pipeline::prepare(m, refuse);
    FAIL() << "accepted an inexact map with --no-sanitize";
  } catch (const core::Error& e) {
    EXPECT_EQ(e.code(), core::ErrorCode::kNotSeamless);
  }
  const pipeline::Prepared p = pipeline::prepare(m);
  EXPECT_TRUE(p.report.sanitized);
  EXPECT_TRUE(p.report.traced);
  EXPECT_EQ(p.tm.blocks.size(), 3u);
  // Tracing splits edges, so compare singular curves (the sanitizer's own tests compare edges).
  EXPECT_EQ(p.analysis.singularities.curves.size(),
            pipeline::prepare(prism(3)).analysis.singularities.curves.size());
  pipeline::HexMeshOptions o;
  o.quantize.targetHexes = 200;
  const pipeline::HexMeshResult r = pipeline::makeHexMesh(p, o);
  EXPECT_TRUE(r.verification.ok());
  EXPECT_TRUE(r.valid());
}

}  // namespace

namespace {

TEST(Pipeline, ValidNeedsTheCertificateUnlessInvertedHexesAreAccepted) {
  // A result whose scaled Jacobians are all fine but one hex is inverted inside (what the
  // certificate finds on 2019_brokenbullet flexible @1, docs/design.md).
  flexhex::pipeline::HexMeshResult r;
  r.certificate.verdict = {flexhex::hex::JacobianVerdict::kPositive,
                           flexhex::hex::JacobianVerdict::kNonPositive};
  r.certificate.certified = 1;
  r.certificate.negative = 1;
  EXPECT_FALSE(r.valid());
  r.certificate.verdict[1] = flexhex::hex::JacobianVerdict::kPositive;
  r.certificate.certified = 2;
  r.certificate.negative = 0;
  EXPECT_TRUE(r.valid());
  r.certificate.verdict[1] = flexhex::hex::JacobianVerdict::kUndecided;
  r.certificate.certified = 1;
  r.certificate.uncertified = 1;
  EXPECT_FALSE(r.valid());        // uncertified is not valid either
  r.certificateRequired = false;  // --min-quality ≤ 0
  EXPECT_TRUE(r.valid());
  r.belowMinQuality = 1;
  EXPECT_FALSE(r.valid());
}

}  // namespace

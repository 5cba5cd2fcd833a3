// Sanitization of perturbed generated maps: exact, aligned, same singularities; failures.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "flexhex/analysis/map_analysis.hpp"
#include "flexhex/core/error.hpp"
#include "flexhex/generate/quad_layout.hpp"
#include "flexhex/generate/shapes.hpp"
#include "flexhex/io/hexex_writer.hpp"
#include "flexhex/sanitize/sanitize.hpp"

namespace {

using namespace flexhex;
using core::ErrorCode;
using core::TetId;
using mesh::SeamlessMap;

/// What a floating-point parametrization tool would write: every parameter p becomes the
/// double p·(1 + e₁) + e₂ with e₁, e₂ uniform in [−noise, noise] (the absolute part also moves
/// the many exact zeros of generated maps); walls dropped.
SeamlessMap perturbed(const SeamlessMap& exact, double noise, unsigned seed) {
  SeamlessMap m = exact;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (TetId t : m.mesh.tets()) {
    for (int c = 0; c < 4; ++c) {
      for (int i = 0; i < 3; ++i) {
        const double p = m.params.value(t, c, i).get_d();
        const double d = p * (1.0 + noise * unit(rng)) + noise * unit(rng);
        m.params.set(t, c, i, core::fromDouble(d));
      }
    }
  }
  mesh::refreshDoubleParams(m);
  m.walls.clear();
  m.exactSyntax = false;
  return m;
}

struct Shape {
  std::string name;
  SeamlessMap map;
};

std::vector<Shape> shapes() {
  std::vector<Shape> out;
  generate::BoxOptions b;
  b.nx = 3;
  b.ny = 2;
  b.nz = 2;
  b.scale = core::Rational(3, 2);
  out.push_back({"box", generate::box(b)});
  b.withFeatures = true;
  b.withWalls = true;
  out.push_back({"box_features", generate::box(b)});
  for (int k = 3; k <= 6; ++k) {
    generate::PrismOptions p;
    p.valence = k;
    p.side = 2;
    p.height = 2;
    out.push_back({"prism" + std::to_string(k), generate::singularPrism(p)});
  }
  generate::PrismOptions pf;
  pf.valence = 5;
  pf.withFeatures = true;
  pf.withWalls = true;
  out.push_back({"prism5_features", generate::singularPrism(pf)});
  generate::ExtrusionOptions e;
  e.side = 1;
  e.height = 1;
  out.push_back({"pair35", generate::extrudeQuadLayout(generate::singularPairLayout(3, 5), e)});
  out.push_back({"pair33", generate::extrudeQuadLayout(generate::singularPairLayout(3, 3), e)});
  return out;
}

void expectExactAndSame(const SeamlessMap& original, const SeamlessMap& out) {
  const analysis::MapAnalysis a = analysis::analyzeMap(original);
  analysis::MapAnalysis b;
  ASSERT_NO_THROW(b = analysis::analyzeMap(out));  // exact, alignment required
  EXPECT_TRUE(b.transitions.isExact());
  for (TetId t : out.mesh.tets()) ASSERT_GT(sgn(mesh::parametricVolume6(out, t)), 0);
  // Same singular edges with the same index, edge by edge (the mesh is unchanged).
  EXPECT_EQ(a.singularities.edges, b.singularities.edges);
  for (core::EdgeId e : out.mesh.edges())
    ASSERT_EQ(a.singularities.index[e], b.singularities.index[e]);
  EXPECT_EQ(a.singularities.curves.size(), b.singularities.curves.size());
  EXPECT_EQ(a.features.edges, b.features.edges);
  EXPECT_EQ(a.features.faces, b.features.faces);
}

TEST(Sanitize, ExactInputIsReturnedUnchanged) {
  for (const Shape& s : shapes()) {
    SCOPED_TRACE(s.name);
    const sanitize::SanitizeResult r = sanitize::sanitizeMap(s.map);
    EXPECT_FALSE(r.report.changed);
    EXPECT_EQ(io::formatHexex(r.map), io::formatHexex(s.map));
    EXPECT_EQ(r.map.walls, s.map.walls);
  }
}

TEST(Sanitize, PerturbedShapesBecomeExactWithTheSameSingularities) {
  for (const double noise : {1e-9, 1e-6}) {
    for (const Shape& s : shapes()) {
      SCOPED_TRACE(s.name + " noise " + std::to_string(noise));
      const SeamlessMap in = perturbed(s.map, noise, 7);
      // The perturbed map really is inexact (so this is not the unchanged path).
      EXPECT_THROW((void)analysis::analyzeMap(in), core::Error);
      sanitize::SanitizeResult r;
      ASSERT_NO_THROW(r = sanitize::sanitizeMap(in));
      EXPECT_TRUE(r.report.changed);
      EXPECT_GT(r.report.facesSnapped, 0u);
      EXPECT_GT(r.report.residualBefore, 0.0);
      EXPECT_EQ(r.report.residualAfter, 0.0);
      EXPECT_LT(r.report.maxDisplacement, 100 * noise);
      EXPECT_TRUE(r.map.walls.empty());
      expectExactAndSame(s.map, r.map);
      // Same cut: the input's charts are kept as the gauge.
      EXPECT_EQ(analysis::analyzeMap(s.map).transitions.numNonIdentity(),
                analysis::analyzeMap(r.map).transitions.numNonIdentity());
    }
  }
}

generate::BoxOptions snapBox() {
  generate::BoxOptions b;
  b.nx = 3;
  b.ny = 2;
  b.nz = 2;
  b.scale = core::Rational(3, 2);
  return b;
}

std::size_t differingCorners(const SeamlessMap& a, const SeamlessMap& b) {
  std::size_t n = 0;
  for (TetId t : a.mesh.tets())
    for (int c = 0; c < 4; ++c)
      for (int i = 0; i < 3; ++i) n += a.params[t][c][i] != b.params[t][c][i];
  return n;
}

TEST(Sanitize, NoiseOnABoxIsUndoneExactly) {
  // Box parameters are multiples of 3/2: equal coordinates are equated and every class rounds
  // back to its coarse dyadic, so the exact map comes back (the plain grid method does not).
  const SeamlessMap exact = generate::box(snapBox());
  const SeamlessMap in = perturbed(exact, 1e-9, 6);
  const sanitize::SanitizeResult r = sanitize::sanitizeMap(in);
  EXPECT_TRUE(r.report.changed);
  EXPECT_GT(r.report.coincidences, 0u);
  EXPECT_EQ(r.report.snapExemptTets, 0u);
  EXPECT_EQ(differingCorners(exact, r.map), 0u);
  sanitize::SanitizeOptions plain;
  plain.coincidentTolerance = 0;
  plain.roundTolerance = 0;
  const sanitize::SanitizeResult g = sanitize::sanitizeMap(in, plain);
  EXPECT_EQ(g.report.coincidences, 0u);
  EXPECT_GT(differingCorners(exact, g.map), 0u);
  expectExactAndSame(exact, g.map);
}

TEST(Sanitize, ACoordinateApartByMoreThanTheToleranceIsNotSnapped) {
  // Interior vertex (1, 1, 1) moved by 2^−20 ≈ 1e-6 along u: 20× the snapping tolerance
  // (1e-8 of the scale 4.5), so it must stay off the plane u = 3/2 of its neighbours.
  SeamlessMap exact = generate::box(snapBox());
  const core::VertexId moved(1 + 4 * (1 + 3 * 1));
  const core::Rational shift(1, 1 << 20);
  for (TetId t : exact.mesh.tets())
    for (int c = 0; c < 4; ++c)
      if (exact.mesh.tetVertices(t)[c] == moved)
        exact.params.set(t, c, 0, exact.params.value(t, c, 0) + shift);
  mesh::refreshDoubleParams(exact);
  ASSERT_NO_THROW((void)analysis::analyzeMap(exact));
  const sanitize::SanitizeResult r = sanitize::sanitizeMap(perturbed(exact, 1e-9, 8));
  std::size_t corners = 0;
  for (TetId t : r.map.mesh.tets()) {
    for (int c = 0; c < 4; ++c) {
      const core::Rational u = r.map.params.value(t, c, 0);
      if (r.map.mesh.tetVertices(t)[c] != moved) {
        EXPECT_EQ(u, exact.params[t][c][0]);  // the rest snaps back exactly
        continue;
      }
      ++corners;
      EXPECT_NE(u, core::Rational(3, 2));
      EXPECT_LT(std::abs(core::Rational(u - exact.params[t][c][0]).get_d()), 1e-8 * 4.5);
    }
  }
  EXPECT_GT(corners, 0u);
  expectExactAndSame(exact, r.map);
}

TEST(Sanitize, SnappingThatWouldFlattenTetsFallsBackAroundThem) {
  // Interior vertex (1, 1, 1) moved to u = 3 − 2^−26: 1.5e-8 from the plane u = 3, inside the
  // snapping tolerance (4.5e-8) but a real offset, so equating it with that plane flattens
  // the tets between; the second attempt leaves the vertex's star alone.
  SeamlessMap exact = generate::box(snapBox());
  const core::VertexId moved(1 + 4 * (1 + 3 * 1));
  for (TetId t : exact.mesh.tets())
    for (int c = 0; c < 4; ++c)
      if (exact.mesh.tetVertices(t)[c] == moved)
        exact.params.set(t, c, 0, core::Rational(3) - core::Rational(1, 1 << 26));
  mesh::refreshDoubleParams(exact);
  ASSERT_NO_THROW((void)analysis::analyzeMap(exact));
  const sanitize::SanitizeResult r = sanitize::sanitizeMap(perturbed(exact, 1e-9, 9));
  EXPECT_GT(r.report.snapExemptTets, 0u);
  EXPECT_LT(r.report.snapExemptTets, exact.mesh.numTets());
  expectExactAndSame(exact, r.map);
}

TEST(Sanitize, SeamFacesMatchTheGeneratedCut) {
  // The prism's only non-identity faces are the 2·k·a·h sector sides (shapes.hpp).
  generate::PrismOptions p;
  p.valence = 5;
  const SeamlessMap exact = generate::singularPrism(p);
  const sanitize::SanitizeResult r = sanitize::sanitizeMap(perturbed(exact, 1e-9, 3));
  EXPECT_EQ(r.report.seamFaces, 2u * 5 * 2 * 2);
  EXPECT_GT(r.report.pinnedClasses, 0u);  // the singular chain's cross coordinates
}

TEST(Sanitize, LargeNoiseIsNotSeamlessAndNamesAFace) {
  generate::PrismOptions p;
  p.valence = 3;
  const SeamlessMap in = perturbed(generate::singularPrism(p), 0.2, 11);
  try {
    (void)sanitize::sanitizeMap(in);
    FAIL() << "expected kNotSeamless";
  } catch (const core::Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kNotSeamless);
    EXPECT_NE(e.message().find("face ("), std::string::npos) << e.message();
    EXPECT_NE(e.message().find("too far from seamless"), std::string::npos) << e.message();
  }
  // The same noise passes the face check with a loose bound, and then fails elsewhere (the
  // map is far from aligned) — never returns a map that is not exact.
  sanitize::SanitizeOptions loose;
  loose.maxRelativeResidual = 10;
  try {
    const sanitize::SanitizeResult r = sanitize::sanitizeMap(in, loose);
    EXPECT_NO_THROW((void)analysis::analyzeMap(r.map));
  } catch (const core::Error& e) {
    EXPECT_TRUE(e.code() == ErrorCode::kNotSeamless || e.code() == ErrorCode::kNotAligned ||
                e.code() == ErrorCode::kInvalidStructure)
        << e.what();
  }
}

/// Rotates the parameters of tet t about the w axis through u = v = 0 by `degrees`.
void rotateTet(SeamlessMap& m, TetId t, double degrees) {
  const double a = degrees * std::numbers::pi / 180;
  for (int c = 0; c < 4; ++c) {
    const core::Vec3d p = m.paramsD[t][c];
    m.params.set(t, c,
                 core::Vec3Q(core::fromDouble(p[0] * std::cos(a) - p[1] * std::sin(a)),
                             core::fromDouble(p[0] * std::sin(a) + p[1] * std::cos(a)),
                             core::fromDouble(p[2])));
  }
}

/// A central edge of the regular (valence 4) prism: on the w axis, interior.
core::EdgeId centralEdge(const SeamlessMap& m) {
  for (core::EdgeId e : m.mesh.edges()) {
    if (m.mesh.isBoundary(e)) continue;
    const TetId t = m.mesh.edgeFan(e).front();
    bool onAxis = true;
    for (core::VertexId v : m.mesh.edgeVertices(e))
      onAxis = onAxis && m.param(t, v)[0] == 0 && m.param(t, v)[1] == 0;
    if (onAxis) return e;
  }
  return core::EdgeId::invalid();
}

TEST(Sanitize, RotationsInconsistentAroundAnEdgeAreNotAligned) {
  generate::PrismOptions p;
  p.valence = 4;
  const SeamlessMap exact = generate::singularPrism(p);
  const core::EdgeId e = centralEdge(exact);
  ASSERT_TRUE(e.isValid());
  const auto fan = exact.mesh.edgeFan(e);
  ASSERT_GE(fan.size(), 4u);
  sanitize::SanitizeOptions loose;
  loose.maxRelativeResidual = 1.0;  // let 40° misfits through the face check

  // Must not fire: a whole quarter turn of one tet is only a change of its chart.
  SeamlessMap gauge = perturbed(exact, 1e-9, 5);
  rotateTet(gauge, fan[1], 90);
  mesh::refreshDoubleParams(gauge);
  sanitize::SanitizeResult ok;
  ASSERT_NO_THROW(ok = sanitize::sanitizeMap(gauge, loose));
  expectExactAndSame(exact, ok.map);

  // Must fire: rotations by 50° and 100° snap to +90°, +90°, −90° around the edge: the
  // holonomy is a quarter turn although the angle is 360°.
  SeamlessMap bad = exact;
  rotateTet(bad, fan[1], 50);
  rotateTet(bad, fan[2], 100);
  mesh::refreshDoubleParams(bad);
  try {
    (void)sanitize::sanitizeMap(bad, loose);
    FAIL() << "expected kNotAligned";
  } catch (const core::Error& err) {
    EXPECT_EQ(err.code(), ErrorCode::kNotAligned);
    EXPECT_NE(err.message().find("rotations inconsistent"), std::string::npos) << err.message();
    EXPECT_NE(err.message().find("edge ("), std::string::npos) << err.message();
  }
}

TEST(Sanitize, SingularEdgeFarFromItsAxisIsNotAligned) {
  generate::PrismOptions p;
  p.valence = 3;
  const SeamlessMap exact = generate::singularPrism(p);
  // The middle vertex of the central chain (u = v = 0, w = 1), moved by 0.2 along u in every
  // chart: the faces stay within a loose residual bound, the singular edges tilt by ~0.2.
  SeamlessMap in = perturbed(exact, 1e-9, 4);
  core::VertexId mid = core::VertexId::invalid();
  for (TetId t : exact.mesh.tets())
    for (int c = 0; c < 4; ++c)
      if (exact.params[t][c] == core::Vec3Q(0, 0, 1)) mid = exact.mesh.tetVertices(t)[c];
  ASSERT_TRUE(mid.isValid());
  for (TetId t : in.mesh.vertexTets(mid)) {
    const int c = in.mesh.localCorner(t, mid);
    in.params.set(t, c, 0, in.params.value(t, c, 0) + core::Rational(1, 5));
  }
  mesh::refreshDoubleParams(in);
  sanitize::SanitizeOptions loose;
  loose.maxRelativeResidual = 1.0;
  try {
    (void)sanitize::sanitizeMap(in, loose);
    FAIL() << "expected kNotAligned";
  } catch (const core::Error& err) {
    EXPECT_EQ(err.code(), ErrorCode::kNotAligned);
    EXPECT_NE(err.message().find("singular edge ("), std::string::npos) << err.message();
    EXPECT_NE(err.message().find("not near a parametric axis"), std::string::npos) << err.message();
  }
  // Must not fire: the same map without the move sanitizes.
  EXPECT_NO_THROW((void)sanitize::sanitizeMap(perturbed(exact, 1e-9, 4), loose));
}

TEST(Sanitize, FeatureFaceFarFromAxisPlaneIsNotAligned) {
  generate::BoxOptions b;
  b.nx = b.ny = b.nz = 2;
  SeamlessMap in = perturbed(generate::box(b), 1e-9, 2);
  // Tilt the whole map slightly about w: seamless still (one chart), boundary no longer planar.
  for (TetId t : in.mesh.tets()) rotateTet(in, t, 3);
  mesh::refreshDoubleParams(in);
  try {
    (void)sanitize::sanitizeMap(in);
    FAIL() << "expected kNotAligned";
  } catch (const core::Error& err) {
    EXPECT_EQ(err.code(), ErrorCode::kNotAligned);
    EXPECT_NE(err.message().find("feature face ("), std::string::npos) << err.message();
  }
}

TEST(Sanitize, RejectsBadOptions) {
  generate::BoxOptions b;
  sanitize::SanitizeOptions o;
  o.gridBits = 0;
  EXPECT_THROW((void)sanitize::sanitizeMap(generate::box(b), o), core::Error);
  sanitize::SanitizeOptions nan;
  nan.residualTolerance = std::nan("");
  EXPECT_THROW((void)sanitize::sanitizeMap(generate::box(b), nan), core::Error);
}

// The CLI's --tolerance: a face residual up to residualTolerance (parameter units) is snapped
// whatever its relative size; above it the face is refused, and the message prints the
// residual in %g (std::to_string printed a 1e-9 residual as 0.000000).
TEST(Sanitize, ResidualToleranceAcceptsFacesUpToItInParameterUnits) {
  generate::PrismOptions p;
  p.valence = 3;
  const SeamlessMap in = perturbed(generate::singularPrism(p), 1e-9, 3);
  sanitize::SanitizeOptions strict;
  strict.maxRelativeResidual = 0;
  strict.absoluteTolerance = 0;
  try {
    (void)sanitize::sanitizeMap(in, strict);
    FAIL() << "expected kNotSeamless with no tolerance at all";
  } catch (const core::Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kNotSeamless);
    EXPECT_EQ(e.message().find("0.000000"), std::string::npos) << e.message();
    EXPECT_NE(e.message().find("e-"), std::string::npos) << e.message();
  }
  sanitize::SanitizeOptions tiny = strict;
  tiny.residualTolerance = 1e-30;
  EXPECT_THROW((void)sanitize::sanitizeMap(in, tiny), core::Error);
  sanitize::SanitizeOptions tolerant = strict;
  tolerant.residualTolerance = 1e-6;
  const sanitize::SanitizeResult r = sanitize::sanitizeMap(in, tolerant);
  EXPECT_TRUE(r.report.changed);
  EXPECT_NO_THROW((void)analysis::analyzeMap(r.map));
}

}  // namespace

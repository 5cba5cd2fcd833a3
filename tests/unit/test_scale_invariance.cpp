// Object-space scale (issue #14 item 11): the generated prism with its coordinates multiplied
// by 10^±150 is refused at read time with a message that names the problem (it used to fail
// `quantize` verification with "solid angle of 12.566371", overflow to NaN), and within the
// documented bounds (|x| ≤ 1e50, extent ≥ 1e-50) a scaled copy gives the same layout, the same
// hex mesh connectivity and the same quality as the unscaled prism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "flexhex/core/error.hpp"
#include "flexhex/generate/shapes.hpp"
#include "flexhex/io/hexex_reader.hpp"
#include "flexhex/io/hexex_writer.hpp"
#include "flexhex/pipeline/hex_mesh_job.hpp"

namespace {

using namespace flexhex;

std::string prismText() {
  generate::PrismOptions o;
  o.valence = 5;
  o.withWalls = true;
  o.withFeatures = true;
  return io::formatHexex(generate::singularPrism(o));
}

/// The .hexex text with every coordinate multiplied by 10^exponent, exactly in decimal (the
/// exponent of each number's %.17e form is shifted), parameters untouched.
std::string scaled(const std::string& text, int exponent) {
  std::istringstream in(text);
  std::ostringstream out;
  std::string line;
  std::getline(in, line);
  out << line << '\n';
  const std::size_t n = std::stoul(line);
  for (std::size_t i = 0; i < n; ++i) {
    std::getline(in, line);
    std::istringstream coords(line);
    double x = 0;
    for (int k = 0; k < 3; ++k) {
      coords >> x;
      char buffer[64];
      std::snprintf(buffer, sizeof buffer, "%.17e", x);
      const std::string s(buffer);
      const std::size_t e = s.find('e');
      out << (k ? " " : "") << s.substr(0, e) << 'e' << std::stoi(s.substr(e + 1)) + exponent;
    }
    out << '\n';
  }
  out << in.rdbuf();
  return out.str();
}

core::Error errorOf(const std::string& text) {
  try {
    (void)io::parseHexex(text, "scaled.hexex");
  } catch (const core::Error& e) {
    return e;
  }
  return core::Error(core::ErrorCode::kInternal, "no error");
}

pipeline::HexMeshResult meshOf(const std::string& text) {
  pipeline::HexMeshOptions o;
  o.quantize.mode = quant::SingularityMode::kFlexible;
  o.quantize.targetHexes = 200;
  return pipeline::makeHexMesh(pipeline::prepare(io::parseHexex(text, "scaled.hexex")), o);
}

TEST(ScaleInvariance, PrismScaledBy1e150Or1eMinus150IsRefusedAtReadTime) {
  const std::string text = prismText();
  const core::Error huge = errorOf(scaled(text, 150));
  EXPECT_EQ(huge.code(), core::ErrorCode::kInvalidInput) << huge.what();
  EXPECT_NE(huge.message().find("coordinate of magnitude"), std::string::npos) << huge.what();
  EXPECT_EQ(huge.message().find("solid angle"), std::string::npos) << huge.what();
  const core::Error tiny = errorOf(scaled(text, -150));
  EXPECT_EQ(tiny.code(), core::ErrorCode::kInvalidInput) << tiny.what();
  EXPECT_NE(tiny.message().find("bounding box is only"), std::string::npos) << tiny.what();
  // Both name a line of the file (found by the fuzzer: the extent error had line 0).
  EXPECT_GT(huge.where().line, 0u);
  EXPECT_GT(tiny.where().line, 0u);
  // The unscaled text and a shift by 0 read.
  EXPECT_NO_THROW((void)io::parseHexex(scaled(text, 0), "scaled.hexex"));
}

TEST(ScaleInvariance, PrismScaledWithinTheBoundsGivesTheSameMesh) {
  const std::string text = prismText();
  const pipeline::HexMeshResult base = meshOf(text);
  ASSERT_TRUE(base.valid());
  ASSERT_GT(base.quantization.hexes, 1);
  for (int exponent : {40, -40}) {
    SCOPED_TRACE(exponent);
    const pipeline::HexMeshResult r = meshOf(scaled(text, exponent));
    EXPECT_EQ(r.quantization.q, base.quantization.q);
    EXPECT_EQ(r.quantization.hexes, base.quantization.hexes);
    EXPECT_EQ(r.mesh.mesh.numHexes(), base.mesh.mesh.numHexes());
    EXPECT_TRUE(r.valid());
    EXPECT_NEAR(r.quality.minScaledJacobian, base.quality.minScaledJacobian, 1e-6);
    EXPECT_NEAR(r.quality.meanScaledJacobian, base.quality.meanScaledJacobian, 1e-6);
  }
}

/// The prism as a map in memory with every coordinate multiplied by `factor` (or, if nan,
/// vertex 3's x set to NaN): what a library user who builds maps without the reader may pass.
mesh::SeamlessMap prismInMemory(double factor) {
  generate::PrismOptions o;
  o.valence = 5;
  o.withWalls = true;
  mesh::SeamlessMap map = generate::singularPrism(o);
  core::IdVector<core::VertexId, core::Vec3d> positions = map.mesh.positions();
  core::IdVector<core::TetId, mesh::TetVertices> tets;
  for (core::TetId t : map.mesh.tets()) tets.push_back(map.mesh.tetVertices(t));
  if (std::isnan(factor)) {
    positions[core::VertexId::fromIndex(3)][0] = factor;
  } else {
    for (core::Vec3d& p : positions) p = p * factor;
  }
  map.mesh = mesh::TetMesh(std::move(positions), std::move(tets));
  return map;
}

TEST(ScaleInvariance, PrepareRefusesMapsBuiltInMemoryOutsideTheScale) {
  for (double factor : {1e150, 1e-150, std::nan("")}) {
    SCOPED_TRACE(factor);
    try {
      (void)pipeline::prepare(prismInMemory(factor));
      ADD_FAILURE() << "prepare accepted coordinates scaled by " << factor;
    } catch (const core::Error& e) {
      EXPECT_EQ(e.code(), core::ErrorCode::kInvalidInput) << e.what();
      const std::string expected = std::isnan(factor) ? "vertex 3 has a non-finite"
                                   : factor > 1       ? "coordinate of magnitude"
                                                      : "bounding box is only";
      EXPECT_NE(e.message().find(expected), std::string::npos) << e.what();
    }
  }
  // Within the bounds the in-memory map is prepared as its file would be.
  EXPECT_EQ(pipeline::prepare(prismInMemory(1e40)).tm.blocks.size(),
            pipeline::prepare(prismInMemory(1)).tm.blocks.size());
}

}  // namespace

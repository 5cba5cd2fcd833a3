// Messages that must say what is wrong, compactly: NUL bytes and devices as input, bad feature
// face indices, tiny residuals, and object coordinates too large or too small for double
// precision (refused at read time: boxes scaled by 1e150 and 1e-150).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "flexhex/analysis/transitions.hpp"
#include "flexhex/core/error.hpp"
#include "flexhex/generate/shapes.hpp"
#include "flexhex/io/hexex_reader.hpp"
#include "flexhex/io/hexex_writer.hpp"
#include "flexhex/mesh/seamless_map.hpp"

namespace {

namespace io = flexhex::io;
using flexhex::core::Error;
using flexhex::core::ErrorCode;
using flexhex::core::Rational;

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

/// The error `f` throws (code and what()), or a failure.
template <class F>
Error errorOf(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "accepted";
  return Error(ErrorCode::kInternal, "no error");
}

/// generate::box as .hexex text with every vertex coordinate multiplied by `factor`.
std::string scaledBox(double factor) {
  flexhex::generate::BoxOptions b;
  b.nx = b.ny = b.nz = 2;
  b.withWalls = true;
  std::istringstream in(io::formatHexex(flexhex::generate::box(b)));
  std::ostringstream out;
  std::size_t n = 0;
  in >> n;
  out << n << '\n';
  for (std::size_t i = 0; i < n; ++i) {
    double x = 0, y = 0, z = 0;
    in >> x >> y >> z;
    char buf[128];
    std::snprintf(buf, sizeof buf, "%.17g %.17g %.17g\n", x * factor, y * factor, z * factor);
    out << buf;
  }
  out << in.rdbuf();
  return out.str();
}

TEST(Messages, CoordinatesOutOfTheDoubleSafeRangeAreRefusedAtReadTime) {
  const Error huge = errorOf([] { (void)io::parseHexex(scaledBox(1e150), "big.hexex"); });
  EXPECT_EQ(huge.code(), ErrorCode::kInvalidInput);
  EXPECT_TRUE(contains(huge.message(), "coordinate of magnitude")) << huge.what();
  EXPECT_TRUE(contains(huge.message(), "scale the mesh down")) << huge.what();
  EXPECT_GT(huge.where().line, 1u);  // the offending vertex's line

  const Error tiny = errorOf([] { (void)io::parseHexex(scaledBox(1e-150), "small.hexex"); });
  EXPECT_EQ(tiny.code(), ErrorCode::kInvalidInput);
  EXPECT_TRUE(contains(tiny.message(), "bounding box is only")) << tiny.what();
  EXPECT_TRUE(contains(tiny.message(), "scale the mesh up")) << tiny.what();

  // Read as data only, on request.
  io::HexexReadOptions asData;
  asData.refuseExtremeCoordinates = false;
  EXPECT_NO_THROW((void)io::parseHexex(scaledBox(1e150), "big.hexex", asData));

  // Within the bounds (coordinates up to 2·factor, extent 2·factor) the same box reads.
  for (double factor : {1.0, 4e49, 1e-50, 1e-20, 1e40})
    EXPECT_NO_THROW((void)io::parseHexex(scaledBox(factor), "ok.hexex")) << factor;
}

TEST(Messages, NulBytesSayTheFileIsNotText) {
  const std::string text = std::string("2\n0 0 0\n\0 0 0\n", 14);
  const Error e = errorOf([&] { (void)io::parseHexex(text, "bin.hexex"); });
  EXPECT_EQ(e.code(), ErrorCode::kParse);
  EXPECT_TRUE(contains(e.message(), "NUL byte")) << e.what();
  EXPECT_TRUE(contains(e.message(), "not a text .hexex")) << e.what();
  EXPECT_EQ(e.where().line, 3u);
}

TEST(Messages, DevZeroIsNotAnEmptyFile) {
  // Used to read as empty ("file ends before the vertex count"); must stop at the first NUL
  // (not read on forever) and say so.
  const Error e = errorOf([] { (void)io::readHexex("/dev/zero"); });
  EXPECT_EQ(e.code(), ErrorCode::kParse);
  EXPECT_TRUE(contains(e.message(), "NUL byte")) << e.what();
  EXPECT_FALSE(contains(e.message(), "file ends")) << e.what();
  // /dev/null is an empty stream: that one does end before the vertex count.
  const Error empty = errorOf([] { (void)io::readHexex("/dev/null"); });
  EXPECT_TRUE(contains(empty.message(), "file ends before the vertex count")) << empty.what();
}

TEST(Messages, BadFeatureFaceIndexIsCalledSo) {
  flexhex::generate::BoxOptions b;
  b.withWalls = true;
  b.withFeatures = true;
  std::string text = io::formatHexex(flexhex::generate::box(b));
  // The last line is a feature face: break its last index.
  ASSERT_EQ(text.back(), '\n');
  const std::size_t lastLine = text.rfind('\n', text.size() - 2) + 1;
  const std::size_t lastSpace = text.rfind(' ');
  ASSERT_GT(lastSpace, lastLine);
  text = text.substr(0, lastSpace + 1) + "x\n";
  const Error e = errorOf([&] { (void)io::parseHexex(text, "f.hexex"); });
  EXPECT_EQ(e.code(), ErrorCode::kParse);
  EXPECT_TRUE(contains(e.message(), "feature face vertex index")) << e.what();
  EXPECT_FALSE(contains(e.message(), "feature vertex index")) << e.what();
}

TEST(Messages, TinyResidualsPrintInExponentNotation) {
  flexhex::generate::BoxOptions b;
  b.nx = b.ny = b.nz = 2;
  flexhex::mesh::SeamlessMap map = flexhex::generate::box(b);
  // Perturb u (= 0) of one corner of a tet at the boundary vertex (0, 1, 1) by 2^-100: exact in
  // double, so the residual is about 1e-30 and used to print as 0.000000.
  flexhex::core::VertexId v;
  for (flexhex::core::VertexId w : map.mesh.vertices()) {
    const auto& p = map.mesh.position(w);
    if (p[0] == 0 && p[1] == 1 && p[2] == 1) v = w;
  }
  ASSERT_TRUE(v.isValid());
  const flexhex::core::TetId t = map.mesh.vertexTets(v).front();
  const int corner = map.mesh.localCorner(t, v);
  Rational delta(1);
  delta /= Rational(mpz_class(1) << 100);
  map.params.set(t, corner, 0, map.params.value(t, corner, 0) + delta);
  flexhex::mesh::refreshDoubleParams(map);
  const Error e = errorOf([&] { (void)flexhex::analysis::computeTransitions(map); });
  EXPECT_EQ(e.code(), ErrorCode::kNotSeamless);
  EXPECT_TRUE(contains(e.message(), "e-31")) << e.message();
  EXPECT_FALSE(contains(e.message(), "0.000000")) << e.message();
}

}  // namespace

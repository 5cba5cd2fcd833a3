#include <gtest/gtest.h>

#include <unistd.h>
#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "flexhex/core/error.hpp"
#include "flexhex/generate/shapes.hpp"
#include "flexhex/io/hexex_reader.hpp"
#include "flexhex/io/hexex_writer.hpp"

using flexhex::core::ErrorCode;
using flexhex::core::IdVector;
using flexhex::core::Rational;
using flexhex::core::TetId;
using flexhex::core::Vec3d;
using flexhex::core::Vec3Q;
using flexhex::core::VertexId;
using flexhex::mesh::SeamlessMap;
using flexhex::mesh::TetMesh;

namespace {

/// Same mesh, parameters, walls and features; positions compared bit for bit.
void expectSameMap(const SeamlessMap& a, const SeamlessMap& b) {
  ASSERT_EQ(a.mesh.numVertices(), b.mesh.numVertices());
  ASSERT_EQ(a.mesh.numTets(), b.mesh.numTets());
  for (VertexId v : a.mesh.vertices()) {
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_EQ(std::bit_cast<std::uint64_t>(a.mesh.position(v)[k]),
                std::bit_cast<std::uint64_t>(b.mesh.position(v)[k]))
          << "vertex " << v << " coordinate " << k << ": " << a.mesh.position(v)[k] << " vs "
          << b.mesh.position(v)[k];
    }
  }
  for (TetId t : a.mesh.tets()) {
    EXPECT_EQ(a.mesh.tetVertices(t), b.mesh.tetVertices(t)) << "tet " << t;
    EXPECT_EQ(a.params[t], b.params[t]) << "tet " << t;
  }
  // Element ids follow from the tets, so equal id lists name equal elements; compare the
  // vertex triples too, independently of how ids are assigned.
  ASSERT_EQ(a.walls.size(), b.walls.size());
  for (std::size_t i = 0; i < a.walls.size(); ++i)
    EXPECT_EQ(a.mesh.faceVertices(a.walls[i]), b.mesh.faceVertices(b.walls[i]));
  EXPECT_EQ(a.walls, b.walls);
  EXPECT_EQ(a.features.vertices, b.features.vertices);
  EXPECT_EQ(a.features.edges, b.features.edges);
  EXPECT_EQ(a.features.faces, b.features.faces);
  EXPECT_EQ(a.hasWallSection, b.hasWallSection);
}

SeamlessMap roundTrip(const SeamlessMap& map) {
  // The format carries any double (awkwardTet has DBL_MAX coordinates); the reader's refusal
  // of coordinates too large for the geometry stages is not what these tests are about.
  flexhex::io::HexexReadOptions options;
  options.refuseExtremeCoordinates = false;
  return flexhex::io::parseHexex(flexhex::io::formatHexex(map), "round-trip", options);
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::vector<std::string> tokens(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string t; in >> t;) out.push_back(t);
  return out;
}

/// A single tet with awkward coordinates and large / negative / fractional parameters.
SeamlessMap awkwardTet() {
  IdVector<VertexId, Vec3d> positions;
  positions.push_back(Vec3d(0.1, -0.0, 1.0 / 3.0));
  positions.push_back(Vec3d(std::numeric_limits<double>::denorm_min(), 1e-310, std::numbers::pi));
  positions.push_back(Vec3d(std::numeric_limits<double>::max(), -1e300, 123456789.123456789));
  positions.push_back(Vec3d(std::numeric_limits<double>::min(), std::nextafter(1.0, 2.0), -2.5));
  IdVector<TetId, flexhex::mesh::TetVertices> tets;
  tets.push_back({VertexId(0), VertexId(1), VertexId(2), VertexId(3)});
  SeamlessMap map;
  map.mesh = TetMesh(std::move(positions), std::move(tets));
  mpz_class big;
  mpz_ui_pow_ui(big.get_mpz_t(), 2, 100);
  const Rational x(big, mpz_class(3));
  const Vec3Q p0(Rational(-1, 3), Rational(5), Rational(-7, 4));
  // p0 + positive multiples of the axes: positive parametric volume.
  map.params.push_back(
      {p0, p0 + Vec3Q(x, 0, 0), p0 + Vec3Q(0, Rational(1, 1000003), 0), p0 + Vec3Q(0, 0, 2)});
  flexhex::mesh::refreshDoubleParams(map);
  return map;
}

std::filesystem::path tempPath(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("flexhex_writer_" + std::to_string(::getpid()) + "_" + name);
}

}  // namespace

TEST(HexexWriter, PlainBoxHasOnlyVerticesAndTets) {
  flexhex::generate::BoxOptions o;
  o.nx = 2;
  const SeamlessMap map = flexhex::generate::box(o);
  const std::string text = flexhex::io::formatHexex(map);
  const std::vector<std::string> ls = lines(text);
  const std::size_t n = map.mesh.numVertices(), m = map.mesh.numTets();
  ASSERT_EQ(ls.size(), 2 + n + m);
  EXPECT_EQ(ls[0], std::to_string(n));
  EXPECT_EQ(ls[1 + n], std::to_string(m));
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(tokens(ls[1 + i]).size(), 3u);
  for (std::size_t i = 0; i < m; ++i) {
    const std::vector<std::string> tk = tokens(ls[2 + n + i]);
    ASSERT_EQ(tk.size(), 16u);
    // Integer parameters are written without a denominator.
    for (std::size_t k = 4; k < 16; ++k) EXPECT_EQ(tk[k].find('/'), std::string::npos) << tk[k];
  }
  const SeamlessMap back = roundTrip(map);
  expectSameMap(map, back);
  EXPECT_FALSE(back.hasWallSection);
  EXPECT_TRUE(back.exactSyntax);
}

TEST(HexexWriter, ParametersAreExactFractions) {
  flexhex::generate::BoxOptions o;
  o.scale = Rational(2, 3);
  const SeamlessMap map = flexhex::generate::box(o);
  const std::string text = flexhex::io::formatHexex(map);
  EXPECT_NE(text.find("2/3"), std::string::npos);
  EXPECT_EQ(text.find('.'), std::string::npos);  // no decimal anywhere: integer coordinates
  expectSameMap(map, roundTrip(map));
}

TEST(HexexWriter, AwkwardNumbersRoundTripExactly) {
  const SeamlessMap map = awkwardTet();
  const SeamlessMap back = roundTrip(map);
  expectSameMap(map, back);
  EXPECT_TRUE(std::signbit(back.mesh.position(VertexId(0))[1]));  // −0 stays −0
  // Every parameter token uses the exact syntax and reads back to the same rational.
  const std::vector<std::string> ls = lines(flexhex::io::formatHexex(map));
  ASSERT_EQ(ls.size(), 7u);
  const std::vector<std::string> tk = tokens(ls[6]);
  ASSERT_EQ(tk.size(), 16u);
  for (std::size_t c = 0; c < 4; ++c) {
    for (std::size_t k = 0; k < 3; ++k) {
      const std::string& token = tk[4 + 3 * c + k];
      EXPECT_TRUE(flexhex::core::isIntegerOrFractionSyntax(token)) << token;
      EXPECT_EQ(flexhex::core::parseRational(token), map.params[TetId(0)][c][k]) << token;
    }
  }
}

TEST(HexexWriter, DecimalInputIsWrittenExactly) {
  // Decimal parameters are rationals; the writer turns them into num/den without loss.
  const std::string text =
      "4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n1\n"
      "0 1 2 3 0.1 0 0 1.1 0 0 0.1 2.5e-1 0 0.1 0 1e-3\n";
  const SeamlessMap map = flexhex::io::parseHexex(text, "decimal");
  EXPECT_FALSE(map.exactSyntax);
  const std::string written = flexhex::io::formatHexex(map);
  EXPECT_NE(written.find("1/10 0 0 11/10 0 0 1/10 1/4 0 1/10 0 1/1000"), std::string::npos)
      << written;
  const SeamlessMap back = flexhex::io::parseHexex(written, "exact");
  EXPECT_TRUE(back.exactSyntax);
  expectSameMap(map, back);
}

TEST(HexexWriter, GeneratedShapesRoundTripWithAndWithoutWallsAndFeatures) {
  for (bool walls : {false, true}) {
    for (bool features : {false, true}) {
      SCOPED_TRACE(testing::Message() << "walls=" << walls << " features=" << features);
      flexhex::generate::BoxOptions b;
      b.nx = 3;
      b.ny = 2;
      b.nz = 1;
      b.scale = Rational(5, 7);
      b.withWalls = walls;
      if (walls) b.wallPlanesU = {1};
      b.withFeatures = features;
      const SeamlessMap box = flexhex::generate::box(b);
      const SeamlessMap boxBack = roundTrip(box);
      expectSameMap(box, boxBack);
      EXPECT_EQ(boxBack.hasWallSection, walls || features);
      EXPECT_EQ(boxBack.walls.empty(), !walls);
      EXPECT_EQ(boxBack.features.edges.empty(), !features);

      for (int k : {3, 5}) {
        flexhex::generate::PrismOptions p;
        p.valence = k;
        p.withWalls = walls;
        p.withFeatures = features;
        const SeamlessMap prism = flexhex::generate::singularPrism(p);
        expectSameMap(prism, roundTrip(prism));
      }
    }
  }
}

TEST(HexexWriter, SectionLayout) {
  flexhex::generate::BoxOptions o;
  o.withWalls = true;
  o.withFeatures = true;
  const SeamlessMap map = flexhex::generate::box(o);
  const std::vector<std::string> ls = lines(flexhex::io::formatHexex(map));
  const std::size_t n = map.mesh.numVertices(), m = map.mesh.numTets();
  const std::size_t w = map.walls.size();
  const auto& f = map.features;
  ASSERT_EQ(ls.size(), 2 + n + m + 1 + w + 1 + f.vertices.size() + f.edges.size() + f.faces.size());
  std::size_t at = 2 + n + m;
  EXPECT_EQ(ls[at++], std::to_string(w));
  for (std::size_t i = 0; i < w; ++i, ++at) {
    const std::vector<std::string> tk = tokens(ls[at]);
    ASSERT_EQ(tk.size(), 4u);
    EXPECT_EQ(tk[3], "0");
    const auto& fv = map.mesh.faceVertices(map.walls[i]);
    for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(tk[k], std::to_string(fv[k].index()));
  }
  EXPECT_EQ(ls[at++], std::to_string(f.vertices.size()) + " " + std::to_string(f.edges.size()) +
                          " " + std::to_string(f.faces.size()));
  for (std::size_t i = 0; i < f.vertices.size(); ++i, ++at)
    EXPECT_EQ(ls[at], std::to_string(f.vertices[i].index()));
  for (std::size_t i = 0; i < f.edges.size(); ++i, ++at) {
    const auto& ev = map.mesh.edgeVertices(f.edges[i]);
    EXPECT_EQ(ls[at], std::to_string(ev[0].index()) + " " + std::to_string(ev[1].index()));
  }
  for (std::size_t i = 0; i < f.faces.size(); ++i, ++at) EXPECT_EQ(tokens(ls[at]).size(), 3u);
}

TEST(HexexWriter, EmptyWallSectionIsKept) {
  SeamlessMap map = flexhex::generate::box({});
  map.hasWallSection = true;
  const std::string text = flexhex::io::formatHexex(map);
  ASSERT_GE(text.size(), 9u);
  EXPECT_EQ(text.substr(text.size() - 9), "\n0\n0 0 0\n");
  const SeamlessMap back = roundTrip(map);
  EXPECT_TRUE(back.hasWallSection);
  EXPECT_TRUE(back.walls.empty());
  expectSameMap(map, back);
}

TEST(HexexWriter, FeaturesWithoutWallSectionFlagStillWriteBothSections) {
  SeamlessMap map = flexhex::generate::box({});
  map.features.vertices = {VertexId(0), VertexId(7)};
  map.hasWallSection = false;
  const SeamlessMap back = roundTrip(map);
  EXPECT_TRUE(back.hasWallSection);  // a feature section needs a wall section before it
  EXPECT_EQ(back.features.vertices, map.features.vertices);
  EXPECT_TRUE(back.walls.empty());
}

TEST(HexexWriter, WritesFilesThatReadBack) {
  flexhex::generate::PrismOptions p;
  p.valence = 5;
  p.withWalls = true;
  p.withFeatures = true;
  const SeamlessMap map = flexhex::generate::singularPrism(p);
  const std::filesystem::path path = tempPath("prism.hexex");
  flexhex::io::writeHexex(map, path);
  const SeamlessMap back = flexhex::io::readHexex(path);
  expectSameMap(map, back);
  // The file holds exactly formatHexex's text; writing again replaces it.
  std::ifstream in(path, std::ios::binary);
  std::ostringstream onDisk;
  onDisk << in.rdbuf();
  EXPECT_EQ(onDisk.str(), flexhex::io::formatHexex(map));
  const SeamlessMap small = flexhex::generate::box({});
  flexhex::io::writeHexex(small, path);
  expectSameMap(small, flexhex::io::readHexex(path));
  std::filesystem::remove(path);
}

TEST(HexexWriter, UnwritablePathIsAnIoError) {
  const SeamlessMap map = flexhex::generate::box({});
  const std::filesystem::path dir = tempPath("dir");
  std::filesystem::create_directories(dir);
  for (const std::filesystem::path& bad : {dir / "missing" / "x.hexex", dir}) {
    try {
      flexhex::io::writeHexex(map, bad);
      ADD_FAILURE() << "no error for " << bad;
    } catch (const flexhex::core::Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kIo) << e.what();
      EXPECT_EQ(e.where().file, bad.string());
    }
  }
  std::filesystem::remove_all(dir);
}

TEST(HexexWriter, RejectsMapsThatCannotBeReadBack) {
  auto expectInvalid = [](const SeamlessMap& map) {
    try {
      (void)flexhex::io::formatHexex(map);
      ADD_FAILURE() << "no error";
    } catch (const flexhex::core::Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument) << e.what();
    }
  };
  for (double bad : {std::numeric_limits<double>::infinity(), std::nan("")}) {
    SeamlessMap map = awkwardTet();
    IdVector<VertexId, Vec3d> positions = map.mesh.positions();
    positions[VertexId(2)][1] = bad;
    IdVector<TetId, flexhex::mesh::TetVertices> tets;
    tets.push_back(map.mesh.tetVertices(TetId(0)));
    map.mesh = TetMesh(std::move(positions), std::move(tets));
    expectInvalid(map);
  }
  SeamlessMap missingParams = flexhex::generate::box({});
  missingParams.params.resize(missingParams.params.size() - 1);
  expectInvalid(missingParams);
  SeamlessMap badWall = flexhex::generate::box({});
  badWall.walls.push_back(flexhex::core::FaceId::fromIndex(badWall.mesh.numFaces()));
  expectInvalid(badWall);
}

// The streaming writer hands the text on in ~1 MiB pieces; the pieces must join to exactly the
// text formatHexex builds whole, including the wall and feature sections after the last piece.
TEST(HexexWriter, StreamedTextEqualsFormattedText) {
  flexhex::generate::BoxOptions o;
  o.nx = 24;
  o.ny = 20;
  o.nz = 16;
  o.scale = flexhex::core::Rational(7, 3);  // fractions: long parameter tokens
  o.withWalls = true;
  o.wallPlanesU = {5, 11};
  o.withFeatures = true;
  const SeamlessMap map = flexhex::generate::box(o);
  const std::string whole = flexhex::io::formatHexex(map);
  ASSERT_GT(whole.size(), std::size_t{3} << 20);  // several pieces
  std::ostringstream streamed;
  flexhex::io::writeHexex(map, streamed);
  EXPECT_TRUE(streamed.str() == whole)
      << "streamed " << streamed.str().size() << " bytes, formatted " << whole.size();
}

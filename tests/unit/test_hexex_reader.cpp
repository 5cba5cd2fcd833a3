// The .hexex reader against every class of bad input, and the valid edge cases it must accept.
//
// Inputs are built here as strings (a unit cube in 5 tets with the identity map, and a few
// small non-manifold configurations). Every rejection must be a core::Error with the right
// code whose what() starts with "name:LINE:" and says what is wrong.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "flexhex/core/error.hpp"
#include "flexhex/core/rational.hpp"
#include "flexhex/io/hexex_reader.hpp"
#include "flexhex/mesh/seamless_map.hpp"

// Address-space limits cannot be used under AddressSanitizer (it reserves terabytes).
#if defined(__SANITIZE_ADDRESS__)
#define FLEXHEX_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define FLEXHEX_TEST_ASAN 1
#endif
#endif

namespace {

namespace io = flexhex::io;
using flexhex::core::Error;
using flexhex::core::ErrorCode;
using flexhex::core::Rational;
using flexhex::core::Vec3Q;
using flexhex::mesh::SeamlessMap;

constexpr const char* kName = "test.hexex";

// ---- building inputs ----------------------------------------------------------------------

/// A .hexex file as sections of lines, so tests can break one line and know its number.
struct HexexText {
  std::vector<std::string> vertices;
  std::vector<std::string> tets;
  bool walls = false;
  std::vector<std::string> wallLines;
  bool features = false;
  std::vector<std::string> featureVertices, featureEdges, featureFaces;

  [[nodiscard]] std::vector<std::string> lines() const {
    std::vector<std::string> out;
    out.push_back(std::to_string(vertices.size()));
    out.insert(out.end(), vertices.begin(), vertices.end());
    out.push_back(std::to_string(tets.size()));
    out.insert(out.end(), tets.begin(), tets.end());
    if (walls) {
      out.push_back(std::to_string(wallLines.size()));
      out.insert(out.end(), wallLines.begin(), wallLines.end());
    }
    if (features) {
      out.push_back(std::to_string(featureVertices.size()) + " " +
                    std::to_string(featureEdges.size()) + " " +
                    std::to_string(featureFaces.size()));
      for (const auto* list : {&featureVertices, &featureEdges, &featureFaces})
        out.insert(out.end(), list->begin(), list->end());
    }
    return out;
  }
  [[nodiscard]] std::string str() const { return join(lines()); }

  // 1-based line numbers of records (the count lines come first).
  [[nodiscard]] std::size_t vertexLine(std::size_t i) const { return 2 + i; }
  [[nodiscard]] std::size_t tetCountLine() const { return 2 + vertices.size(); }
  [[nodiscard]] std::size_t tetLine(std::size_t i) const { return tetCountLine() + 1 + i; }
  [[nodiscard]] std::size_t wallCountLine() const { return tetLine(tets.size()); }
  [[nodiscard]] std::size_t wallLine(std::size_t i) const { return wallCountLine() + 1 + i; }
  [[nodiscard]] std::size_t featureCountLine() const { return wallLine(wallLines.size()); }
  [[nodiscard]] std::size_t featureLine(std::size_t i) const { return featureCountLine() + 1 + i; }

  static std::string join(const std::vector<std::string>& lines) {
    std::string s;
    for (const std::string& l : lines) s += l + "\n";
    return s;
  }
};

// Unit cube corners: vertex i = (i>>2 & 1, i>>1 & 1, i & 1), as in libHexEx's minimal example.
constexpr std::array<std::array<int, 3>, 8> kCorner{
    {{0, 0, 0}, {0, 0, 1}, {0, 1, 0}, {0, 1, 1}, {1, 0, 0}, {1, 0, 1}, {1, 1, 0}, {1, 1, 1}}};
// Four corner tets and the central one, all positively oriented.
constexpr std::array<std::array<int, 4>, 5> kCubeTets{
    {{0, 4, 2, 1}, {4, 7, 2, 1}, {1, 7, 2, 3}, {1, 4, 7, 5}, {4, 2, 7, 6}}};

enum class Syntax { kDecimal, kFraction };

std::string number(int v, Syntax syntax) {
  // "3/3" rather than "1": the fraction path, and canonicalisation, get exercised.
  if (syntax == Syntax::kDecimal) return v == 0 ? "0.0" : std::to_string(v) + ".0";
  return std::to_string(3 * v) + "/3";
}

std::string tetLine(const std::array<int, 4>& t, const std::array<std::array<int, 3>, 4>& params,
                    Syntax syntax) {
  std::string s;
  for (int v : t) s += std::to_string(v) + " ";
  for (const auto& p : params)
    for (int x : p) s += number(x, syntax) + " ";
  s.pop_back();
  return s;
}

/// A tet whose parameters are its corners' coordinates (identity map).
std::string identityTet(const std::array<int, 4>& t, Syntax syntax = Syntax::kDecimal) {
  return tetLine(t, {kCorner[t[0]], kCorner[t[1]], kCorner[t[2]], kCorner[t[3]]}, syntax);
}

HexexText cube(Syntax syntax = Syntax::kDecimal) {
  HexexText h;
  for (const auto& c : kCorner)
    h.vertices.push_back(number(c[0], syntax) + " " + number(c[1], syntax) + " " +
                         number(c[2], syntax));
  for (const auto& t : kCubeTets) h.tets.push_back(identityTet(t, syntax));
  return h;
}

/// The cube with three boundary walls and one interior wall, and features on one corner.
HexexText cubeWithWallsAndFeatures(Syntax syntax = Syntax::kFraction) {
  HexexText h = cube(syntax);
  h.walls = true;
  h.wallLines = {"0 4 2 0", "0 2 1 0", "0 4 1 0", "4 2 1 0"};
  h.features = true;
  h.featureVertices = {"0", "7"};
  h.featureEdges = {"0 4", "0 1", "0 2"};
  h.featureFaces = {"0 4 2", "0 2 1"};
  return h;
}

/// Vertices given as integer coordinates; tets with the identity map.
HexexText fromCoordinates(const std::vector<std::array<int, 3>>& points,
                          const std::vector<std::array<int, 4>>& tets) {
  HexexText h;
  for (const auto& p : points)
    h.vertices.push_back(std::to_string(p[0]) + " " + std::to_string(p[1]) + " " +
                         std::to_string(p[2]));
  for (const auto& t : tets) {
    h.tets.push_back(
        tetLine(t, {points[t[0]], points[t[1]], points[t[2]], points[t[3]]}, Syntax::kFraction));
  }
  return h;
}

// ---- checking errors ------------------------------------------------------------------------

/// Parses `text`; succeeds if it throws core::Error with `code`, a what() beginning with
/// "test.hexex:LINE:" and containing `fragment`.
::testing::AssertionResult rejects(const std::string& text, ErrorCode code, std::size_t line,
                                   const std::string& fragment,
                                   const io::HexexReadOptions& options = {}) {
  try {
    const SeamlessMap map = io::parseHexex(text, kName, options);
    return ::testing::AssertionFailure() << "accepted (" << map.mesh.numTets() << " tets, "
                                         << map.mesh.numVertices() << " vertices)";
  } catch (const Error& e) {
    const std::string what = e.what();
    const std::string prefix = std::string(kName) + ":" + std::to_string(line) + ": ";
    if (e.code() != code) {
      return ::testing::AssertionFailure()
             << "wrong code " << flexhex::core::toString(e.code()) << " (want "
             << flexhex::core::toString(code) << "): " << what;
    }
    if (what.rfind(prefix, 0) != 0 || e.where().line != line) {
      return ::testing::AssertionFailure() << "want prefix '" << prefix << "': " << what;
    }
    if (what.find(fragment) == std::string::npos) {
      return ::testing::AssertionFailure() << "no '" << fragment << "' in: " << what;
    }
    // Hostile tokens are quoted shortened: messages stay short whatever the input.
    if (what.size() > 2000) {
      return ::testing::AssertionFailure() << "message of " << what.size() << " bytes";
    }
    return ::testing::AssertionSuccess();
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "non-Error exception: " << e.what();
  }
}

::testing::AssertionResult parseFails(const std::string& text, std::size_t line,
                                      const std::string& fragment) {
  return rejects(text, ErrorCode::kParse, line, fragment);
}
::testing::AssertionResult invalid(const std::string& text, std::size_t line,
                                   const std::string& fragment) {
  return rejects(text, ErrorCode::kInvalidInput, line, fragment);
}

std::string firstLines(const HexexText& h, std::size_t n) {
  std::vector<std::string> l = h.lines();
  l.resize(n);
  return HexexText::join(l);
}

Vec3Q q3(int x, int y, int z) {
  return {Rational(x), Rational(y), Rational(z)};
}

// ---- valid input --------------------------------------------------------------------------

void expectCubeTopology(const SeamlessMap& map) {
  EXPECT_EQ(map.mesh.numVertices(), 8u);
  EXPECT_EQ(map.mesh.numTets(), 5u);
  EXPECT_EQ(map.mesh.numFaces(), 16u);  // 4 interior (around the central tet) + 12 boundary
  EXPECT_EQ(map.mesh.numEdges(), 18u);  // 12 cube edges + 6 face diagonals
  std::size_t boundary = 0;
  for (auto f : map.mesh.faces()) boundary += map.mesh.isBoundary(f) ? 1 : 0;
  EXPECT_EQ(boundary, 12u);
  ASSERT_EQ(map.params.size(), 5u);
  ASSERT_EQ(map.paramsD.size(), 5u);
  for (auto t : map.mesh.tets()) {
    EXPECT_GT(flexhex::mesh::parametricVolume6(map, t), 0);
    for (int c = 0; c < 4; ++c) {
      const auto v = map.mesh.tetVertices(t)[static_cast<std::size_t>(c)];
      const auto& p = kCorner[v.index()];
      EXPECT_EQ(map.param(t, c), q3(p[0], p[1], p[2])) << "tet " << t << " corner " << c;
      EXPECT_EQ(map.paramsD[t][static_cast<std::size_t>(c)][0], p[0]);
    }
  }
  for (auto v : map.mesh.vertices()) {
    const auto& p = kCorner[v.index()];
    EXPECT_EQ(map.mesh.position(v)[0], p[0]);
    EXPECT_EQ(map.mesh.position(v)[1], p[1]);
    EXPECT_EQ(map.mesh.position(v)[2], p[2]);
  }
}

TEST(HexexReader, MinimalCubeDecimal) {
  io::HexexReadReport report;
  const SeamlessMap map = io::parseHexex(cube(Syntax::kDecimal).str(), kName, {}, &report);
  expectCubeTopology(map);
  EXPECT_FALSE(map.exactSyntax);
  EXPECT_FALSE(map.hasWallSection);
  EXPECT_TRUE(map.walls.empty());
  EXPECT_TRUE(map.features.vertices.empty());
  EXPECT_EQ(map.source, kName);
  EXPECT_TRUE(report.warnings.empty());
  EXPECT_EQ(report.invertedObjectTets, 0u);
}

TEST(HexexReader, MinimalCubeFraction) {
  const SeamlessMap map = io::parseHexex(cube(Syntax::kFraction).str(), kName);
  expectCubeTopology(map);
  EXPECT_TRUE(map.exactSyntax);
}

TEST(HexexReader, IntegerParametersAreExactSyntax) {
  HexexText h = cube();
  for (std::size_t i = 0; i < kCubeTets.size(); ++i) {
    const auto& t = kCubeTets[i];
    h.tets[i] =
        tetLine(t, {kCorner[t[0]], kCorner[t[1]], kCorner[t[2]], kCorner[t[3]]}, Syntax::kFraction);
  }
  h.tets[0] = "0 4 2 1 0 0 0 1 0 0 0 1 0 0 0 1";  // plain integers
  const SeamlessMap map = io::parseHexex(h.str(), kName);
  EXPECT_TRUE(map.exactSyntax);
  // Decimal vertex coordinates do not matter: only parameters count.
  EXPECT_EQ(map.mesh.numTets(), 5u);
}

TEST(HexexReader, OneDecimalParameterMakesSyntaxInexact) {
  HexexText h = cube(Syntax::kFraction);
  h.tets[2] = "1 7 2 3 0 0 1 1 1 1 0 1 0 0 1 1.0";
  EXPECT_FALSE(io::parseHexex(h.str(), kName).exactSyntax);
}

TEST(HexexReader, WallsAndFeatures) {
  io::HexexReadReport report;
  const SeamlessMap map = io::parseHexex(cubeWithWallsAndFeatures().str(), kName, {}, &report);
  expectCubeTopology(map);
  EXPECT_TRUE(map.exactSyntax);
  EXPECT_TRUE(map.hasWallSection);
  EXPECT_EQ(map.walls.size(), 4u);
  EXPECT_TRUE(std::is_sorted(map.walls.begin(), map.walls.end()));
  const auto interior = map.mesh.findFace(flexhex::core::VertexId(4), flexhex::core::VertexId(2),
                                          flexhex::core::VertexId(1));
  ASSERT_TRUE(interior.isValid());
  EXPECT_FALSE(map.mesh.isBoundary(interior));
  EXPECT_TRUE(std::binary_search(map.walls.begin(), map.walls.end(), interior));
  ASSERT_EQ(map.features.vertices.size(), 2u);
  EXPECT_EQ(map.features.vertices[0].index(), 0u);
  EXPECT_EQ(map.features.vertices[1].index(), 7u);
  EXPECT_EQ(map.features.edges.size(), 3u);
  EXPECT_EQ(map.features.faces.size(), 2u);
  for (auto e : map.features.edges) EXPECT_EQ(map.mesh.edgeVertices(e)[0].index(), 0u);
  EXPECT_EQ(report.duplicateWalls, 0u);
}

TEST(HexexReader, DuplicateWallsAndFeaturesAreMerged) {
  HexexText h = cubeWithWallsAndFeatures();
  h.wallLines.push_back("2 4 0 5/7");  // same facet as line 1, other order; distance ignored
  h.featureVertices.push_back("7");
  h.featureEdges.push_back("4 0");
  io::HexexReadReport report;
  const SeamlessMap map = io::parseHexex(h.str(), kName, {}, &report);
  EXPECT_EQ(map.walls.size(), 4u);
  EXPECT_EQ(report.duplicateWalls, 1u);
  EXPECT_EQ(report.warnings.size(), 1u);
  EXPECT_EQ(map.features.vertices.size(), 2u);
  EXPECT_EQ(map.features.edges.size(), 3u);
}

TEST(HexexReader, WallsWithoutDistance) {
  HexexText h = cubeWithWallsAndFeatures();
  h.wallLines = {"0 4 2", "0 2 1"};
  h.features = false;
  EXPECT_EQ(io::parseHexex(h.str(), kName).walls.size(), 2u);
}

TEST(HexexReader, EmptyWallSection) {
  const SeamlessMap map = io::parseHexex(cube().str() + "0\n", kName);
  EXPECT_TRUE(map.hasWallSection);
  EXPECT_TRUE(map.walls.empty());
  const SeamlessMap withFeatures = io::parseHexex(cube().str() + "0\n0 0 0\n", kName);
  EXPECT_TRUE(withFeatures.hasWallSection);
  EXPECT_TRUE(withFeatures.features.edges.empty());
}

TEST(HexexReader, WallsWithoutFeatureSection) {
  HexexText h = cubeWithWallsAndFeatures();
  h.features = false;
  const SeamlessMap map = io::parseHexex(h.str(), kName);
  EXPECT_EQ(map.walls.size(), 4u);
  EXPECT_TRUE(map.features.faces.empty());
}

TEST(HexexReader, CrlfLineEndings) {
  std::string text;
  for (const std::string& l : cubeWithWallsAndFeatures().lines()) text += l + "\r\n";
  const SeamlessMap map = io::parseHexex(text, kName);
  expectCubeTopology(map);
  EXPECT_EQ(map.walls.size(), 4u);
  EXPECT_EQ(map.features.faces.size(), 2u);
  // Line numbers stay right with CRLF.
  std::string bad = text;
  bad.replace(bad.find("0 4 1 0"), 7, "0 4 1 x");
  EXPECT_TRUE(parseFails(bad, cubeWithWallsAndFeatures().wallLine(2), "wall distance"));
}

TEST(HexexReader, BlankLinesAndTrailingWhitespace) {
  std::string text = "\n  \n";  // two blank lines first
  for (const std::string& l : cubeWithWallsAndFeatures().lines())
    text += "\t" + l + " \t \r\n \n";  // indentation, trailing blanks, a blank line after each
  text += "\n\n   \n";
  const SeamlessMap map = io::parseHexex(text, kName);
  expectCubeTopology(map);
  EXPECT_EQ(map.features.edges.size(), 3u);
  // Errors count blank lines: tet 2 is record 13, i.e. physical line 2 + 2·13 − 1 = 27.
  std::string bad = text;
  bad.replace(bad.find("1 7 2 3"), 7, "1 7 2 9");
  EXPECT_TRUE(invalid(bad, 27, "tet 2 references vertex 9"));
}

TEST(HexexReader, NoTrailingNewline) {
  std::string text = cubeWithWallsAndFeatures().str();
  text.pop_back();
  EXPECT_EQ(io::parseHexex(text, kName).features.faces.size(), 2u);
  std::string plain = cube().str();
  plain.pop_back();
  EXPECT_EQ(io::parseHexex(plain, kName).mesh.numTets(), 5u);
}

TEST(HexexReader, NegativeZeroAndSigns) {
  HexexText h = cube();
  h.vertices[0] = "-0 -0.0 +0";
  h.tets[0] = "0 4 2 1 -0 -0.0 -0/7 +1 0 0 0 +2/2 0e5 -0 0 1";
  const SeamlessMap map = io::parseHexex(h.str(), kName);
  expectCubeTopology(map);
}

TEST(HexexReader, PlusSignFractionAndDecimalCoordinates) {
  HexexText h = cube(Syntax::kFraction);
  h.vertices[7] = "+1.0 +1/1 +1e0";  // a leading '+' was rejected for coordinates
  h.tets[0] = "0 4 2 1 0 0 0 +1/2 0 0 0 +1/2 0 0 0 +1/2";
  const SeamlessMap map = io::parseHexex(h.str(), kName);
  EXPECT_EQ(map.mesh.position(flexhex::core::VertexId(7))[0], 1.0);
  EXPECT_EQ(map.mesh.position(flexhex::core::VertexId(7))[1], 1.0);
  const Rational half(1, 2);
  EXPECT_EQ(map.param(flexhex::core::TetId(0), 1), Vec3Q(half, Rational(0), Rational(0)));
  EXPECT_TRUE(map.exactSyntax);
}

TEST(HexexReader, DecimalParametersAreExact) {
  HexexText h = cube();
  // Scaled identity: u = x/1000, so corner 1 of tet 0 is 1e-3, written four ways.
  h.tets[0] = "0 4 2 1 0 0 0 1e-3 0 0 0 0.001 0 0 0 1E-0000000003";
  const SeamlessMap map = io::parseHexex(h.str(), kName);
  const Rational milli(1, 1000);
  EXPECT_EQ(map.param(flexhex::core::TetId(0), 1)[0], milli);
  EXPECT_EQ(map.param(flexhex::core::TetId(0), 2)[1], milli);
  EXPECT_EQ(map.param(flexhex::core::TetId(0), 3)[2], milli);
  EXPECT_FALSE(map.exactSyntax);

  h.tets[0] = "0 4 2 1 0 0 0 0.1 0 0 0 2.5E+2 0 0 0 .5";
  const SeamlessMap m2 = io::parseHexex(h.str(), kName);
  EXPECT_EQ(m2.param(flexhex::core::TetId(0), 1)[0], Rational(1, 10));  // not the double 0.1
  EXPECT_EQ(m2.param(flexhex::core::TetId(0), 2)[1], Rational(250));
  EXPECT_EQ(m2.param(flexhex::core::TetId(0), 3)[2], Rational(1, 2));
}

TEST(HexexReader, LongExactParametersAreKept) {
  HexexText h = cube();
  // 1 - 10^-60 as a fraction with 60-digit denominator: exactness beyond double precision.
  const std::string den = "1" + std::string(60, '0');
  const std::string num = std::string(60, '9');
  h.tets[0] = "0 4 2 1 0 0 0 " + num + "/" + den + " 0 0 0 1 0 0 0 1";
  const SeamlessMap map = io::parseHexex(h.str(), kName);
  mpz_class n(num), d(den);
  EXPECT_EQ(map.param(flexhex::core::TetId(0), 1)[0], Rational(n, d));
  EXPECT_NE(map.param(flexhex::core::TetId(0), 1)[0], Rational(1));
}

TEST(HexexReader, TinyCoordinatesUnderflowToZero) {
  HexexText h = cube();
  h.vertices[0] = "1e-400 -1e-4000 0";
  const SeamlessMap map = io::parseHexex(h.str(), kName);
  EXPECT_EQ(map.mesh.position(flexhex::core::VertexId(0))[0], 0.0);
  EXPECT_EQ(map.mesh.position(flexhex::core::VertexId(0))[1], 0.0);
}

TEST(HexexReader, ReportsUnreferencedVerticesAndInvertedObjectTets) {
  HexexText h = cube();
  h.vertices.push_back("5 5 5");  // in no tet
  // Mirror the geometry (x -> -x) but keep the map: object volumes turn negative.
  for (std::size_t i = 0; i < 8; ++i) {
    const auto& c = kCorner[i];
    h.vertices[i] = std::to_string(-c[0]) + " " + std::to_string(c[1]) + " " + std::to_string(c[2]);
  }
  io::HexexReadReport report;
  const SeamlessMap map = io::parseHexex(h.str(), kName, {}, &report);
  EXPECT_EQ(map.mesh.numVertices(), 9u);
  EXPECT_EQ(report.unreferencedVertices, 1u);
  EXPECT_EQ(report.invertedObjectTets, 5u);
  EXPECT_EQ(report.warnings.size(), 2u);
}

TEST(HexexReader, InteriorVertexWithSphereLinkIsAccepted) {
  // An octahedron split into 8 tets around its centre (vertex 0): the centre's link is a sphere.
  const std::vector<std::array<int, 3>> p{{0, 0, 0},  {1, 0, 0}, {0, 1, 0}, {-1, 0, 0},
                                          {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  std::vector<std::array<int, 4>> tets;
  for (int i = 0; i < 4; ++i) {
    const int a = 1 + i;
    const int b = 1 + (i + 1) % 4;
    tets.push_back({0, a, b, 5});
    tets.push_back({0, b, a, 6});
  }
  const SeamlessMap map = io::parseHexex(fromCoordinates(p, tets).str(), kName);
  EXPECT_EQ(map.mesh.numTets(), 8u);
  EXPECT_FALSE(map.mesh.isBoundary(flexhex::core::VertexId(0)));
}

TEST(HexexReader, ReadsFileFromDisk) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("flexhex_reader_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto good = dir / "cube.hexex";
  std::ofstream(good, std::ios::binary) << cubeWithWallsAndFeatures().str();
  const SeamlessMap map = io::readHexex(good);
  EXPECT_EQ(map.mesh.numTets(), 5u);
  EXPECT_EQ(map.source, good.string());

  // Errors from a file name the path and line.
  const auto bad = dir / "bad.hexex";
  std::ofstream(bad, std::ios::binary) << "2\n0 0 0\n0 0 zero\n";
  try {
    io::readHexex(bad);
    ADD_FAILURE() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kParse);
    EXPECT_EQ(std::string(e.what()).rfind(bad.string() + ":3: ", 0), 0u) << e.what();
  }
  std::filesystem::remove_all(dir);
}

// ---- I/O errors ---------------------------------------------------------------------------

::testing::AssertionResult ioFails(const std::filesystem::path& path, const std::string& fragment,
                                   const io::HexexReadOptions& options = {}) {
  try {
    io::readHexex(path, options);
    return ::testing::AssertionFailure() << "accepted";
  } catch (const Error& e) {
    const std::string what = e.what();
    if (e.code() != ErrorCode::kIo) return ::testing::AssertionFailure() << "code: " << what;
    if (what.rfind(path.string() + ": ", 0) != 0 || what.find(fragment) == std::string::npos)
      return ::testing::AssertionFailure() << what;
    return ::testing::AssertionSuccess();
  }
}

TEST(HexexReader, MissingFileIsIoError) {
  EXPECT_TRUE(ioFails("/nonexistent/dir/missing.hexex", "cannot open"));
}

TEST(HexexReader, DirectoryIsIoError) {
  EXPECT_TRUE(ioFails(std::filesystem::temp_directory_path(), "directory"));
}

TEST(HexexReader, FileOverSizeLimitIsIoError) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("flexhex_big_" + std::to_string(::getpid()) + ".hexex");
  std::ofstream(path, std::ios::binary) << cube().str();
  io::HexexReadOptions options;
  options.maxFileBytes = 100;
  EXPECT_TRUE(ioFails(path, "more than the limit", options));
  std::filesystem::remove(path);
}

// ---- truncation ---------------------------------------------------------------------------

TEST(HexexReader, EmptyFile) {
  EXPECT_TRUE(parseFails("", 1, "file ends before the vertex count"));
  EXPECT_TRUE(parseFails("\n \r\n\t\n", 3, "file ends before the vertex count"));
}

// A count is checked against the non-blank lines left as soon as it is read, so truncation is
// reported at the count of the section that was cut.
TEST(HexexReader, TruncatedInVertices) {
  EXPECT_TRUE(parseFails(firstLines(cube(), 5), 1,
                         "vertex count 8 exceeds the 4 non-blank lines left in the file "
                         "(truncated?)"));
}

TEST(HexexReader, TruncatedBeforeTetCount) {
  EXPECT_TRUE(parseFails(firstLines(cube(), 9), 9, "file ends before the tet count"));
}

TEST(HexexReader, TruncatedInTets) {
  const HexexText h = cube();
  EXPECT_TRUE(parseFails(firstLines(h, h.tetLine(1)), h.tetCountLine(),
                         "tet count 5 exceeds the 2 non-blank lines left"));
}

TEST(HexexReader, TruncatedNumber) {
  std::string text = cube(Syntax::kFraction).str();
  text.resize(text.size() - 2);  // "... 0/3\n" loses "3\n": the file ends in "0/"
  EXPECT_TRUE(parseFails(text, 15, "tet 4 parameter: not a number: '0/'"));
}

TEST(HexexReader, TruncatedInsideALine) {
  const HexexText h = cube();
  std::string text = firstLines(h, h.tetLine(4) + 1);
  text.resize(text.size() - 12);  // cut the last tet line in the middle of its parameters
  EXPECT_TRUE(parseFails(text, h.tetLine(4), "tet 4 of 5: expected 16 values"));
}

TEST(HexexReader, TruncatedInWalls) {
  const HexexText h = cubeWithWallsAndFeatures();
  EXPECT_TRUE(parseFails(firstLines(h, h.wallLine(1)), h.wallCountLine(),
                         "wall facet count 4 exceeds the 2 non-blank lines left"));
}

TEST(HexexReader, TruncatedInFeatures) {
  const HexexText h = cubeWithWallsAndFeatures();
  // 7 feature records announced, 4 lines left: caught at the count line.
  EXPECT_TRUE(parseFails(firstLines(h, h.featureLine(3)), h.featureCountLine(),
                         "feature counts 2 3 2 exceed the 4 non-blank lines left"));
}

// ---- bad counts -----------------------------------------------------------------------------

TEST(HexexReader, CountNotANumber) {
  HexexText h = cube();
  std::vector<std::string> l = h.lines();
  l[0] = "eight";
  EXPECT_TRUE(parseFails(HexexText::join(l), 1, "vertex count is not a non-negative integer"));
  l[0] = "-8";
  EXPECT_TRUE(parseFails(HexexText::join(l), 1, "vertex count is not a non-negative integer"));
  l[0] = "8.0";
  EXPECT_TRUE(parseFails(HexexText::join(l), 1, "'8.0'"));
  l[0] = "+8";
  EXPECT_TRUE(parseFails(HexexText::join(l), 1, "not a non-negative integer"));
  l[0] = "8 5";
  EXPECT_TRUE(parseFails(HexexText::join(l), 1, "expected a single vertex count, found 2 values"));
  l = h.lines();
  l[h.tetCountLine() - 1] = "5x";
  EXPECT_TRUE(parseFails(HexexText::join(l), h.tetCountLine(), "tet count is not"));
}

TEST(HexexReader, HugeCountsRejectedBeforeAllocating) {
  // A count that does not fit in 64 bits, and one that does but exceeds the lines left: both
  // fail at the count line, before any reservation (10^18 records would need exabytes).
  std::vector<std::string> l = cube().lines();
  l[0] = "99999999999999999999999999";
  EXPECT_TRUE(parseFails(HexexText::join(l), 1, "vertex count is too large"));
  l[0] = "1000000000000000000";
  EXPECT_TRUE(parseFails(HexexText::join(l), 1,
                         "vertex count 1000000000000000000 exceeds the supported maximum"));
  l[0] = "20";
  EXPECT_TRUE(parseFails(HexexText::join(l), 1, "vertex count 20 exceeds the 14 non-blank lines"));
  l = cube().lines();
  l[9] = "18446744073709551615";
  EXPECT_TRUE(parseFails(HexexText::join(l), 10, "tet count 18446744073709551615 exceeds"));
  EXPECT_TRUE(parseFails(cube().str() + "1000000000000000000\n", 16,
                         "wall facet count 1000000000000000000 exceeds the 0 non-blank lines"));
  EXPECT_TRUE(parseFails(cube().str() + "0\n1000000000000000000 0 0\n", 17,
                         "feature counts 1000000000000000000 0 0 exceed the 0"));
}

TEST(HexexReader, CountsAboveIdRangeRejected) {
  // Ids and the tet mesh's adjacency offsets are 32-bit: larger meshes cannot be represented.
  EXPECT_TRUE(parseFails("0\n268435457\n", 2,
                         "tet count 268435457 exceeds the supported maximum 268435456"));
  EXPECT_TRUE(parseFails("2147483649\n", 1,
                         "vertex count 2147483649 exceeds the supported maximum 2147483648"));
}

TEST(HexexReader, FeatureCountsThatWrapAround) {
  // 1 + (2^64 − 1) + 1 wraps to 1 in 64 bits; this used to pass the check and then reserve
  // 2^64 − 1 entries (std::length_error, not core::Error).
  HexexText h = cubeWithWallsAndFeatures();
  std::vector<std::string> l = h.lines();
  l[h.featureCountLine() - 1] = "1 18446744073709551615 1";
  EXPECT_TRUE(parseFails(HexexText::join(l), h.featureCountLine(), "feature counts 1 "));
  l[h.featureCountLine() - 1] = "9223372036854775808 9223372036854775808 2";
  EXPECT_TRUE(parseFails(HexexText::join(l), h.featureCountLine(), "exceed"));
  l[h.featureCountLine() - 1] = "2 3";
  EXPECT_TRUE(parseFails(HexexText::join(l), h.featureCountLine(), "expected 3 feature counts"));
  l[h.featureCountLine() - 1] = "2 3 -2";
  EXPECT_TRUE(parseFails(HexexText::join(l), h.featureCountLine(), "feature count is not"));
}

TEST(HexexReader, CountSmallerThanRecords) {
  std::vector<std::string> l = cube().lines();
  l[0] = "7";  // the 8th vertex is then read as the tet count
  EXPECT_TRUE(parseFails(HexexText::join(l), 9, "expected a single tet count, found 3 values"));
  l = cube().lines();
  l[9] = "4";  // the 5th tet is then read as the wall count
  EXPECT_TRUE(parseFails(HexexText::join(l), 15, "expected a single wall facet count"));
}

TEST(HexexReader, CountLargerThanRecords) {
  std::vector<std::string> l = cube().lines();
  l[0] = "9";  // the tet count line is then read as the 9th vertex
  EXPECT_TRUE(parseFails(HexexText::join(l), 10, "vertex 8 of 9: expected 3 values, found 1"));
}

// ---- bad numbers --------------------------------------------------------------------------

TEST(HexexReader, NonNumbers) {
  HexexText h = cube();
  h.vertices[1] = "0.0 abc 1.0";
  EXPECT_TRUE(parseFails(h.str(), 3, "vertex coordinate: not a number: 'abc'"));
  for (const char* bad : {"inf", "nan", "-inf", "0x1p3", "1,5", "1..2", "1e", "--1", "1/2/3",
                          "1.5/2", "/2", "1/", "e3", "."}) {
    HexexText t = cube();
    t.tets[3] = "1 4 7 5 0 0 1 1 0 0 1 1 1 " + std::string(bad) + " 0 1";
    EXPECT_TRUE(parseFails(t.str(), t.tetLine(3), "tet 3 parameter: not a number")) << bad;
    t = cube();
    t.vertices[2] = std::string("0 ") + bad + " 0";
    EXPECT_TRUE(parseFails(t.str(), t.vertexLine(2), "vertex coordinate")) << bad;
  }
}

TEST(HexexReader, ZeroDenominator) {
  HexexText h = cube();
  h.tets[1] = "4 7 2 1 1 0 0 1 1 1 0 1 0 0 0 1/0";
  EXPECT_TRUE(parseFails(h.str(), h.tetLine(1), "tet 1 parameter: zero denominator: '1/0'"));
  h = cube();
  h.tets[1] = "4 7 2 1 1 0 0 1 1 1 0 0/0 0 0 0 1";
  EXPECT_TRUE(parseFails(h.str(), h.tetLine(1), "zero denominator"));
  h = cube();
  h.vertices[3] = "0 1 -1/000";
  EXPECT_TRUE(parseFails(h.str(), h.vertexLine(3), "vertex coordinate: zero denominator"));
  HexexText w = cubeWithWallsAndFeatures();
  w.wallLines[0] = "0 4 2 3/0";
  EXPECT_TRUE(parseFails(w.str(), w.wallLine(0), "wall distance: zero denominator"));
}

TEST(HexexReader, HugeExponents) {
  HexexText h = cube();
  h.tets[4] = "4 2 7 6 1 0 0 0 1 0 1 1 1 1 1 1e5000";
  EXPECT_TRUE(parseFails(h.str(), h.tetLine(4), "decimal exponent too large"));
  h.tets[4] = "4 2 7 6 1 0 0 0 1 0 1 1 1 1 1 1e-99999999999999999999";
  EXPECT_TRUE(parseFails(h.str(), h.tetLine(4), "decimal exponent too large"));
  h = cube();
  h.vertices[0] = "0 0 1e400";  // exact-grammar OK, but no double can hold it
  EXPECT_TRUE(parseFails(h.str(), 2, "vertex coordinate is out of the double range: '1e400'"));
}

TEST(HexexReader, HugeNumbers) {
  // A fraction coordinate with a 400-digit numerator used to become +inf silently.
  HexexText h = cube();
  h.vertices[0] = "0 0 1" + std::string(400, '0') + "/1";
  EXPECT_TRUE(parseFails(h.str(), 2, "vertex coordinate is out of the double range"));
  // Parameters too: the map mirrors them as doubles.
  h = cube();
  h.tets[0] = "0 4 2 1 0 0 0 1e309 0 0 0 1 0 0 0 1";
  EXPECT_TRUE(parseFails(h.str(), h.tetLine(0), "tet 0 parameter is out of the double range"));
  h.tets[0] = "0 4 2 1 0 0 0 -" + std::string(310, '7') + " 0 0 0 1 0 0 0 1";
  EXPECT_TRUE(parseFails(h.str(), h.tetLine(0), "out of the double range"));
  h.tets[0] = "0 4 2 1 0 0 0 " + std::string(310, '7') + "/" + std::string(300, '3') +
              " 0 0 0 1 0 0 0 1";  // huge digits, moderate value: fine
  EXPECT_NO_THROW(io::parseHexex(h.str(), kName));
  // Indices beyond 64 bits.
  h = cube();
  h.tets[0] = "0 4 2 99999999999999999999 0 0 0 1 0 0 0 1 0 0 0 1";
  EXPECT_TRUE(parseFails(h.str(), h.tetLine(0), "tet vertex index is too large"));
}

TEST(HexexReader, VeryLongTokens) {
  HexexText h = cube();
  h.tets[2] = "1 7 2 3 0 0 1 1 1 1 0 1 0 0 1 " + std::string(5000, '1');
  EXPECT_TRUE(parseFails(h.str(), h.tetLine(2), "number has too many digits"));
  h.tets[2] = "1 7 2 3 0 0 1 1 1 1 0 1 0 0 1 1/" + std::string(5000, '1');
  EXPECT_TRUE(parseFails(h.str(), h.tetLine(2), "number has too many digits"));
  h.tets[2] = "1 7 2 3 0 0 1 1 1 1 0 1 0 0 1 0." + std::string(5000, '1');
  EXPECT_TRUE(parseFails(h.str(), h.tetLine(2), "number has too many digits"));
  // A megabyte of junk in one token: the message quotes a short prefix only.
  h.tets[2] = "1 7 2 3 0 0 1 1 1 1 0 1 0 0 1 " + std::string(1 << 20, 'z');
  EXPECT_TRUE(parseFails(h.str(), h.tetLine(2), "'zzzzzzzzzz"));
  h = cube();
  h.vertices[0] = std::string(1 << 20, '5') + " 0 0";
  EXPECT_TRUE(parseFails(h.str(), 2, "too many digits"));
}

TEST(HexexReader, BadIndices) {
  HexexText h = cube();
  h.tets[0] = "0 4 2 1.0 0 0 0 1 0 0 0 1 0 0 0 1";
  EXPECT_TRUE(parseFails(h.str(), h.tetLine(0), "tet vertex index is not a non-negative integer"));
  h.tets[0] = "0 4 -2 1 0 0 0 1 0 0 0 1 0 0 0 1";
  EXPECT_TRUE(parseFails(h.str(), h.tetLine(0), "'-2'"));
  HexexText w = cubeWithWallsAndFeatures();
  w.wallLines[1] = "0 2 one 0";
  EXPECT_TRUE(parseFails(w.str(), w.wallLine(1), "wall vertex index is not"));
  w = cubeWithWallsAndFeatures();
  w.featureEdges[0] = "0 4x";
  EXPECT_TRUE(parseFails(w.str(), w.featureLine(2), "feature vertex index is not"));
}

TEST(HexexReader, WrongNumberOfValues) {
  HexexText h = cube();
  h.vertices[4] = "1 0 0 0";
  EXPECT_TRUE(parseFails(h.str(), 6, "vertex 4 of 8: expected 3 values, found 4"));
  h = cube();
  h.tets[1] += " 0";
  EXPECT_TRUE(parseFails(h.str(), h.tetLine(1), "tet 1 of 5: expected 16 values, found 17"));
  HexexText w = cubeWithWallsAndFeatures();
  w.wallLines[2] = "0 4 1 0 7";
  EXPECT_TRUE(parseFails(w.str(), w.wallLine(2), "expected 3 vertex indices and an optional"));
  w.wallLines[2] = "0 4";
  EXPECT_TRUE(parseFails(w.str(), w.wallLine(2), "found 2 values"));
  w = cubeWithWallsAndFeatures();
  w.featureFaces[1] = "0 2 1 3";
  EXPECT_TRUE(parseFails(w.str(), w.featureLine(6), "feature face 1 of 2: expected 3 values"));
}

// ---- bytes that are not text --------------------------------------------------------------

TEST(HexexReader, NulBytes) {
  std::string text = cube().str();
  text[text.find("1.0")] = '\0';
  EXPECT_TRUE(parseFails(text, 3, "NUL byte"));
  EXPECT_TRUE(parseFails(std::string("8\0\n", 3), 1, "NUL byte"));
  std::string tail = cube().str() + std::string(1, '\0');
  EXPECT_TRUE(parseFails(tail, 16, "NUL byte"));
}

TEST(HexexReader, BinaryGarbage) {
  // Deterministic pseudo-random bytes (no '\n' in the first 64): one long line of junk.
  std::string junk;
  std::uint32_t x = 12345;
  for (int i = 0; i < 4096; ++i) {
    x = x * 1103515245u + 12345u;
    char c = static_cast<char>(x >> 24);
    if (i < 64 && c == '\n') c = 'x';
    junk += c;
  }
  try {
    io::parseHexex(junk, kName);
    ADD_FAILURE() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kParse);
    EXPECT_EQ(std::string(e.what()).rfind(std::string(kName) + ":1: ", 0), 0u) << e.what();
  }
  // Garbage right after a valid cube (NULs replaced: they have their own message), and
  // non-ASCII bytes in a token.
  std::replace(junk.begin(), junk.end(), '\0', '\x01');
  EXPECT_TRUE(parseFails(cube().str() + junk, 16, "wall facet count"));
  HexexText h = cube();
  h.vertices[0] = "0 \xc3\xa9\xff 0";
  EXPECT_TRUE(parseFails(h.str(), 2, "not a number: '\?\?\?'"));  // non-ASCII shown as '?'
}

TEST(HexexReader, ContentAfterTheLastSection) {
  const HexexText h = cubeWithWallsAndFeatures();
  const std::size_t end = h.featureLine(7);
  EXPECT_TRUE(parseFails(h.str() + "0\n", end, "unexpected content after the feature section"));
  EXPECT_TRUE(parseFails(h.str() + "\n\n0 4 2\n", end + 2, "unexpected content"));
  // After the tets of a plain file, anything must be a wall section.
  EXPECT_TRUE(parseFails(cube().str() + "hello world\n", 16, "expected a single wall facet count"));
  EXPECT_TRUE(parseFails(cube().str() + "walls\n", 16, "wall facet count is not"));
  // After the walls, anything must be the feature counts.
  HexexText w = h;
  w.features = false;
  EXPECT_TRUE(parseFails(w.str() + "3 4\n", w.featureCountLine(), "expected 3 feature counts"));
}

// ---- well-formed text that is not a valid mesh --------------------------------------------

TEST(HexexReader, NoTets) {
  EXPECT_TRUE(invalid("0\n0\n", 2, "the mesh has no tets"));
  HexexText h = cube();
  h.tets.clear();
  EXPECT_TRUE(invalid(h.str(), 10, "the mesh has no tets"));
}

TEST(HexexReader, TetVertexOutOfRange) {
  HexexText h = cube();
  h.tets[0] = "0 4 2 8 0 0 0 1 0 0 0 1 0 0 0 1";
  EXPECT_TRUE(invalid(h.str(), h.tetLine(0), "tet 0 references vertex 8, but there are only 8"));
  h.tets[0] = "0 4 2 18446744073709551615 0 0 0 1 0 0 0 1 0 0 0 1";
  EXPECT_TRUE(invalid(h.str(), h.tetLine(0), "references vertex 18446744073709551615"));
}

TEST(HexexReader, TetRepeatsVertex) {
  HexexText h = cube();
  h.tets[3] = "1 4 4 5 0 0 1 1 0 0 1 1 1 1 0 1";
  EXPECT_TRUE(invalid(h.str(), h.tetLine(3), "tet 3 repeats vertex 4"));
}

TEST(HexexReader, DuplicateTet) {
  HexexText h = cube();
  // Tet 0 again with its corners cyclically rotated (an even permutation keeps the volume).
  h.tets.push_back(
      tetLine({4, 2, 0, 1}, {kCorner[4], kCorner[2], kCorner[0], kCorner[1]}, Syntax::kDecimal));
  EXPECT_TRUE(invalid(h.str(), h.tetLine(5), "tet 5 duplicates tet 0 (line 11)"));
}

TEST(HexexReader, FaceInThreeTets) {
  HexexText h = cube();
  // A ninth vertex outside the cube and a tet on the interior face (4, 2, 1).
  h.vertices.push_back("1 1 -1");
  h.tets.push_back("4 2 1 8 0 0 0 1 0 0 0 1 0 0 0 1");
  EXPECT_TRUE(invalid(h.str(), h.tetLine(5), "non-manifold face (1, 2, 4) is shared by 3 tets"));
}

TEST(HexexReader, ManyTetsOnOneFaceKeepTheMessageShort) {
  HexexText h = cube();
  for (int i = 0; i < 200; ++i) {
    h.vertices.push_back("2 2 " + std::to_string(i));
    h.tets.push_back("4 2 1 " + std::to_string(8 + i) + " 0 0 0 1 0 0 0 1 0 0 0 1");
  }
  EXPECT_TRUE(invalid(h.str(), h.tetLine(204), "is shared by 202 tets"));
}

TEST(HexexReader, ZeroParametricVolume) {
  HexexText h = cube();
  h.tets[2] = "1 7 2 3 0 0 0 0 0 0 0 0 0 0 0 0";
  EXPECT_TRUE(invalid(h.str(), h.tetLine(2), "tet 2 has zero parametric volume (0)"));
  h.tets[2] = "1 7 2 3 0 0 0 1 0 0 2 0 0 3 0 0";  // collinear corners
  EXPECT_TRUE(invalid(h.str(), h.tetLine(2), "zero parametric volume"));
}

TEST(HexexReader, NegativeParametricVolume) {
  HexexText h = cube();
  // Corners 1 and 2 of tet 0 swap their parameters: a mirrored chart.
  h.tets[0] = "0 4 2 1 0 0 0 0 1 0 1 0 0 0 0 1";
  EXPECT_TRUE(invalid(h.str(), h.tetLine(0), "tet 0 has negative parametric volume (-1/6)"));
  // With long exact parameters the volume is shown approximately, not with 600 digits.
  h.tets[0] =
      "0 4 2 1 0 0 0 0 1 0 " + std::string(310, '7') + "/" + std::string(300, '3') + " 0 0 0 0 1";
  EXPECT_TRUE(invalid(h.str(), h.tetLine(0), "negative parametric volume (approximately -3.8"));
}

TEST(HexexReader, InconsistentOrientation) {
  HexexText h = cube();
  // Tet 0 with corners 1 and 2 swapped, and a chart that keeps its parametric volume positive:
  // it now lies on the same side of face (1, 2, 4) as the central tet.
  h.tets[0] = "0 2 4 1 0 0 0 1 0 0 0 1 0 0 0 1";
  EXPECT_TRUE(
      invalid(h.str(), h.tetLine(1), "lie on the same side of their shared face (1, 2, 4)"));
}

TEST(HexexReader, NonManifoldEdge) {
  // Two tets that share only the edge (0, 1).
  const HexexText h =
      fromCoordinates({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, -1, 0}, {0, 0, -1}},
                      {{0, 1, 2, 3}, {0, 1, 4, 5}});
  EXPECT_TRUE(invalid(h.str(), h.tetLine(1), "non-manifold edge (0, 1): its 2 tets form more"));
}

TEST(HexexReader, NonManifoldEdgeBetweenTwoFans) {
  // Two fans of two tets each around edge (0, 1), touching only along it.
  const HexexText h = fromCoordinates(
      {{0, 0, 0}, {0, 0, 1}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {-1, 0, 0}, {-1, -1, 0}, {0, -1, 0}},
      {{0, 2, 3, 1}, {0, 3, 4, 1}, {0, 5, 6, 1}, {0, 6, 7, 1}});
  EXPECT_TRUE(invalid(h.str(), h.tetLine(2), "non-manifold edge (0, 1): its 4 tets"));
}

TEST(HexexReader, NonManifoldVertexTwoFans) {
  // Two tets that share only vertex 0.
  const HexexText h = fromCoordinates(
      {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}},
      {{0, 1, 2, 3}, {0, 4, 6, 5}});
  EXPECT_TRUE(invalid(h.str(), h.vertexLine(0), "vertex 0 is non-manifold: its tets form more"));
}

TEST(HexexReader, NonManifoldVertexWithAnnulusLink) {
  // A cone from vertex 0 over a triangulated square annulus at z = 1: the tets around vertex 0
  // are connected and every edge is manifold, but the surface around vertex 0 is an annulus
  // (Euler characteristic 0), not a disk.
  std::vector<std::array<int, 3>> p{{0, 0, 0}};
  const std::array<std::array<int, 2>, 4> dir{{{1, 0}, {0, 1}, {-1, 0}, {0, -1}}};
  for (const auto& d : dir) p.push_back({2 * d[0], 2 * d[1], 1});  // outer ring 1..4
  for (const auto& d : dir) p.push_back({d[0], d[1], 1});          // inner ring 5..8
  std::vector<std::array<int, 4>> tets;
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4;
    tets.push_back({0, 1 + i, 1 + j, 5 + i});
    tets.push_back({0, 1 + j, 5 + j, 5 + i});
  }
  const HexexText h = fromCoordinates(p, tets);
  EXPECT_TRUE(invalid(h.str(), h.vertexLine(0),
                      "vertex 0 is non-manifold: the surface around it is not a disk (Euler "
                      "characteristic 0)"));
}

TEST(HexexReader, WallNotAFace) {
  HexexText h = cubeWithWallsAndFeatures();
  h.wallLines[1] = "0 7 4 0";  // 0–7 is the cube's body diagonal, no edge
  EXPECT_TRUE(invalid(h.str(), h.wallLine(1), "wall facet (0, 7, 4) is not a face of the mesh"));
  h.wallLines[1] = "0 0 4 0";
  EXPECT_TRUE(invalid(h.str(), h.wallLine(1), "wall facet (0, 0, 4) is not a face"));
  h.wallLines[1] = "0 4 99 0";
  EXPECT_TRUE(invalid(h.str(), h.wallLine(1), "wall facet references vertex 99"));
}

TEST(HexexReader, FeaturesNamingMissingElements) {
  HexexText h = cubeWithWallsAndFeatures();
  h.featureVertices[1] = "8";
  EXPECT_TRUE(invalid(h.str(), h.featureLine(1), "feature vertex references vertex 8"));

  h = cubeWithWallsAndFeatures();
  h.vertices.push_back("3 3 3");  // unreferenced
  h.featureVertices[1] = "8";
  EXPECT_TRUE(invalid(h.str(), h.featureLine(1), "feature vertex 8 belongs to no tet"));

  h = cubeWithWallsAndFeatures();
  h.featureEdges[2] = "0 7";
  EXPECT_TRUE(invalid(h.str(), h.featureLine(4), "feature edge (0, 7) is not an edge"));
  h.featureEdges[2] = "3 3";
  EXPECT_TRUE(invalid(h.str(), h.featureLine(4), "feature edge (3, 3) is not an edge"));
  h.featureEdges[2] = "0 123456789012";
  EXPECT_TRUE(invalid(h.str(), h.featureLine(4), "feature edge references vertex 123456789012"));

  h = cubeWithWallsAndFeatures();
  h.featureFaces[0] = "0 7 4";
  EXPECT_TRUE(invalid(h.str(), h.featureLine(5), "feature face (0, 7, 4) is not a face"));
  h.featureFaces[0] = "0 4 9";
  EXPECT_TRUE(invalid(h.str(), h.featureLine(5), "feature face references vertex 9"));
}

TEST(HexexReader, SeveralProblemsAreListed) {
  HexexText h = cubeWithWallsAndFeatures();
  h.wallLines[1] = "0 7 4 0";
  h.wallLines[2] = "1 6 4 0";
  h.wallLines[3] = "2 5 4 0";
  EXPECT_TRUE(invalid(h.str(), h.wallLine(1), "3 problems, first at line 18"));
  EXPECT_TRUE(invalid(h.str(), h.wallLine(1), "line 20: wall facet (2, 5, 4)"));
  io::HexexReadOptions options;
  options.maxReportedProblems = 1;
  EXPECT_TRUE(rejects(h.str(), ErrorCode::kInvalidInput, h.wallLine(1), "... and 2 more", options));
}

// ---- resource bounds ----------------------------------------------------------------------

#ifndef FLEXHEX_TEST_ASAN
/// Runs the parser in a child process whose address space is limited to what it has now plus
/// `budget` bytes; the child exits 0 if parsing ends in core::Error or success.
void parseUnderAddressLimit(const std::string& text, std::size_t budget) {
  std::size_t vmKb = 0;
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmSize:", 0) == 0) vmKb = std::stoul(line.substr(7));
  const rlimit limit{vmKb * 1024 + budget, vmKb * 1024 + budget};
  if (setrlimit(RLIMIT_AS, &limit) != 0) _exit(5);
  try {
    io::parseHexex(text, kName);
  } catch (const Error&) {
    _exit(0);
  } catch (const std::bad_alloc&) {
    _exit(3);
  } catch (...) {
    _exit(4);
  }
  _exit(0);
}
#endif

TEST(HexexReaderDeathTest, MemoryStaysBoundedForPlausibleCounts) {
#ifdef FLEXHEX_TEST_ASAN
  GTEST_SKIP() << "address-space limits do not work under AddressSanitizer";
#else
  // Counts that the number of (junk) lines makes plausible: reserving for them must cost no
  // more than a small multiple of the text. 10^6 short lines are 2 MB; a RawTet is ~50 bytes
  // and its 12 rationals ~800, so a reservation of 10^6 tets would need ~850 MB.
  constexpr std::size_t kLines = 1000000;
  std::string junk;
  for (std::size_t i = 0; i < kLines; ++i) junk += "x\n";
  const std::size_t budget = 64u << 20;  // 32× the 2 MB text
  const std::string n = std::to_string(kLines);
  EXPECT_EXIT(parseUnderAddressLimit("0\n" + n + "\n" + junk, budget), ::testing::ExitedWithCode(0),
              "");
  EXPECT_EXIT(parseUnderAddressLimit(n + "\n" + junk, budget), ::testing::ExitedWithCode(0), "");
  EXPECT_EXIT(parseUnderAddressLimit(cube().str() + n + "\n" + junk, budget),
              ::testing::ExitedWithCode(0), "");
  EXPECT_EXIT(parseUnderAddressLimit(cube().str() + "0\n0 " + n + " 0\n" + junk, budget),
              ::testing::ExitedWithCode(0), "");
#endif
}

TEST(HexexReaderDeathTest, MemoryStaysBoundedForLargeValidInput) {
#ifdef FLEXHEX_TEST_ASAN
  GTEST_SKIP() << "address-space limits do not work under AddressSanitizer";
#else
  // A strip of 20 000 tets with one-character tokens (the densest valid input): every tet
  // shares a face with the next, each in its own unit chart.
  constexpr int kTets = 20000;
  std::string text = std::to_string(kTets + 3) + "\n";
  for (int i = 0; i < kTets + 3; ++i) text += "0 0 0\n";
  text += std::to_string(kTets) + "\n";
  for (int i = 0; i < kTets; ++i) {
    text += std::to_string(i) + " " + std::to_string(i + 1) + " " + std::to_string(i + 2) + " " +
            std::to_string(i + 3) + " 0 0 0 1 0 0 0 1 0 0 0 1\n";
  }
  const SeamlessMap map = io::parseHexex(text, kName);  // valid, also outside the limit
  EXPECT_EQ(map.mesh.numTets(), static_cast<std::size_t>(kTets));
  EXPECT_EXIT(parseUnderAddressLimit(text, 48 * text.size() + (16u << 20)),
              ::testing::ExitedWithCode(0), "");
#endif
}

TEST(HexexReader, ManyDuplicateWallsAtHighDegreeVertex) {
  // A closed fan of k tets around edge (0, 1) and w copies of one wall facet at its hub: all
  // copies resolve to one face and are merged. (The reader's speed on this input, which used
  // to be quadratic, is measured in bench/bench_reader.cpp, not here.)
  constexpr int kFan = 4000;
  constexpr int kWalls = 20000;
  std::string text = std::to_string(kFan + 2) + "\n0 0 1\n0 0 0\n";
  for (int i = 0; i < kFan; ++i) text += std::to_string(i) + " 0 0\n";  // geometry irrelevant
  text += std::to_string(kFan) + "\n";
  for (int i = 0; i < kFan; ++i) {
    text += "0 1 " + std::to_string(2 + i) + " " + std::to_string(2 + (i + 1) % kFan) +
            " 0 0 0 1 0 0 0 1 0 0 0 1\n";
  }
  text += std::to_string(kWalls) + "\n";
  // Face (0, 1, r_{k-1}) lies in the last tets of the hub's star: the old lookup scanned it all.
  const std::string wall = "0 1 " + std::to_string(kFan + 1) + " 0\n";
  for (int i = 0; i < kWalls; ++i) text += wall;
  io::HexexReadReport report;
  const SeamlessMap map = io::parseHexex(text, kName, {}, &report);
  EXPECT_EQ(map.walls.size(), 1u);
  EXPECT_EQ(report.duplicateWalls, static_cast<std::size_t>(kWalls - 1));
}

}  // namespace

// The .hexex reader: the valid edge cases it must accept, and I/O errors.
#include "hexex_reader_test_support.hpp"

namespace {

using namespace hexex_test;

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

// ---- files are read in chunks (1 MiB), never whole -----------------------------------------

/// The cube with walls and features, padded so that records straddle the reader's chunks: ~3 MiB
/// of blank lines between records and one record line with 1.5 MiB of leading blanks (longer
/// than a chunk).
std::vector<std::string> padded(const std::vector<std::string>& lines) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    out.push_back(i == 9 ? std::string(3 << 19, ' ') + lines[i] : lines[i]);
    // Blank lines of varying length: spaces, tabs, carriage returns.
    for (std::size_t k = 0; k < 1000 + 37 * i; ++k)
      out.push_back(std::string(k % 200, "\t \r"[k % 3]));
  }
  return out;
}

/// What reading `text` from a file and parsing it in memory under the same name give: both
/// maps, or both error messages.
struct FileAndText {
  std::string fileError, textError;
  SeamlessMap fromFile, fromText;
};

FileAndText readBoth(const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("flexhex_chunks_" + std::to_string(::getpid()) + ".hexex");
  std::ofstream(path, std::ios::binary) << text;
  FileAndText r;
  try {
    r.fromFile = io::readHexex(path);
  } catch (const Error& e) {
    r.fileError = e.what();
  }
  try {
    r.fromText = io::parseHexex(text, path.string());
  } catch (const Error& e) {
    r.textError = e.what();
  }
  std::filesystem::remove(path);
  return r;
}

TEST(HexexReader, FileReadInChunksGivesTheSameMapAsText) {
  const std::string text = HexexText::join(padded(cubeWithWallsAndFeatures().lines()));
  ASSERT_GT(text.size(), std::size_t{3} << 20);
  const FileAndText r = readBoth(text);
  ASSERT_EQ(r.fileError, "");
  ASSERT_EQ(r.textError, "");
  expectCubeTopology(r.fromFile);
  EXPECT_EQ(r.fromFile.params, r.fromText.params);
  EXPECT_EQ(r.fromFile.walls, r.fromText.walls);
  EXPECT_EQ(r.fromFile.walls.size(), 4u);
  EXPECT_EQ(r.fromFile.features.edges, r.fromText.features.edges);
  EXPECT_EQ(r.fromFile.features.faces.size(), 2u);
}

TEST(HexexReader, FileReadInChunksGivesTheSameErrorsAsText) {
  const std::vector<std::string> lines = cubeWithWallsAndFeatures().lines();
  // A bad token in the last record (megabytes in), a truncated file, and a count that exceeds
  // the non-blank lines left (counted by the first pass over the file).
  std::vector<std::string> badToken = lines, tooMany = lines;
  badToken.back() = "0 2 x";
  tooMany[15] = "99999";  // the wall count
  ASSERT_EQ(lines[15], "4");
  std::vector<std::string> truncated = padded(lines);
  truncated.resize(truncated.size() / 2);
  badToken = padded(badToken);
  tooMany = padded(tooMany);
  for (const auto& bad : {badToken, truncated, tooMany}) {
    const FileAndText r = readBoth(HexexText::join(bad));
    EXPECT_NE(r.fileError, "");
    EXPECT_EQ(r.fileError, r.textError);
  }
  EXPECT_NE(readBoth(HexexText::join(badToken)).fileError.find("'x'"), std::string::npos);
  EXPECT_NE(readBoth(HexexText::join(tooMany)).fileError.find("exceeds the"), std::string::npos);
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

}  // namespace

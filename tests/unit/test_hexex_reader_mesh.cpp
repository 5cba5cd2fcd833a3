// The .hexex reader against well-formed text that is not a valid mesh, and resource bounds.
#include "hexex_reader_test_support.hpp"

namespace {

using namespace hexex_test;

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

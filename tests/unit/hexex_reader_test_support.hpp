#pragma once
// Shared support for the .hexex reader tests (test_hexex_reader*.cpp): inputs built as
// strings (a unit cube in 5 tets with the identity map, with or without walls and features)
// and the check that a rejection is a core::Error with the right code whose what() starts with
// "name:LINE:" and says what is wrong.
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

namespace hexex_test {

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

inline std::string number(int v, Syntax syntax) {
  // "3/3" rather than "1": the fraction path, and canonicalisation, get exercised.
  if (syntax == Syntax::kDecimal) return v == 0 ? "0.0" : std::to_string(v) + ".0";
  return std::to_string(3 * v) + "/3";
}

inline std::string tetLine(const std::array<int, 4>& t,
                           const std::array<std::array<int, 3>, 4>& params, Syntax syntax) {
  std::string s;
  for (int v : t) s += std::to_string(v) + " ";
  for (const auto& p : params)
    for (int x : p) s += number(x, syntax) + " ";
  s.pop_back();
  return s;
}

/// A tet whose parameters are its corners' coordinates (identity map).
inline std::string identityTet(const std::array<int, 4>& t, Syntax syntax = Syntax::kDecimal) {
  return tetLine(t, {kCorner[t[0]], kCorner[t[1]], kCorner[t[2]], kCorner[t[3]]}, syntax);
}

inline HexexText cube(Syntax syntax = Syntax::kDecimal) {
  HexexText h;
  for (const auto& c : kCorner)
    h.vertices.push_back(number(c[0], syntax) + " " + number(c[1], syntax) + " " +
                         number(c[2], syntax));
  for (const auto& t : kCubeTets) h.tets.push_back(identityTet(t, syntax));
  return h;
}

/// The cube with three boundary walls and one interior wall, and features on one corner.
inline HexexText cubeWithWallsAndFeatures(Syntax syntax = Syntax::kFraction) {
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
inline HexexText fromCoordinates(const std::vector<std::array<int, 3>>& points,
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
inline ::testing::AssertionResult rejects(const std::string& text, ErrorCode code, std::size_t line,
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

inline ::testing::AssertionResult parseFails(const std::string& text, std::size_t line,
                                             const std::string& fragment) {
  return rejects(text, ErrorCode::kParse, line, fragment);
}
inline ::testing::AssertionResult invalid(const std::string& text, std::size_t line,
                                          const std::string& fragment) {
  return rejects(text, ErrorCode::kInvalidInput, line, fragment);
}

inline std::string firstLines(const HexexText& h, std::size_t n) {
  std::vector<std::string> l = h.lines();
  l.resize(n);
  return HexexText::join(l);
}

inline Vec3Q q3(int x, int y, int z) {
  return {Rational(x), Rational(y), Rational(z)};
}

// ---- valid input --------------------------------------------------------------------------

inline void expectCubeTopology(const SeamlessMap& map) {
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

}  // namespace hexex_test

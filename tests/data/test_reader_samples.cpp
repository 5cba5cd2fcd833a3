// The .hexex reader on every real file in the shared data directory (FLEXHEX_DATA_DIR):
// samples/*/*.hexex with walls and features, and plain/*.hexex. Counts are checked against
// samples/index.tsv. Skips with a message when the data is absent (a fresh clone has none).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "flexhex/core/error.hpp"
#include "flexhex/io/hexex_reader.hpp"

namespace {

namespace fs = std::filesystem;
namespace io = flexhex::io;

const fs::path kDataDir = FLEXHEX_DATA_DIR;

/// One row of samples/index.tsv: file, tets, wall_facets, feature_vertices/edges/faces, ...
struct IndexRow {
  std::size_t tets = 0;
  std::size_t walls = 0;
  std::size_t featureVertices = 0;
  std::size_t featureEdges = 0;
  std::size_t featureFaces = 0;
};

std::map<std::string, IndexRow> readIndex(const fs::path& path) {
  std::map<std::string, IndexRow> rows;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> cols;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, '\t');) cols.push_back(c);
    if (cols.size() < 6) continue;
    rows[cols[0]] = {std::stoul(cols[1]), std::stoul(cols[2]), std::stoul(cols[3]),
                     std::stoul(cols[4]), std::stoul(cols[5])};
  }
  return rows;
}

/// *.hexex files directly in `dir` (sorted, for stable output).
std::vector<fs::path> hexexFiles(const fs::path& dir) {
  std::vector<fs::path> files;
  if (!fs::is_directory(dir)) return files;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().extension() == ".hexex") files.push_back(entry);
  std::sort(files.begin(), files.end());
  return files;
}

std::string readAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(ReaderSamples, EverySampleParsesWithIndexedCounts) {
  const fs::path samples = kDataDir / "samples";
  if (!fs::is_directory(samples)) GTEST_SKIP() << "no sample data at " << samples;
  const auto index = readIndex(samples / "index.tsv");
  std::size_t read = 0;
  std::size_t checked = 0;
  std::vector<std::string> seen;
  for (const auto& group : fs::directory_iterator(samples)) {
    if (!group.is_directory()) continue;
    for (const fs::path& file : hexexFiles(group)) {
      const std::string key = group.path().filename().string() + "/" + file.filename().string();
      SCOPED_TRACE(key);
      seen.push_back(key);
      try {
        io::HexexReadReport report;
        const auto map = io::readHexex(file, {}, &report);
        ++read;
        EXPECT_TRUE(map.hasWallSection);
        EXPECT_TRUE(map.exactSyntax);  // samples are written as num/den
        EXPECT_EQ(report.duplicateWalls, 0u);
        const auto row = index.find(key);
        if (row == index.end()) continue;
        ++checked;
        EXPECT_EQ(map.mesh.numTets(), row->second.tets);
        EXPECT_EQ(map.walls.size(), row->second.walls);
        EXPECT_EQ(map.features.vertices.size(), row->second.featureVertices);
        EXPECT_EQ(map.features.edges.size(), row->second.featureEdges);
        EXPECT_EQ(map.features.faces.size(), row->second.featureFaces);
      } catch (const flexhex::core::Error& e) {
        ADD_FAILURE() << e.what();
      }
    }
  }
  EXPECT_GT(read, 0u) << "no .hexex files under " << samples;
  // Every indexed file exists (a missing one would silently shrink the test).
  for (const auto& [key, row] : index)
    EXPECT_NE(std::find(seen.begin(), seen.end(), key), seen.end()) << key << " is indexed";
  EXPECT_EQ(checked, index.size());
}

TEST(ReaderSamples, PlainFilesParse) {
  const fs::path plain = kDataDir / "plain";
  if (!fs::is_directory(plain)) GTEST_SKIP() << "no plain data at " << plain;
  const auto files = hexexFiles(plain);
  ASSERT_FALSE(files.empty());
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    try {
      const auto map = io::readHexex(file);
      EXPECT_GT(map.mesh.numTets(), 0u);
      EXPECT_FALSE(map.hasWallSection);  // plain files stop after the tets
      EXPECT_TRUE(map.walls.empty());
      EXPECT_FALSE(map.exactSyntax);  // and use decimal numbers
      if (file.filename() == "minimal.hexex") {
        EXPECT_EQ(map.mesh.numTets(), 5u);
        EXPECT_EQ(map.mesh.numVertices(), 8u);
      }
    } catch (const flexhex::core::Error& e) {
      ADD_FAILURE() << e.what();
    }
  }
}

/// Parses a damaged copy: it may be accepted (the format has no end marker, so a file cut after
/// a section is a valid shorter file) but any rejection must be a core::Error naming the line.
void expectCleanOutcome(const std::string& text, const std::string& what) {
  try {
    io::parseHexex(text, "damaged.hexex");
  } catch (const flexhex::core::Error& e) {
    EXPECT_GE(e.where().line, 1u) << what << ": " << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("damaged.hexex:", 0), 0u) << what << ": " << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << what << ": non-Error exception " << e.what();
  }
}

TEST(ReaderSamples, DamagedSamplesFailCleanly) {
  const fs::path file = kDataDir / "samples" / "hexalab" / "2017_cylinder-grid.hexex";
  if (!fs::exists(file)) GTEST_SKIP() << "no sample " << file;
  const std::string text = readAll(file);
  ASSERT_FALSE(text.empty());
  std::uint64_t x = 0x9e3779b97f4a7c15ULL;
  auto next = [&x] {
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    return x;
  };
  // Cuts at pseudo-random offsets: real structure, truncated anywhere.
  std::size_t rejected = 0;
  for (int i = 0; i < 40; ++i) {
    const std::size_t cut = next() % text.size();
    try {
      io::parseHexex(text.substr(0, cut), "damaged.hexex");
    } catch (const flexhex::core::Error&) {
      ++rejected;
    }
    expectCleanOutcome(text.substr(0, cut), "cut at " + std::to_string(cut));
  }
  EXPECT_GT(rejected, 30u);  // almost every cut lands inside a section
  // Single damaged bytes: digits, separators, signs, slashes, newlines, NULs, high bytes.
  static constexpr char kBytes[] = "0123456789 \n/-+.eE\t\r\0\xffx";
  const std::string replacements(kBytes, sizeof kBytes - 1);  // keeps the NUL
  for (int i = 0; i < 60; ++i) {
    std::string damaged = text;
    const std::size_t at = next() % damaged.size();
    damaged[at] = replacements[next() % replacements.size()];
    expectCleanOutcome(damaged, "byte " + std::to_string(at));
  }
}

}  // namespace

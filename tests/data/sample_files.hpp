#pragma once
// The shared sample files (../shared/data), listed from samples/index.tsv; tests skip with a
// message when the data directory is absent (a fresh clone has none).

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace flexhex::testdata {

inline std::filesystem::path dataDir() {
  return FLEXHEX_DATA_DIR;
}

inline bool haveSamples() {
  return std::filesystem::exists(dataDir() / "samples" / "index.tsv");
}

struct SampleEntry {
  std::string file;  ///< relative to samples/
  std::size_t tets = 0;
  std::optional<long> paperFix, paperFlex, paperPad;
};

inline std::vector<SampleEntry> sampleEntries() {
  std::vector<SampleEntry> out;
  std::ifstream in(dataDir() / "samples" / "index.tsv");
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> cols;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, '\t')) cols.push_back(c);
    if (cols.size() < 2) continue;
    SampleEntry e;
    e.file = cols[0];
    e.tets = std::stoul(cols[1]);
    auto num = [&](std::size_t i) -> std::optional<long> {
      if (i < cols.size() && !cols[i].empty()) return std::stol(cols[i]);
      return std::nullopt;
    };
    e.paperFix = num(7);
    e.paperFlex = num(8);
    e.paperPad = num(9);
    out.push_back(e);
  }
  return out;
}

/// Sample names for parameterized tests; a placeholder when the data is absent so that the
/// test reports a skip instead of disappearing.
inline std::vector<std::string> sampleNames() {
  std::vector<std::string> names;
  if (haveSamples())
    for (const SampleEntry& e : sampleEntries()) names.push_back(e.file);
  if (names.empty()) names.push_back("missing-data");
  return names;
}

inline std::string testName(const std::string& file) {
  std::string s;
  for (char ch : file) s += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  return s;
}

}  // namespace flexhex::testdata

#pragma once
// Internal: the raw record soup of a .hexex file, before validation.

#include <array>
#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "flexhex/core/error.hpp"
#include "flexhex/core/id_vector.hpp"
#include "flexhex/core/rational.hpp"
#include "flexhex/mesh/param_store.hpp"

namespace flexhex::io::detail {

struct RawVertex {
  core::Vec3d position;
  std::size_t line;
};

struct RawTet {
  std::array<std::uint64_t, 4> vertices;
  std::size_t line;
};

struct RawWall {
  std::array<std::uint64_t, 3> vertices;
  std::size_t line;
};

template <std::size_t N>
struct RawFeature {
  std::array<std::uint64_t, N> vertices;
  std::size_t line;
};

struct RawHexex {
  std::string source;
  /// Line of the tet count (where problems of the mesh as a whole are reported).
  std::size_t tetCountLine = 0;
  std::vector<RawVertex> vertices;
  std::vector<RawTet> tets;
  /// Parameters of tets[i] at index i, kept apart from the records and in the map's own
  /// packed container, so the map takes them over without a copy.
  mesh::ParamStore params;
  bool hasWallSection = false;
  bool hasFeatureSection = false;
  bool exactSyntax = true;
  std::vector<RawWall> walls;
  std::vector<RawFeature<1>> featureVertices;
  std::vector<RawFeature<2>> featureEdges;
  std::vector<RawFeature<3>> featureFaces;
};

/// Text → records. Throws core::Error(kParse) with file:line.
RawHexex parseRaw(std::string_view text, std::string_view sourceName);
/// The same from a seekable stream, read twice in chunks (counted, then parsed) and never held
/// whole. Read failures are core::Error(kIo).
RawHexex parseRaw(std::istream& in, std::string_view sourceName);

/// Collects problems and throws one Error listing the first few (the first one's line is the
/// error's location).
class ProblemList {
 public:
  ProblemList(std::string source, core::ErrorCode code, std::size_t maxListed)
      : source_(std::move(source)), code_(code), maxListed_(maxListed) {}
  void add(std::size_t line, std::string message);
  [[nodiscard]] bool empty() const { return count_ == 0; }
  /// Throws if any problem was added.
  void throwIfAny() const;

 private:
  std::string source_;
  core::ErrorCode code_;
  std::size_t maxListed_;
  std::size_t count_ = 0;
  std::size_t firstLine_ = 0;
  std::string firstMessage_;
  std::vector<std::string> listed_;
};

}  // namespace flexhex::io::detail

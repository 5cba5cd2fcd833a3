#pragma once
/// Reader for .hexex seamless maps: the plain libHexEx format (vertices, tets with per-corner
/// parameters) and the samples' extension (wall facets, feature vertices/edges/faces); format
/// in README.md ("Input format"). Parameters are parsed exactly (num/den or decimal).
///
/// The text is parsed into a raw record list, validated, and only then turned into a mesh.
/// Every problem is reported as core::Error with file and line (ErrorCode kParse for
/// malformed text, kInvalidInput for well-formed text that is not a valid tet mesh / map).
/// Never crashes, hangs or allocates more than a small multiple of the file size.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "flexhex/mesh/seamless_map.hpp"

namespace flexhex::io {

struct HexexReadOptions {
  /// Files larger than this are refused before reading (bytes).
  std::size_t maxFileBytes = std::size_t{8} << 30;
  /// At most this many problems are listed in one error message.
  std::size_t maxReportedProblems = 10;
  /// Refuse coordinates of magnitude above 1e50 and bounding boxes less than 1e-50 across
  /// (kInvalidInput): object-space geometry in double precision overflows or underflows there
  /// (volumes, solid angles, Jacobians). Off only to read such files as data (format tests).
  bool refuseExtremeCoordinates = true;
};

/// Non-fatal findings (the input is usable).
struct HexexReadReport {
  std::vector<std::string> warnings;
  std::size_t invertedObjectTets = 0;    ///< tets with non-positive object-space volume
  std::size_t unreferencedVertices = 0;  ///< vertices in no tet
  std::size_t duplicateWalls = 0;        ///< repeated wall facets (merged)
};

/// Reads and validates a .hexex file. Throws core::Error.
mesh::SeamlessMap readHexex(const std::filesystem::path& path, const HexexReadOptions& options = {},
                            HexexReadReport* report = nullptr);

/// Same, from text already in memory; `sourceName` is used in messages.
mesh::SeamlessMap parseHexex(std::string_view text, std::string_view sourceName,
                             const HexexReadOptions& options = {},
                             HexexReadReport* report = nullptr);

}  // namespace flexhex::io

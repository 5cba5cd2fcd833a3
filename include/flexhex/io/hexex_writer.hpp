#pragma once
/// Writer for .hexex seamless maps, the inverse of io::parseHexex (the format is described in
/// hexex_reader.hpp and in the shared data's README).
///
/// The output is exact: object coordinates are written as the shortest decimal that reads back
/// as the same double, parameters as canonical `num/den` (a plain integer when den = 1). The
/// wall and feature sections are written if map.hasWallSection is set or any wall or feature
/// is present; then both are written (a feature section cannot exist without a wall section
/// before it). Wall facets and features are written by their vertex ids in ascending order,
/// each wall with its distance from map.wallDistances (0 where unknown).
///
/// Round trip: parseHexex(formatHexex(m)) has the same positions (bit for bit, including the
/// sign of zero and subnormals), the same tets in the same corner order, the same exact parameters,
/// walls and features (as sorted, unique id lists, which is how SeamlessMap keeps them). Fields
/// that are not stored in the file come back as the reader sets them: exactSyntax = true,
/// hasWallSection = true whenever a wall section was written, source = the name given to the
/// reader.

#include <filesystem>
#include <iosfwd>
#include <string>

#include "flexhex/mesh/seamless_map.hpp"

namespace flexhex::io {

/// The .hexex text of `map`. Throws core::Error(kInvalidArgument) if a coordinate is not
/// finite (it could not be read back), if the parameter array does not have one entry per
/// tet, or if a wall or feature id is not an element of map.mesh.
std::string formatHexex(const mesh::SeamlessMap& map);

/// Streams formatHexex(map) to `out` in ~1 MiB pieces (the whole text is never held). Throws
/// what formatHexex throws, possibly after part of the text has been written.
void writeHexex(const mesh::SeamlessMap& map, std::ostream& out);

/// Writes formatHexex(map) to `path` (replacing an existing file, atomically: on an error the
/// previous file is kept). Throws core::Error(kIo) if the file cannot be opened or written, and
/// the errors of formatHexex.
void writeHexex(const mesh::SeamlessMap& map, const std::filesystem::path& path);

}  // namespace flexhex::io

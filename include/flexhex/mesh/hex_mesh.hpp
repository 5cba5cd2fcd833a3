#pragma once
/// An all-hexahedral mesh with geometry: what hex-mesh generation (hex/) produces and the
/// writers (io/hex_mesh_writer.hpp) and quality measures (hex/quality.hpp) consume.
///
/// Corner order is VTK's (VTK_HEXAHEDRON = 12): corners 0–3 are the bottom face (z = 0 of the
/// hex's local frame) counter-clockwise seen from above, corners 4–7 the top face above them:
/// local positions (0,0,0) (1,0,0) (1,1,0) (0,1,0) (0,0,1) (1,0,1) (1,1,1) (0,1,1). A hex is
/// positively oriented when this local frame is right-handed in object space.

#include <array>
#include <cstdint>
#include <vector>

#include "flexhex/core/vec3.hpp"

namespace flexhex::mesh {

struct HexMesh {
  using VertexIndex = std::uint32_t;
  using Hex = std::array<VertexIndex, 8>;

  std::vector<core::Vec3d> positions;  ///< per vertex
  std::vector<Hex> hexes;
  /// Optional per-hex tag (e.g. the T-mesh block a hex comes from); empty or one per hex.
  std::vector<std::int32_t> hexTag;

  [[nodiscard]] std::size_t numVertices() const { return positions.size(); }
  [[nodiscard]] std::size_t numHexes() const { return hexes.size(); }
};

/// Local corner positions of the 8 hex corners (VTK order), as 0/1 offsets.
inline constexpr std::array<std::array<int, 3>, 8> kHexCornerOffsets{
    {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};

/// kHexCornerNeighbour[c][a]: the corner reached from corner c along local axis a, derived
/// from the offsets so it cannot disagree with them.
inline constexpr std::array<std::array<int, 3>, 8> kHexCornerNeighbour = [] {
  std::array<std::array<int, 3>, 8> t{};
  for (std::size_t c = 0; c < 8; ++c)
    for (std::size_t a = 0; a < 3; ++a) {
      std::array<int, 3> o = kHexCornerOffsets[c];
      o[a] = 1 - o[a];
      for (std::size_t j = 0; j < 8; ++j)
        if (kHexCornerOffsets[j] == o) t[c][a] = static_cast<int>(j);
    }
  return t;
}();

/// The 6 faces of a hex as corner indices, each counter-clockwise seen from outside:
/// −z, +z, −y, +x, +y, −x.
inline constexpr std::array<std::array<int, 4>, 6> kHexFaces{
    {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}};

}  // namespace flexhex::mesh

#pragma once
/// Legacy ASCII VTK unstructured grids (ParaView, VisIt and HexaLab-compatible viewers open
/// them): points, cells of any linear type, and integer or real cell data.

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "flexhex/core/vec3.hpp"

namespace flexhex::io {

/// VTK linear cell types used here.
enum class VtkCellType : std::uint8_t {
  kVertex = 1,
  kLine = 3,
  kTriangle = 5,
  kQuad = 9,
  kTetra = 10,
  kHexahedron = 12,
};

struct VtkCellField {
  std::string name;            ///< no whitespace
  std::vector<double> values;  ///< one per cell
};

struct VtkGrid {
  std::vector<core::Vec3d> points;
  std::vector<VtkCellType> cellTypes;
  /// Point indices of each cell, concatenated; cellOffsets has cells + 1 entries.
  std::vector<std::uint32_t> cellPoints;
  std::vector<std::uint32_t> cellOffsets{0};
  std::vector<VtkCellField> cellFields;

  void addCell(VtkCellType type, std::initializer_list<std::uint32_t> points);
  template <std::size_t N>
  void addCell(VtkCellType type, const std::array<std::uint32_t, N>& pts) {
    cellTypes.push_back(type);
    cellPoints.insert(cellPoints.end(), pts.begin(), pts.end());
    cellOffsets.push_back(static_cast<std::uint32_t>(cellPoints.size()));
  }
  [[nodiscard]] std::size_t numCells() const { return cellTypes.size(); }
};

/// Writes `grid` to `path`. Throws core::Error(kIo) on failure and kInvalidArgument if a field
/// has the wrong length or a cell references a missing point.
void writeVtk(const VtkGrid& grid, const std::filesystem::path& path,
              const std::string& title = "flexhex");

}  // namespace flexhex::io

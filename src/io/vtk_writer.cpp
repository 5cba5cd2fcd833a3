#include "flexhex/io/vtk_writer.hpp"

#include <cstdio>
#include <string>

#include "flexhex/core/error.hpp"
#include "flexhex/io/text_file.hpp"

namespace flexhex::io {

void VtkGrid::addCell(VtkCellType type, std::initializer_list<std::uint32_t> pts) {
  cellTypes.push_back(type);
  cellPoints.insert(cellPoints.end(), pts.begin(), pts.end());
  cellOffsets.push_back(static_cast<std::uint32_t>(cellPoints.size()));
}

void writeVtk(const VtkGrid& grid, const std::filesystem::path& path, const std::string& title) {
  using core::Error;
  using core::ErrorCode;
  const std::size_t nCells = grid.numCells();
  if (grid.cellOffsets.size() != nCells + 1 || grid.cellOffsets.back() != grid.cellPoints.size()) {
    throw Error(ErrorCode::kInvalidArgument, "VTK grid: inconsistent cell offsets");
  }
  for (std::uint32_t p : grid.cellPoints) {
    if (p >= grid.points.size()) {
      throw Error(ErrorCode::kInvalidArgument,
                  "VTK grid: cell references missing point " + std::to_string(p));
    }
  }
  for (const VtkCellField& f : grid.cellFields) {
    if (f.values.size() != nCells) {
      throw Error(ErrorCode::kInvalidArgument,
                  "VTK grid: field '" + f.name + "' has " + std::to_string(f.values.size()) +
                      " values for " + std::to_string(nCells) + " cells");
    }
  }

  // Through a temporary file: a failed write keeps the previous file (text_file.hpp).
  AtomicFile file(path);
  std::ostream& out = file.stream();
  char buf[96];
  out << "# vtk DataFile Version 3.0\n" << title << "\nASCII\nDATASET UNSTRUCTURED_GRID\n";
  out << "POINTS " << grid.points.size() << " double\n";
  for (const core::Vec3d& p : grid.points) {
    std::snprintf(buf, sizeof buf, "%.17g %.17g %.17g\n", p[0], p[1], p[2]);
    out << buf;
  }
  out << "CELLS " << nCells << ' ' << nCells + grid.cellPoints.size() << '\n';
  for (std::size_t c = 0; c < nCells; ++c) {
    out << grid.cellOffsets[c + 1] - grid.cellOffsets[c];
    for (std::uint32_t k = grid.cellOffsets[c]; k < grid.cellOffsets[c + 1]; ++k)
      out << ' ' << grid.cellPoints[k];
    out << '\n';
  }
  out << "CELL_TYPES " << nCells << '\n';
  for (VtkCellType t : grid.cellTypes) out << static_cast<int>(t) << '\n';
  if (!grid.cellFields.empty()) {
    out << "CELL_DATA " << nCells << '\n';
    for (const VtkCellField& f : grid.cellFields) {
      out << "SCALARS " << f.name << " double 1\nLOOKUP_TABLE default\n";
      for (double v : f.values) {
        std::snprintf(buf, sizeof buf, "%.17g\n", v);
        out << buf;
      }
    }
  }
  file.commit();
}

}  // namespace flexhex::io

#pragma once
/// Writers for all-hex meshes (mesh::HexMesh) in the formats hex-mesh viewers and solvers read:
///
/// - kVtk: legacy ASCII VTK UNSTRUCTURED_GRID, cells of type 12 (VTK_HEXAHEDRON), for ParaView,
///   VisIt and HexaLab. CELL_DATA holds hexTag as the int field "tag" (when present) and every
///   HexCellField as a double field.
/// - kMedit: MEDIT .mesh (MeshVersionFormatted 2), read by HexaLab, MEDIT and the INRIA Gamma
///   tools. Vertices carry reference 0, hexahedra 1-based indices and hexTag (or 0) as their
///   reference. The format has no per-element scalar section (MEDIT keeps those in separate
///   .sol files), so cell fields are validated but not written.
/// - kGmsh: Gmsh MSH 4.1 ASCII: one 3-D node block and one 3-D element block (type 5, 8-node
///   hexahedron) on the discrete volume 1, node and element tags 1..n; hexTag (as "tag") and
///   every HexCellField as an $ElementData view. Without an $Entities section Gmsh 4 creates the
///   discrete volume itself when reading.
///
/// All three formats use VTK's hexahedron corner order, the order of HexMesh, so corners are
/// written as stored (the sources are cited in hex_mesh_writer.cpp). Coordinates and field
/// values are written as the shortest decimal that reads back as the same double.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "flexhex/mesh/hex_mesh.hpp"

namespace flexhex::io {

enum class HexMeshFormat { kVtk, kMedit, kGmsh };

/// From the file extension, case-insensitively: .vtk → kVtk, .mesh → kMedit (MEDIT, read by
/// HexaLab), .msh → kGmsh (MSH 4.1 ASCII); nullopt otherwise (also for .meshb, .vtu, …).
std::optional<HexMeshFormat> hexMeshFormatFromPath(std::string_view path);

/// A named per-hex scalar field (e.g. "scaled_jacobian"), one value per hex.
struct HexCellField {
  std::string name;  ///< non-empty, printable ASCII without spaces or '"'; unique per call
  std::vector<double> values;
};

/// The text of `mesh` in `format`. Throws core::Error(kInvalidArgument) if a field has the
/// wrong size, a bad or duplicate name (also "tag" when mesh.hexTag is set) or a non-finite
/// value, if hexTag is neither empty nor one per hex, if a hex names a missing vertex, or if a
/// coordinate is not finite (none of the formats could read it back).
std::string formatHexMesh(const mesh::HexMesh& mesh, HexMeshFormat format,
                          const std::vector<HexCellField>& cellFields = {});

/// Writes formatHexMesh to path (replacing an existing file); throws core::Error(kIo) if it
/// cannot be written, kInvalidArgument if a field has the wrong size or a hex names a missing
/// vertex (the errors of formatHexMesh, raised before the file is touched).
void writeHexMesh(const mesh::HexMesh& mesh, const std::string& path, HexMeshFormat format,
                  const std::vector<HexCellField>& cellFields = {});

}  // namespace flexhex::io

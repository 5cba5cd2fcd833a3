#pragma once
/// Writers for all-hex meshes (mesh::HexMesh) in the formats hex-mesh viewers and solvers read:
///
/// - kVtkBinary (the default for .vtk): legacy VTK UNSTRUCTURED_GRID, BINARY (big-endian, as
///   the legacy format requires), cells of type 12 (VTK_HEXAHEDRON), for ParaView, VisIt and
///   meshio. CELL_DATA holds hexTag as the int field "tag" (when present) and every
///   HexCellField as a double field. Legacy cell data is 32-bit: at most 2³¹ − 1 vertices and
///   (2³¹ − 1)/9 hexes.
/// - kVtk: the same as ASCII text (`hexmesh --ascii`), which HexaLab also reads; about twice
///   the size and 5 times slower to write (10⁶ hexes: 144 MB in 1.0 s against 77 MB in 0.2 s).
/// - kVtu: VTK XML UnstructuredGrid with raw appended data (little-endian, UInt64 block
///   headers), the same fields; Int32 connectivity and offsets where they fit, Int64 beyond.
/// - kMedit: MEDIT .mesh (MeshVersionFormatted 2), read by HexaLab, MEDIT and the INRIA Gamma
///   tools. Vertices carry reference 0, hexahedra 1-based indices and hexTag (or 0) as their
///   reference. The format has no per-element scalar section (MEDIT keeps those in separate
///   .sol files), so cell fields are validated but not written.
/// - kGmsh: Gmsh MSH 4.1 ASCII: one 3-D node block and one 3-D element block (type 5, 8-node
///   hexahedron) on the discrete volume 1, node and element tags 1..n; hexTag (as "tag") and
///   every HexCellField as an $ElementData view. Without an $Entities section Gmsh 4 creates the
///   discrete volume itself when reading.
///
/// All formats use VTK's hexahedron corner order, the order of HexMesh, so corners are written
/// as stored (the sources are cited in hex_mesh_writer.cpp). The text formats write coordinates
/// and field values as the shortest decimal that reads back as the same double; the binary
/// ones write the doubles' bytes.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "flexhex/mesh/hex_mesh.hpp"

namespace flexhex::io {

enum class HexMeshFormat { kVtk, kVtkBinary, kVtu, kMedit, kGmsh };

/// From the file extension, case-insensitively: .vtk → kVtkBinary (kVtk, ASCII, is chosen
/// explicitly), .vtu → kVtu, .mesh → kMedit (MEDIT, read by HexaLab), .msh → kGmsh (MSH 4.1
/// ASCII); nullopt otherwise (also for .meshb, .vtk.gz, …).
std::optional<HexMeshFormat> hexMeshFormatFromPath(std::string_view path);

/// A named per-hex scalar field (e.g. "scaled_jacobian"), one value per hex.
struct HexCellField {
  std::string name;  ///< non-empty, printable ASCII without spaces or '"'; unique per call
  std::vector<double> values;
};

/// The contents of the file `mesh` would be written as in `format` (bytes for the binary
/// formats). Throws core::Error(kInvalidArgument) if a field has the wrong size, a bad or
/// duplicate name (also "tag" when mesh.hexTag is set) or a non-finite value, if hexTag is
/// neither empty nor one per hex, if a hex names a missing vertex, if a coordinate is not
/// finite (none of the formats could read it back), or if the mesh is too large for legacy VTK.
std::string formatHexMesh(const mesh::HexMesh& mesh, HexMeshFormat format,
                          const std::vector<HexCellField>& cellFields = {});

/// Writes formatHexMesh to path (replacing an existing file atomically, io/text_file.hpp),
/// streamed in chunks of about 1 MB rather than built as one string; throws core::Error(kIo) if
/// it cannot be written, kInvalidArgument for the errors of formatHexMesh (raised before the
/// file is touched).
void writeHexMesh(const mesh::HexMesh& mesh, const std::string& path, HexMeshFormat format,
                  const std::vector<HexCellField>& cellFields = {});

}  // namespace flexhex::io

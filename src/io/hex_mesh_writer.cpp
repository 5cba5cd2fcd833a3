// Hex-mesh writers: VTK legacy, MEDIT .mesh and Gmsh MSH 4.1 (see hex_mesh_writer.hpp).
//
// Corner order. HexMesh stores VTK_HEXAHEDRON order: corners 0-3 the bottom face, cyclic, 4-7
// the top face with corner 4+i above corner i. The other two formats use the same order, so no
// format permutes corners:
// - MEDIT / HexaLab: HexaLab's loader (cnr-isti-vclab/HexaLab, src/loader.cpp) maps the eight
//   corners of a .mesh "Hexahedra" record and of a VTK cell to its internal slots with one and
//   the same permutation (0 1 3 2 4 5 7 6), so it expects VTK's order in .mesh files too. The
//   MEDIT sample hexahexa_2x2x2.mesh (J. Burkardt's MEDIT data, after P. Frey, "MEDIT: an
//   interactive mesh visualization software", INRIA RT-0253) agrees: its first hex is
//   1 2 5 4 10 11 14 13, the bottom face as a cycle, then the vertices straight above.
// - Gmsh: the reference manual's "Node ordering" section (the diagram in MHexahedron.h) numbers
//   the 8-node hexahedron (type 5) with 0-3 counter-clockwise in the (u, v) plane at w = 0 and
//   4-7 above them along w: 0 (0,0,0), 1 (1,0,0), 2 (1,1,0), 3 (0,1,0), 4 (0,0,1) ... - VTK's.
#include "flexhex/io/hex_mesh_writer.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <set>
#include <string>
#include <system_error>

#include "flexhex/core/error.hpp"
#include "flexhex/io/text_file.hpp"
#include "hex_mesh_output.hpp"

namespace flexhex::io {
namespace {

using core::Error;
using core::ErrorCode;
using detail::OutputSink;
using mesh::HexMesh;

/// VTK_HEXAHEDRON and Gmsh's 8-node hexahedron element type.
constexpr int kVtkHexahedron = 12;
constexpr int kGmshHexahedron = 5;

void appendDouble(std::string& out, double d) {
  // Shortest text that parses back to the same double (never more than max_digits10 = 17
  // significant digits); strtod, std::from_chars and the three readers all accept it.
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof(buf), d);
  core::require(ec == std::errc(), "to_chars of a double cannot fail");
  out.append(buf, end);
}

template <class Int>
void appendInt(std::string& out, Int i) {
  char buf[24];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof(buf), i);
  core::require(ec == std::errc(), "to_chars of an integer cannot fail");
  out.append(buf, end);
}

void appendLine(std::string& out, const char* text, std::size_t n) {
  out += text;
  appendInt(out, n);
  out += '\n';
}

bool validFieldName(const std::string& name) {
  // One token in VTK's SCALARS line and inside Gmsh's quoted string tag.
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char ch) {
    const auto u = static_cast<unsigned char>(ch);
    return u > 0x20 && u < 0x7f && ch != '"';
  });
}

void validate(const HexMesh& m, const std::vector<HexCellField>& fields) {
  const std::string nHexes = std::to_string(m.numHexes());
  for (std::size_t v = 0; v < m.numVertices(); ++v) {
    const core::Vec3d& p = m.positions[v];
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) {
      throw Error(ErrorCode::kInvalidArgument,
                  "hex mesh: vertex " + std::to_string(v) + " has a non-finite coordinate");
    }
  }
  for (std::size_t h = 0; h < m.numHexes(); ++h) {
    for (std::size_t c = 0; c < 8; ++c) {
      const HexMesh::VertexIndex v = m.hexes[h][c];
      if (v >= m.numVertices()) {
        throw Error(ErrorCode::kInvalidArgument, "hex mesh: hex " + std::to_string(h) + " corner " +
                                                     std::to_string(c) + " names vertex " +
                                                     std::to_string(v) + ", but the mesh has " +
                                                     std::to_string(m.numVertices()) + " vertices");
      }
    }
  }
  if (!m.hexTag.empty() && m.hexTag.size() != m.numHexes()) {
    throw Error(ErrorCode::kInvalidArgument, "hex mesh: hexTag has " +
                                                 std::to_string(m.hexTag.size()) + " entries for " +
                                                 nHexes + " hexes");
  }
  std::set<std::string> names;
  if (!m.hexTag.empty()) names.insert("tag");  // the name hexTag is written under
  for (const HexCellField& f : fields) {
    if (!validFieldName(f.name)) {
      throw Error(ErrorCode::kInvalidArgument,
                  "hex mesh: cell field name '" + f.name +
                      "' must be non-empty printable ASCII without spaces or '\"'");
    }
    if (!names.insert(f.name).second) {
      throw Error(
          ErrorCode::kInvalidArgument,
          "hex mesh: cell field name '" + f.name + "' is used twice" +
              (f.name == "tag" && !m.hexTag.empty() ? " (hexTag is written as 'tag')" : ""));
    }
    if (f.values.size() != m.numHexes()) {
      throw Error(ErrorCode::kInvalidArgument, "hex mesh: cell field '" + f.name + "' has " +
                                                   std::to_string(f.values.size()) +
                                                   " values for " + nHexes + " hexes");
    }
    for (std::size_t h = 0; h < f.values.size(); ++h) {
      if (!std::isfinite(f.values[h])) {
        throw Error(ErrorCode::kInvalidArgument, "hex mesh: cell field '" + f.name +
                                                     "' is not finite at hex " + std::to_string(h));
      }
    }
  }
}

void appendPosition(std::string& out, const core::Vec3d& p) {
  appendDouble(out, p[0]);
  out += ' ';
  appendDouble(out, p[1]);
  out += ' ';
  appendDouble(out, p[2]);
}

/// The 8 corners of `hex`, each plus `base` (0 or 1), space-separated.
void appendCorners(std::string& out, const HexMesh::Hex& hex, std::uint64_t base) {
  for (std::size_t c = 0; c < 8; ++c) {
    if (c > 0) out += ' ';
    appendInt(out, std::uint64_t{hex[c]} + base);
  }
}

void formatVtk(OutputSink& sink, const HexMesh& m, const std::vector<HexCellField>& fields) {
  std::string& out = sink.buffer();
  sink.reserve(64 * m.numVertices() + 96 * m.numHexes() * (1 + fields.size()));
  // HexaLab's VTK reader wants one point and one cell per line, as written here.
  out += "# vtk DataFile Version 3.0\nflexhex hex mesh\nASCII\nDATASET UNSTRUCTURED_GRID\n";
  out += "POINTS ";
  appendInt(out, m.numVertices());
  out += " double\n";
  for (const core::Vec3d& p : m.positions) {
    appendPosition(out, p);
    out += '\n';
    sink.poll();
  }
  out += "CELLS ";
  appendInt(out, m.numHexes());
  out += ' ';
  appendInt(out, 9 * m.numHexes());  // the count 8 plus the 8 corners, per cell
  out += '\n';
  for (const HexMesh::Hex& hex : m.hexes) {
    out += "8 ";
    appendCorners(out, hex, 0);
    out += '\n';
    sink.poll();
  }
  appendLine(out, "CELL_TYPES ", m.numHexes());
  for (std::size_t h = 0; h < m.numHexes(); ++h) {
    appendInt(out, kVtkHexahedron);
    out += '\n';
    sink.poll();
  }
  if (m.hexTag.empty() && fields.empty()) return;
  appendLine(out, "CELL_DATA ", m.numHexes());
  if (!m.hexTag.empty()) {
    out += "SCALARS tag int 1\nLOOKUP_TABLE default\n";
    for (std::int32_t t : m.hexTag) {
      appendInt(out, t);
      out += '\n';
      sink.poll();
    }
  }
  for (const HexCellField& f : fields) {
    out += "SCALARS " + f.name + " double 1\nLOOKUP_TABLE default\n";
    for (double v : f.values) {
      appendDouble(out, v);
      out += '\n';
      sink.poll();
    }
  }
}

void formatMedit(OutputSink& sink, const HexMesh& m) {
  std::string& out = sink.buffer();
  sink.reserve(64 * m.numVertices() + 96 * m.numHexes());
  // Version 2: coordinates are doubles.
  out += "MeshVersionFormatted 2\n\nDimension 3\n\nVertices\n";
  appendInt(out, m.numVertices());
  out += '\n';
  for (const core::Vec3d& p : m.positions) {
    appendPosition(out, p);
    out += " 0\n";
    sink.poll();
  }
  out += "\nHexahedra\n";
  appendInt(out, m.numHexes());
  out += '\n';
  for (std::size_t h = 0; h < m.numHexes(); ++h) {
    appendCorners(out, m.hexes[h], 1);
    out += ' ';
    appendInt(out, m.hexTag.empty() ? 0 : m.hexTag[h]);
    out += '\n';
    sink.poll();
  }
  out += "\nEnd\n";
}

/// One $ElementData view over all hexes (element tags 1..n), value(h) for hex h.
template <class Value>
void appendGmshElementData(OutputSink& sink, const std::string& name, std::size_t nHexes,
                           Value value) {
  std::string& out = sink.buffer();
  // 1 string tag (the view name), 1 real tag (time 0), 3 integer tags (time step 0,
  // 1 component, nHexes values).
  out += "$ElementData\n1\n\"" + name + "\"\n1\n0\n3\n0\n1\n";
  appendInt(out, nHexes);
  out += '\n';
  for (std::size_t h = 0; h < nHexes; ++h) {
    appendInt(out, h + 1);
    out += ' ';
    value(out, h);
    out += '\n';
    sink.poll();
  }
  out += "$EndElementData\n";
}

void formatGmsh(OutputSink& sink, const HexMesh& m, const std::vector<HexCellField>& fields) {
  const std::size_t nv = m.numVertices();
  const std::size_t nh = m.numHexes();
  std::string& out = sink.buffer();
  sink.reserve(72 * nv + 112 * nh + 32 * nh * fields.size());
  out += "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";

  // numEntityBlocks numNodes minNodeTag maxNodeTag, then the block header
  // entityDim entityTag parametric numNodesInBlock, the node tags, the coordinates.
  out += "$Nodes\n";
  if (nv == 0) {
    out += "0 0 0 0\n";
  } else {
    out += "1 ";
    appendInt(out, nv);
    out += " 1 ";
    appendInt(out, nv);
    out += "\n3 1 0 ";
    appendInt(out, nv);
    out += '\n';
    sink.poll();
    for (std::size_t v = 0; v < nv; ++v) {
      appendInt(out, v + 1);
      out += '\n';
      sink.poll();
    }
    for (const core::Vec3d& p : m.positions) {
      appendPosition(out, p);
      out += '\n';
      sink.poll();
    }
  }
  out += "$EndNodes\n";

  // numEntityBlocks numElements minElementTag maxElementTag, then the block header
  // entityDim entityTag elementType numElementsInBlock, then "elementTag nodeTag x 8".
  out += "$Elements\n";
  if (nh == 0) {
    out += "0 0 0 0\n";
  } else {
    out += "1 ";
    appendInt(out, nh);
    out += " 1 ";
    appendInt(out, nh);
    out += "\n3 1 ";
    appendInt(out, kGmshHexahedron);
    out += ' ';
    appendInt(out, nh);
    out += '\n';
    sink.poll();
    for (std::size_t h = 0; h < nh; ++h) {
      appendInt(out, h + 1);
      out += ' ';
      appendCorners(out, m.hexes[h], 1);
      out += '\n';
      sink.poll();
    }
  }
  out += "$EndElements\n";

  if (nh == 0) return;  // a view without values would be empty
  if (!m.hexTag.empty()) {
    appendGmshElementData(sink, "tag", nh,
                          [&](std::string& o, std::size_t h) { appendInt(o, m.hexTag[h]); });
  }
  for (const HexCellField& f : fields) {
    appendGmshElementData(sink, f.name, nh,
                          [&](std::string& o, std::size_t h) { appendDouble(o, f.values[h]); });
  }
}

}  // namespace

std::optional<HexMeshFormat> hexMeshFormatFromPath(std::string_view path) {
  // path::extension() looks at the last component only and gives "" for dot-files like ".vtk".
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  if (ext == ".vtk") return HexMeshFormat::kVtkBinary;
  if (ext == ".vtu") return HexMeshFormat::kVtu;
  if (ext == ".mesh") return HexMeshFormat::kMedit;
  if (ext == ".msh") return HexMeshFormat::kGmsh;
  return std::nullopt;
}

namespace {

/// Every check, before any output.
void check(const HexMesh& mesh, HexMeshFormat format, const std::vector<HexCellField>& fields) {
  validate(mesh, fields);
  detail::checkFormatLimits(mesh, format);
}

/// Writes a checked `mesh` in `format` into `sink`.
void writeFormatted(OutputSink& sink, const HexMesh& mesh, HexMeshFormat format,
                    const std::vector<HexCellField>& cellFields) {
  switch (format) {
    case HexMeshFormat::kVtk:
      formatVtk(sink, mesh, cellFields);
      return;
    case HexMeshFormat::kVtkBinary:
      detail::writeVtkBinary(sink, mesh, cellFields);
      return;
    case HexMeshFormat::kVtu:
      detail::writeVtu(sink, mesh, cellFields);
      return;
    case HexMeshFormat::kMedit:
      formatMedit(sink, mesh);
      return;
    case HexMeshFormat::kGmsh:
      formatGmsh(sink, mesh, cellFields);
      return;
  }
  throw Error(ErrorCode::kInvalidArgument, "hex mesh: unknown output format");
}

}  // namespace

std::string formatHexMesh(const HexMesh& mesh, HexMeshFormat format,
                          const std::vector<HexCellField>& cellFields) {
  check(mesh, format, cellFields);
  OutputSink sink(nullptr);
  writeFormatted(sink, mesh, format, cellFields);
  return sink.take();
}

void writeHexMesh(const HexMesh& mesh, const std::string& path, HexMeshFormat format,
                  const std::vector<HexCellField>& cellFields) {
  // The checks run before the file is touched: a mesh that cannot be written leaves no file.
  check(mesh, format, cellFields);
  writeFileAtomically(path, [&](std::ostream& stream) {
    OutputSink sink(&stream);
    writeFormatted(sink, mesh, format, cellFields);
    sink.flush();
  });
}

}  // namespace flexhex::io

// Binary hex-mesh output: legacy VTK BINARY and VTK XML .vtu with raw appended data.
//
// Sources: "VTK File Formats" (VTK User's Guide, 11th ed., and docs.vtk.org/en/latest/
// design_documents/VTKFileFormats.html). Legacy format: the header lines are text, the data
// after each section line is binary, big-endian ("the binary data must be placed into the file
// immediately after the newline character from the previous ASCII keyword and parameter
// sequence"), int is 4 bytes, double 8; VTK's own writer ends each binary block with a newline,
// and readers (VTK, meshio) expect it. XML format: appended data starts after the '_' that
// follows <AppendedData encoding="raw">; each array is a header of header_type (UInt64 here)
// holding the array's byte count, then its bytes in byte_order; a DataArray's offset counts
// from the first byte after '_'. Cells are given as connectivity (all corners), offsets (end of
// each cell in connectivity) and types (UInt8, 12 = VTK_HEXAHEDRON).
#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <limits>
#include <ostream>
#include <string>

#include "flexhex/core/error.hpp"
#include "hex_mesh_output.hpp"

namespace flexhex::io::detail {
namespace {

using core::Error;
using core::ErrorCode;
using mesh::HexMesh;

constexpr std::uint8_t kVtkHexahedron = 12;
constexpr std::uint64_t kInt32Max = std::numeric_limits<std::int32_t>::max();

enum class Endian { kLittle, kBig };

template <class T>
void appendBinary(std::string& out, T value, Endian endian) {
  auto bytes = std::bit_cast<std::array<char, sizeof(T)>>(value);
  const bool nativeBig = std::endian::native == std::endian::big;
  if (nativeBig != (endian == Endian::kBig)) std::reverse(bytes.begin(), bytes.end());
  out.append(bytes.data(), bytes.size());
}

/// `count` values value(i), polling the sink every few thousand.
template <class T, class Value>
void appendArray(OutputSink& sink, std::size_t count, Endian endian, Value value) {
  std::string& out = sink.buffer();
  for (std::size_t i = 0; i < count; ++i) {
    appendBinary<T>(out, static_cast<T>(value(i)), endian);
    if ((i & 4095) == 4095) sink.poll();
  }
  sink.poll();
}

void appendPoints(OutputSink& sink, const HexMesh& m, Endian endian) {
  appendArray<double>(sink, 3 * m.numVertices(), endian,
                      [&](std::size_t i) { return m.positions[i / 3][i % 3]; });
}

template <class Index>
void appendConnectivity(OutputSink& sink, const HexMesh& m, Endian endian) {
  appendArray<Index>(sink, 8 * m.numHexes(), endian,
                     [&](std::size_t i) { return m.hexes[i / 8][i % 8]; });
}

std::string escapeXml(const std::string& s) {
  std::string out;
  for (char ch : s) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

/// One appended array of the .vtu file: its XML element and its size in bytes.
struct VtuArray {
  std::string type, name;
  int components = 1;
  std::uint64_t bytes = 0;
};

}  // namespace

OutputSink::OutputSink(std::ostream* stream) : stream_(stream) {
  if (stream_ != nullptr) buffer_.reserve(kChunk + 4096);
}

void OutputSink::reserve(std::size_t bytes) {
  if (stream_ == nullptr) buffer_.reserve(bytes);
}

void OutputSink::flush() {
  if (stream_ == nullptr || buffer_.empty()) return;
  stream_->write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
  buffer_.clear();
}

void checkFormatLimits(const HexMesh& m, HexMeshFormat format) {
  if (format != HexMeshFormat::kVtk && format != HexMeshFormat::kVtkBinary) return;
  // Legacy readers hold point ids and the CELLS size (9 per hex) in 32-bit ints.
  if (m.numVertices() > kInt32Max || 9 * std::uint64_t{m.numHexes()} > kInt32Max) {
    throw Error(ErrorCode::kInvalidArgument,
                "hex mesh: " + std::to_string(m.numHexes()) + " hexes and " +
                    std::to_string(m.numVertices()) +
                    " vertices are too many for legacy VTK (32-bit cell data); write .vtu");
  }
}

void writeVtkBinary(OutputSink& sink, const HexMesh& m, const std::vector<HexCellField>& fields) {
  const std::size_t nv = m.numVertices(), nh = m.numHexes();
  sink.reserve(64 + 24 * nv + 40 * nh + 8 * nh * (1 + fields.size()) + 64 * fields.size());
  std::string& out = sink.buffer();
  out += "# vtk DataFile Version 3.0\nflexhex hex mesh\nBINARY\nDATASET UNSTRUCTURED_GRID\n";
  out += "POINTS " + std::to_string(nv) + " double\n";
  appendPoints(sink, m, Endian::kBig);
  out += "\nCELLS " + std::to_string(nh) + ' ' + std::to_string(9 * nh) + '\n';
  // Per cell its corner count, then the corners.
  appendArray<std::int32_t>(sink, 9 * nh, Endian::kBig, [&](std::size_t i) {
    return i % 9 == 0 ? std::uint32_t{8} : m.hexes[i / 9][i % 9 - 1];
  });
  out += "\nCELL_TYPES " + std::to_string(nh) + '\n';
  appendArray<std::int32_t>(sink, nh, Endian::kBig, [](std::size_t) { return kVtkHexahedron; });
  out += '\n';
  if (m.hexTag.empty() && fields.empty()) return;
  out += "CELL_DATA " + std::to_string(nh) + '\n';
  if (!m.hexTag.empty()) {
    out += "SCALARS tag int 1\nLOOKUP_TABLE default\n";
    appendArray<std::int32_t>(sink, nh, Endian::kBig, [&](std::size_t h) { return m.hexTag[h]; });
    out += '\n';
  }
  for (const HexCellField& f : fields) {
    out += "SCALARS " + f.name + " double 1\nLOOKUP_TABLE default\n";
    appendArray<double>(sink, nh, Endian::kBig, [&](std::size_t h) { return f.values[h]; });
    out += '\n';
  }
}

void writeVtu(OutputSink& sink, const HexMesh& m, const std::vector<HexCellField>& fields) {
  const std::uint64_t nv = m.numVertices(), nh = m.numHexes();
  // 32-bit indices where they fit (half the size), 64-bit otherwise.
  const bool wideIds = nv > kInt32Max;
  const bool wideOffsets = 8 * nh > kInt32Max;
  const std::uint64_t idBytes = wideIds ? 8 : 4, offsetBytes = wideOffsets ? 8 : 4;
  std::vector<VtuArray> arrays{{"Float64", "Points", 3, 24 * nv},
                               {wideIds ? "Int64" : "Int32", "connectivity", 1, 8 * nh * idBytes},
                               {wideOffsets ? "Int64" : "Int32", "offsets", 1, nh * offsetBytes},
                               {"UInt8", "types", 1, nh}};
  if (!m.hexTag.empty()) arrays.push_back({"Int32", "tag", 1, 4 * nh});
  for (const HexCellField& f : fields) arrays.push_back({"Float64", f.name, 1, 8 * nh});

  sink.reserve(2048 + 8 * arrays.size() + 24 * nv + (32 + 8 * fields.size()) * nh * 2);
  std::string& out = sink.buffer();
  out += "<?xml version=\"1.0\"?>\n";
  out +=
      "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n  <UnstructuredGrid>\n";
  out += "    <Piece NumberOfPoints=\"" + std::to_string(nv) + "\" NumberOfCells=\"" +
         std::to_string(nh) + "\">\n";
  std::uint64_t offset = 0;
  for (std::size_t a = 0; a < arrays.size(); ++a) {
    if (a == 0) out += "      <Points>\n";
    if (a == 1) out += "      <Cells>\n";
    if (a == 4) out += "      <CellData>\n";
    const VtuArray& x = arrays[a];
    out += "        <DataArray type=\"" + x.type + "\" Name=\"" + escapeXml(x.name) + "\"";
    if (x.components != 1) out += " NumberOfComponents=\"" + std::to_string(x.components) + "\"";
    out += " format=\"appended\" offset=\"" + std::to_string(offset) + "\"/>\n";
    offset += 8 + x.bytes;
    if (a == 0) out += "      </Points>\n";
    if (a == 3) out += "      </Cells>\n";
  }
  if (arrays.size() > 4) out += "      </CellData>\n";
  out += "    </Piece>\n  </UnstructuredGrid>\n  <AppendedData encoding=\"raw\">\n   _";

  const Endian le = Endian::kLittle;
  auto header = [&](std::size_t a) { appendBinary<std::uint64_t>(out, arrays[a].bytes, le); };
  header(0);
  appendPoints(sink, m, le);
  header(1);
  if (wideIds)
    appendConnectivity<std::int64_t>(sink, m, le);
  else
    appendConnectivity<std::int32_t>(sink, m, le);
  header(2);
  auto offsetOf = [](std::size_t h) { return 8 * (std::uint64_t{h} + 1); };
  if (wideOffsets)
    appendArray<std::int64_t>(sink, nh, le, offsetOf);
  else
    appendArray<std::int32_t>(sink, nh, le, offsetOf);
  header(3);
  appendArray<std::uint8_t>(sink, nh, le, [](std::size_t) { return kVtkHexahedron; });
  std::size_t next = 4;
  if (!m.hexTag.empty()) {
    header(next++);
    appendArray<std::int32_t>(sink, nh, le, [&](std::size_t h) { return m.hexTag[h]; });
  }
  for (const HexCellField& f : fields) {
    header(next++);
    appendArray<double>(sink, nh, le, [&](std::size_t h) { return f.values[h]; });
  }
  out += "\n  </AppendedData>\n</VTKFile>\n";
}

}  // namespace flexhex::io::detail

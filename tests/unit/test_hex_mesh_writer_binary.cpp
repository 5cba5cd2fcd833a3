// Binary hex-mesh output (legacy VTK BINARY, .vtu with raw appended data), read back with the
// independent reader in tests/support/binary_vtk_reader.hpp; and streamed file output equal to
// the formatted bytes in every format.
#include <gtest/gtest.h>

#include <unistd.h>

#include <array>
#include <bit>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "flexhex/core/error.hpp"
#include "flexhex/io/hex_mesh_writer.hpp"
#include "support/binary_vtk_reader.hpp"

namespace {

using flexhex::core::Vec3d;
using flexhex::io::formatHexMesh;
using flexhex::io::HexCellField;
using flexhex::io::HexMeshFormat;
using flexhex::mesh::HexMesh;
using flexhex::testsupport::parseLegacyBinaryVtk;
using flexhex::testsupport::parseVtu;
using flexhex::testsupport::ReadHexMesh;

/// An n × n × n grid of unit hexes with awkward coordinates (bit patterns must survive) and
/// vertices numbered backwards, tagged and with two fields.
HexMesh grid(int n, bool tagged) {
  HexMesh m;
  const int nv = n + 1;
  auto vid = [&](int i, int j, int k) {
    return static_cast<std::uint32_t>(nv * nv * nv - 1 - (i + nv * (j + nv * k)));
  };
  m.positions.resize(static_cast<std::size_t>(nv * nv * nv));
  for (int k = 0; k < nv; ++k)
    for (int j = 0; j < nv; ++j)
      for (int i = 0; i < nv; ++i)
        m.positions[vid(i, j, k)] = Vec3d(i / 3.0 - 1e-300, j * 0.1 + 1e20, -k * 7.0 / 9.0);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        HexMesh::Hex h{};
        for (std::size_t c = 0; c < 8; ++c) {
          const auto& o = flexhex::mesh::kHexCornerOffsets[c];
          h[c] = vid(i + o[0], j + o[1], k + o[2]);
        }
        m.hexes.push_back(h);
        if (tagged) m.hexTag.push_back(static_cast<std::int32_t>(m.hexes.size()) * 7 - 1000);
      }
  return m;
}

std::vector<HexCellField> fields(std::size_t n) {
  HexCellField a{"scaled_jacobian", {}}, b{"volume", {}};
  for (std::size_t h = 0; h < n; ++h) {
    a.values.push_back(1.0 / static_cast<double>(h + 3));
    b.values.push_back(-2.5e-310 * static_cast<double>(h));
  }
  return {a, b};
}

void expectSame(const HexMesh& m, const std::vector<HexCellField>& f, const ReadHexMesh& r) {
  ASSERT_EQ(r.points.size(), m.numVertices());
  for (std::size_t v = 0; v < m.numVertices(); ++v)
    for (std::size_t a = 0; a < 3; ++a)
      ASSERT_EQ(std::bit_cast<std::uint64_t>(r.points[v][a]),
                std::bit_cast<std::uint64_t>(m.positions[v][a]))
          << "vertex " << v;
  ASSERT_EQ(r.hexes.size(), m.numHexes());
  ASSERT_EQ(r.cellTypes.size(), m.numHexes());
  for (std::size_t h = 0; h < m.numHexes(); ++h) {
    EXPECT_EQ(r.cellTypes[h], 12);
    for (std::size_t c = 0; c < 8; ++c) ASSERT_EQ(r.hexes[h][c], m.hexes[h][c]) << "hex " << h;
  }
  if (m.hexTag.empty()) {
    EXPECT_TRUE(r.intFields.empty());
  } else {
    ASSERT_EQ(r.intFields.size(), 1u);
    ASSERT_EQ(r.intFields.count("tag"), 1u);
    for (std::size_t h = 0; h < m.numHexes(); ++h) EXPECT_EQ(r.intFields.at("tag")[h], m.hexTag[h]);
  }
  ASSERT_EQ(r.doubleFields.size(), f.size());
  for (const HexCellField& x : f) {
    ASSERT_EQ(r.doubleFields.count(x.name), 1u) << x.name;
    const std::vector<double>& got = r.doubleFields.at(x.name);
    ASSERT_EQ(got.size(), x.values.size());
    for (std::size_t h = 0; h < got.size(); ++h)
      EXPECT_EQ(std::bit_cast<std::uint64_t>(got[h]), std::bit_cast<std::uint64_t>(x.values[h]));
  }
}

std::filesystem::path tempPath(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("flexhex_binwriter_" + std::to_string(::getpid()) + "_" + name);
}

TEST(HexMeshWriterBinary, FormatsFromTheExtension) {
  using flexhex::io::hexMeshFormatFromPath;
  EXPECT_EQ(hexMeshFormatFromPath("out.vtk"), HexMeshFormat::kVtkBinary);
  EXPECT_EQ(hexMeshFormatFromPath("a/OUT.VTU"), HexMeshFormat::kVtu);
  EXPECT_EQ(hexMeshFormatFromPath("out.vtu.gz"), std::nullopt);
}

TEST(HexMeshWriterBinary, LegacyVtkRoundTripsBitForBitInBigEndian) {
  const HexMesh m = grid(3, true);
  const auto f = fields(m.numHexes());
  const std::string bytes = formatHexMesh(m, HexMeshFormat::kVtkBinary, f);
  expectSame(m, f, parseLegacyBinaryVtk(bytes));
  // Big-endian, whatever the machine: the first coordinate's most significant byte first.
  const std::string header = "DATASET UNSTRUCTURED_GRID\nPOINTS 64 double\n";
  const std::size_t at = bytes.find(header);
  ASSERT_NE(at, std::string::npos);
  const auto first = std::bit_cast<std::uint64_t>(m.positions[0][0]);
  for (std::size_t b = 0; b < 8; ++b)
    EXPECT_EQ(static_cast<unsigned char>(bytes[at + header.size() + b]),
              static_cast<unsigned char>(first >> (56 - 8 * b)));
  // Smaller than the ASCII file of the same mesh.
  EXPECT_LT(bytes.size(), formatHexMesh(m, HexMeshFormat::kVtk, f).size());
}

TEST(HexMeshWriterBinary, VtuRoundTripsBitForBitInLittleEndian) {
  const HexMesh m = grid(3, true);
  const auto f = fields(m.numHexes());
  const std::string bytes = formatHexMesh(m, HexMeshFormat::kVtu, f);
  expectSame(m, f, parseVtu(bytes));
  // The first block: its UInt64 byte count (24 per point), least significant byte first.
  const std::size_t at = bytes.find("<AppendedData encoding=\"raw\">\n   _");
  ASSERT_NE(at, std::string::npos);
  const std::size_t data = bytes.find('_', at) + 1;
  EXPECT_EQ(static_cast<unsigned char>(bytes[data]), 24u * 64u % 256u);
  EXPECT_EQ(static_cast<unsigned char>(bytes[data + 1]), 24u * 64u / 256u);
  EXPECT_EQ(bytes.substr(bytes.size() - 30), "\n  </AppendedData>\n</VTKFile>\n");
}

TEST(HexMeshWriterBinary, WithoutTagsOrFieldsThereIsNoCellData) {
  const HexMesh m = grid(2, false);
  const std::string vtk = formatHexMesh(m, HexMeshFormat::kVtkBinary);
  expectSame(m, {}, parseLegacyBinaryVtk(vtk));
  EXPECT_EQ(vtk.find("CELL_DATA"), std::string::npos);
  const std::string vtu = formatHexMesh(m, HexMeshFormat::kVtu);
  expectSame(m, {}, parseVtu(vtu));
  EXPECT_EQ(vtu.find("<CellData"), std::string::npos);
  // Fields without tags.
  const auto f = fields(m.numHexes());
  expectSame(m, f, parseVtu(formatHexMesh(m, HexMeshFormat::kVtu, f)));
  expectSame(m, f, parseLegacyBinaryVtk(formatHexMesh(m, HexMeshFormat::kVtkBinary, f)));
}

TEST(HexMeshWriterBinary, EmptyMeshes) {
  const HexMesh empty;
  expectSame(empty, {}, parseLegacyBinaryVtk(formatHexMesh(empty, HexMeshFormat::kVtkBinary)));
  expectSame(empty, {}, parseVtu(formatHexMesh(empty, HexMeshFormat::kVtu)));
}

TEST(HexMeshWriterBinary, EscapesFieldNamesInXml) {
  const HexMesh m = grid(1, false);
  const std::string vtu = formatHexMesh(m, HexMeshFormat::kVtu, {{"a<b&c>'", {0.5}}});
  EXPECT_NE(vtu.find("Name=\"a&lt;b&amp;c&gt;&apos;\""), std::string::npos);
}

TEST(HexMeshWriterBinary, StreamedFilesEqualTheFormattedBytesInEveryFormat) {
  // 40³ hexes: every format is several times the 1 MB chunk the writer streams in.
  const HexMesh m = grid(40, true);
  const auto f = fields(m.numHexes());
  const std::filesystem::path path = tempPath("big");
  for (HexMeshFormat format : {HexMeshFormat::kVtk, HexMeshFormat::kVtkBinary, HexMeshFormat::kVtu,
                               HexMeshFormat::kMedit, HexMeshFormat::kGmsh}) {
    flexhex::io::writeHexMesh(m, path.string(), format, f);
    const std::string file = flexhex::testsupport::readWholeFile(path.string());
    EXPECT_GT(file.size(), std::size_t{2} << 20);
    EXPECT_EQ(file, formatHexMesh(m, format, f)) << static_cast<int>(format);
  }
  expectSame(m, f, parseVtu(formatHexMesh(m, HexMeshFormat::kVtu, f)));  // multi-chunk content too
  std::filesystem::remove(path);
}

TEST(HexMeshWriterBinary, InvalidInputLeavesNoFile) {
  HexMesh m = grid(1, false);
  m.hexes[0][3] = 1000;
  for (HexMeshFormat format : {HexMeshFormat::kVtkBinary, HexMeshFormat::kVtu}) {
    const std::filesystem::path path = tempPath("invalid");
    std::filesystem::remove(path);
    try {
      flexhex::io::writeHexMesh(m, path.string(), format);
      ADD_FAILURE() << "no error";
    } catch (const flexhex::core::Error& e) {
      EXPECT_EQ(e.code(), flexhex::core::ErrorCode::kInvalidArgument) << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(path));
  }
}

}  // namespace

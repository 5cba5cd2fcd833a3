#pragma once
// A small reader for the binary hex-mesh files flexhex writes, for tests only and written
// independently of src/io: legacy VTK BINARY (big-endian) UNSTRUCTURED_GRID with POINTS double,
// CELLS, CELL_TYPES and CELL_DATA SCALARS (int or double), and VTK XML UnstructuredGrid with raw
// appended data (UInt64 headers, little-endian, Float64/Int32/Int64/UInt8 arrays). Every
// violation of the format it finds is thrown as std::runtime_error with the byte offset.

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace flexhex::testsupport {

struct ReadHexMesh {
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<std::int64_t, 8>> hexes;
  std::vector<int> cellTypes;
  std::map<std::string, std::vector<double>> doubleFields;
  std::map<std::string, std::vector<std::int64_t>> intFields;
};

inline std::string readWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

namespace detail {

class Bytes {
 public:
  explicit Bytes(const std::string& data) : d_(data) {}
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(what + " at byte " + std::to_string(at_));
  }
  /// The text up to the next '\n' (consumed, not returned).
  std::string line() {
    const std::size_t end = d_.find('\n', at_);
    if (end == std::string::npos) fail("no end of line");
    std::string l = d_.substr(at_, end - at_);
    at_ = end + 1;
    return l;
  }
  template <class T>
  T value(bool bigEndian) {
    if (at_ + sizeof(T) > d_.size()) fail("truncated binary data");
    std::array<char, sizeof(T)> b;
    std::memcpy(b.data(), d_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    if (bigEndian != (std::endian::native == std::endian::big)) std::reverse(b.begin(), b.end());
    return std::bit_cast<T>(b);
  }
  void expectLine(const std::string& want) {
    const std::string got = line();
    if (got != want) fail("expected '" + want + "', got '" + got + "'");
  }
  std::size_t& at() { return at_; }
  const std::string& data() const { return d_; }

 private:
  const std::string& d_;
  std::size_t at_ = 0;
};

inline std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> w;
  for (std::string t; in >> t;) w.push_back(t);
  return w;
}

/// The value of attribute `name` in the XML element text `element`.
inline std::string attribute(const std::string& element, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const std::size_t p = element.find(key);
  if (p == std::string::npos) throw std::runtime_error("no " + name + " in " + element);
  const std::size_t start = p + key.size();
  return element.substr(start, element.find('"', start) - start);
}

}  // namespace detail

/// Legacy VTK, BINARY.
inline ReadHexMesh parseLegacyBinaryVtk(const std::string& data) {
  detail::Bytes in(data);
  ReadHexMesh m;
  in.expectLine("# vtk DataFile Version 3.0");
  (void)in.line();  // title
  in.expectLine("BINARY");
  in.expectLine("DATASET UNSTRUCTURED_GRID");
  std::vector<std::string> w = detail::words(in.line());
  if (w.size() != 3 || w[0] != "POINTS" || w[2] != "double") in.fail("bad POINTS line");
  const std::size_t nPoints = std::stoull(w[1]);
  for (std::size_t v = 0; v < nPoints; ++v) {
    std::array<double, 3> p{};
    for (double& x : p) x = in.value<double>(true);
    m.points.push_back(p);
  }
  if (in.line() != "") in.fail("binary block not ended by a newline");
  w = detail::words(in.line());
  if (w.size() != 3 || w[0] != "CELLS") in.fail("bad CELLS line");
  const std::size_t nCells = std::stoull(w[1]);
  if (std::stoull(w[2]) != 9 * nCells) in.fail("CELLS size is not 9 per hex");
  for (std::size_t c = 0; c < nCells; ++c) {
    if (in.value<std::int32_t>(true) != 8) in.fail("a cell without 8 corners");
    std::array<std::int64_t, 8> hex{};
    for (std::int64_t& x : hex) x = in.value<std::int32_t>(true);
    m.hexes.push_back(hex);
  }
  if (in.line() != "") in.fail("binary block not ended by a newline");
  if (in.line() != "CELL_TYPES " + std::to_string(nCells)) in.fail("bad CELL_TYPES line");
  for (std::size_t c = 0; c < nCells; ++c) m.cellTypes.push_back(in.value<std::int32_t>(true));
  if (in.line() != "") in.fail("binary block not ended by a newline");
  if (in.at() == data.size()) return m;
  if (in.line() != "CELL_DATA " + std::to_string(nCells)) in.fail("bad CELL_DATA line");
  while (in.at() < data.size()) {
    w = detail::words(in.line());
    if (w.size() != 4 || w[0] != "SCALARS" || w[3] != "1") in.fail("bad SCALARS line");
    in.expectLine("LOOKUP_TABLE default");
    if (w[2] == "int") {
      auto& f = m.intFields[w[1]];
      for (std::size_t c = 0; c < nCells; ++c) f.push_back(in.value<std::int32_t>(true));
    } else if (w[2] == "double") {
      auto& f = m.doubleFields[w[1]];
      for (std::size_t c = 0; c < nCells; ++c) f.push_back(in.value<double>(true));
    } else {
      in.fail("unknown SCALARS type " + w[2]);
    }
    if (in.line() != "") in.fail("binary block not ended by a newline");
  }
  return m;
}

/// VTK XML UnstructuredGrid with raw appended data.
inline ReadHexMesh parseVtu(const std::string& data) {
  const std::size_t appended = data.find("<AppendedData encoding=\"raw\">");
  if (appended == std::string::npos) throw std::runtime_error("no raw AppendedData");
  const std::size_t base = data.find('_', appended) + 1;  // offsets count from here
  const std::string xml = data.substr(0, appended);
  const std::string file = xml.substr(xml.find("<VTKFile"));
  if (detail::attribute(file, "byte_order") != "LittleEndian" ||
      detail::attribute(file, "header_type") != "UInt64" ||
      detail::attribute(file, "type") != "UnstructuredGrid")
    throw std::runtime_error("not a little-endian UInt64 UnstructuredGrid");
  const std::string piece = xml.substr(xml.find("<Piece"));
  const std::size_t nPoints = std::stoull(detail::attribute(piece, "NumberOfPoints"));
  const std::size_t nCells = std::stoull(detail::attribute(piece, "NumberOfCells"));

  // Every DataArray: (section, name) -> values as double or int64.
  ReadHexMesh m;
  std::vector<double> points;
  std::vector<std::int64_t> connectivity, offsets, types;
  const std::size_t cellData = xml.find("<CellData");
  for (std::size_t p = xml.find("<DataArray"); p != std::string::npos;
       p = xml.find("<DataArray", p + 1)) {
    const std::string el = xml.substr(p, xml.find('>', p) - p);
    if (detail::attribute(el, "format") != "appended") throw std::runtime_error("not appended");
    const std::string type = detail::attribute(el, "type"), name = detail::attribute(el, "Name");
    detail::Bytes in(data);
    in.at() = base + std::stoull(detail::attribute(el, "offset"));
    const auto bytes = in.value<std::uint64_t>(false);
    const std::size_t size = type == "Float64" || type == "Int64" ? 8 : type == "Int32" ? 4 : 1;
    if (bytes % size != 0) in.fail("block size is not a multiple of the value size");
    std::vector<double> dv;
    std::vector<std::int64_t> iv;
    for (std::uint64_t i = 0; i < bytes / size; ++i) {
      if (type == "Float64")
        dv.push_back(in.value<double>(false));
      else if (type == "Int64")
        iv.push_back(in.value<std::int64_t>(false));
      else if (type == "Int32")
        iv.push_back(in.value<std::int32_t>(false));
      else if (type == "UInt8")
        iv.push_back(in.value<std::uint8_t>(false));
      else
        in.fail("unknown type " + type);
    }
    const bool isCellData = cellData != std::string::npos && p > cellData;
    if (name == "Points" && !isCellData)
      points = dv;
    else if (name == "connectivity" && !isCellData)
      connectivity = iv;
    else if (name == "offsets" && !isCellData)
      offsets = iv;
    else if (name == "types" && !isCellData)
      types = iv;
    else if (type == "Float64")
      m.doubleFields[name] = dv;
    else
      m.intFields[name] = iv;
  }
  if (points.size() != 3 * nPoints) throw std::runtime_error("Points has the wrong size");
  if (offsets.size() != nCells || types.size() != nCells)
    throw std::runtime_error("offsets or types have the wrong size");
  for (std::size_t v = 0; v < nPoints; ++v)
    m.points.push_back({points[3 * v], points[3 * v + 1], points[3 * v + 2]});
  std::int64_t start = 0;
  for (std::size_t c = 0; c < nCells; ++c) {
    if (offsets[c] != start + 8 || static_cast<std::size_t>(offsets[c]) > connectivity.size())
      throw std::runtime_error("cell " + std::to_string(c) + " does not have 8 corners");
    std::array<std::int64_t, 8> hex{};
    for (std::size_t k = 0; k < 8; ++k) hex[k] = connectivity[static_cast<std::size_t>(start) + k];
    m.hexes.push_back(hex);
    m.cellTypes.push_back(static_cast<int>(types[c]));
    start = offsets[c];
  }
  for (const auto& [name, f] : m.doubleFields)
    if (f.size() != nCells) throw std::runtime_error("field " + name + " has the wrong size");
  for (const auto& [name, f] : m.intFields)
    if (f.size() != nCells) throw std::runtime_error("field " + name + " has the wrong size");
  return m;
}

/// By the first bytes: legacy binary VTK or .vtu.
inline ReadHexMesh parseBinaryHexMesh(const std::string& data) {
  return data.rfind("# vtk DataFile", 0) == 0 ? parseLegacyBinaryVtk(data) : parseVtu(data);
}

}  // namespace flexhex::testsupport

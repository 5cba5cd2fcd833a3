#include <gtest/gtest.h>

#include <unistd.h>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "flexhex/core/error.hpp"
#include "flexhex/io/hex_mesh_writer.hpp"

using flexhex::core::ErrorCode;
using flexhex::core::Vec3d;
using flexhex::io::formatHexMesh;
using flexhex::io::HexCellField;
using flexhex::io::HexMeshFormat;
using flexhex::mesh::HexMesh;

namespace {

// ---------------------------------------------------------------------------------------------
// The test mesh: 2 x 1 x 1 hexes on a 3 x 2 x 2 vertex grid with awkward coordinates (they must
// survive the text round trip bit for bit) and scrambled vertex numbers (so that corner order
// cannot come out right by accident).

const std::array<double, 3> kXs{-0.1, 1.0 / 3.0, 2.0 + 1e-15};
const std::array<double, 2> kYs{-0.0, 0.7};
const std::array<double, 2> kZs{1e-300, 5e8 / 3.0};

/// The vertex at grid point (i, j, k): a permutation of the lexicographic number (5 and 12 are
/// coprime).
std::uint32_t vid(int i, int j, int k) {
  const int lex = i + 3 * (j + 2 * k);
  return static_cast<std::uint32_t>((5 * lex + 3) % 12);
}

/// The corner order all three formats expect, as local (x, y, z) offsets, written out here
/// rather than taken from the library: bottom face counter-clockwise seen from +z, then the top
/// face with corner 4 + c above corner c. VTK_HEXAHEDRON (VTK file formats), MEDIT/HexaLab
/// (HexaLab's loader reads .mesh hexes with the same corner map as VTK cells) and Gmsh's
/// 8-node hexahedron (reference manual, "Node ordering") all use it.
constexpr std::array<std::array<int, 3>, 8> kExpectedCorners{
    {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};

Vec3d gridPoint(int i, int j, int k) {
  return {kXs[i], kYs[j], kZs[k]};
}

HexMesh twoHexes(bool withTags) {
  HexMesh m;
  m.positions.resize(12);
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 3; ++i) m.positions[vid(i, j, k)] = gridPoint(i, j, k);
  for (int h = 0; h < 2; ++h) {
    HexMesh::Hex hex{};
    for (std::size_t c = 0; c < 8; ++c) {
      const auto& o = flexhex::mesh::kHexCornerOffsets[c];
      hex[c] = vid(h + o[0], o[1], o[2]);
    }
    m.hexes.push_back(hex);
  }
  if (withTags) m.hexTag = {7, -2};
  return m;
}

const std::vector<HexCellField> kFields{{"scaled_jacobian", {1.0, 0.1}},
                                        {"volume", {-1.0 / 3.0, 2.5e-310}}};

// ---------------------------------------------------------------------------------------------
// Small ad-hoc readers: just enough of each format to check what the writers promise.

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::vector<std::string> tokens(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string t; in >> t;) out.push_back(t);
  return out;
}

/// strtod of the whole token; fails the test on trailing garbage.
double toDouble(const std::string& s) {
  char* end = nullptr;
  const double d = std::strtod(s.c_str(), &end);
  EXPECT_EQ(end, s.c_str() + s.size()) << "not a number: '" << s << "'";
  return d;
}

long long toInt(const std::string& s) {
  std::size_t used = 0;
  const long long i = std::stoll(s, &used);
  EXPECT_EQ(used, s.size()) << "not an integer: '" << s << "'";
  return i;
}

/// What a reader recovers; corners are 0-based whatever the file's base.
struct Parsed {
  std::vector<Vec3d> positions;
  std::vector<std::array<long long, 8>> hexes;
  std::map<std::string, std::vector<std::string>> fields;  ///< name -> per-hex value text
};

/// Sequential line cursor with test-failing expectations.
class Cursor {
 public:
  explicit Cursor(const std::string& text) : lines_(lines(text)) {}
  bool done() const { return at_ >= lines_.size(); }
  const std::string& next() {
    static const std::string kEmpty;
    EXPECT_FALSE(done()) << "unexpected end of text";
    return done() ? kEmpty : lines_[at_++];
  }
  std::vector<std::string> nextTokens() { return tokens(next()); }
  void expect(const std::string& line) { EXPECT_EQ(next(), line) << "line " << at_; }
  /// The next line that is not blank.
  const std::string& nextNonBlank() {
    while (!done() && tokens(lines_[at_]).empty()) ++at_;
    return next();
  }

 private:
  std::vector<std::string> lines_;
  std::size_t at_ = 0;
};

Parsed parseVtk(const std::string& text) {
  Parsed p;
  Cursor in(text);
  in.expect("# vtk DataFile Version 3.0");
  EXPECT_FALSE(in.next().empty()) << "title";
  in.expect("ASCII");
  in.expect("DATASET UNSTRUCTURED_GRID");
  std::vector<std::string> t = in.nextTokens();
  EXPECT_EQ(t.size(), 3u);
  if (t.size() != 3) return p;
  EXPECT_EQ(t[0], "POINTS");
  EXPECT_EQ(t[2], "double");
  const long long nPoints = toInt(t[1]);
  for (long long v = 0; v < nPoints; ++v) {
    t = in.nextTokens();  // one point per line (HexaLab reads them line by line)
    EXPECT_EQ(t.size(), 3u) << "point " << v;
    if (t.size() != 3) return p;
    p.positions.push_back({toDouble(t[0]), toDouble(t[1]), toDouble(t[2])});
  }
  t = in.nextTokens();
  EXPECT_EQ(t.size(), 3u);
  if (t.size() != 3) return p;
  EXPECT_EQ(t[0], "CELLS");
  const long long nCells = toInt(t[1]);
  EXPECT_EQ(toInt(t[2]), 9 * nCells);
  for (long long c = 0; c < nCells; ++c) {
    t = in.nextTokens();
    EXPECT_EQ(t.size(), 9u) << "cell " << c;
    if (t.size() != 9) return p;
    EXPECT_EQ(t[0], "8");
    std::array<long long, 8> hex{};
    for (std::size_t k = 0; k < 8; ++k) hex[k] = toInt(t[k + 1]);
    p.hexes.push_back(hex);
  }
  in.expect("CELL_TYPES " + std::to_string(nCells));
  for (long long c = 0; c < nCells; ++c) EXPECT_EQ(in.next(), "12") << "cell " << c;
  if (in.done()) return p;
  in.expect("CELL_DATA " + std::to_string(nCells));
  while (!in.done()) {
    t = in.nextTokens();
    EXPECT_EQ(t.size(), 4u);
    if (t.size() != 4) return p;
    EXPECT_EQ(t[0], "SCALARS");
    EXPECT_EQ(t[3], "1");
    // Type recorded with the name so that the test can tell int from double fields.
    std::vector<std::string>& values = p.fields[t[1] + ":" + t[2]];
    in.expect("LOOKUP_TABLE default");
    for (long long c = 0; c < nCells; ++c) values.push_back(in.next());
  }
  return p;
}

Parsed parseMedit(const std::string& text, std::vector<long long>& refs) {
  Parsed p;
  std::istringstream in(text);
  auto word = [&] {
    std::string w;
    EXPECT_TRUE(static_cast<bool>(in >> w)) << "unexpected end of text";
    return w;
  };
  EXPECT_EQ(word(), "MeshVersionFormatted");
  EXPECT_EQ(word(), "2");
  EXPECT_EQ(word(), "Dimension");
  EXPECT_EQ(word(), "3");
  EXPECT_EQ(word(), "Vertices");
  const long long nv = toInt(word());
  for (long long v = 0; v < nv; ++v) {
    const double x = toDouble(word());
    const double y = toDouble(word());
    const double z = toDouble(word());
    p.positions.push_back({x, y, z});
    EXPECT_EQ(word(), "0") << "vertex reference";
  }
  EXPECT_EQ(word(), "Hexahedra");
  const long long nh = toInt(word());
  for (long long h = 0; h < nh; ++h) {
    std::array<long long, 8> hex{};
    for (std::size_t k = 0; k < 8; ++k) {
      const long long oneBased = toInt(word());
      EXPECT_GE(oneBased, 1) << "MEDIT indices are 1-based";
      EXPECT_LE(oneBased, nv);
      hex[k] = oneBased - 1;
    }
    p.hexes.push_back(hex);
    refs.push_back(toInt(word()));
  }
  EXPECT_EQ(word(), "End");
  std::string rest;
  EXPECT_FALSE(static_cast<bool>(in >> rest)) << "text after End: " << rest;
  return p;
}

Parsed parseGmsh(const std::string& text) {
  Parsed p;
  Cursor in(text);
  in.expect("$MeshFormat");
  in.expect("4.1 0 8");
  in.expect("$EndMeshFormat");

  in.expect("$Nodes");
  std::vector<std::string> t = in.nextTokens();
  EXPECT_EQ(t.size(), 4u);
  if (t.size() != 4) return p;
  const long long nBlocks = toInt(t[0]);
  const long long nv = toInt(t[1]);
  EXPECT_EQ(nBlocks, nv == 0 ? 0 : 1);
  EXPECT_EQ(toInt(t[2]), nv == 0 ? 0 : 1) << "min node tag";
  EXPECT_EQ(toInt(t[3]), nv) << "max node tag";
  if (nBlocks == 1) {
    // entityDim 3 (a volume), entityTag 1, not parametric, all nodes.
    EXPECT_EQ(in.next(), "3 1 0 " + std::to_string(nv));
    std::vector<long long> tags;
    for (long long v = 0; v < nv; ++v) tags.push_back(toInt(in.next()));
    for (long long v = 0; v < nv; ++v) {
      EXPECT_EQ(tags[v], v + 1) << "node tags are 1-based, in order";
      t = in.nextTokens();
      EXPECT_EQ(t.size(), 3u);
      if (t.size() != 3) return p;
      p.positions.push_back({toDouble(t[0]), toDouble(t[1]), toDouble(t[2])});
    }
  }
  in.expect("$EndNodes");

  in.expect("$Elements");
  t = in.nextTokens();
  EXPECT_EQ(t.size(), 4u);
  if (t.size() != 4) return p;
  const long long nh = toInt(t[1]);
  EXPECT_EQ(toInt(t[0]), nh == 0 ? 0 : 1);
  EXPECT_EQ(toInt(t[2]), nh == 0 ? 0 : 1) << "min element tag";
  EXPECT_EQ(toInt(t[3]), nh) << "max element tag";
  if (nh > 0) {
    // entityDim 3, entityTag 1, element type 5 (8-node hexahedron), all hexes.
    EXPECT_EQ(in.next(), "3 1 5 " + std::to_string(nh));
    for (long long h = 0; h < nh; ++h) {
      t = in.nextTokens();
      EXPECT_EQ(t.size(), 9u);
      if (t.size() != 9) return p;
      EXPECT_EQ(toInt(t[0]), h + 1) << "element tags are 1-based, in order";
      std::array<long long, 8> hex{};
      for (std::size_t k = 0; k < 8; ++k) {
        const long long nodeTag = toInt(t[k + 1]);
        EXPECT_GE(nodeTag, 1);
        EXPECT_LE(nodeTag, nv);
        hex[k] = nodeTag - 1;
      }
      p.hexes.push_back(hex);
    }
  }
  in.expect("$EndElements");

  while (!in.done()) {
    in.expect("$ElementData");
    in.expect("1");  // one string tag: the quoted view name
    const std::string quoted = in.next();
    EXPECT_GE(quoted.size(), 2u);
    EXPECT_EQ(quoted.front(), '"');
    EXPECT_EQ(quoted.back(), '"');
    std::vector<std::string>& values = p.fields[quoted.substr(1, quoted.size() - 2)];
    in.expect("1");  // one real tag: the time
    EXPECT_EQ(toDouble(in.next()), 0.0);
    in.expect("3");  // three integer tags: time step, components, number of values
    in.expect("0");
    in.expect("1");
    EXPECT_EQ(toInt(in.next()), nh);
    for (long long h = 0; h < nh; ++h) {
      t = in.nextTokens();
      EXPECT_EQ(t.size(), 2u);
      if (t.size() != 2) return p;
      EXPECT_EQ(toInt(t[0]), h + 1) << "element tag";
      values.push_back(t[1]);
    }
    in.expect("$EndElementData");
  }
  return p;
}

// ---------------------------------------------------------------------------------------------

/// Positions bit for bit, corners as in `m`, and every corner where kExpectedCorners puts it.
void expectSameMesh(const HexMesh& m, const Parsed& p) {
  ASSERT_EQ(p.positions.size(), m.numVertices());
  for (std::size_t v = 0; v < m.numVertices(); ++v) {
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_EQ(std::bit_cast<std::uint64_t>(p.positions[v][k]),
                std::bit_cast<std::uint64_t>(m.positions[v][k]))
          << "vertex " << v << " coordinate " << k << ": " << p.positions[v][k] << " vs "
          << m.positions[v][k];
    }
  }
  ASSERT_EQ(p.hexes.size(), m.numHexes());
  for (std::size_t h = 0; h < m.numHexes(); ++h) {
    for (std::size_t c = 0; c < 8; ++c) {
      ASSERT_GE(p.hexes[h][c], 0);
      ASSERT_LT(p.hexes[h][c], static_cast<long long>(m.numVertices()));
      EXPECT_EQ(p.hexes[h][c], m.hexes[h][c]) << "hex " << h << " corner " << c;
      // Geometrically: hex h spans grid cells x in [h, h+1], y and z in [0, 1].
      const auto& o = kExpectedCorners[c];
      const Vec3d want = gridPoint(static_cast<int>(h) + o[0], o[1], o[2]);
      EXPECT_EQ(p.positions[p.hexes[h][c]], want) << "hex " << h << " corner " << c;
    }
  }
}

void expectDoubles(const std::vector<std::string>& text, const std::vector<double>& want,
                   const std::string& what) {
  ASSERT_EQ(text.size(), want.size()) << what;
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(toDouble(text[i])),
              std::bit_cast<std::uint64_t>(want[i]))
        << what << "[" << i << "] = " << text[i];
  }
}

std::filesystem::path tempPath(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("flexhex_hexwriter_" + std::to_string(::getpid()) + "_" + name);
}

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void expectInvalid(const HexMesh& m, const std::vector<HexCellField>& fields,
                   const std::string& messagePart) {
  for (HexMeshFormat f : {HexMeshFormat::kVtk, HexMeshFormat::kMedit, HexMeshFormat::kGmsh}) {
    try {
      (void)formatHexMesh(m, f, fields);
      ADD_FAILURE() << "no error; expected one containing '" << messagePart << "'";
    } catch (const flexhex::core::Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument) << e.what();
      EXPECT_NE(e.message().find(messagePart), std::string::npos) << e.what();
    }
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------

TEST(HexMeshWriterTestMesh, CornersFollowTheVtkConventionOfHexMesh) {
  // Guards the fixture: the mesh really is two positively oriented hexes in VTK order, so the
  // format checks below test the writers and not the test mesh.
  const HexMesh m = twoHexes(false);
  for (const HexMesh::Hex& hex : m.hexes) {
    const Vec3d& p0 = m.positions[hex[0]];
    const Vec3d a = m.positions[hex[1]] - p0;
    const Vec3d b = m.positions[hex[3]] - p0;
    const Vec3d c = m.positions[hex[4]] - p0;
    const double det = a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                       a[2] * (b[0] * c[1] - b[1] * c[0]);
    EXPECT_GT(det, 0.0);
  }
  EXPECT_EQ(m.hexes[0][6], m.hexes[1][7]);  // the shared face x = kXs[1]
  EXPECT_EQ(m.hexes[0][2], m.hexes[1][3]);
}

TEST(HexMeshWriterFormat, DetectsTheFormatFromTheExtension) {
  using flexhex::io::hexMeshFormatFromPath;
  EXPECT_EQ(hexMeshFormatFromPath("out.vtk"), HexMeshFormat::kVtkBinary);  // kVtk: ASCII, asked for
  EXPECT_EQ(hexMeshFormatFromPath("dir/sub/out.mesh"), HexMeshFormat::kMedit);
  EXPECT_EQ(hexMeshFormatFromPath("/abs/out.msh"), HexMeshFormat::kGmsh);
  EXPECT_EQ(hexMeshFormatFromPath("OUT.VTK"), HexMeshFormat::kVtkBinary);
  EXPECT_EQ(hexMeshFormatFromPath("a.b.Mesh"), HexMeshFormat::kMedit);
  EXPECT_EQ(hexMeshFormatFromPath("out.MSH"), HexMeshFormat::kGmsh);
  for (const char* none : {"out", "out.", "out.meshb", "out.msh2", "out.vtk.gz", "dir.vtk/out",
                           ".vtk", "", "out.hexex"}) {
    EXPECT_EQ(hexMeshFormatFromPath(none), std::nullopt) << "'" << none << "'";
  }
}

TEST(HexMeshWriterVtk, WritesHexCellsTagsAndFields) {
  const HexMesh m = twoHexes(true);
  const Parsed p = parseVtk(formatHexMesh(m, HexMeshFormat::kVtk, kFields));
  expectSameMesh(m, p);
  ASSERT_EQ(p.fields.size(), 3u);
  ASSERT_EQ(p.fields.count("tag:int"), 1u);
  EXPECT_EQ(p.fields.at("tag:int"), (std::vector<std::string>{"7", "-2"}));
  expectDoubles(p.fields.at("scaled_jacobian:double"), kFields[0].values, "scaled_jacobian");
  expectDoubles(p.fields.at("volume:double"), kFields[1].values, "volume");
}

TEST(HexMeshWriterVtk, WritesNoCellDataWithoutTagsOrFields) {
  const HexMesh m = twoHexes(false);
  const std::string text = formatHexMesh(m, HexMeshFormat::kVtk);
  const Parsed p = parseVtk(text);
  expectSameMesh(m, p);
  EXPECT_TRUE(p.fields.empty());
  EXPECT_EQ(text.find("CELL_DATA"), std::string::npos);
  // Fields without tags: only the fields.
  const Parsed withFields = parseVtk(formatHexMesh(m, HexMeshFormat::kVtk, kFields));
  EXPECT_EQ(withFields.fields.size(), 2u);
  EXPECT_EQ(withFields.fields.count("tag:int"), 0u);
}

TEST(HexMeshWriterMedit, WritesOneBasedHexahedraWithTagReferences) {
  const HexMesh m = twoHexes(true);
  std::vector<long long> refs;
  const Parsed p = parseMedit(formatHexMesh(m, HexMeshFormat::kMedit, kFields), refs);
  expectSameMesh(m, p);
  EXPECT_EQ(refs, (std::vector<long long>{7, -2}));
}

TEST(HexMeshWriterMedit, UsesReferenceZeroWithoutTags) {
  const HexMesh m = twoHexes(false);
  std::vector<long long> refs;
  const std::string text = formatHexMesh(m, HexMeshFormat::kMedit);
  const Parsed p = parseMedit(text, refs);
  expectSameMesh(m, p);
  EXPECT_EQ(refs, (std::vector<long long>{0, 0}));
  // MEDIT has no per-element field section: fields change nothing.
  EXPECT_EQ(formatHexMesh(m, HexMeshFormat::kMedit, kFields), text);
}

TEST(HexMeshWriterGmsh, WritesMsh41WithHexahedraAndElementData) {
  const HexMesh m = twoHexes(true);
  const Parsed p = parseGmsh(formatHexMesh(m, HexMeshFormat::kGmsh, kFields));
  expectSameMesh(m, p);
  ASSERT_EQ(p.fields.size(), 3u);
  ASSERT_EQ(p.fields.count("tag"), 1u);
  EXPECT_EQ(p.fields.at("tag"), (std::vector<std::string>{"7", "-2"}));
  expectDoubles(p.fields.at("scaled_jacobian"), kFields[0].values, "scaled_jacobian");
  expectDoubles(p.fields.at("volume"), kFields[1].values, "volume");
}

TEST(HexMeshWriterGmsh, WritesNoElementDataWithoutTagsOrFields) {
  const HexMesh m = twoHexes(false);
  const std::string text = formatHexMesh(m, HexMeshFormat::kGmsh);
  const Parsed p = parseGmsh(text);
  expectSameMesh(m, p);
  EXPECT_TRUE(p.fields.empty());
  EXPECT_EQ(text.find("$ElementData"), std::string::npos);
}

TEST(HexMeshWriterEmpty, WritesEmptyMeshesInEveryFormat) {
  const HexMesh empty;
  expectSameMesh(empty, parseVtk(formatHexMesh(empty, HexMeshFormat::kVtk)));
  std::vector<long long> refs;
  expectSameMesh(empty, parseMedit(formatHexMesh(empty, HexMeshFormat::kMedit), refs));
  EXPECT_TRUE(refs.empty());
  expectSameMesh(empty, parseGmsh(formatHexMesh(empty, HexMeshFormat::kGmsh)));
}

TEST(HexMeshWriterErrors, RejectsFieldsOfTheWrongSize) {
  const HexMesh m = twoHexes(false);
  expectInvalid(m, {{"q", {1.0}}}, "'q' has 1 values for 2 hexes");
  expectInvalid(m, {{"q", {1.0, 2.0, 3.0}}}, "'q' has 3 values for 2 hexes");
  HexMesh badTags = twoHexes(false);
  badTags.hexTag = {1, 2, 3};
  expectInvalid(badTags, {}, "hexTag has 3 entries for 2 hexes");
}

TEST(HexMeshWriterErrors, RejectsMissingVertices) {
  HexMesh m = twoHexes(false);
  m.hexes[1][5] = 12;
  expectInvalid(m, {}, "hex 1 corner 5 names vertex 12, but the mesh has 12 vertices");
}

TEST(HexMeshWriterErrors, RejectsNonFiniteNumbers) {
  for (double bad : {std::numeric_limits<double>::infinity(), std::nan("")}) {
    HexMesh m = twoHexes(false);
    m.positions[4][2] = bad;
    expectInvalid(m, {}, "vertex 4 has a non-finite coordinate");
    expectInvalid(twoHexes(false), {{"q", {0.0, bad}}}, "'q' is not finite at hex 1");
  }
}

TEST(HexMeshWriterErrors, RejectsBadOrDuplicateFieldNames) {
  const HexMesh m = twoHexes(false);
  for (const char* bad : {"", "two words", "quo\"te", "tab\there", "new\nline"})
    expectInvalid(m, {{bad, {0.0, 1.0}}}, "must be non-empty printable ASCII");
  expectInvalid(m, {{"q", {0.0, 1.0}}, {"q", {2.0, 3.0}}}, "'q' is used twice");
  // "tag" is free without hexTag, taken with it.
  EXPECT_NO_THROW((void)formatHexMesh(m, HexMeshFormat::kVtk, {{"tag", {0.0, 1.0}}}));
  expectInvalid(twoHexes(true), {{"tag", {0.0, 1.0}}}, "hexTag is written as 'tag'");
}

TEST(HexMeshWriterFile, WritesExactlyTheFormattedText) {
  const HexMesh m = twoHexes(true);
  for (HexMeshFormat f : {HexMeshFormat::kVtk, HexMeshFormat::kMedit, HexMeshFormat::kGmsh}) {
    const std::filesystem::path path = tempPath("out_" + std::to_string(static_cast<int>(f)));
    flexhex::io::writeHexMesh(m, path.string(), f, kFields);
    EXPECT_EQ(readFile(path), formatHexMesh(m, f, kFields));
    // Writing again replaces the file.
    const HexMesh untagged = twoHexes(false);
    flexhex::io::writeHexMesh(untagged, path.string(), f);
    EXPECT_EQ(readFile(path), formatHexMesh(untagged, f));
    std::filesystem::remove(path);
  }
}

TEST(HexMeshWriterFile, UnwritablePathIsAnIoError) {
  const HexMesh m = twoHexes(true);
  const std::filesystem::path dir = tempPath("dir");
  std::filesystem::create_directories(dir);
  for (const std::filesystem::path& bad : {dir / "missing" / "x.vtk", dir}) {
    try {
      flexhex::io::writeHexMesh(m, bad.string(), HexMeshFormat::kVtk);
      ADD_FAILURE() << "no error for " << bad;
    } catch (const flexhex::core::Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kIo) << e.what();
      EXPECT_EQ(e.where().file, bad.string());
    }
  }
  std::filesystem::remove_all(dir);
}

TEST(HexMeshWriterFile, InvalidInputLeavesNoFile) {
  HexMesh m = twoHexes(false);
  m.hexes[0][0] = 99;
  const std::filesystem::path path = tempPath("invalid.msh");
  std::filesystem::remove(path);
  try {
    flexhex::io::writeHexMesh(m, path.string(), HexMeshFormat::kGmsh);
    ADD_FAILURE() << "no error";
  } catch (const flexhex::core::Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(path));
}

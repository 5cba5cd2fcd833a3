// .hexex: validate raw records, then build the SeamlessMap (DESIGN §3.1).
#include "flexhex/io/hexex_reader.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <unordered_map>

#include "flexhex/core/error.hpp"
#include "hexex_raw.hpp"

namespace flexhex::io {
namespace {

using core::Error;
using core::ErrorCode;
using detail::ProblemList;
using detail::RawHexex;

std::string idList(std::initializer_list<std::uint64_t> ids) {
  std::string s = "(";
  bool first = true;
  for (std::uint64_t i : ids) {
    if (!first) s += ", ";
    s += std::to_string(i);
    first = false;
  }
  return s + ")";
}

/// Index checks and duplicate detection on the raw records; nothing is built yet.
void validateIndices(const RawHexex& raw, const HexexReadOptions& options) {
  ProblemList problems(raw.source, ErrorCode::kInvalidInput, options.maxReportedProblems);
  const std::uint64_t n = raw.vertices.size();
  if (raw.tets.empty()) problems.add(0, "the mesh has no tets");
  for (std::size_t i = 0; i < raw.tets.size(); ++i) {
    const auto& t = raw.tets[i];
    bool inRange = true;
    for (std::uint64_t v : t.vertices) {
      if (v >= n) {
        problems.add(t.line, "tet " + std::to_string(i) + " references vertex " +
                                 std::to_string(v) + ", but there are only " + std::to_string(n) +
                                 " vertices");
        inRange = false;
      }
    }
    if (!inRange) continue;
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b)
        if (t.vertices[a] == t.vertices[b])
          problems.add(t.line, "tet " + std::to_string(i) + " repeats vertex " +
                                   std::to_string(t.vertices[a]));
  }
  problems.throwIfAny();

  // Duplicate tets (same vertex set), reported with both lines.
  std::vector<std::pair<std::array<std::uint64_t, 4>, std::size_t>> keys;
  keys.reserve(raw.tets.size());
  for (std::size_t i = 0; i < raw.tets.size(); ++i) {
    auto k = raw.tets[i].vertices;
    std::sort(k.begin(), k.end());
    keys.emplace_back(k, i);
  }
  std::sort(keys.begin(), keys.end());
  for (std::size_t i = 1; i < keys.size(); ++i) {
    if (keys[i].first == keys[i - 1].first) {
      problems.add(raw.tets[keys[i].second].line,
                   "tet " + std::to_string(keys[i].second) + " duplicates tet " +
                       std::to_string(keys[i - 1].second) + " (line " +
                       std::to_string(raw.tets[keys[i - 1].second].line) + ")");
    }
  }
  problems.throwIfAny();

  // Non-manifold faces: a triangle in more than two tets.
  std::vector<std::pair<std::array<std::uint64_t, 3>, std::size_t>> faces;
  faces.reserve(4 * raw.tets.size());
  for (std::size_t i = 0; i < raw.tets.size(); ++i) {
    const auto& v = raw.tets[i].vertices;
    for (int f = 0; f < 4; ++f) {
      std::array<std::uint64_t, 3> k{};
      int m = 0;
      for (int c = 0; c < 4; ++c)
        if (c != f) k[m++] = v[c];
      std::sort(k.begin(), k.end());
      faces.emplace_back(k, i);
    }
  }
  std::sort(faces.begin(), faces.end());
  for (std::size_t i = 0; i < faces.size();) {
    std::size_t j = i;
    while (j < faces.size() && faces[j].first == faces[i].first) ++j;
    if (j - i > 2) {
      std::string tets;
      for (std::size_t k = i; k < j; ++k)
        tets += (k > i ? ", " : "") + std::to_string(faces[k].second) + " (line " +
                std::to_string(raw.tets[faces[k].second].line) + ")";
      const auto& f = faces[i].first;
      problems.add(raw.tets[faces[j - 1].second].line,
                   "non-manifold face " + idList({f[0], f[1], f[2]}) + " is shared by " +
                       std::to_string(j - i) + " tets: " + tets);
    }
    i = j;
  }
  problems.throwIfAny();

  // Exact parametric orientation.
  for (std::size_t i = 0; i < raw.tets.size(); ++i) {
    const auto& p = raw.tets[i].params;
    const core::Rational det = core::tripleProduct(p[1] - p[0], p[2] - p[0], p[3] - p[0]);
    if (sgn(det) <= 0) {
      problems.add(raw.tets[i].line, "tet " + std::to_string(i) + " has " +
                                         (sgn(det) == 0 ? "zero" : "negative") +
                                         " parametric volume (" + core::toString(det / 6) + ")");
    }
  }
  problems.throwIfAny();

  // Walls and features refer to vertices.
  auto checkRange = [&](std::size_t line, std::uint64_t v, const char* what) {
    if (v >= n) {
      problems.add(line, std::string(what) + " references vertex " + std::to_string(v) +
                             ", but there are only " + std::to_string(n) + " vertices");
    }
  };
  for (const auto& w : raw.walls)
    for (std::uint64_t v : w.vertices) checkRange(w.line, v, "wall facet");
  for (const auto& f : raw.featureVertices) checkRange(f.line, f.vertices[0], "feature vertex");
  for (const auto& f : raw.featureEdges)
    for (std::uint64_t v : f.vertices) checkRange(f.line, v, "feature edge");
  for (const auto& f : raw.featureFaces)
    for (std::uint64_t v : f.vertices) checkRange(f.line, v, "feature face");
  problems.throwIfAny();
}

/// Every vertex star must be a single fan of tets (a ball or half-ball), so that edges and
/// faces around it can be walked.
void validateVertexManifold(const mesh::TetMesh& mesh, const RawHexex& raw, ProblemList& problems,
                            HexexReadReport& report) {
  std::vector<core::TetId> stack;
  std::unordered_map<std::uint32_t, bool> seen;
  for (core::VertexId v : mesh.vertices()) {
    const auto star = mesh.vertexTets(v);
    if (star.empty()) {
      ++report.unreferencedVertices;
      continue;
    }
    seen.clear();
    for (core::TetId t : star) seen[t.index()] = false;
    stack.assign(1, star.front());
    seen[star.front().index()] = true;
    std::size_t reached = 1;
    while (!stack.empty()) {
      const core::TetId t = stack.back();
      stack.pop_back();
      const int c = mesh.localCorner(t, v);
      for (int f = 0; f < 4; ++f) {
        if (f == c) continue;  // faces containing v are those not opposite v
        const core::HalfFaceId o = mesh.opposite(mesh::TetMesh::halfFace(t, f));
        if (!o.isValid()) continue;
        const core::TetId u = mesh::TetMesh::tetOf(o);
        auto it = seen.find(u.index());
        if (it != seen.end() && !it->second) {
          it->second = true;
          ++reached;
          stack.push_back(u);
        }
      }
    }
    if (reached != star.size()) {
      problems.add(raw.vertices[v.index()].line,
                   "vertex " + std::to_string(v.index()) +
                       " is non-manifold: its tets form more than one fan");
    }
  }
}

}  // namespace

mesh::SeamlessMap parseHexex(std::string_view text, std::string_view sourceName,
                             const HexexReadOptions& options, HexexReadReport* reportOut) {
  HexexReadReport localReport;
  HexexReadReport& report = reportOut != nullptr ? *reportOut : localReport;
  report = HexexReadReport();

  RawHexex raw = detail::parseRaw(text, sourceName);
  validateIndices(raw, options);

  core::IdVector<core::VertexId, core::Vec3d> positions;
  positions.reserve(raw.vertices.size());
  for (const auto& v : raw.vertices) positions.push_back(v.position);
  core::IdVector<core::TetId, mesh::TetVertices> tetVertices;
  tetVertices.reserve(raw.tets.size());
  for (const auto& t : raw.tets) {
    tetVertices.push_back(
        {core::VertexId::fromIndex(t.vertices[0]), core::VertexId::fromIndex(t.vertices[1]),
         core::VertexId::fromIndex(t.vertices[2]), core::VertexId::fromIndex(t.vertices[3])});
  }

  mesh::SeamlessMap map;
  map.source = std::string(sourceName);
  map.exactSyntax = raw.exactSyntax;
  map.hasWallSection = raw.hasWallSection;
  try {
    map.mesh = mesh::TetMesh(std::move(positions), std::move(tetVertices));
  } catch (const Error& e) {
    // Faces were checked above; what remains are non-manifold edges.
    throw Error(ErrorCode::kInvalidInput, e.message(), {std::string(sourceName), 0});
  }
  {
    ProblemList problems(map.source, ErrorCode::kInvalidInput, options.maxReportedProblems);
    validateVertexManifold(map.mesh, raw, problems, report);
    problems.throwIfAny();
  }

  map.params.reserve(raw.tets.size());
  for (auto& t : raw.tets) map.params.push_back(std::move(t.params));
  mesh::refreshDoubleParams(map);

  for (core::TetId t : map.mesh.tets())
    if (map.mesh.signedVolume6(t) <= 0) ++report.invertedObjectTets;
  if (report.invertedObjectTets > 0) {
    report.warnings.push_back(std::to_string(report.invertedObjectTets) +
                              " tets have non-positive object-space volume");
  }
  if (report.unreferencedVertices > 0) {
    report.warnings.push_back(std::to_string(report.unreferencedVertices) +
                              " vertices belong to no tet");
  }

  // Walls and features must name mesh elements.
  ProblemList problems(map.source, ErrorCode::kInvalidInput, options.maxReportedProblems);
  auto vid = [](std::uint64_t i) { return core::VertexId::fromIndex(i); };
  for (const auto& w : raw.walls) {
    const core::FaceId f =
        map.mesh.findFace(vid(w.vertices[0]), vid(w.vertices[1]), vid(w.vertices[2]));
    if (!f.isValid()) {
      problems.add(w.line, "wall facet " + idList({w.vertices[0], w.vertices[1], w.vertices[2]}) +
                               " is not a face of the mesh");
    } else {
      map.walls.push_back(f);
    }
  }
  for (const auto& fv : raw.featureVertices) {
    if (map.mesh.vertexTets(vid(fv.vertices[0])).empty()) {
      problems.add(fv.line,
                   "feature vertex " + std::to_string(fv.vertices[0]) + " belongs to no tet");
    } else {
      map.features.vertices.push_back(vid(fv.vertices[0]));
    }
  }
  for (const auto& fe : raw.featureEdges) {
    const core::EdgeId e = map.mesh.findEdge(vid(fe.vertices[0]), vid(fe.vertices[1]));
    if (!e.isValid()) {
      problems.add(fe.line, "feature edge " + idList({fe.vertices[0], fe.vertices[1]}) +
                                " is not an edge of the mesh");
    } else {
      map.features.edges.push_back(e);
    }
  }
  for (const auto& ff : raw.featureFaces) {
    const core::FaceId f =
        map.mesh.findFace(vid(ff.vertices[0]), vid(ff.vertices[1]), vid(ff.vertices[2]));
    if (!f.isValid()) {
      problems.add(ff.line, "feature face " +
                                idList({ff.vertices[0], ff.vertices[1], ff.vertices[2]}) +
                                " is not a face of the mesh");
    } else {
      map.features.faces.push_back(f);
    }
  }
  problems.throwIfAny();

  auto sortUnique = [](auto& v) {
    std::sort(v.begin(), v.end());
    const std::size_t before = v.size();
    v.erase(std::unique(v.begin(), v.end()), v.end());
    return before - v.size();
  };
  report.duplicateWalls = sortUnique(map.walls);
  if (report.duplicateWalls > 0) {
    report.warnings.push_back(std::to_string(report.duplicateWalls) +
                              " wall facets are listed twice");
  }
  sortUnique(map.features.vertices);
  sortUnique(map.features.edges);
  sortUnique(map.features.faces);
  return map;
}

mesh::SeamlessMap readHexex(const std::filesystem::path& path, const HexexReadOptions& options,
                            HexexReadReport* report) {
  const std::string name = path.string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw Error(ErrorCode::kIo, "is a directory", {name, 0});
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorCode::kIo, "cannot open file", {name, 0});
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) throw Error(ErrorCode::kIo, "cannot determine file size", {name, 0});
  if (static_cast<std::uintmax_t>(size) > options.maxFileBytes) {
    throw Error(ErrorCode::kIo,
                "file is " + std::to_string(size) + " bytes, more than the limit of " +
                    std::to_string(options.maxFileBytes),
                {name, 0});
  }
  in.seekg(0, std::ios::beg);
  std::string text(static_cast<std::size_t>(size), '\0');
  if (size > 0 && !in.read(text.data(), size))
    throw Error(ErrorCode::kIo, "read failed", {name, 0});
  return parseHexex(text, name, options, report);
}

}  // namespace flexhex::io

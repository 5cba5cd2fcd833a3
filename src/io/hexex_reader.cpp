// .hexex: validate raw records, then build the SeamlessMap (DESIGN §3.1).
#include "flexhex/io/hexex_reader.hpp"

#include "flexhex/mesh/coordinate_scale.hpp"
#include "flexhex/mesh/param_volume.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "flexhex/core/array_key.hpp"
#include "flexhex/core/bucket_sort.hpp"
#include "flexhex/core/error.hpp"
#include "flexhex/core/format.hpp"
#include "flexhex/mesh/coordinate_scale.hpp"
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

/// A rational for a message: exact if short, else approximate (the volume of a tet with
/// 4096-digit parameters has tens of thousands of digits).
std::string shortNumber(const core::Rational& q) {
  std::string exact = core::toString(q);
  if (exact.size() <= 40) return exact;
  std::ostringstream approx;
  approx << "approximately " << core::toDouble(q);
  return approx.str();
}

/// "tet 3 (line 9)": how tets are named in messages.
std::string tetAt(const RawHexex& raw, std::size_t t) {
  return "tet " + std::to_string(t) + " (line " + std::to_string(raw.tets[t].line) + ")";
}

/// One side of a face, keyed by its sorted vertices. `flipped` is the parity of the permutation
/// that sorts the outward corner order: the two sides of an interior face of a consistently
/// oriented mesh have opposite parity.
struct RawHalfFace {
  std::array<std::uint32_t, 3> key;
  std::uint32_t tet;
  std::uint8_t local;
  std::uint8_t flipped;
};

struct RawEdgeEntry {
  std::array<std::uint32_t, 2> key;
  std::uint32_t tet;
};

constexpr std::uint32_t kNoTet = std::numeric_limits<std::uint32_t>::max();

/// Coordinates outside the scale double-precision geometry supports (mesh/coordinate_scale.hpp)
/// are refused here, with the line of the vertex (or of the first vertex for a too small box).
void validateCoordinateScale(const RawHexex& raw) {
  const auto problem = mesh::findCoordinateScaleProblem(
      raw.vertices.size(), [&](std::size_t i) { return raw.vertices[i].position; });
  if (problem)
    throw Error(ErrorCode::kInvalidInput, problem->message,
                {raw.source, raw.vertices[problem->vertex].line});
}

/// Index checks, duplicate and non-manifold detection on the raw records, each problem with
/// its line; nothing is built yet. After this, TetMesh construction cannot fail.
void validateIndices(const RawHexex& raw, const HexexReadOptions& options) {
  ProblemList problems(raw.source, ErrorCode::kInvalidInput, options.maxReportedProblems);
  const std::uint64_t n = raw.vertices.size();
  if (raw.tets.empty()) problems.add(raw.tetCountLine, "the mesh has no tets");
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
  // From here on every vertex index is < n <= 2^31 (the parser's limit) and fits 32 bits.
  auto vertex = [&](std::size_t t, std::size_t c) {
    return static_cast<std::uint32_t>(raw.tets[t].vertices[c]);
  };
  const auto nTets = static_cast<std::uint32_t>(raw.tets.size());

  // Duplicate tets (same vertex set), reported with both lines.
  {
    using Key = std::pair<std::array<std::uint32_t, 4>, std::uint32_t>;
    const std::vector<Key> keys = core::bucketSorted<Key>(
        n,
        [&](auto&& emit) {
          for (std::uint32_t i = 0; i < nTets; ++i) {
            std::array<std::uint32_t, 4> k{vertex(i, 0), vertex(i, 1), vertex(i, 2), vertex(i, 3)};
            std::sort(k.begin(), k.end());
            emit(Key{k, i});
          }
        },
        [](const Key& k) { return k.first[0]; },
        [](const Key& a, const Key& b) {
          return !core::keyEqual(a.first, b.first) ? core::keyLess(a.first, b.first)
                                                   : a.second < b.second;
        });
    for (std::size_t i = 1; i < keys.size(); ++i) {
      if (core::keyEqual(keys[i].first, keys[i - 1].first)) {
        problems.add(raw.tets[keys[i].second].line, "tet " + std::to_string(keys[i].second) +
                                                        " duplicates " +
                                                        tetAt(raw, keys[i - 1].second));
      }
    }
    problems.throwIfAny();
  }

  // Non-manifold faces: a triangle in more than two tets.
  // Sorted by key, then tet (bucketed on the smallest vertex: core/bucket_sort.hpp).
  std::vector<RawHalfFace> halfFaces = core::bucketSorted<RawHalfFace>(
      n,
      [&](auto&& emit) {
        for (std::uint32_t i = 0; i < nTets; ++i) {
          for (std::size_t f = 0; f < 4; ++f) {
            std::array<std::uint32_t, 3> k{};
            for (std::size_t c = 0; c < 3; ++c)
              k[c] = vertex(i, static_cast<std::size_t>(mesh::kFaceCorners[f][c]));
            const int inversions = int{k[0] > k[1]} + int{k[0] > k[2]} + int{k[1] > k[2]};
            std::sort(k.begin(), k.end());
            emit(RawHalfFace{k, i, static_cast<std::uint8_t>(f),
                             static_cast<std::uint8_t>(inversions % 2)});
          }
        }
      },
      [](const RawHalfFace& h) { return h.key[0]; },
      [](const RawHalfFace& a, const RawHalfFace& b) {
        return !core::keyEqual(a.key, b.key) ? core::keyLess(a.key, b.key) : a.tet < b.tet;
      });
  for (std::size_t i = 0; i < halfFaces.size();) {
    std::size_t j = i;
    while (j < halfFaces.size() && core::keyEqual(halfFaces[j].key, halfFaces[i].key)) ++j;
    if (j - i > 2) {
      // List a few tets only: a face in 10^5 tets must not make a message of megabytes.
      constexpr std::size_t kListed = 4;
      std::string tets;
      for (std::size_t k = i; k < j && k < i + kListed; ++k)
        tets += (k > i ? ", " : "") + tetAt(raw, halfFaces[k].tet);
      if (j - i > kListed) tets += ", ...";
      const auto& f = halfFaces[i].key;
      problems.add(raw.tets[halfFaces[j - 1].tet].line,
                   "non-manifold face " + idList({f[0], f[1], f[2]}) + " is shared by " +
                       std::to_string(j - i) + " tets: " + tets);
    }
    i = j;
  }
  problems.throwIfAny();

  // Exact parametric orientation.
  for (std::size_t i = 0; i < raw.tets.size(); ++i) {
    // The sign only, on machine words where the packed values allow (mesh/param_volume.hpp);
    // the rational volume is built for the message alone.
    if (mesh::parametricVolumeSign(raw.params, core::TetId::fromIndex(i)) <= 0) {
      const core::Rational det = mesh::parametricVolume6(raw.params, core::TetId::fromIndex(i));
      problems.add(raw.tets[i].line, "tet " + std::to_string(i) + " has " +
                                         (sgn(det) == 0 ? "zero" : "negative") +
                                         " parametric volume (" + shortNumber(det / 6) + ")");
    }
  }
  problems.throwIfAny();

  // Combinatorial orientation: neighbours must induce opposite orientations on their shared
  // face. Otherwise they lie on the same side of it (overlap), and walking around edges fails.
  std::vector<std::uint32_t> neighbour(4 * raw.tets.size(), kNoTet);
  for (std::size_t i = 0; i < halfFaces.size();) {
    std::size_t j = i;
    while (j < halfFaces.size() && core::keyEqual(halfFaces[j].key, halfFaces[i].key)) ++j;
    if (j - i == 2) {
      const RawHalfFace& a = halfFaces[i];
      const RawHalfFace& b = halfFaces[i + 1];
      if (a.flipped == b.flipped) {
        problems.add(raw.tets[b.tet].line, "tet " + std::to_string(b.tet) + " and " +
                                               tetAt(raw, a.tet) +
                                               " lie on the same side of their shared face " +
                                               idList({a.key[0], a.key[1], a.key[2]}) +
                                               " (inconsistent orientation or overlapping tets)");
      }
      neighbour[4 * std::size_t{a.tet} + a.local] = b.tet;
      neighbour[4 * std::size_t{b.tet} + b.local] = a.tet;
    }
    i = j;
  }
  problems.throwIfAny();
  std::vector<RawHalfFace>().swap(halfFaces);

  // Non-manifold edges: the tets around an edge must form one fan (connected through faces
  // containing the edge). Faces are in at most two tets, so each fan is a path or a cycle.
  {
    const std::vector<RawEdgeEntry> edges = core::bucketSorted<RawEdgeEntry>(
        n,
        [&](auto&& emit) {
          for (std::uint32_t i = 0; i < nTets; ++i) {
            for (const auto& ec : mesh::kEdgeCorners) {
              std::uint32_t a = vertex(i, static_cast<std::size_t>(ec[0]));
              std::uint32_t b = vertex(i, static_cast<std::size_t>(ec[1]));
              if (a > b) std::swap(a, b);
              emit(RawEdgeEntry{{a, b}, i});
            }
          }
        },
        [](const RawEdgeEntry& e) { return e.key[0]; },
        [](const RawEdgeEntry& a, const RawEdgeEntry& b) {
          return !core::keyEqual(a.key, b.key) ? core::keyLess(a.key, b.key) : a.tet < b.tet;
        });
    // Per-tet stamps (edge group start + 1) instead of per-edge sets: O(1) to reset.
    std::vector<std::size_t> inFan(raw.tets.size(), 0);
    std::vector<std::size_t> reached(raw.tets.size(), 0);
    std::vector<std::uint32_t> stack;
    for (std::size_t i = 0; i < edges.size();) {
      std::size_t j = i;
      while (j < edges.size() && core::keyEqual(edges[j].key, edges[i].key)) ++j;
      const std::size_t stamp = i + 1;
      for (std::size_t k = i; k < j; ++k) inFan[edges[k].tet] = stamp;
      stack.assign(1, edges[i].tet);
      reached[edges[i].tet] = stamp;
      std::size_t count = 1;
      while (!stack.empty()) {
        const std::uint32_t t = stack.back();
        stack.pop_back();
        for (std::size_t f = 0; f < 4; ++f) {
          // Faces containing the edge are those opposite a corner off the edge.
          const std::uint32_t c = vertex(t, f);
          if (c == edges[i].key[0] || c == edges[i].key[1]) continue;
          const std::uint32_t u = neighbour[4 * std::size_t{t} + f];
          if (u == kNoTet || inFan[u] != stamp || reached[u] == stamp) continue;
          reached[u] = stamp;
          ++count;
          stack.push_back(u);
        }
      }
      if (count != j - i) {
        std::size_t apart = i;
        while (reached[edges[apart].tet] == stamp) ++apart;
        problems.add(raw.tets[edges[apart].tet].line,
                     "non-manifold edge " + idList({edges[i].key[0], edges[i].key[1]}) + ": its " +
                         std::to_string(j - i) + " tets form more than one fan (" +
                         tetAt(raw, edges[apart].tet) + " is not connected to " +
                         tetAt(raw, edges[i].tet) + " around it)");
      }
      i = j;
    }
    problems.throwIfAny();
  }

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

/// Every vertex star must be a ball or half-ball, so that edges and faces around it can be
/// walked: its tets form a single fan (connected through faces containing v), and its link
/// (the triangles opposite v) is a sphere (χ = 2) or, on the boundary, a disk (χ = 1). The link
/// is a surface because every edge fan was checked, so connectivity plus χ decide.
void validateVertexManifold(const mesh::TetMesh& mesh, const RawHexex& raw, ProblemList& problems,
                            HexexReadReport& report) {
  // Per-tet stamps (vertex index + 1): a per-vertex set would be rebuilt for every vertex.
  std::vector<std::uint32_t> inStar(mesh.numTets(), 0);
  std::vector<std::uint32_t> reached(mesh.numTets(), 0);
  std::vector<core::TetId> stack;
  for (core::VertexId v : mesh.vertices()) {
    const auto star = mesh.vertexTets(v);
    if (star.empty()) {
      ++report.unreferencedVertices;
      continue;
    }
    const std::uint32_t stamp = v.index() + 1;
    for (core::TetId t : star) inStar[t.index()] = stamp;
    stack.assign(1, star.front());
    reached[star.front().index()] = stamp;
    std::size_t count = 1;
    std::size_t boundaryFaces = 0;
    while (!stack.empty()) {
      const core::TetId t = stack.back();
      stack.pop_back();
      const int c = mesh.localCorner(t, v);
      for (int f = 0; f < 4; ++f) {
        if (f == c) continue;  // faces containing v are those not opposite v
        const core::HalfFaceId o = mesh.opposite(mesh::TetMesh::halfFace(t, f));
        if (!o.isValid()) {
          ++boundaryFaces;
          continue;
        }
        const core::TetId u = mesh::TetMesh::tetOf(o);
        if (inStar[u.index()] != stamp || reached[u.index()] == stamp) continue;
        reached[u.index()] = stamp;
        ++count;
        stack.push_back(u);
      }
    }
    const std::size_t line = raw.vertices[v.index()].line;
    if (count != star.size()) {
      problems.add(line, "vertex " + std::to_string(v.index()) +
                             " is non-manifold: its tets form more than one fan");
      continue;
    }
    // Link: vertices = edges at v, edges = faces at v, triangles = tets at v. Each tet has 3
    // faces at v; interior ones are shared by two tets, boundary ones are not.
    const auto tets = static_cast<std::int64_t>(star.size());
    const auto faces = (3 * tets + static_cast<std::int64_t>(boundaryFaces)) / 2;
    const auto euler = static_cast<std::int64_t>(mesh.vertexEdges(v).size()) - faces + tets;
    const std::int64_t expected = boundaryFaces > 0 ? 1 : 2;
    if (euler != expected) {
      problems.add(line, "vertex " + std::to_string(v.index()) +
                             " is non-manifold: the surface around it is not a " +
                             (boundaryFaces > 0 ? "disk" : "sphere") + " (Euler characteristic " +
                             std::to_string(euler) + ")");
    }
  }
}

/// Looks faces and edges up by their sorted vertices in O(log n) (TetMesh::findFace walks a
/// vertex star, which is quadratic for many walls at a high-degree vertex).
class ElementIndex {
 public:
  explicit ElementIndex(const mesh::TetMesh& mesh) {
    faces_.reserve(mesh.numFaces());
    for (core::FaceId f : mesh.faces()) {
      const auto& v = mesh.faceVertices(f);
      faces_.push_back({{v[0].index(), v[1].index(), v[2].index()}, f});
    }
    std::sort(faces_.begin(), faces_.end());
    edges_.reserve(mesh.numEdges());
    for (core::EdgeId e : mesh.edges()) {
      const auto& v = mesh.edgeVertices(e);
      edges_.push_back({{v[0].index(), v[1].index()}, e});
    }
    std::sort(edges_.begin(), edges_.end());
  }

  /// Vertex indices must be < numVertices (they were range-checked).
  [[nodiscard]] core::FaceId face(const std::array<std::uint64_t, 3>& v) const {
    std::array<std::uint32_t, 3> key{static_cast<std::uint32_t>(v[0]),
                                     static_cast<std::uint32_t>(v[1]),
                                     static_cast<std::uint32_t>(v[2])};
    std::sort(key.begin(), key.end());
    return find(faces_, key, core::FaceId::invalid());
  }
  [[nodiscard]] core::EdgeId edge(const std::array<std::uint64_t, 2>& v) const {
    std::array<std::uint32_t, 2> key{static_cast<std::uint32_t>(v[0]),
                                     static_cast<std::uint32_t>(v[1])};
    std::sort(key.begin(), key.end());
    return find(edges_, key, core::EdgeId::invalid());
  }

 private:
  template <class Key, class IdT>
  static IdT find(const std::vector<std::pair<Key, IdT>>& list, const Key& key, IdT none) {
    const auto it =
        std::lower_bound(list.begin(), list.end(), key,
                         [](const auto& entry, const Key& k) { return entry.first < k; });
    return it != list.end() && it->first == key ? it->second : none;
  }

  std::vector<std::pair<std::array<std::uint32_t, 3>, core::FaceId>> faces_;
  std::vector<std::pair<std::array<std::uint32_t, 2>, core::EdgeId>> edges_;
};

}  // namespace

namespace {

/// Records → validated map (everything after the text is parsed).
mesh::SeamlessMap buildMap(RawHexex raw, std::string_view sourceName,
                           const HexexReadOptions& options, HexexReadReport* reportOut) {
  HexexReadReport localReport;
  HexexReadReport& report = reportOut != nullptr ? *reportOut : localReport;
  report = HexexReadReport();

  validateIndices(raw, options);
  if (options.refuseExtremeCoordinates) validateCoordinateScale(raw);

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
    // validateIndices checks everything TetMesh rejects, with lines; this is a safety net.
    throw Error(ErrorCode::kInvalidInput, e.message(), {std::string(sourceName), raw.tetCountLine});
  }
  {
    ProblemList problems(map.source, ErrorCode::kInvalidInput, options.maxReportedProblems);
    validateVertexManifold(map.mesh, raw, problems, report);
    problems.throwIfAny();
  }

  map.params = std::move(raw.params);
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
  const ElementIndex index(map.mesh);
  for (const auto& w : raw.walls) {
    const core::FaceId f = index.face(w.vertices);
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
    const core::EdgeId e = index.edge(fe.vertices);
    if (!e.isValid()) {
      problems.add(fe.line, "feature edge " + idList({fe.vertices[0], fe.vertices[1]}) +
                                " is not an edge of the mesh");
    } else {
      map.features.edges.push_back(e);
    }
  }
  for (const auto& ff : raw.featureFaces) {
    const core::FaceId f = index.face(ff.vertices);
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

/// Parses the text, then releases it before the mesh is built: the text (≈ 560 bytes per tet)
/// and the mesh are never held at the same time.
mesh::SeamlessMap parseOwnedText(std::string text, std::string_view sourceName,
                                 const HexexReadOptions& options, HexexReadReport* report) {
  if (report != nullptr) *report = HexexReadReport();  // also when parsing fails
  RawHexex raw = detail::parseRaw(text, sourceName);
  std::string().swap(text);
  return buildMap(std::move(raw), sourceName, options, report);
}

}  // namespace

mesh::SeamlessMap parseHexex(std::string_view text, std::string_view sourceName,
                             const HexexReadOptions& options, HexexReadReport* reportOut) {
  if (reportOut != nullptr) *reportOut = HexexReadReport();  // also when parsing fails
  return buildMap(detail::parseRaw(text, sourceName), sourceName, options, reportOut);
}

namespace {

/// Reads a stream that is not a regular file, in chunks: a NUL byte (binary data, /dev/zero)
/// is refused as soon as it is seen, and more than `maxBytes` (an endless device) too.
std::string readStream(std::istream& in, const std::string& name, std::size_t maxBytes) {
  std::string text;
  std::array<char, 1 << 16> chunk{};
  while (in) {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    const auto got = static_cast<std::size_t>(in.gcount());
    if (got == 0) break;
    if (std::find(chunk.begin(), chunk.begin() + static_cast<std::ptrdiff_t>(got), '\0') !=
        chunk.begin() + static_cast<std::ptrdiff_t>(got)) {
      throw Error(ErrorCode::kParse,
                  "contains a NUL byte: not a text .hexex file (binary data or a device?)",
                  {name, 0});
    }
    if (text.size() + got > maxBytes) {
      throw Error(ErrorCode::kIo,
                  "input is more than the limit of " + std::to_string(maxBytes) + " bytes",
                  {name, 0});
    }
    text.append(chunk.data(), got);
  }
  if (in.bad()) throw Error(ErrorCode::kIo, "read failed", {name, 0});
  return text;
}

}  // namespace

mesh::SeamlessMap readHexex(const std::filesystem::path& path, const HexexReadOptions& options,
                            HexexReadReport* report) {
  const std::string name = path.string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw Error(ErrorCode::kIo, "is a directory", {name, 0});
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorCode::kIo, "cannot open file", {name, 0});
  if (!std::filesystem::is_regular_file(path, ec)) {
    // A device, FIFO or process substitution has no size to seek to (it used to read as an
    // empty file: "file ends before the vertex count" for /dev/zero).
    return parseOwnedText(readStream(in, name, options.maxFileBytes), name, options, report);
  }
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
  // Parsed from the stream in chunks: the file text (≈ 560 bytes per tet) is never held.
  if (report != nullptr) *report = HexexReadReport();  // also when parsing fails
  return buildMap(detail::parseRaw(in, name), name, options, report);
}

}  // namespace flexhex::io

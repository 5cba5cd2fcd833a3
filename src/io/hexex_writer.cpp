// .hexex writer (see hexex_writer.hpp for the round-trip contract).
#include "flexhex/io/hexex_writer.hpp"

#include <charconv>
#include <cmath>
#include <cstring>
#include <ostream>
#include <string>
#include <system_error>

#include "flexhex/core/error.hpp"
#include "flexhex/io/text_file.hpp"

namespace flexhex::io {
namespace {

using core::Error;
using core::ErrorCode;

void appendDouble(std::string& out, double d) {
  // Shortest representation that parses back to the same double; at most 24 characters.
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof(buf), d);
  core::require(ec == std::errc(), "to_chars of a finite double cannot fail");
  out.append(buf, end);
}

void appendIndex(std::string& out, std::uint32_t i) {
  char buf[16];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof(buf), i);
  core::require(ec == std::errc(), "to_chars of an index cannot fail");
  out.append(buf, end);
}

template <std::size_t N>
void appendIds(std::string& out, const std::array<core::VertexId, N>& ids) {
  for (std::size_t i = 0; i < N; ++i) {
    if (i > 0) out += ' ';
    appendIndex(out, ids[i].index());
  }
}

/// Canonical mpq text ("num" or "num/den", the reader's exact syntax) appended in place: no
/// temporary string per value (12 per tet).
void appendRational(std::string& out, const core::Rational& q) {
  const mpq_srcptr r = q.get_mpq_t();
  const std::size_t bound =
      mpz_sizeinbase(mpq_numref(r), 10) + mpz_sizeinbase(mpq_denref(r), 10) + 3;
  const std::size_t old = out.size();
  out.resize(old + bound);
  mpq_get_str(out.data() + old, 10, r);
  out.resize(old + std::strlen(out.data() + old));
}

/// The text, either kept whole (formatHexex) or handed to a stream in ~1 MiB pieces, so that
/// writing a 10^7-tet map does not hold its ~6 GB of text in memory.
class Sink {
 public:
  explicit Sink(std::ostream* stream) : stream_(stream) {}
  std::string& text() { return text_; }
  /// At a line end: passes the text on once enough has gathered.
  void lineDone() {
    if (stream_ != nullptr && text_.size() >= kChunk) flush();
  }
  void flush() {
    if (stream_ == nullptr) return;
    stream_->write(text_.data(), static_cast<std::streamsize>(text_.size()));
    text_.clear();
  }

 private:
  static constexpr std::size_t kChunk = std::size_t{1} << 20;
  std::ostream* stream_;
  std::string text_;
};

void format(const mesh::SeamlessMap& map, Sink& sink) {
  const mesh::TetMesh& m = map.mesh;
  if (map.params.size() != m.numTets()) {
    throw Error(ErrorCode::kInvalidArgument, "map has " + std::to_string(map.params.size()) +
                                                 " parameter records for " +
                                                 std::to_string(m.numTets()) + " tets");
  }
  std::string& out = sink.text();

  out += std::to_string(m.numVertices());
  out += '\n';
  for (core::VertexId v : m.vertices()) {
    const core::Vec3d& p = m.position(v);
    for (std::size_t k = 0; k < 3; ++k) {
      if (!std::isfinite(p[k])) {
        throw Error(ErrorCode::kInvalidArgument,
                    "vertex " + std::to_string(v.index()) + " has a non-finite coordinate");
      }
      if (k > 0) out += ' ';
      appendDouble(out, p[k]);
    }
    out += '\n';
    sink.lineDone();
  }

  out += std::to_string(m.numTets());
  out += '\n';
  mesh::TetParams p;  // reused across tets
  for (core::TetId t : m.tets()) {
    appendIds(out, m.tetVertices(t));
    map.params.load(t, p);
    for (const core::Vec3Q& q : p) {
      for (std::size_t k = 0; k < 3; ++k) {
        out += ' ';
        appendRational(out, q[k]);
      }
    }
    out += '\n';
    sink.lineDone();
  }

  const mesh::ExplicitFeatures& fe = map.features;
  auto checkIds = [](const auto& ids, std::size_t n, const char* what) {
    for (const auto id : ids) {
      if (!id.isValid() || id.index() >= n) {
        throw Error(ErrorCode::kInvalidArgument, std::string(what) + " id " +
                                                     std::to_string(id.index()) +
                                                     " is not an element of the mesh");
      }
    }
  };
  checkIds(map.walls, m.numFaces(), "wall face");
  checkIds(fe.vertices, m.numVertices(), "feature vertex");
  checkIds(fe.edges, m.numEdges(), "feature edge");
  checkIds(fe.faces, m.numFaces(), "feature face");
  const bool hasFeatures = !fe.vertices.empty() || !fe.edges.empty() || !fe.faces.empty();
  if (!map.hasWallSection && map.walls.empty() && !hasFeatures) {
    sink.flush();
    return;
  }

  out += std::to_string(map.walls.size());
  out += '\n';
  const bool distances = map.wallDistances.size() == map.walls.size();
  for (std::size_t i = 0; i < map.walls.size(); ++i) {
    appendIds(out, m.faceVertices(map.walls[i]));
    out += ' ';
    if (distances && std::isfinite(map.wallDistances[i])) {
      appendDouble(out, map.wallDistances[i]);
    } else {
      out += '0';  // unknown
    }
    out += '\n';
    sink.lineDone();
  }
  out += std::to_string(fe.vertices.size()) + ' ' + std::to_string(fe.edges.size()) + ' ' +
         std::to_string(fe.faces.size()) + '\n';
  for (core::VertexId v : fe.vertices) {
    appendIndex(out, v.index());
    out += '\n';
  }
  for (core::EdgeId e : fe.edges) {
    appendIds(out, m.edgeVertices(e));
    out += '\n';
  }
  for (core::FaceId f : fe.faces) {
    appendIds(out, m.faceVertices(f));
    out += '\n';
  }
  sink.flush();
}

}  // namespace

std::string formatHexex(const mesh::SeamlessMap& map) {
  Sink sink(nullptr);
  // Rough size guess: ~60 bytes per vertex, ~120 per tet; avoids most reallocations.
  sink.text().reserve(64 * map.mesh.numVertices() + 128 * map.mesh.numTets() +
                      32 * map.walls.size());
  format(map, sink);
  return std::move(sink.text());
}

void writeHexex(const mesh::SeamlessMap& map, std::ostream& out) {
  Sink sink(&out);
  format(map, sink);
}

void writeHexex(const mesh::SeamlessMap& map, const std::filesystem::path& path) {
  writeFileAtomically(path, [&](std::ostream& out) { writeHexex(map, out); });
}

}  // namespace flexhex::io

// libFuzzer target for the .hexex reader (io::parseHexex); scripts/fuzz.sh builds and runs it.
//
// Every input must end in one of two ways:
//  - a core::Error of code kParse or kInvalidInput whose what() begins "fuzz.hexex:LINE: " with
//    1 <= LINE <= the number of lines of the input, or
//  - a map that passes the consistency checks below (nothing half-validated is accepted).
// Anything else is a finding and aborts: another exception type, a sanitizer report, a hang
// (libFuzzer -timeout), or a peak of live heap memory during the call above
// kBytesPerInputByte × size + kSlackBytes (the reader's promise: memory bounded by a small
// multiple of the input, whatever counts the input claims).
#include <sanitizer/allocator_interface.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "flexhex/core/error.hpp"
#include "flexhex/io/hexex_reader.hpp"
#include "flexhex/mesh/seamless_map.hpp"

namespace {

namespace core = flexhex::core;
namespace mesh = flexhex::mesh;

constexpr const char* kSource = "fuzz.hexex";
// The densest valid input (one-character tokens) peaks near 30 bytes per input byte, nearly all
// of it exact rationals (12 per tet line); the slack covers fixed costs of tiny inputs.
constexpr std::int64_t kBytesPerInputByte = 64;
constexpr std::int64_t kSlackBytes = 256 * 1024;

// ---- heap accounting through the sanitizer allocator's hooks ----------------------------------

std::atomic<bool> gTracking{false};
std::atomic<std::int64_t> gLive{0};
std::atomic<std::int64_t> gPeak{0};

void onMalloc(const volatile void* /*ptr*/, std::size_t size) {
  if (!gTracking.load(std::memory_order_relaxed)) return;
  const std::int64_t now =
      gLive.fetch_add(static_cast<std::int64_t>(size)) + static_cast<std::int64_t>(size);
  std::int64_t peak = gPeak.load(std::memory_order_relaxed);
  while (now > peak && !gPeak.compare_exchange_weak(peak, now)) {
  }
}

void onFree(const volatile void* ptr) {
  if (!gTracking.load(std::memory_order_relaxed)) return;
  // Called before the chunk is released, so its size is still known.
  gLive.fetch_sub(
      static_cast<std::int64_t>(__sanitizer_get_allocated_size(const_cast<const void*>(ptr))));
}

[[noreturn]] void finding(const std::string& what) {
  std::fprintf(stderr, "\n*** fuzz_hexex_reader: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

void check(bool condition, const char* what) {
  if (!condition) finding(std::string("accepted map is inconsistent: ") + what);
}

std::size_t countLines(std::string_view text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
}

template <class T>
bool sortedUnique(const std::vector<T>& v) {
  return std::adjacent_find(v.begin(), v.end(), [](T a, T b) { return !(a < b); }) == v.end();
}

/// What the reader promises about a map it accepts.
void checkMap(const mesh::SeamlessMap& map) {
  const mesh::TetMesh& m = map.mesh;
  check(m.numTets() > 0, "no tets");
  check(map.params.size() == m.numTets() && map.paramsD.size() == m.numTets(), "params size");
  check(map.source == kSource, "source name");
  for (core::TetId t : m.tets()) {
    check(sgn(mesh::parametricVolume6(map, t)) > 0, "non-positive parametric volume");
    const auto& tv = m.tetVertices(t);
    for (std::size_t c = 0; c < 4; ++c) {
      check(tv[c].index() < m.numVertices(), "tet vertex out of range");
      for (std::size_t d = c + 1; d < 4; ++d) check(tv[c] != tv[d], "tet repeats a vertex");
      for (std::size_t k = 0; k < 3; ++k) check(std::isfinite(map.paramsD[t][c][k]), "param");
    }
    for (int f = 0; f < 4; ++f) {
      const core::HalfFaceId h = mesh::TetMesh::halfFace(t, f);
      const core::HalfFaceId o = m.opposite(h);
      if (o.isValid()) check(m.opposite(o) == h, "opposite is not an involution");
    }
  }
  for (core::VertexId v : m.vertices())
    for (std::size_t k = 0; k < 3; ++k) check(std::isfinite(m.position(v)[k]), "position");
  std::size_t fanTets = 0;
  for (core::EdgeId e : m.edges()) {
    const auto fan = m.edgeFan(e);
    check(!fan.empty(), "edge without tets");
    fanTets += fan.size();
    for (core::TetId t : fan) check(m.localEdge(t, e) >= 0, "fan tet misses its edge");
  }
  check(fanTets == 6 * m.numTets(), "edge fans do not cover every tet edge once");
  check(sortedUnique(map.walls), "walls not sorted and unique");
  for (core::FaceId f : map.walls) check(f.index() < m.numFaces(), "wall out of range");
  check(sortedUnique(map.features.vertices), "feature vertices not sorted and unique");
  for (core::VertexId v : map.features.vertices)
    check(v.index() < m.numVertices() && !m.vertexTets(v).empty(), "feature vertex");
  check(sortedUnique(map.features.edges), "feature edges not sorted and unique");
  for (core::EdgeId e : map.features.edges) check(e.index() < m.numEdges(), "feature edge");
  check(sortedUnique(map.features.faces), "feature faces not sorted and unique");
  for (core::FaceId f : map.features.faces) check(f.index() < m.numFaces(), "feature face");
  if (!map.hasWallSection) check(map.walls.empty(), "walls without a wall section");
}

void checkError(const core::Error& e, std::string_view text) {
  const std::string what = e.what();
  if (e.code() != core::ErrorCode::kParse && e.code() != core::ErrorCode::kInvalidInput)
    finding("unexpected error code: " + what);
  const std::size_t line = e.where().line;
  if (e.where().file != kSource || line == 0 || line > countLines(text))
    finding("error without a valid location: " + what);
  const std::string prefix = std::string(kSource) + ":" + std::to_string(line) + ": ";
  if (what.rfind(prefix, 0) != 0) finding("what() does not start with '" + prefix + "': " + what);
  if (e.message().empty()) finding("empty message");
  // Tokens are quoted shortened and problem lists are capped: messages stay small.
  if (what.size() > 4096) finding("message of " + std::to_string(what.size()) + " bytes");
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  __sanitizer_install_malloc_and_free_hooks(onMalloc, onFree);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  gLive.store(0);
  gPeak.store(0);
  gTracking.store(true);
  try {
    const mesh::SeamlessMap map = flexhex::io::parseHexex(text, kSource);
    checkMap(map);
  } catch (const core::Error& e) {
    gTracking.store(false);
    checkError(e, text);
  } catch (const std::exception& e) {
    finding(std::string("exception other than core::Error: ") + e.what());
  }
  gTracking.store(false);
  const std::int64_t peak = gPeak.load();
  const std::int64_t bound = kBytesPerInputByte * static_cast<std::int64_t>(size) + kSlackBytes;
  if (peak > bound) {
    finding("peak heap " + std::to_string(peak) + " bytes for a " + std::to_string(size) +
            "-byte input (bound " + std::to_string(bound) + ")");
  }
  if (std::getenv("FLEXHEX_FUZZ_MEMORY") != nullptr) {
    std::fprintf(stderr, "memory: input %zu bytes, peak %lld bytes\n", size,
                 static_cast<long long>(peak));
  }
  return 0;
}

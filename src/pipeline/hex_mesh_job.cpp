// The whole job: stages strung together and timed.
#include "flexhex/pipeline/hex_mesh_job.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>

#include "flexhex/core/error.hpp"
#include "flexhex/core/stopwatch.hpp"
#include "flexhex/hex/hex_connectivity.hpp"
#include "flexhex/io/hexex_reader.hpp"
#include "flexhex/mesh/coordinate_scale.hpp"
#include "flexhex/pipeline/meshability_cut.hpp"
#include "flexhex/tmesh/build_from_walls.hpp"

namespace flexhex::pipeline {

bool hasWalls(const mesh::SeamlessMap& map) {
  return map.hasWallSection && !map.walls.empty();
}

Prepared prepare(const std::filesystem::path& input, const PrepareOptions& options) {
  core::Stopwatch watch;
  mesh::SeamlessMap map;
  {
    const core::ProgressStage stage(options.progress, "read");
    map = io::readHexex(input);
  }
  const double readSeconds = watch.seconds();
  Prepared p = prepare(std::move(map), options);
  p.report.seconds.read = readSeconds;
  p.seconds = watch.seconds();
  return p;
}

analysis::MapAnalysis analyzeOrSanitize(mesh::SeamlessMap& map, const PrepareOptions& options,
                                        PrepareReport& report) {
  core::Stopwatch watch;
  try {
    const core::ProgressStage stage(options.progress, "analysis");
    analysis::MapAnalysis a = analysis::analyzeMap(map);
    report.seconds.analysis = watch.seconds();
    return a;
  } catch (const core::Error& e) {
    const bool inexact =
        e.code() == core::ErrorCode::kNotSeamless || e.code() == core::ErrorCode::kNotAligned;
    if (!inexact || !options.sanitize) throw;
  }
  report.seconds.analysis = watch.seconds();
  watch.restart();
  const core::ProgressStage stage(options.progress, "sanitize");
  sanitize::SanitizeResult s = sanitize::sanitizeMap(map, options.sanitizeOptions);
  map = std::move(s.map);
  report.sanitized = s.report.changed;
  report.sanitize = s.report;
  analysis::MapAnalysis a = analysis::analyzeMap(map);
  report.seconds.sanitize = watch.seconds();
  return a;
}

Prepared prepare(mesh::SeamlessMap map, const PrepareOptions& options) {
  core::Stopwatch total, watch;
  Prepared p;
  // A file was checked by the reader; a map built in memory is checked here.
  mesh::checkCoordinateScale(map.mesh);
  p.map = std::move(map);
  p.report.inputTets = p.map.mesh.numTets();
  p.analysis = analyzeOrSanitize(p.map, options, p.report);
  if (!hasWalls(p.map) || options.retrace) {
    watch.restart();
    const core::ProgressStage stage(options.progress, "trace");
    trace::TraceResult traced = trace::traceMotorcycleComplex(p.map, p.analysis, options.trace);
    p.map = std::move(traced.map);
    p.report.traced = true;
    p.report.trace = traced.report;
    // The refined map is the input map, cut: its analysis is redone on the new elements.
    p.analysis = analysis::analyzeMap(p.map);
    p.report.seconds.trace = watch.seconds();
  }
  p.report.refinedTets = p.map.mesh.numTets();
  watch.restart();
  {
    const core::ProgressStage stage(options.progress, "tmesh");
    p.tm = tmesh::buildFromWalls(p.map, p.analysis);
  }
  p.report.seconds.tmesh = watch.seconds();
  p.seconds = total.seconds();
  return p;
}

hex::VerifyOptions verifyOptionsFor(const quant::QuantizeOptions& options) {
  hex::VerifyOptions vo;
  vo.mode = options.mode;
  vo.indexLow = options.indexLow;
  vo.indexHigh = options.indexHigh;
  return vo;
}

void acceptVerifiedOnly(quant::QuantizeOptions& options) {
  const hex::VerifyOptions vo = verifyOptionsFor(options);
  options.accept = [vo](const mesh::SeamlessMap& map, const tmesh::TMesh& tm,
                        const quant::Quantization& q) {
    return hex::verifyQuantization(map, tm, q, vo).count == 0;
  };
}

namespace {

using VertexIndex = mesh::HexMesh::VertexIndex;

/// One flag per vertex: the seeds and the vertices of the hexes within `rings` layers of them
/// (layer 1: the hexes with a seed corner).
std::vector<std::uint8_t> verticesAround(const mesh::HexMesh& m,
                                         const std::vector<VertexIndex>& seeds, int rings) {
  std::vector<std::uint8_t> mark(m.numVertices(), 0);
  for (const VertexIndex v : seeds) mark[v] = 1;
  for (int r = 0; r < rings; ++r) {
    std::vector<std::uint8_t> next = mark;
    for (const auto& hex : m.hexes) {
      bool touches = false;
      for (const VertexIndex v : hex) touches = touches || mark[v] != 0;
      if (touches)
        for (const VertexIndex v : hex) next[v] = 1;
    }
    mark.swap(next);
  }
  return mark;
}

bool touches(const hex::Quad& q, const std::vector<std::uint8_t>& region) {
  return std::any_of(q.begin(), q.end(), [&](VertexIndex v) { return region[v] != 0; });
}

/// A lower bound of the two-sided distance (as measureSurfaceDistance defines it, without its
/// sampling) of the mesh now, from `before`, measured when only vertices in `region` have
/// moved since. The worst out → in sample of `before`, on a quad with no vertex in the region,
/// is still a boundary point at the same distance from the input. The worst in → out sample x
/// was exactly `before.inToOut.max` from the nearest quad fan, so the unchanged quads are no
/// closer to it now: its distance now is the smaller of that and its distance to the fans of
/// the quads that touch the region.
double hausdorffLowerBound(const mesh::HexMesh& m, const std::vector<hex::Quad>& quads,
                           const std::vector<std::uint8_t>& region,
                           const hex::SurfaceDistance& before) {
  double bound = 0;
  if (!touches(before.worstOutputQuad, region)) bound = before.outToIn.max;
  const core::Vec3d& x = before.inToOut.worst;
  double nearest = before.inToOut.max;
  for (const hex::Quad& q : quads) {
    if (!touches(q, region)) continue;
    const auto& p = m.positions;
    const core::Vec3d c = (p[q[0]] + p[q[1]] + p[q[2]] + p[q[3]]) * 0.25;
    for (std::size_t k = 0; k < 4; ++k) {
      const core::Vec3d d = hex::closestOnTriangle({p[q[k]], p[q[(k + 1) % 4]], c}, x) - x;
      nearest = std::min(nearest, std::sqrt(core::dot(d, d)));
    }
  }
  return std::max(bound, nearest);
}

/// The surface-fitting pass, then the untangler again around the moved vertices
/// (SurfaceFitOptions::reimproveRings; the rest of the mesh is pinned, the moved vertices too).
/// Undone unless the result has no non-positive hex, every hex certified positive
/// (jacobian_certificate.hpp), a minimum scaled Jacobian of at least min(its value before,
/// keepMinScaledJacobian), and a smaller two-sided Hausdorff estimate than before. The cheap
/// checks come first: if hausdorffLowerBound already shows that the distance cannot have gone
/// down — before the re-optimisation when the worst out → in sample is outside the region
/// and attains the maximum — neither the re-optimisation nor the second measurement runs.
/// Fills r.surfaceDistance with the kept state's distance.
void fitSurfaceAndReimprove(HexMeshResult& r, const Prepared& input,
                            const std::vector<hex::Triangle>& surface,
                            const HexMeshOptions& options) {
  const std::vector<core::Vec3d> positions = r.mesh.mesh.positions;
  const std::vector<hex::Quad> quads = hex::boundaryQuads(r.mesh.mesh);
  const hex::SurfaceDistance distanceBefore =
      hex::measureSurfaceDistance(r.mesh.mesh, quads, surface, options.surfaceDistance);
  r.surfaceDistance = distanceBefore;
  r.surfaceFit = hex::fitSurface(r.mesh, quads, surface, options.surfaceFit);
  if (r.surfaceFit.moved == 0) return;
  auto revert = [&](const char* reason) {
    r.mesh.mesh.positions = positions;
    r.surfaceFit.reverted = true;
    r.surfaceFit.revertReason = reason;
  };
  const std::vector<std::uint8_t> region =
      verticesAround(r.mesh.mesh, r.surfaceFit.movedVertices, options.surfaceFit.reimproveRings);
  const double before = distanceBefore.hausdorff();
  if (!touches(distanceBefore.worstOutputQuad, region) && distanceBefore.outToIn.max >= before) {
    revert("the worst boundary point is out of the moves' reach");
    return;
  }
  const double minBefore = r.improve.minScaledJacobianAfter;
  const std::vector<hex::VertexConstraint> constraints = r.mesh.constraint;
  for (std::size_t v = 0; v < region.size(); ++v)
    if (region[v] == 0) r.mesh.constraint[v] = hex::VertexConstraint::kFeatureNode;
  for (const auto v : r.surfaceFit.movedVertices)
    r.mesh.constraint[v] = hex::VertexConstraint::kFeatureNode;
  hex::ImproveOptions again = options.improveOptions;
  again.maxIterations = std::max(1, again.maxIterations / 2);
  // The qualities before the re-optimisation: the untangler's, except at the fit's moves.
  std::vector<double> fitted = r.improve.scaledJacobians;
  for (std::size_t h = 0; h < fitted.size(); ++h) {
    const auto& hex = r.mesh.mesh.hexes[h];
    if (std::any_of(hex.begin(), hex.end(),
                    [&](VertexIndex v) { return r.mesh.mesh.positions[v] != positions[v]; }))
      fitted[h] = hex::scaledJacobian(hex::hexCorners(r.mesh.mesh, h));
  }
  hex::ImproveReport second =
      hex::improveHexMesh(r.mesh, input.map, input.tm, again, std::move(fitted));
  r.mesh.constraint = constraints;
  if (hausdorffLowerBound(r.mesh.mesh, quads, region, distanceBefore) >= before) {
    revert("the two-sided distance cannot have gone down (bound from its worst points)");
    return;
  }
  if (second.invertedAfter > 0 ||
      second.minScaledJacobianAfter <
          std::min(minBefore, options.surfaceFit.keepMinScaledJacobian)) {
    revert("the re-optimised mesh's minimum scaled Jacobian fell");
    return;
  }
  if (!hex::certifyMeshJacobians(r.mesh.mesh, options.certificate).allCertified()) {
    revert("a re-optimised hex is not certified positive");
    return;
  }
  const hex::SurfaceDistance distanceAfter =
      hex::measureSurfaceDistance(r.mesh.mesh, quads, surface, options.surfaceDistance);
  if (distanceAfter.hausdorff() >= before) {
    revert("the two-sided distance did not go down");
    return;
  }
  r.surfaceDistance = distanceAfter;
  r.improve.scaledJacobians = std::move(second.scaledJacobians);
  r.improve.iterations += second.iterations;
  r.improve.sweeps += second.sweeps;
  r.improve.seconds += second.seconds;
  if (second.hitCap) {
    r.improve.hitCap = true;
    for (const std::string& n : second.notes) r.improve.notes.push_back("after surface fit: " + n);
  }
}

}  // namespace

namespace {

HexMeshResult makeHexMeshOnce(const Prepared& input, const HexMeshOptions& options) {
  HexMeshResult r;
  core::Stopwatch watch;
  {
    const core::ProgressStage stage(options.progress, "quantize");
    quant::QuantizeOptions qo = options.quantize;
    if (!qo.progress) qo.progress = options.progress;
    // A layout the verifier refuses cannot become a mesh, so coarsest mode must not pick one.
    if (qo.coarsest && !qo.accept) acceptVerifiedOnly(qo);
    r.quantization = quant::quantize(input.map, input.tm, qo);
  }
  r.seconds.quantize = watch.seconds();
  watch = core::Stopwatch();
  // One connectivity for the verification and the placement (built once: 0.4 s at 10⁶ hexes).
  std::optional<hex::HexConnectivity> connectivity;
  {
    const core::ProgressStage stage(options.progress, "verify");
    connectivity.emplace(hex::buildHexConnectivity(input.tm, r.quantization.q));
    r.verification = hex::verifyQuantization(input.map, input.tm, r.quantization.q, *connectivity,
                                             verifyOptionsFor(options.quantize));
  }
  r.seconds.verify = watch.seconds();
  if (!r.verification.ok()) {
    throw core::Error(core::ErrorCode::kInvalidStructure,
                      "the quantization failed independent verification (" +
                          r.verification.problems.front() + "); no mesh built");
  }
  watch = core::Stopwatch();
  {
    const core::ProgressStage stage(options.progress, "place");
    r.mesh = hex::placeHexMesh(input.map, input.tm, r.quantization.q, *connectivity);
    connectivity.reset();
    r.placedQuality = hex::measureQuality(r.mesh.mesh);
  }
  r.seconds.place = watch.seconds();
  const std::vector<hex::Triangle> surface = options.measureSurfaceDistance || options.fitSurface
                                                 ? hex::boundaryTriangles(input.map.mesh)
                                                 : std::vector<hex::Triangle>{};
  if (options.improve) {
    const core::ProgressStage stage(options.progress, "improve");
    r.improve = hex::improveHexMesh(r.mesh, input.map, input.tm, options.improveOptions,
                                    r.placedQuality.scaledJacobian);
    r.seconds.improve = r.improve.seconds;
    if (options.fitSurface) {
      core::Stopwatch fitWatch;
      fitSurfaceAndReimprove(r, input, surface, options);
      r.seconds.fit = fitWatch.seconds();
      r.seconds.surface = r.surfaceDistance.seconds;
    }
    // The untangler's per-hex values are those of the kept state (measureQuality's).
    r.quality = hex::summarizeQuality(std::move(r.improve.scaledJacobians));
  } else {
    r.quality = r.placedQuality;
  }
  r.belowMinQuality = r.quality.below(options.minQuality);
  {
    const core::ProgressStage stage(options.progress, "certify");
    r.certificate = hex::certifyMeshJacobians(r.mesh.mesh, options.certificate);
  }
  r.seconds.certify = r.certificate.seconds;
  r.certificateRequired = options.minQuality > 0;
  // The fitting pass measured the distance of the state it kept.
  if (options.measureSurfaceDistance && !(options.improve && options.fitSurface)) {
    r.surfaceDistance = hex::measureSurfaceDistance(r.mesh.mesh, surface, options.surfaceDistance);
    r.seconds.surface = r.surfaceDistance.seconds;
  }
  return r;
}

}  // namespace

HexMeshResult makeHexMesh(const Prepared& input, const HexMeshOptions& options) {
  if (options.meshabilityRetries < 0)
    throw core::Error(core::ErrorCode::kInvalidArgument, "meshability retries must be ≥ 0");
  HexMeshResult first = makeHexMeshOnce(input, options);
  if (first.valid() || options.meshabilityRetries == 0) return first;
  // A refused mesh whose refused hexes sit on collapsed arcs: forbid what collapsed there and
  // quantize again at the same target (the cut removes only the refused layout; every structure
  // rule and the verifier still hold for the next one).
  core::Stopwatch total;
  HexMeshOptions retry = options;
  std::vector<MeshabilityRetry> retries;
  std::optional<HexMeshResult> current;
  for (int k = 0; k < options.meshabilityRetries; ++k) {
    const HexMeshResult& previous = current ? *current : first;
    const std::vector<hex::HexId> refused = refusedHexes(
        previous.quality, previous.certificate, previous.certificateRequired, options.minQuality);
    std::vector<quant::Constraint> cuts =
        meshabilityCuts(input.tm, previous.quantization.q, refused);
    if (cuts.empty()) break;
    for (quant::Constraint& c : cuts) retry.quantize.extraRows.push_back(std::move(c));
    MeshabilityRetry m;
    m.refusedHexes = refused.size();
    m.cutRows = retry.quantize.extraRows.size() - options.quantize.extraRows.size();
    core::reportIteration(options.progress, "meshability",
                          std::to_string(refused.size()) +
                              " hex(es) refused: quantizing again with " +
                              std::to_string(m.cutRows) + " meshability cut row(s)",
                          total.seconds());
    try {
      current = makeHexMeshOnce(input, retry);
    } catch (const core::Error& e) {
      // Cut rows the lazy loop cannot satisfy, or a layout the verifier refuses.
      if (e.code() != core::ErrorCode::kInvalidStructure) throw;
      m.note = e.what();
      retries.push_back(std::move(m));
      break;
    }
    m.hexes = current->mesh.mesh.numHexes();
    m.valid = current->valid();
    retries.push_back(std::move(m));
    if (current->valid()) {
      current->meshabilityRetries = std::move(retries);
      current->meshabilityRetryKept = true;
      return std::move(*current);
    }
  }
  first.meshabilityRetries = std::move(retries);
  return first;
}

}  // namespace flexhex::pipeline

// The whole job: stages strung together and timed.
#include "flexhex/pipeline/hex_mesh_job.hpp"

#include <algorithm>

#include "flexhex/core/error.hpp"
#include "flexhex/core/stopwatch.hpp"
#include "flexhex/hex/hex_connectivity.hpp"
#include "flexhex/io/hexex_reader.hpp"
#include "flexhex/mesh/coordinate_scale.hpp"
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

/// The surface-fitting pass, then the untangler again with the moved vertices pinned where
/// the pass put them. Undone unless the result has no non-positive hex, every hex certified
/// positive (jacobian_certificate.hpp), a minimum scaled
/// Jacobian of at least min(its value before, keepMinScaledJacobian), and a smaller two-sided
/// Hausdorff estimate than before (the re-optimisation also slides the other surface vertices,
/// which can cost more than the pulled vertices gain). Fills r.surfaceDistance with the kept
/// state's distance.
void fitSurfaceAndReimprove(HexMeshResult& r, const Prepared& input,
                            const std::vector<hex::Triangle>& surface,
                            const HexMeshOptions& options) {
  const std::vector<core::Vec3d> positions = r.mesh.mesh.positions;
  const double minBefore = hex::measureQuality(r.mesh.mesh).minScaledJacobian;
  const hex::SurfaceDistance distanceBefore =
      hex::measureSurfaceDistance(r.mesh.mesh, surface, options.surfaceDistance);
  r.surfaceDistance = distanceBefore;
  r.surfaceFit = hex::fitSurface(r.mesh, surface, options.surfaceFit);
  if (r.surfaceFit.moved == 0) return;
  const std::vector<hex::VertexConstraint> constraints = r.mesh.constraint;
  for (const auto v : r.surfaceFit.movedVertices)
    r.mesh.constraint[v] = hex::VertexConstraint::kFeatureNode;
  hex::ImproveOptions again = options.improveOptions;
  again.maxIterations = std::max(1, again.maxIterations / 2);
  const hex::ImproveReport second = hex::improveHexMesh(r.mesh, input.map, input.tm, again);
  r.mesh.constraint = constraints;
  const hex::HexQuality after = hex::measureQuality(r.mesh.mesh);
  const hex::SurfaceDistance distanceAfter =
      hex::measureSurfaceDistance(r.mesh.mesh, surface, options.surfaceDistance);
  if (after.nonPositive > 0 ||
      !hex::certifyMeshJacobians(r.mesh.mesh, options.certificate).allCertified() ||
      after.minScaledJacobian < std::min(minBefore, options.surfaceFit.keepMinScaledJacobian) ||
      distanceAfter.hausdorff() >= distanceBefore.hausdorff()) {
    r.mesh.mesh.positions = positions;
    r.surfaceFit.reverted = true;
    return;
  }
  r.surfaceDistance = distanceAfter;
  r.improve.iterations += second.iterations;
  r.improve.sweeps += second.sweeps;
  r.improve.seconds += second.seconds;
  if (second.hitCap) {
    r.improve.hitCap = true;
    for (const std::string& n : second.notes) r.improve.notes.push_back("after surface fit: " + n);
  }
}

}  // namespace

HexMeshResult makeHexMesh(const Prepared& input, const HexMeshOptions& options) {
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
  {
    const core::ProgressStage stage(options.progress, "verify");
    r.verification = hex::verifyQuantization(input.map, input.tm, r.quantization.q,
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
    const hex::HexConnectivity connectivity = hex::buildHexConnectivity(input.tm, r.quantization.q);
    r.mesh = hex::placeHexMesh(input.map, input.tm, r.quantization.q, connectivity);
    r.placedQuality = hex::measureQuality(r.mesh.mesh);
  }
  r.seconds.place = watch.seconds();
  const std::vector<hex::Triangle> surface = options.measureSurfaceDistance || options.fitSurface
                                                 ? hex::boundaryTriangles(input.map.mesh)
                                                 : std::vector<hex::Triangle>{};
  if (options.improve) {
    const core::ProgressStage stage(options.progress, "improve");
    r.improve = hex::improveHexMesh(r.mesh, input.map, input.tm, options.improveOptions);
    r.seconds.improve = r.improve.seconds;
    if (options.fitSurface) {
      core::Stopwatch fitWatch;
      fitSurfaceAndReimprove(r, input, surface, options);
      r.seconds.fit = fitWatch.seconds();
      r.seconds.surface = r.surfaceDistance.seconds;
    }
    r.quality = hex::measureQuality(r.mesh.mesh);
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

}  // namespace flexhex::pipeline

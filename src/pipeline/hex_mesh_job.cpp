// The whole job: stages strung together and timed.
#include "flexhex/pipeline/hex_mesh_job.hpp"

#include "flexhex/core/error.hpp"
#include "flexhex/core/stopwatch.hpp"
#include "flexhex/hex/hex_connectivity.hpp"
#include "flexhex/io/hexex_reader.hpp"
#include "flexhex/tmesh/build_from_walls.hpp"

namespace flexhex::pipeline {

Prepared prepare(const std::filesystem::path& input) {
  core::Stopwatch watch;
  Prepared p = prepare(io::readHexex(input));
  p.seconds = watch.seconds();
  return p;
}

Prepared prepare(mesh::SeamlessMap map) {
  core::Stopwatch watch;
  Prepared p;
  p.map = std::move(map);
  p.analysis = analysis::analyzeMap(p.map);
  if (!p.map.hasWallSection) {
    throw core::Error(core::ErrorCode::kUnsupported,
                      "the file has no wall facets; tracing the motorcycle complex from scratch is "
                      "not implemented yet",
                      {p.map.source, 0});
  }
  p.tm = tmesh::buildFromWalls(p.map, p.analysis);
  p.seconds = watch.seconds();
  return p;
}

hex::VerifyOptions verifyOptionsFor(const quant::QuantizeOptions& options) {
  hex::VerifyOptions vo;
  vo.mode = options.mode;
  vo.indexLow = options.indexLow;
  vo.indexHigh = options.indexHigh;
  return vo;
}

HexMeshResult makeHexMesh(const Prepared& input, const HexMeshOptions& options) {
  HexMeshResult r;
  core::Stopwatch watch;
  r.quantization = quant::quantize(input.map, input.tm, options.quantize);
  r.seconds.quantize = watch.seconds();
  watch = core::Stopwatch();
  r.verification = hex::verifyQuantization(input.map, input.tm, r.quantization.q,
                                           verifyOptionsFor(options.quantize));
  r.seconds.verify = watch.seconds();
  if (!r.verification.ok()) {
    throw core::Error(core::ErrorCode::kInvalidStructure,
                      "the quantization failed independent verification (" +
                          r.verification.problems.front() + "); no mesh built");
  }
  watch = core::Stopwatch();
  const hex::HexConnectivity connectivity = hex::buildHexConnectivity(input.tm, r.quantization.q);
  r.mesh = hex::placeHexMesh(input.map, input.tm, r.quantization.q, connectivity);
  r.placedQuality = hex::measureQuality(r.mesh.mesh);
  r.seconds.place = watch.seconds();
  if (options.improve) {
    r.improve = hex::improveHexMesh(r.mesh, input.map, input.tm, options.improveOptions);
    r.seconds.improve = r.improve.seconds;
    r.quality = hex::measureQuality(r.mesh.mesh);
  } else {
    r.quality = r.placedQuality;
  }
  r.belowMinQuality = r.quality.below(options.minQuality);
  return r;
}

}  // namespace flexhex::pipeline

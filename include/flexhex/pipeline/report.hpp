#pragma once
/// The JSON reports of the whole job, built once in the library: `flexhex hexmesh --json`
/// prints them, the Python bindings return them as dicts, and library users can log them.
/// Keys are documented in README.md ("--json"); changing one changes all front ends alike.

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "flexhex/hex/jacobian_certificate.hpp"
#include "flexhex/hex/quality.hpp"
#include "flexhex/hex/untangle.hpp"
#include "flexhex/pipeline/block_structured.hpp"
#include "flexhex/pipeline/hex_mesh_job.hpp"

namespace flexhex::pipeline {

/// Reports keep the order in which keys are added (the order README and the CLI print).
using Json = nlohmann::ordered_json;

/// Adds what preparing the input did: sanitized (with sanitize_residual_before and
/// sanitize_seconds if so), traced, trace_seconds, input_tets, refined_tets (and
/// toroidal_cuts if traced).
void addPrepareReport(Json& j, const PrepareReport& report);

/// What the quantization tried beyond its lazy loop: relax_trials, relax_dropped,
/// objective_before_relax, cluster_branches, cluster_branches_kept, arc_candidate {run, taken},
/// feature_objective (the same keys in `quantize --json` and `hexmesh --json`).
void addSearchReport(Json& j, const quant::QuantizationResult& r);

/// min_scaled_jacobian, mean_scaled_jacobian, non_positive, below_0.3.
[[nodiscard]] Json qualityReport(const hex::HexQuality& quality);

/// certified, uncertified, negative, subdivided, max_depth.
[[nodiscard]] Json certificateReport(const hex::MeshJacobianCertificate& certificate);

/// `improve` of `hexmesh --json` (plain and block-structured): method, sweeps, iterations,
/// epsilon_updates, anchored_runs, escape_rounds, escapes_kept, hit_cap, unrepairable, notes,
/// phases.
[[nodiscard]] Json improveReport(const hex::ImproveReport& improve);
/// `surface_distance` of `hexmesh --json`: the two-sided distance, relative to the input's
/// bounding-box diagonal (hex/surface_distance.hpp).
[[nodiscard]] Json surfaceDistanceReport(const hex::SurfaceDistance& distance);

/// What the job's caller knows and the job does not: where the input came from, whether and
/// where the mesh was written, and the times outside makeHexMesh.
struct HexMeshReportContext {
  std::string input;                  ///< "file"
  std::optional<std::string> output;  ///< "output": the file written, or null
  double writeSeconds = 0;            ///< seconds.write
  double totalSeconds = 0;            ///< seconds.total (the caller's whole run)
};

/// The report of one `makeHexMesh` run on `prepared` with `options` (the CLI's
/// `hexmesh --json`): input and preparation, mode, quantization figures, hex counts, edge
/// valences, placed and final quality, improvement, validity, certificate, times, peak memory.
[[nodiscard]] Json hexMeshReport(const Prepared& prepared, const HexMeshOptions& options,
                                 const HexMeshResult& result, const HexMeshReportContext& context);

/// The caller's side of a block-structured run (as HexMeshReportContext, plus the layout file
/// and how the layout's target was given).
struct BlockStructuredReportContext {
  std::string input;
  std::optional<std::string> output, layoutOutput;  ///< the files written, or null
  bool layoutCoarsest = false;  ///< layout_target "coarsest" (else the layout's target)
  double prepareSeconds = 0, writeSeconds = 0, totalSeconds = 0;
};

/// `hexmesh --block-structured --json`: preparation, mode, the layout (target, solver,
/// objective, blocks, verified, quality, valid), sheets, the fine mesh (hexes, quality,
/// certificate, valid), times, peak memory.
[[nodiscard]] Json blockStructuredReport(const Prepared& prepared,
                                         const BlockStructuredOptions& options,
                                         const BlockStructuredResult& result,
                                         const BlockStructuredReportContext& context);

}  // namespace flexhex::pipeline

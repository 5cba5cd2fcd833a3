#pragma once
/// The whole job as one call, for the CLI and for library users: read → analyse → T-mesh →
/// quantize (and verify) → hex connectivity → placement → untangling → quality. Each stage is
/// its own module; this only strings them together and times them.

#include <filesystem>
#include <string>

#include "flexhex/analysis/map_analysis.hpp"
#include "flexhex/hex/jacobian_certificate.hpp"
#include "flexhex/hex/placement.hpp"
#include "flexhex/hex/quality.hpp"
#include "flexhex/hex/surface_distance.hpp"
#include "flexhex/hex/surface_fit.hpp"
#include "flexhex/hex/untangle.hpp"
#include "flexhex/hex/verify.hpp"
#include "flexhex/mesh/seamless_map.hpp"
#include "flexhex/quant/quantize.hpp"
#include "flexhex/sanitize/sanitize.hpp"
#include "flexhex/tmesh/tmesh.hpp"
#include "flexhex/trace/trace.hpp"

namespace flexhex::pipeline {

/// How an input is prepared.
struct PrepareOptions {
  /// Ignore the walls a file carries and trace the motorcycle complex anew.
  bool retrace = false;
  /// Sanitize a map that is not exactly seamless or aligned (sanitize::sanitizeMap) instead of
  /// refusing it. A sanitized map has new parameters, so its walls are dropped and traced anew.
  bool sanitize = true;
  sanitize::SanitizeOptions sanitizeOptions;
  trace::TraceOptions trace;
  /// Stages as they start and end: "read", "analysis", "sanitize", "trace", "tmesh".
  core::ProgressSink progress;
};

/// What preparing an input did, with times per stage (seconds).
struct PrepareReport {
  bool sanitized = false;  ///< the map was not exactly seamless/aligned and was sanitized
  sanitize::SanitizeReport sanitize;  ///< filled if sanitized
  bool traced = false;                ///< the walls were traced (the input had none, or retrace)
  std::size_t inputTets = 0;          ///< tets of the map as given
  std::size_t refinedTets = 0;        ///< tets after tracing split them (= inputTets if not traced)
  trace::TraceReport trace;           ///< filled if traced
  struct Seconds {
    double read = 0, analysis = 0, sanitize = 0, trace = 0, tmesh = 0;
  } seconds;
};

/// An input with its analysis and T-mesh. If the walls were traced, `map` is the refined map
/// that carries them (and `analysis` its analysis).
struct Prepared {
  mesh::SeamlessMap map;
  analysis::MapAnalysis analysis;
  tmesh::TMesh tm;
  PrepareReport report;
  double seconds = 0;
};

/// Whether a map carries walls to build the T-mesh from. A wall section that lists no facet
/// counts as none (the samples' format allows `0` followed by features).
bool hasWalls(const mesh::SeamlessMap& map);

/// The analysis of `map`, the first step of prepare(): if the map is not exactly seamless or
/// aligned and options.sanitize, it is sanitized first (`map` replaced, `report.sanitized`,
/// `report.sanitize` and the analysis/sanitize seconds filled); otherwise the analysis's
/// kNotSeamless / kNotAligned is thrown.
analysis::MapAnalysis analyzeOrSanitize(mesh::SeamlessMap& map, const PrepareOptions& options,
                                        PrepareReport& report);

/// Analyses a map and builds its T-mesh: from its walls, or — if it has none, or
/// options.retrace — from walls traced from scratch (trace::traceMotorcycleComplex). A map
/// that is not exactly seamless or aligned is sanitized first (unless !options.sanitize).
/// Throws core::Error: kNotSeamless / kNotAligned from the analysis or the sanitizer (too far
/// from seamless), the tracer's errors,
/// kInvalidInput/kUnsupported from the T-mesh construction.
Prepared prepare(mesh::SeamlessMap map, const PrepareOptions& options = {});
/// The same for a .hexex file (reader errors first).
Prepared prepare(const std::filesystem::path& input, const PrepareOptions& options = {});

/// The verifier's options matching a quantization's mode and index bounds.
hex::VerifyOptions verifyOptionsFor(const quant::QuantizeOptions& options);

/// Sets options.accept so that, in coarsest mode, only quantizations that pass the independent
/// verification (hex::verifyQuantization with verifyOptionsFor(options)) count — the same
/// check `quantize --verify` and makeHexMesh run on the result.
void acceptVerifiedOnly(quant::QuantizeOptions& options);

struct HexMeshOptions {
  quant::QuantizeOptions quantize;
  bool improve = true;
  hex::ImproveOptions improveOptions;
  /// A mesh is valid if no hex has a scaled Jacobian below this (default: not inverted, not
  /// degenerate) and, if this is > 0, every hex's Jacobian is certified positive on the whole
  /// hex (a threshold ≤ 0 accepts inverted hexes, so it does not ask for the certificate).
  double minQuality = 1e-6;
  hex::JacobianCertificateOptions certificate;
  /// Stages as they start and end: "quantize", "verify", "place", "improve", "certify"; also
  /// the lazy iterations, unless quantize.progress is set (then those go there).
  core::ProgressSink progress;
  /// After improving: pull boundary vertices onto input vertices the boundary misses
  /// (hex/surface_fit.hpp), re-improve with them pinned, and keep that only if no hex is
  /// non-positive, the minimum scaled Jacobian stays ≥ min(before, keepMinScaledJacobian) and
  /// the two-sided Hausdorff estimate went down (else surfaceFit.reverted). Only with `improve`.
  bool fitSurface = true;
  hex::SurfaceFitOptions surfaceFit;
  /// Measure the two-sided distance between the mesh's boundary and the input surface
  /// (hex/surface_distance.hpp) into HexMeshResult::surfaceDistance.
  bool measureSurfaceDistance = true;
  hex::SurfaceDistanceOptions surfaceDistance;
  /// When the mesh is refused (a hex below minQuality or not certified) and the refused hexes
  /// have collapsed (zero) arcs at their corners: quantize again at the same target and mode
  /// with a meshability cut per refused hex (pipeline/meshability_cut.hpp) and mesh that, up to
  /// this many times; the first valid mesh is returned, else the first attempt's. 0: never.
  /// The block-structured job sets 0 for its layout (it has its own same-target rungs).
  int meshabilityRetries = 6;
};

/// One re-quantization with meshability cuts (HexMeshOptions::meshabilityRetries).
struct MeshabilityRetry {
  std::size_t refusedHexes = 0;  ///< hexes of the attempt before it that were refused
  std::size_t cutRows = 0;       ///< cut rows in all (cumulative) this attempt was quantized with
  std::size_t hexes = 0;         ///< hexes of this attempt (0 if it failed to quantize/verify)
  bool valid = false;
  std::string note;  ///< why the attempt ended without a mesh, if it did
};

struct HexMeshResult {
  quant::QuantizationResult quantization;
  hex::HexVerification verification;
  hex::PlacedHexMesh mesh;
  hex::HexQuality placedQuality, quality;
  hex::ImproveReport improve;
  hex::SurfaceFitReport surfaceFit;
  std::size_t belowMinQuality = 0;
  /// det J > 0 on the whole of every hex (hex/jacobian_certificate.hpp) of the final mesh: the
  /// scaled Jacobian only looks at corners and centre.
  hex::MeshJacobianCertificate certificate;
  bool certificateRequired = true;  ///< options.minQuality > 0
  /// Boundary of the final mesh against the input's boundary (if measured; zero otherwise).
  hex::SurfaceDistance surfaceDistance;
  /// Re-quantizations with meshability cuts that ran after the first mesh was refused, in
  /// order; empty if the first was valid or nothing was collapsed at the refused hexes.
  std::vector<MeshabilityRetry> meshabilityRetries;
  bool meshabilityRetryKept = false;  ///< the result is a retry's (the last one listed)
  struct Seconds {
    /// surface: measuring the final distance; fit: the surface-fitting pass, including its
    /// re-improvement and its two distance measurements.
    double quantize = 0, verify = 0, place = 0, improve = 0, fit = 0, certify = 0, surface = 0;
  } seconds;
  /// No hex below minQuality and (if required) every hex certified positive.
  [[nodiscard]] bool valid() const {
    return belowMinQuality == 0 && (!certificateRequired || certificate.allCertified());
  }
};

/// Quantizes, verifies and builds the hex mesh. In coarsest mode without an accept test, only
/// verified quantizations count (acceptVerifiedOnly). Throws core::Error(kInvalidStructure) if the
/// quantization fails the independent verification — no mesh is built from it. An invalid
/// mesh (hexes below minQuality, or not certified positive) is first retried with meshability
/// cuts (options.meshabilityRetries) and otherwise returned with valid() false: the caller
/// decides whether to write it.
HexMeshResult makeHexMesh(const Prepared& input, const HexMeshOptions& options);

}  // namespace flexhex::pipeline

#pragma once
/// The file-to-file jobs `flexhex sanitize` and `flexhex trace` run, as library functions with
/// their JSON reports, so that the CLI, the Python module and C++ callers share one flow and
/// one report per job (as pipeline/report.hpp does for the hex-mesh job).

#include <filesystem>
#include <string>

#include "flexhex/pipeline/hex_mesh_job.hpp"
#include "flexhex/pipeline/report.hpp"

namespace flexhex::pipeline {

/// Reads `input`, sanitizes it (sanitize::sanitizeMap: throws kNotSeamless / kNotAligned
/// before anything is written if the map cannot be made exact) and writes the exact map to
/// `output` (unchanged if it was exact already).
struct SanitizeFileResult {
  std::size_t tets = 0;
  sanitize::SanitizeReport report;
  double readSeconds = 0, writeSeconds = 0, totalSeconds = 0;
};
SanitizeFileResult sanitizeFile(const std::filesystem::path& input,
                                const std::filesystem::path& output,
                                const sanitize::SanitizeOptions& options = {},
                                const core::ProgressSink& progress = {});

/// `flexhex sanitize --json`: file, output, sanitized, tets, residuals, counts, seconds.
[[nodiscard]] Json sanitizeReport(const SanitizeFileResult& r, const std::string& input,
                                  const std::string& output);

/// Reads `input`, sanitizes it if it is not exactly seamless (as `prepare`, unless
/// options.sanitize is false), traces the motorcycle complex from scratch (the file's walls
/// are ignored) and writes the refined map with walls and features to `output`.
struct TraceFileResult {
  PrepareReport prepared;  ///< sanitized, sanitize report and seconds
  trace::TraceReport trace;
  double readSeconds = 0, analysisSeconds = 0, writeSeconds = 0, totalSeconds = 0;
};
TraceFileResult traceFile(const std::filesystem::path& input, const std::filesystem::path& output,
                          const PrepareOptions& options = {});

/// `flexhex trace --json`: file, output, sanitized, tets, edge splits, wall facets, fronts,
/// toroidal cuts, blocks, seconds, peak memory.
[[nodiscard]] Json traceReport(const TraceFileResult& r, const std::string& input,
                               const std::string& output);

}  // namespace flexhex::pipeline

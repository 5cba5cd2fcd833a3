#pragma once
/// FlexHex: everything a user needs for the whole job, from a .hexex map (or a generated one)
/// to a hex mesh and its report. Include this one header and link flexhex::flexhex
/// (find_package(flexhex); see examples/whole_job.cpp).
///
/// The stages, in the order the job runs them (each also usable alone):
/// - io::readHexex / io::writeHexex: the .hexex format; generate::box, generate::singularPrism
///   and the quad-layout extrusions: exact example maps built in memory;
/// - analysis::analyzeMap, analysis::summarize: transitions, singularities, features;
/// - sanitize::sanitizeMap: approximately seamless (float) maps made exact;
/// - trace::traceMotorcycleComplex, tmesh::buildFromWalls, tmesh::validate: the T-mesh;
/// - quant::quantize: integer arc lengths for a target hex count (fixed, flexible, padded);
/// - hex::verifyQuantization, hex::placeHexMesh, hex::improveHexMesh, hex::measureQuality,
///   hex::certifyMeshJacobians: the hex mesh, its quality and its certificate;
/// - io::writeHexMesh: .vtk, .vtu, .mesh, .msh;
/// - pipeline::prepare + pipeline::makeHexMesh (and makeBlockStructuredMesh): all of it as two
///   calls, pipeline::hexMeshReport / pipeline::describeMap + infoReport: the CLI's JSON
///   reports; pipeline::sanitizeFile / traceFile (+ sanitizeReport / traceReport): the
///   file-to-file jobs of `flexhex sanitize` and `flexhex trace`.
///
/// Headers under <module>/detail/ are helpers of the implementation, installed only because
/// tests and other headers use them; they may change without notice.

#include "flexhex/analysis/map_analysis.hpp"
#include "flexhex/analysis/map_summary.hpp"
#include "flexhex/core/error.hpp"
#include "flexhex/core/memory.hpp"
#include "flexhex/core/stopwatch.hpp"
#include "flexhex/generate/quad_layout.hpp"
#include "flexhex/generate/shapes.hpp"
#include "flexhex/hex/hex_connectivity.hpp"
#include "flexhex/hex/jacobian_certificate.hpp"
#include "flexhex/hex/placement.hpp"
#include "flexhex/hex/quality.hpp"
#include "flexhex/hex/untangle.hpp"
#include "flexhex/hex/verify.hpp"
#include "flexhex/io/hex_mesh_writer.hpp"
#include "flexhex/io/hexex_reader.hpp"
#include "flexhex/io/hexex_writer.hpp"
#include "flexhex/mesh/hex_mesh.hpp"
#include "flexhex/mesh/seamless_map.hpp"
#include "flexhex/mesh/subdivide.hpp"
#include "flexhex/pipeline/block_structured.hpp"
#include "flexhex/pipeline/file_jobs.hpp"
#include "flexhex/pipeline/hex_mesh_job.hpp"
#include "flexhex/pipeline/map_info.hpp"
#include "flexhex/pipeline/report.hpp"
#include "flexhex/quant/quantize.hpp"
#include "flexhex/quant/quantize_limits.hpp"
#include "flexhex/sanitize/sanitize.hpp"
#include "flexhex/tmesh/tmesh.hpp"
#include "flexhex/tmesh/tmesh_summary.hpp"
#include "flexhex/tmesh/validate.hpp"
#include "flexhex/trace/trace.hpp"

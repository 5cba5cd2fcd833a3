// hexmesh --block-structured: layout, per-sheet fine quantization, fine mesh, both written.
#include "hexmesh_blocks.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "flexhex/core/memory.hpp"
#include "flexhex/core/stopwatch.hpp"
#include "flexhex/io/hex_mesh_writer.hpp"
#include "flexhex/pipeline/block_structured.hpp"
#include "flexhex/pipeline/report.hpp"

namespace flexhex::cli {
namespace {

io::HexMeshFormat checkedOutput(const std::string& path, bool ascii) {
  std::optional<io::HexMeshFormat> format = io::hexMeshFormatFromPath(path);
  if (!format)
    throw core::Error(core::ErrorCode::kInvalidArgument,
                      "unknown output format for '" + path + "' (use .vtk, .vtu, .mesh or .msh)");
  if (ascii && *format == io::HexMeshFormat::kVtu)
    throw core::Error(core::ErrorCode::kInvalidArgument,
                      "--ascii: .vtu is written binary only; use .vtk for ASCII VTK");
  if (ascii && *format == io::HexMeshFormat::kVtkBinary) format = io::HexMeshFormat::kVtk;
  const std::filesystem::path dir =
      std::filesystem::absolute(std::filesystem::path(path)).parent_path();
  if (!std::filesystem::is_directory(dir) || ::access(dir.c_str(), W_OK) != 0)
    throw core::Error(core::ErrorCode::kIo, "cannot write into directory " + dir.string(),
                      {path, 0});
  return *format;
}

}  // namespace

ExitCode runBlockStructured(const BlockStructuredCliOptions& o) {
  core::Stopwatch total, watch;
  const QuantizeCliOptions& qc = *o.quantize;
  if (qc.target <= 0 || qc.quantize.coarsest)
    throw core::Error(core::ErrorCode::kInvalidArgument,
                      "--block-structured needs the fine hex count as --target N (the layout's "
                      "target is its own argument: a number or 'coarsest')");
  const io::HexMeshFormat format = checkedOutput(o.output, o.ascii);
  std::optional<io::HexMeshFormat> layoutFormat;
  if (!o.layoutOut.empty()) layoutFormat = checkedOutput(o.layoutOut, o.ascii);

  pipeline::BlockStructuredOptions options;
  // The fine target is the one the memory and --max-hexes checks are about.
  options.targetHexes =
      toQuantizeOptions(qc, quant::kHexMeshBytesPerHex, "hex meshing").targetHexes;
  QuantizeCliOptions layoutCli = qc;
  layoutCli.quantize.coarsest = o.layoutTarget == "coarsest";
  layoutCli.target = layoutCli.quantize.coarsest ? 0 : std::stod(o.layoutTarget);
  options.layout = *o.job;
  options.layout.quantize = toQuantizeOptions(layoutCli, quant::kHexMeshBytesPerHex, "hex meshing");
  options.layoutRetries = o.layoutRetries;
  options.layoutCuts = o.layoutCuts;
  options.stricterModes = o.stricterModes;
  options.refinableLayout = o.refinableLayout;

  pipeline::PrepareOptions po = toPrepareOptions(qc);
  po.progress = o.job->progress;
  const pipeline::Prepared p = pipeline::prepare(std::filesystem::path(qc.input), po);
  const double prepareSeconds = watch.seconds();
  const pipeline::BlockStructuredResult job = pipeline::makeBlockStructuredMesh(p, options);
  const pipeline::HexMeshResult& layout = job.layout;
  const bool valid = job.valid();
  const bool layoutValid = job.layoutValid();

  watch = core::Stopwatch();
  bool written = false, layoutWritten = false;
  if (valid || o.allowInvalid) {
    const core::ProgressStage stage(o.job->progress, "write");
    io::writeHexMesh(job.mesh.mesh, o.output, format, pipeline::fineCellData(job));
    written = true;
  }
  if (layoutFormat && (layoutValid || o.allowInvalid)) {
    const core::ProgressStage stage(o.job->progress, "write layout");
    io::writeHexMesh(layout.mesh.mesh, o.layoutOut, *layoutFormat, pipeline::layoutCellData(job));
    layoutWritten = true;
  }
  const double writeSeconds = watch.seconds();

  if (o.json) {
    pipeline::BlockStructuredReportContext context;
    context.input = qc.input;
    if (written) context.output = o.output;
    if (layoutWritten) context.layoutOutput = o.layoutOut;
    context.layoutCoarsest = layoutCli.quantize.coarsest;
    context.prepareSeconds = prepareSeconds;
    context.writeSeconds = writeSeconds;
    context.totalSeconds = total.seconds();
    printJson(pipeline::blockStructuredReport(p, options, job, context));
  } else {
    std::cout << prepareText(p.report);
    for (std::size_t k = 0; k + 1 < job.attempts.size(); ++k)
      std::cout << fmt::format("refused {} ({}), {} blocks: {}\n",
                               pipeline::describe(job.attempts[k]),
                               pipeline::toString(job.attempts[k].kind),
                               job.attempts[k].layoutBlocks, job.attempts[k].refusal);
    std::cout << fmt::format(
        "layout         {} blocks ({} mode, target {}), scaled Jacobian min {:.3f}{}\n",
        job.layoutBlocks(), quant::toString(job.attempts.back().mode),
        job.fellBack() ? fmt::format("{}, {}",
                                     job.attempts.back().layoutTarget > 0
                                         ? fmt::format("{:g}", job.attempts.back().layoutTarget)
                                         : std::string("coarsest"),
                                     pipeline::toString(job.attempts.back().kind))
                       : o.layoutTarget,
        layout.quality.minScaledJacobian, layoutValid ? "" : " (INVALID)");
    long minN = 0, maxN = 0;
    if (!job.counts.n.empty()) {
      minN = *std::min_element(job.counts.n.begin(), job.counts.n.end());
      maxN = *std::max_element(job.counts.n.begin(), job.counts.n.end());
    }
    std::cout << fmt::format("sheets         {}, fine edges per sheet {}…{} (scale {:.4g})\n",
                             job.sheets.numSheets, minN, maxN, job.counts.scale);
    std::cout << fmt::format("hex mesh       {} hexes, {} vertices (target {:g})\n",
                             job.mesh.mesh.numHexes(), job.mesh.mesh.numVertices(),
                             options.targetHexes);
    std::cout << fmt::format(
        "placed         scaled Jacobian min {:.3f}, mean {:.3f}, {} hex(es) ≤ 0\n",
        job.placedQuality.minScaledJacobian, job.placedQuality.meanScaledJacobian,
        job.placedQuality.nonPositive);
    if (o.job->improve) printImprovement(job.improve, job.quality);
    std::cout << fmt::format(
        "time           prepare {:.3f} s, layout {:.3f} s, refine {:.3f} s, place {:.3f} s, "
        "improve {:.3f} s, write {:.3f} s\n",
        prepareSeconds, job.seconds.layout, job.seconds.refine + job.seconds.verify,
        job.seconds.place, job.seconds.improve, writeSeconds);
    if (written)
      std::cout << fmt::format("written        {}{}\n", o.output,
                               valid ? "" : " (INVALID: --allow-invalid)");
    if (layoutWritten)
      std::cout << fmt::format("written        {} (layout){}\n", o.layoutOut,
                               layoutValid ? "" : " (INVALID: --allow-invalid)");
  }
  // Never silent: a mesh from another layout than the one asked for says so on stderr too.
  if (job.fellBack())
    std::cerr << fmt::format(
                     "flexhex: the layout at target {} ({} mode) was refused ({}); {} with the "
                     "{} (attempt {}: {}, {} blocks)",
                     o.layoutTarget, qc.mode, job.attempts.front().refusal,
                     valid ? "meshed" : "also refused", pipeline::describe(job.attempts.back()),
                     job.attempts.size(), pipeline::toString(job.attempts.back().kind),
                     job.layoutBlocks())
              << std::endl;
  const char* suffix = "no mesh written (--allow-invalid writes it anyway)";
  if (!valid) {
    std::cerr << fmt::format(
                     "flexhex: {} hex(es) of the block-structured mesh have a scaled Jacobian "
                     "below {:g} (min {:.3g}), {} are not certified positive on the whole hex; {}",
                     job.belowMinQuality, o.job->minQuality, job.quality.minScaledJacobian,
                     job.certificate.verdict.size() - job.certificate.certified,
                     written ? "written anyway (--allow-invalid)" : suffix)
              << std::endl;
  }
  if (layoutFormat && !layoutValid) {
    std::cerr << fmt::format(
                     "flexhex: {} layout hex(es) have a scaled Jacobian below {:g} (min {:.3g}); "
                     "{}",
                     layout.belowMinQuality, o.job->minQuality, layout.quality.minScaledJacobian,
                     layoutWritten ? "layout written anyway (--allow-invalid)"
                                   : "no layout written (--allow-invalid writes it anyway)")
              << std::endl;
  }
  return valid && (!layoutFormat || layoutValid) ? ExitCode::kOk : ExitCode::kValidation;
}

void printImprovement(const hex::ImproveReport& improve, const hex::HexQuality& quality) {
  const std::string work = improve.method == hex::UntangleMethod::kGlobal
                               ? fmt::format("{} L-BFGS iteration(s), {} ε update(s)",
                                             improve.iterations, improve.epsilonUpdates)
                               : fmt::format("{} Gauss–Seidel sweep(s)", improve.sweeps);
  std::cout << fmt::format(
      "improved       scaled Jacobian min {:.3f}, mean {:.3f}, {} hex(es) ≤ 0 after {}\n",
      quality.minScaledJacobian, quality.meanScaledJacobian, quality.nonPositive, work);
  if (improve.unrepairable > 0)
    std::cout << fmt::format(
        "unrepairable   {} inverted hex(es) with only fixed corners (feature nodes)\n",
        improve.unrepairable);
  for (const std::string& note : improve.notes)
    std::cout << fmt::format("improve note   {}\n", note);
}

}  // namespace flexhex::cli

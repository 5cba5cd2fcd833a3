// flexhex hexmesh FILE -o OUT.{vtk,vtu,mesh,msh} [quantization options] [--no-improve]
//                [--untangler global|local] [--max-sweeps N] [--max-iterations N]
//                [--allow-invalid] [--ascii] [--json]
#include <fmt/format.h>
#include <unistd.h>

#include <array>
#include <filesystem>
#include <iostream>

#include "cli_common.hpp"
#include "flexhex/core/stopwatch.hpp"
#include "flexhex/io/hex_mesh_writer.hpp"
#include "flexhex/pipeline/hex_mesh_job.hpp"
#include "flexhex/pipeline/report.hpp"
#include "hexmesh_blocks.hpp"
#include "option_checks.hpp"
#include "quantize_options.hpp"

namespace flexhex::cli {
namespace {

struct HexMeshCliOptions : QuantizeCliOptions {
  std::string output;
  /// --no-improve, --max-sweeps, --max-iterations, --min-quality bind to these fields (the
  /// defaults are the library's); `quantize` is filled from the quantization options.
  pipeline::HexMeshOptions job;
  std::string untangler = std::string(hex::untangleMethodName(job.improveOptions.method));
  bool allowInvalid = false;
  bool ascii = false;  ///< .vtk as ASCII text instead of binary
  bool json = false;
  bool quiet = false;
  /// --block-structured LAYOUT_TARGET (a number or "coarsest"; empty: off) and --layout-out.
  std::string blockStructured, layoutOut;
  /// --layout-retries: the block-structured fallback ladder (default the library's).
  int layoutRetries = pipeline::BlockStructuredOptions{}.layoutRetries;
  /// --layout-cuts, --no-stricter-modes: the same-target rungs before the ladder.
  int layoutCuts = pipeline::BlockStructuredOptions{}.layoutCuts;
  bool noStricterModes = !pipeline::BlockStructuredOptions{}.stricterModes;
  /// --layout-rules: refinable (BlockStructuredOptions::refinableLayout) or chord.
  std::string layoutRules = "refinable";
};

constexpr std::array<hex::UntangleMethod, 2> kUntanglers{hex::UntangleMethod::kGlobal,
                                                         hex::UntangleMethod::kLocal};

ExitCode runHexMesh(const HexMeshCliOptions& o) {
  pipeline::HexMeshOptions options = o.job;
  options.progress = progressSink(o.quiet);
  for (hex::UntangleMethod m : kUntanglers)  // --untangler was checked against these names
    if (o.untangler == hex::untangleMethodName(m)) options.improveOptions.method = m;
  if (!o.blockStructured.empty()) {
    return runBlockStructured({&o, o.blockStructured, o.output, o.layoutOut, &options,
                               o.allowInvalid, o.json, o.ascii, o.layoutRetries,
                               o.layoutRules == "refinable", o.layoutCuts, !o.noStricterModes});
  }
  core::Stopwatch total, watch;
  std::optional<io::HexMeshFormat> format = io::hexMeshFormatFromPath(o.output);
  if (!format)
    throw core::Error(core::ErrorCode::kInvalidArgument, "unknown output format for '" + o.output +
                                                             "' (use .vtk, .vtu, .mesh or .msh)");
  if (o.ascii && *format == io::HexMeshFormat::kVtu)
    throw core::Error(core::ErrorCode::kInvalidArgument,
                      "--ascii: .vtu is written binary only; use .vtk for ASCII VTK");
  if (o.ascii && *format == io::HexMeshFormat::kVtkBinary) format = io::HexMeshFormat::kVtk;
  // Fail before the work, not after it, if the output cannot be written.
  const std::filesystem::path outDir =
      std::filesystem::absolute(std::filesystem::path(o.output)).parent_path();
  if (!std::filesystem::is_directory(outDir) || ::access(outDir.c_str(), W_OK) != 0)
    throw core::Error(core::ErrorCode::kIo, "cannot write into directory " + outDir.string(),
                      {o.output, 0});
  // The target is checked before any allocation: against --max-hexes and, at the measured
  // memory per hex of the whole job, against the memory this process may use.
  options.quantize = toQuantizeOptions(o, quant::kHexMeshBytesPerHex, "hex meshing");
  pipeline::PrepareOptions po = toPrepareOptions(o);
  po.progress = options.progress;
  const pipeline::Prepared p = pipeline::prepare(std::filesystem::path(o.input), po);
  const double prepareSeconds = watch.seconds();

  const pipeline::HexMeshResult job = pipeline::makeHexMesh(p, options);
  const quant::QuantizationResult& r = job.quantization;
  const hex::PlacedHexMesh& placed = job.mesh;
  const hex::HexQuality& placedQuality = job.placedQuality;
  const hex::HexQuality& quality = job.quality;
  const hex::ImproveReport& improve = job.improve;
  const std::size_t bad = job.belowMinQuality;
  const bool valid = job.valid();
  const double quantizeSeconds = job.seconds.quantize + job.seconds.verify;
  const double placeSeconds = job.seconds.place;

  bool written = false;
  double writeSeconds = 0;
  if (valid || o.allowInvalid) {
    const core::ProgressStage stage(options.progress, "write");
    watch = core::Stopwatch();
    io::writeHexMesh(placed.mesh, o.output, *format, {{"scaled_jacobian", quality.scaledJacobian}});
    writeSeconds = watch.seconds();
    written = true;
  }

  if (o.json) {
    printJson(pipeline::hexMeshReport(
        p, options, job,
        {o.input, written ? std::optional<std::string>(o.output) : std::nullopt, writeSeconds,
         total.seconds()}));
  } else {
    std::cout << prepareText(p.report);
    std::cout << fmt::format("hex mesh       {} hexes, {} vertices ({} mode, target {})\n",
                             placed.mesh.numHexes(), placed.mesh.numVertices(), o.mode, r.target);
    std::string singular;
    for (const auto& [valence, n] : job.verification.interiorValence)
      if (valence != 4)
        singular += fmt::format("{}{} of valence {}", singular.empty() ? "" : ", ", n, valence);
    std::cout << fmt::format("singular edges {} (interior hex edges)\n",
                             singular.empty() ? std::string("none") : singular);
    std::cout << fmt::format(
        "placed         scaled Jacobian min {:.3f}, mean {:.3f}, {} hex(es) ≤ 0\n",
        placedQuality.minScaledJacobian, placedQuality.meanScaledJacobian,
        placedQuality.nonPositive);
    if (o.job.improve) printImprovement(improve, quality);
    for (std::size_t k = 0; k < job.meshabilityRetries.size(); ++k) {
      const pipeline::MeshabilityRetry& m = job.meshabilityRetries[k];
      std::cout << fmt::format(
          "meshability   retry {}: {} refused hex(es) → re-quantized with {} cut row(s): {}\n",
          k + 1, m.refusedHexes, m.cutRows,
          !m.note.empty() ? m.note
          : m.valid       ? fmt::format("{} hexes, valid{}", m.hexes,
                                  job.meshabilityRetryKept ? " (this mesh)" : "")
                          : fmt::format("{} hexes, refused too", m.hexes));
    }
    const hex::MeshJacobianCertificate& cert = job.certificate;
    std::cout << fmt::format(
        "certificate    det J > 0 on the whole hex: {} certified, {} uncertified, {} negative "
        "({} subdivided)\n",
        cert.certified, cert.uncertified, cert.negative, cert.subdivided);
    if (o.job.improve && o.job.fitSurface)
      std::cout << fmt::format(
          "surface fit    {} boundary vertex(es) moved onto input vertices ({} input vertices "
          "off the mesh, {} moves refused){}\n",
          job.surfaceFit.moved, job.surfaceFit.candidates, job.surfaceFit.rejected,
          job.surfaceFit.reverted ? "; undone: " + job.surfaceFit.revertReason : "");
    const hex::SurfaceDistance& sd = job.surfaceDistance;
    std::cout << fmt::format(
        "surface        distance to the input surface (of the bbox diagonal): Hausdorff {:.3f}% "
        "(input → mesh {:.3f}%, mesh → input {:.3f}%), mean {:.4f}%\n",
        100 * sd.relative(sd.hausdorff()), 100 * sd.relative(sd.inToOut.max),
        100 * sd.relative(sd.outToIn.max), 100 * sd.relative(sd.mean()));
    std::cout << fmt::format(
        "time           prepare {:.3f} s, quantize {:.3f} s, place {:.3f} s, improve {:.3f} s, "
        "certify {:.3f} s, surface {:.3f} s, write {:.3f} s\n",
        prepareSeconds, quantizeSeconds, placeSeconds, improve.seconds, job.seconds.certify,
        job.seconds.surface, writeSeconds);
    if (written)
      std::cout << fmt::format("written        {}{}\n", o.output,
                               valid ? "" : " (INVALID: --allow-invalid)");
  }
  if (!valid) {
    const hex::MeshJacobianCertificate& cert = job.certificate;
    std::string why;
    if (bad > 0)
      why = fmt::format("{} hex(es) have a scaled Jacobian below {:g} (min {:.3g})", bad,
                        o.job.minQuality, quality.minScaledJacobian);
    if (job.certificateRequired && !cert.allCertified())
      why += fmt::format(
          "{}{} hex(es) have det J ≤ 0 somewhere in the hex and {} could not be "
          "certified positive",
          why.empty() ? "" : "; ", cert.negative, cert.uncertified);
    std::cerr << fmt::format("flexhex: after {}, {}; {}",
                             o.job.improve ? "untangling" : "placement", why,
                             written ? "written anyway (--allow-invalid)"
                                     : "no mesh written (--allow-invalid writes it anyway)")
              << std::endl;
    return ExitCode::kValidation;
  }
  return ExitCode::kOk;
}

}  // namespace

void addHexMeshCommand(CLI::App& app, CommandBody& selected) {
  auto o = std::make_shared<HexMeshCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "hexmesh", "Quantize, then build, untangle and write the hex mesh (.vtk, .vtu, .mesh, .msh)");
  addQuantizeOptions(cmd, *o);
  addOutputOption(cmd, o->output,
                  "output hex mesh: .vtk (legacy VTK, binary; ParaView), .vtu (VTK XML), .mesh "
                  "(HexaLab), .msh (Gmsh 4.1)",
                  true);
  cmd->add_flag("!--no-improve", o->job.improve, "write the initial placement, not untangled");
  cmd->add_flag("!--no-surface-fit", o->job.fitSurface,
                "skip pulling boundary vertices onto input vertices the mesh's boundary misses");
  cmd->add_option("--untangler", o->untangler,
                  "global (L-BFGS over the whole mesh, then quality phases) or local "
                  "(Gauss–Seidel around poor hexes)")
      ->check(CLI::IsMember(std::vector<std::string>{hex::untangleMethodName(kUntanglers[0]),
                                                     hex::untangleMethodName(kUntanglers[1])}));
  cmd->add_option("--max-sweeps", o->job.improveOptions.maxSweeps,
                  "local untangler: sweeps at most")
      ->check(nonNegativeNumber());
  cmd->add_option("--max-iterations", o->job.improveOptions.maxIterations,
                  "global untangler: L-BFGS iterations at most, all phases")
      ->check(nonNegativeNumber());
  cmd->add_option("--meshability-retries", o->job.meshabilityRetries,
                  "if the mesh is refused and its refused hexes sit on collapsed arcs, "
                  "re-quantize at most this many times at the same target with a cut forbidding "
                  "those collapses (reported; 0: never)")
      ->check(nonNegativeNumber());
  cmd->add_flag("--allow-invalid", o->allowInvalid,
                "write the mesh even if hexes are inverted (exit code 5 all the same)");
  cmd->add_option("--min-quality", o->job.minQuality,
                  "smallest acceptable scaled Jacobian of a hex (the default: not inverted, not "
                  "degenerate); above 0, every hex must also be certified positive inside")
      ->check(finiteNumber(-1, 1));
  cmd->add_flag("--ascii", o->ascii, "write .vtk as ASCII text (binary by default)");
  cmd->add_flag("--json", o->json, "print one JSON object");
  addQuietFlag(cmd, o->quiet);
  auto* blocks =
      cmd->add_option("--block-structured", o->blockStructured,
                      "block-structured mesh: quantize at this layout target (a number, or "
                      "'coarsest'), then refine every layout hex to reach --target N")
          ->check(targetValue());
  cmd->add_option("--layout-output", o->layoutOut,
                  "with --block-structured: also write the layout itself as a hex mesh")
      ->needs(blocks);
  cmd->add_option("--layout-cuts", o->layoutCuts,
                  "with --block-structured: if the mesh is refused, re-quantize at most this "
                  "many times at the same layout target and mode (after padded, before fixed "
                  "mode) with a cut forbidding the refused blocks' collapsed arcs (reported; "
                  "0: never)")
      ->check(nonNegativeNumber())
      ->needs(blocks);
  cmd->add_flag("--no-stricter-modes", o->noStricterModes,
                "with --block-structured: if the mesh is still refused, do not try the stricter "
                "singularity modes (padded, then fixed) at the same layout target")
      ->needs(blocks);
  cmd->add_option("--layout-retries", o->layoutRetries,
                  "with --block-structured: if the mesh is still refused, retry at most this "
                  "many times with a layout target 10 times the last (reported; 0: never)")
      ->check(nonNegativeNumber())
      ->needs(blocks);
  cmd->add_option("--layout-rules", o->layoutRules,
                  "with --block-structured: 'refinable' (default) quantizes the layout so that "
                  "its refinement can be meshed (two hexes around an edge and two corners at a "
                  "vertex on curved boundary too); 'chord' uses the plain rules")
      ->check(CLI::IsMember({"refinable", "chord"}))
      ->needs(blocks);
  // Deprecated spelling, hidden from --help.
  cmd->add_option("--layout-out", o->layoutOut)->group("")->needs(blocks);
  cmd->callback([o, &selected] { selected = [o] { return runHexMesh(*o); }; });
}

}  // namespace flexhex::cli

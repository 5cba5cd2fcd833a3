// flexhex hexmesh FILE -o OUT.{vtk,vtu,mesh,msh} [quantization options] [--no-improve]
//                [--untangler global|local] [--max-sweeps N] [--max-iterations N]
//                [--allow-invalid] [--ascii] [--json]
#include <fmt/format.h>
#include <unistd.h>

#include <filesystem>
#include <iostream>

#include "cli_common.hpp"
#include "flexhex/core/stopwatch.hpp"
#include "flexhex/io/hex_mesh_writer.hpp"
#include "flexhex/pipeline/hex_mesh_job.hpp"
#include "hexmesh_blocks.hpp"
#include "option_checks.hpp"
#include "quantize_options.hpp"

namespace flexhex::cli {
namespace {

struct HexMeshCliOptions : QuantizeCliOptions {
  std::string output;
  bool improve = true;
  bool fitSurface = true;  ///< the surface-fitting pass after improving
  int maxSweeps = 200;
  std::string untangler = "global";
  int maxIterations = hex::ImproveOptions{}.maxIterations;
  bool allowInvalid = false;
  bool ascii = false;  ///< .vtk as ASCII text instead of binary
  bool json = false;
  /// Every hex needs a scaled Jacobian at least this large; the default only excludes
  /// inverted and (numerically) degenerate hexes.
  double minQuality = 1e-6;
  /// --block-structured LAYOUT_TARGET (a number or "coarsest"; empty: off) and --layout-out.
  std::string blockStructured, layoutOut;
};

Json qualityJson(const hex::HexQuality& q) {
  return {{"min_scaled_jacobian", q.minScaledJacobian},
          {"mean_scaled_jacobian", q.meanScaledJacobian},
          {"non_positive", q.nonPositive},
          {"below_0.3", q.below(0.3)}};
}

Json certificateJson(const hex::MeshJacobianCertificate& c) {
  return {{"certified", c.certified},
          {"uncertified", c.uncertified},
          {"negative", c.negative},
          {"subdivided", c.subdivided},
          {"max_depth", c.maxDepth}};
}

Json pointJson(const core::Vec3d& p) {
  return Json::array({p[0], p[1], p[2]});
}

/// Distances relative to the input's bounding-box diagonal; the worst samples in object units.
Json surfaceDistanceJson(const hex::SurfaceDistance& d) {
  return {{"in_to_out", d.relative(d.inToOut.max)},
          {"out_to_in", d.relative(d.outToIn.max)},
          {"hausdorff", d.relative(d.hausdorff())},
          {"mean", d.relative(d.mean())},
          {"in_to_out_mean", d.relative(d.inToOut.mean)},
          {"out_to_in_mean", d.relative(d.outToIn.mean)},
          {"relative_to", "bbox diagonal"},
          {"diagonal", d.diagonal},
          {"worst_in_to_out",
           {{"at", pointJson(d.inToOut.worst)}, {"nearest", pointJson(d.inToOut.worstTarget)}}},
          {"worst_out_to_in",
           {{"at", pointJson(d.outToIn.worst)}, {"nearest", pointJson(d.outToIn.worstTarget)}}},
          {"input_triangles", d.inputTriangles},
          {"output_quads", d.outputQuads},
          {"samples", d.inToOut.samples + d.outToIn.samples}};
}

ExitCode runHexMesh(const HexMeshCliOptions& o) {
  if (!o.blockStructured.empty()) {
    return runBlockStructured({&o, o.blockStructured, o.output, o.layoutOut, o.improve, o.maxSweeps,
                               o.allowInvalid, o.json, o.minQuality, o.ascii});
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
  pipeline::HexMeshOptions options;
  options.quantize = toQuantizeOptions(o, quant::kHexMeshBytesPerHex, "hex meshing");
  const pipeline::Prepared p =
      pipeline::prepare(std::filesystem::path(o.input), toPrepareOptions(o));
  const double prepareSeconds = watch.seconds();

  options.improve = o.improve;
  options.improveOptions.maxSweeps = o.maxSweeps;
  options.improveOptions.maxIterations = o.maxIterations;
  options.improveOptions.method =
      o.untangler == "local" ? hex::UntangleMethod::kLocal : hex::UntangleMethod::kGlobal;
  options.minQuality = o.minQuality;
  options.fitSurface = o.fitSurface;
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
    watch = core::Stopwatch();
    io::writeHexMesh(placed.mesh, o.output, *format, {{"scaled_jacobian", quality.scaledJacobian}});
    writeSeconds = watch.seconds();
    written = true;
  }

  if (o.json) {
    Json j;
    j["file"] = o.input;
    addPrepareJson(j, p.report);
    j["output"] = written ? Json(o.output) : Json(nullptr);
    j["mode"] = o.mode;
    j["objective_kind"] = o.objective;
    j["target"] = r.target;
    j["solver"] = r.solver;
    j["solver_status"] = r.solverStatus;
    j["objective"] = r.objective;
    j["d_feature"] = r.featureDistortion;
    j["d_arc"] = r.arcDistortion;
    j["lazy_iterations"] = r.lazyIterations;
    j["constraints"] = r.constraints;
    j["arcs"] = r.q.size();
    j["zero_arcs"] = r.zeroArcs;
    j["hexes"] = placed.mesh.numHexes();
    j["vertices"] = placed.mesh.numVertices();
    j["verified"] = job.verification.ok();
    // The singularity structure of the result: hex edges by valence (interior 4 and boundary
    // 2 are regular).
    Json interior = Json::object(), boundary = Json::object();
    for (const auto& [valence, n] : job.verification.interiorValence)
      interior[std::to_string(valence)] = n;
    for (const auto& [valence, n] : job.verification.boundaryValence)
      boundary[std::to_string(valence)] = n;
    j["interior_edge_valence"] = interior;
    j["boundary_edge_valence"] = boundary;
    j["placed"] = qualityJson(placedQuality);
    j["quality"] = qualityJson(quality);
    j["improve_sweeps"] = improve.sweeps;
    j["improve"] = {{"method", hex::untangleMethodName(improve.method)},
                    {"sweeps", improve.sweeps},
                    {"iterations", improve.iterations},
                    {"epsilon_updates", improve.epsilonUpdates},
                    {"hit_cap", improve.hitCap},
                    {"unrepairable", improve.unrepairable},
                    {"notes", improve.notes},
                    {"phases", improve.phases}};
    j["min_quality"] = o.minQuality;
    j["below_min_quality"] = bad;
    j["jacobian_certificate"] = certificateJson(job.certificate);
    j["surface_distance"] = surfaceDistanceJson(job.surfaceDistance);
    j["surface_fit"] = {{"enabled", o.fitSurface && o.improve},
                        {"candidates", job.surfaceFit.candidates},
                        {"moved", job.surfaceFit.moved},
                        {"rejected", job.surfaceFit.rejected},
                        {"reverted", job.surfaceFit.reverted}};
    j["valid"] = valid;
    j["seconds"] = {{"prepare", prepareSeconds},      {"quantize", quantizeSeconds},
                    {"place", placeSeconds},          {"improve", improve.seconds},
                    {"surface_fit", job.seconds.fit}, {"certify", job.seconds.certify},
                    {"surface", job.seconds.surface}, {"write", writeSeconds},
                    {"total", total.seconds()}};
    j["peak_memory_bytes"] = core::peakMemoryBytes();
    printJson(j);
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
    if (o.improve) {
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
    const hex::MeshJacobianCertificate& cert = job.certificate;
    std::cout << fmt::format(
        "certificate    det J > 0 on the whole hex: {} certified, {} uncertified, {} negative "
        "({} subdivided)\n",
        cert.certified, cert.uncertified, cert.negative, cert.subdivided);
    if (o.improve && o.fitSurface)
      std::cout << fmt::format(
          "surface fit    {} boundary vertex(es) moved onto input vertices ({} input vertices "
          "off the mesh, {} moves refused){}\n",
          job.surfaceFit.moved, job.surfaceFit.candidates, job.surfaceFit.rejected,
          job.surfaceFit.reverted ? "; undone: the re-optimised mesh was worse" : "");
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
                        o.minQuality, quality.minScaledJacobian);
    if (job.certificateRequired && !cert.allCertified())
      why += fmt::format(
          "{}{} hex(es) have det J ≤ 0 somewhere in the hex and {} could not be "
          "certified positive",
          why.empty() ? "" : "; ", cert.negative, cert.uncertified);
    std::cerr << fmt::format("flexhex: after {}, {}; {}", o.improve ? "untangling" : "placement",
                             why,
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
  cmd->add_option("-o,--output", o->output,
                  "output hex mesh: .vtk (legacy VTK, binary; ParaView), .vtu (VTK XML), .mesh "
                  "(HexaLab), .msh (Gmsh 4.1)")
      ->required();
  cmd->add_flag("!--no-improve", o->improve, "write the initial placement, not untangled");
  cmd->add_flag("!--no-surface-fit", o->fitSurface,
                "skip pulling boundary vertices onto input vertices the mesh's boundary misses");
  cmd->add_option("--untangler", o->untangler,
                  "global (L-BFGS over the whole mesh, then quality phases) or local "
                  "(Gauss–Seidel around poor hexes)")
      ->check(CLI::IsMember({"global", "local"}));
  cmd->add_option("--max-sweeps", o->maxSweeps, "local untangler: sweeps at most")
      ->check(nonNegativeNumber());
  cmd->add_option("--max-iterations", o->maxIterations,
                  "global untangler: L-BFGS iterations at most, all phases")
      ->check(nonNegativeNumber());
  cmd->add_flag("--allow-invalid", o->allowInvalid,
                "write the mesh even if hexes are inverted (exit code 5 all the same)");
  cmd->add_option("--min-quality", o->minQuality,
                  "smallest acceptable scaled Jacobian of a hex (default 1e-6: not inverted, not "
                  "degenerate); above 0, every hex must also be certified positive inside")
      ->check(finiteNumber(-1, 1));
  cmd->add_flag("--ascii", o->ascii, "write .vtk as ASCII text (binary by default)");
  cmd->add_flag("--json", o->json, "print one JSON object");
  auto* blocks =
      cmd->add_option("--block-structured", o->blockStructured,
                      "block-structured mesh: quantize at this layout target (a number, or "
                      "'coarsest'), then refine every layout hex to reach --target N")
          ->check(targetValue());
  cmd->add_option("--layout-out", o->layoutOut,
                  "with --block-structured: also write the layout itself as a hex mesh")
      ->needs(blocks);
  cmd->callback([o, &selected] { selected = [o] { return runHexMesh(*o); }; });
}

}  // namespace flexhex::cli

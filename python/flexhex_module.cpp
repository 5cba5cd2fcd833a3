// Python bindings (pybind11): the whole job, the analysis and the example generator, with the
// library's own reports as dicts and the mesh as NumPy arrays. Every default is read from the
// library's options structs, so Python, the CLI and C++ callers agree.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "flexhex/flexhex.hpp"

namespace py = pybind11;

namespace flexhex::python {
namespace {

using pipeline::Json;

/// A JSON report as Python objects (dict, list, int, float, str, bool, None), keys in order.
py::object toPython(const Json& j) {
  switch (j.type()) {
    case Json::value_t::null:
      return py::none();
    case Json::value_t::boolean:
      return py::bool_(j.get<bool>());
    case Json::value_t::number_integer:
      return py::int_(j.get<std::int64_t>());
    case Json::value_t::number_unsigned:
      return py::int_(j.get<std::uint64_t>());
    case Json::value_t::number_float:
      return py::float_(j.get<double>());
    case Json::value_t::string:
      return py::str(j.get_ref<const std::string&>());
    case Json::value_t::array: {
      py::list list;
      for (const Json& e : j) list.append(toPython(e));
      return py::object(std::move(list));
    }
    case Json::value_t::object: {
      py::dict dict;
      for (const auto& [key, value] : j.items()) dict[py::str(key)] = toPython(value);
      return py::object(std::move(dict));
    }
    default:  // binary, discarded: never in a report
      return py::none();
  }
}

/// The job's result as Python sees it: NumPy arrays plus the report.
struct PyHexMesh {
  py::array_t<double> vertices;     ///< N×3
  py::array_t<std::int64_t> hexes;  ///< M×8, VTK corner order (as the .vtk writer)
  py::array_t<double> quality;      ///< M: scaled Jacobian (min over corners and centre)
  py::array_t<std::int32_t> block;  ///< M: the T-mesh block of every hex (cell data `tag`)
  py::dict report;
  bool valid = false;
};

/// The arrays of a placed mesh; `block` per hex (empty: -1), `valid` as the job decided.
PyHexMesh toPython(const mesh::HexMesh& m, const std::vector<double>& quality,
                   const std::vector<std::int32_t>& block, bool valid, const Json& report) {
  const auto nv = static_cast<py::ssize_t>(m.numVertices());
  const auto nh = static_cast<py::ssize_t>(m.numHexes());
  PyHexMesh r;
  r.vertices = py::array_t<double>({nv, py::ssize_t{3}});
  auto v = r.vertices.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < nv; ++i)
    for (py::ssize_t a = 0; a < 3; ++a)
      v(i, a) = m.positions[static_cast<std::size_t>(i)].c[static_cast<std::size_t>(a)];
  r.hexes = py::array_t<std::int64_t>({nh, py::ssize_t{8}});
  auto h = r.hexes.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < nh; ++i)
    for (py::ssize_t c = 0; c < 8; ++c)
      h(i, c) = m.hexes[static_cast<std::size_t>(i)][static_cast<std::size_t>(c)];
  r.quality = py::array_t<double>(nh);
  auto q = r.quality.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < nh; ++i) q(i) = quality[static_cast<std::size_t>(i)];
  r.block = py::array_t<std::int32_t>(nh);
  auto b = r.block.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < nh; ++i)
    b(i) = block.empty() ? -1 : block[static_cast<std::size_t>(i)];
  r.report = toPython(report);
  r.valid = valid;
  return r;
}

[[noreturn]] void invalidArgument(const std::string& message) {
  throw core::Error(core::ErrorCode::kInvalidArgument, message);
}

struct HexMeshArgs {
  std::string input;
  std::optional<double> target;
  std::string mode, objective, solver, untangler;
  bool coarsest = false;
  double maxHexes = 0, timeLimit = 0, minQuality = 0;
  std::pair<int, int> indexBounds;
  bool vertexRule = true, geometryRules = true, improve = true, retrace = false, sanitize = true;
  int maxSweeps = 0, maxIterations = 0;
  int relax = 0, clusterBranches = -1;
  bool arcCandidate = true;
  std::optional<std::string> output;
  bool allowInvalid = false;
  /// block_structured: the layout's target (a number) or "coarsest"; none: a plain hex mesh.
  std::optional<std::string> blockStructured;
  std::optional<std::string> layoutOutput;
  double tolerance = -1;
  int layoutRetries = 0;                  ///< block_structured's fallback ladder (layout_retries)
  std::string layoutRules = "refinable";  ///< block_structured's layout rules (layout_rules)
  int layoutCuts = 0;                     ///< block_structured's cut rungs (layout_cuts)
  bool stricterModes = true;              ///< block_structured's stricter-mode rungs
  int meshabilityRetries = 6;             ///< meshability_retries (--meshability-retries)
};

pipeline::HexMeshOptions toOptions(const HexMeshArgs& a) {
  pipeline::HexMeshOptions options;
  quant::QuantizeOptions& qo = options.quantize;
  if (!a.target && !a.coarsest) invalidArgument("hexmesh: give a target or coarsest=True");
  if (a.target && a.coarsest)
    invalidArgument("hexmesh: target and coarsest=True exclude each other");
  qo.targetHexes = a.coarsest ? 1.0 : *a.target;
  qo.coarsest = a.coarsest;
  const auto mode = quant::parseSingularityMode(a.mode);
  if (!mode) invalidArgument("mode '" + a.mode + "': use fixed, flexible or padded");
  qo.mode = *mode;
  const auto objective = quant::parseObjective(a.objective);
  if (!objective) invalidArgument("objective '" + a.objective + "': use arc or feature");
  qo.objective = *objective;
  const auto solver = quant::parseSolver(a.solver);
  if (!solver) invalidArgument("solver '" + a.solver + "': use auto, isp, exact or brute");
  qo.solver = *solver;
  qo.timeLimitSeconds = a.timeLimit;
  qo.indexLow = a.indexBounds.first;
  qo.indexHigh = a.indexBounds.second;
  qo.vertexRule = a.vertexRule;
  qo.geometryRules = a.geometryRules;
  qo.relaxTrials = a.relax;
  qo.clusterBranches = a.clusterBranches;
  qo.arcCandidate = a.arcCandidate;
  qo.maxHexes = a.maxHexes;
  // As the CLI: the target is refused before the input is read if it exceeds maxHexes or the
  // memory the whole job would need.
  quant::checkTarget(qo.targetHexes, qo.maxHexes, quant::kHexMeshBytesPerHex,
                     core::availableMemoryBytes(), "hex meshing");
  quant::checkQuantizeOptions(qo);
  options.improve = a.improve;
  if (a.untangler == "global")
    options.improveOptions.method = hex::UntangleMethod::kGlobal;
  else if (a.untangler == "local")
    options.improveOptions.method = hex::UntangleMethod::kLocal;
  else
    invalidArgument("untangler '" + a.untangler + "': use global or local");
  if (a.maxSweeps < 0 || a.maxIterations < 0)
    invalidArgument("max_sweeps and max_iterations must be non-negative");
  options.improveOptions.maxSweeps = a.maxSweeps;
  options.improveOptions.maxIterations = a.maxIterations;
  if (!std::isfinite(a.minQuality) || a.minQuality < -1 || a.minQuality > 1)
    invalidArgument("min_quality must lie in [-1, 1]");
  options.minQuality = a.minQuality;
  if (a.meshabilityRetries < 0) invalidArgument("meshability_retries must be non-negative");
  options.meshabilityRetries = a.meshabilityRetries;
  return options;
}

std::optional<io::HexMeshFormat> outputFormat(const std::optional<std::string>& path) {
  if (!path) return std::nullopt;
  std::optional<io::HexMeshFormat> format = io::hexMeshFormatFromPath(*path);
  if (!format)
    invalidArgument("unknown output format for '" + *path + "' (use .vtk, .vtu, .mesh or .msh)");
  return format;
}

pipeline::PrepareOptions prepareOptions(const HexMeshArgs& a) {
  pipeline::PrepareOptions po;
  po.retrace = a.retrace;
  po.sanitize = a.sanitize;
  if (!std::isfinite(a.tolerance)) invalidArgument("tolerance must be a finite number");
  if (a.tolerance >= 0) po.sanitizeOptions.residualTolerance = a.tolerance;
  return po;
}

PyHexMesh hexmesh(const HexMeshArgs& a) {
  core::Stopwatch total;
  const pipeline::HexMeshOptions options = toOptions(a);
  const std::optional<io::HexMeshFormat> format = outputFormat(a.output);
  const pipeline::PrepareOptions po = prepareOptions(a);
  std::optional<pipeline::Prepared> prepared;
  std::optional<pipeline::HexMeshResult> job;
  bool written = false;
  double writeSeconds = 0;
  {
    // The job is pure C++ on its own data: other Python threads may run meanwhile.
    py::gil_scoped_release release;
    prepared = pipeline::prepare(std::filesystem::path(a.input), po);
    job = pipeline::makeHexMesh(*prepared, options);
    if (a.output && (job->valid() || a.allowInvalid)) {
      core::Stopwatch watch;
      io::writeHexMesh(job->mesh.mesh, *a.output, *format,
                       {{"scaled_jacobian", job->quality.scaledJacobian}});
      writeSeconds = watch.seconds();
      written = true;
    }
  }
  const Json report = pipeline::hexMeshReport(
      *prepared, options, *job,
      {a.input, written ? a.output : std::nullopt, writeSeconds, total.seconds()});
  return toPython(job->mesh.mesh, job->quality.scaledJacobian, job->mesh.mesh.hexTag, job->valid(),
                  report);
}

/// hexmesh(..., block_structured=LAYOUT): as `flexhex hexmesh --block-structured LAYOUT
/// --target N`; `block` is the layout hex of every fine hex.
PyHexMesh blockStructured(const HexMeshArgs& a) {
  core::Stopwatch total;
  if (!a.target) invalidArgument("block_structured needs the fine hex count as target");
  if (a.coarsest)
    invalidArgument(
        "block_structured: give the layout's coarsest as block_structured=\"coarsest\"");
  pipeline::BlockStructuredOptions options;
  // toOptions checks the fine target against max_hexes and the memory, as the CLI does.
  options.targetHexes = toOptions(a).quantize.targetHexes;
  HexMeshArgs layout = a;
  layout.coarsest = *a.blockStructured == "coarsest";
  if (layout.coarsest) {
    layout.target.reset();
  } else {
    double t = 0;
    try {
      std::size_t used = 0;
      t = std::stod(*a.blockStructured, &used);
      if (used != a.blockStructured->size()) throw std::invalid_argument("trailing characters");
    } catch (const std::exception&) {
      invalidArgument("block_structured '" + *a.blockStructured +
                      "': give the layout's target hex count or \"coarsest\"");
    }
    layout.target = t;
  }
  options.layout = toOptions(layout);
  if (a.layoutRetries < 0) invalidArgument("layout_retries must be >= 0");
  options.layoutRetries = a.layoutRetries;
  if (a.layoutCuts < 0) invalidArgument("layout_cuts must be >= 0");
  options.layoutCuts = a.layoutCuts;
  options.stricterModes = a.stricterModes;
  if (a.layoutRules != "refinable" && a.layoutRules != "chord")
    invalidArgument("layout_rules '" + a.layoutRules + "': give \"refinable\" or \"chord\"");
  options.refinableLayout = a.layoutRules == "refinable";
  const std::optional<io::HexMeshFormat> format = outputFormat(a.output);
  const std::optional<io::HexMeshFormat> layoutFormat = outputFormat(a.layoutOutput);
  const pipeline::PrepareOptions po = prepareOptions(a);
  std::optional<pipeline::Prepared> prepared;
  std::optional<pipeline::BlockStructuredResult> job;
  pipeline::BlockStructuredReportContext context;
  context.input = a.input;
  context.layoutCoarsest = layout.coarsest;
  std::vector<std::int32_t> block;
  {
    py::gil_scoped_release release;
    core::Stopwatch watch;
    prepared = pipeline::prepare(std::filesystem::path(a.input), po);
    context.prepareSeconds = watch.seconds();
    job = pipeline::makeBlockStructuredMesh(*prepared, options);
    block.reserve(job->block.size());
    for (hex::HexId b : job->block) block.push_back(static_cast<std::int32_t>(b.index()));
    watch.restart();
    if (a.output && (job->valid() || a.allowInvalid)) {
      io::writeHexMesh(job->mesh.mesh, *a.output, *format, pipeline::fineCellData(*job));
      context.output = a.output;
    }
    if (a.layoutOutput && (job->layoutValid() || a.allowInvalid)) {
      io::writeHexMesh(job->layout.mesh.mesh, *a.layoutOutput, *layoutFormat,
                       pipeline::layoutCellData(*job));
      context.layoutOutput = a.layoutOutput;
    }
    context.writeSeconds = watch.seconds();
  }
  context.totalSeconds = total.seconds();
  const Json report = pipeline::blockStructuredReport(*prepared, options, *job, context);
  return toPython(job->mesh.mesh, job->quality.scaledJacobian, block, job->valid(), report);
}

py::dict sanitizeMap(const std::string& input, const std::string& output, double maxResidual,
                     double maxDeviation, double tolerance, double snapTolerance) {
  sanitize::SanitizeOptions o;
  if (!std::isfinite(maxResidual) || maxResidual < 0)
    invalidArgument("max_residual must be a non-negative number");
  if (!std::isfinite(maxDeviation) || maxDeviation < 0)
    invalidArgument("max_deviation must be a non-negative number");
  if (!std::isfinite(tolerance)) invalidArgument("tolerance must be a finite number");
  if (!std::isfinite(snapTolerance) || snapTolerance < 0)
    invalidArgument("snap_tolerance must be a non-negative number");
  o.coincidentTolerance = o.roundTolerance = snapTolerance;
  o.maxRelativeResidual = maxResidual;
  o.maxAlignmentDeviation = maxDeviation;
  if (tolerance >= 0) o.residualTolerance = tolerance;
  std::optional<pipeline::SanitizeFileResult> r;
  {
    py::gil_scoped_release release;
    r = pipeline::sanitizeFile(input, output, o);
  }
  return toPython(pipeline::sanitizeReport(*r, input, output));
}

py::dict traceMap(const std::string& input, const std::string& output, bool sanitize,
                  double tolerance) {
  HexMeshArgs a;
  a.sanitize = sanitize;
  a.tolerance = tolerance;
  const pipeline::PrepareOptions po = prepareOptions(a);
  std::optional<pipeline::TraceFileResult> r;
  {
    py::gil_scoped_release release;
    r = pipeline::traceFile(input, output, po);
  }
  return toPython(pipeline::traceReport(*r, input, output));
}

py::dict info(const std::string& input, double tolerance) {
  core::Stopwatch total;
  std::optional<pipeline::MapInfo> described;
  {
    py::gil_scoped_release release;
    described = pipeline::describeMap(input, {tolerance, {}});
  }
  return toPython(pipeline::infoReport(*described, input, total.seconds()));
}

void generatePrism(const std::string& output, int valence, int side, int height, int subdivision,
                   bool walls, bool features) {
  py::gil_scoped_release release;
  generate::PrismOptions o;
  o.valence = valence;
  o.side = side;
  o.height = height;
  o.subdivision = subdivision;
  o.withWalls = walls;
  o.withFeatures = features;
  io::writeHexex(generate::singularPrism(o), output);
}

void generateBox(const std::string& output, std::array<int, 3> size, bool walls, bool features) {
  py::gil_scoped_release release;
  generate::BoxOptions o;
  o.nx = size[0];
  o.ny = size[1];
  o.nz = size[2];
  o.withWalls = walls;
  o.withFeatures = features;
  io::writeHexex(generate::box(o), output);
}

}  // namespace
}  // namespace flexhex::python

PYBIND11_MODULE(flexhex, m) {
  using namespace flexhex;
  using namespace flexhex::python;
  m.doc() =
      "FlexHex: hex meshes from seamless volumetric parametrizations (.hexex), with flexible "
      "singularities (Brückler & Campen 2026).";

  py::enum_<core::ErrorCode>(m, "ErrorCode", "What kind of problem a flexhex.Error reports")
      .value("INVALID_ARGUMENT", core::ErrorCode::kInvalidArgument)
      .value("IO", core::ErrorCode::kIo)
      .value("PARSE", core::ErrorCode::kParse)
      .value("INVALID_INPUT", core::ErrorCode::kInvalidInput)
      .value("NOT_SEAMLESS", core::ErrorCode::kNotSeamless)
      .value("NOT_ALIGNED", core::ErrorCode::kNotAligned)
      .value("INVALID_STRUCTURE", core::ErrorCode::kInvalidStructure)
      .value("UNSUPPORTED", core::ErrorCode::kUnsupported)
      .value("INTERNAL", core::ErrorCode::kInternal);

  // flexhex.Error(RuntimeError): str() is the library's full message (with file:line);
  // attributes code (ErrorCode), message (without the location), file and line.
  static py::exception<core::Error> error(m, "Error", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const core::Error& e) {
      // Called as a type: an instance to carry the attributes (py::exception::operator() only
      // sets the error).
      py::object instance = py::reinterpret_borrow<py::object>(error.ptr())(e.what());
      instance.attr("code") = py::cast(e.code());
      instance.attr("message") = e.message();
      instance.attr("file") = e.where().file;
      instance.attr("line") = e.where().line;
      PyErr_SetObject(error.ptr(), instance.ptr());
    }
  });

  py::class_<PyHexMesh>(m, "HexMesh", "A hex mesh made by flexhex.hexmesh")
      .def_readonly("vertices", &PyHexMesh::vertices, "N×3 float64 vertex positions")
      .def_readonly("hexes", &PyHexMesh::hexes,
                    "M×8 int64 vertex indices per hex, VTK_HEXAHEDRON corner order")
      .def_readonly("quality", &PyHexMesh::quality,
                    "M float64: scaled Jacobian per hex (minimum over corners and centre)")
      .def_readonly("block", &PyHexMesh::block, "M int32: the T-mesh block of every hex")
      .def_readonly("report", &PyHexMesh::report,
                    "the job's report, the dict `flexhex hexmesh --json` prints")
      .def_readonly("valid", &PyHexMesh::valid,
                    "no hex below min_quality and (min_quality > 0) every hex certified positive")
      .def("__repr__", [](const PyHexMesh& h) {
        return "<flexhex.HexMesh " + std::to_string(h.hexes.shape(0)) + " hexes, " +
               std::to_string(h.vertices.shape(0)) + " vertices" + (h.valid ? "" : ", INVALID") +
               ">";
      });

  const quant::QuantizeOptions qd;
  const hex::ImproveOptions id;
  const pipeline::HexMeshOptions hd;
  m.def(
      "hexmesh",
      [](const std::string& path, std::optional<double> target, const std::string& mode,
         const std::string& objective, const std::string& solver, bool coarsest, double maxHexes,
         double timeLimit, std::pair<int, int> indexBounds, bool vertexRule, bool geometryRules,
         int relax, int clusterBranches, bool arcCandidate, bool improve,
         const std::string& untangler, int maxSweeps, int maxIterations, double minQuality,
         std::optional<std::string> output, bool allowInvalid, bool retrace, bool sanitize,
         const py::object& blockStructuredLayout, std::optional<std::string> layoutOutput,
         double tolerance, int layoutRetries, const std::string& layoutRules, int layoutCuts,
         bool stricterModes, int meshabilityRetries) {
        HexMeshArgs a{.input = path,
                      .target = target,
                      .mode = mode,
                      .objective = objective,
                      .solver = solver,
                      .untangler = untangler,
                      .coarsest = coarsest,
                      .maxHexes = maxHexes,
                      .timeLimit = timeLimit,
                      .minQuality = minQuality,
                      .indexBounds = indexBounds,
                      .vertexRule = vertexRule,
                      .geometryRules = geometryRules,
                      .improve = improve,
                      .retrace = retrace,
                      .sanitize = sanitize,
                      .maxSweeps = maxSweeps,
                      .maxIterations = maxIterations,
                      .relax = relax,
                      .clusterBranches = clusterBranches,
                      .arcCandidate = arcCandidate,
                      .output = std::move(output),
                      .allowInvalid = allowInvalid,
                      .blockStructured = std::nullopt,
                      .layoutOutput = std::move(layoutOutput),
                      .tolerance = tolerance,
                      .layoutRetries = layoutRetries,
                      .layoutRules = layoutRules,
                      .layoutCuts = layoutCuts,
                      .stricterModes = stricterModes,
                      .meshabilityRetries = meshabilityRetries};
        if (blockStructuredLayout.is_none()) {
          if (a.layoutOutput) invalidArgument("layout_output needs block_structured");
          return hexmesh(a);
        }
        a.blockStructured = py::str(blockStructuredLayout).cast<std::string>();
        return blockStructured(a);
      },
      py::arg("path"), py::arg("target") = py::none(),
      py::arg("mode") = std::string(quant::toString(qd.mode)), py::kw_only(),
      py::arg("objective") = std::string(quant::toString(qd.objective)),
      py::arg("solver") = std::string(quant::toString(qd.solver)), py::arg("coarsest") = false,
      py::arg("max_hexes") = qd.maxHexes, py::arg("time_limit") = qd.timeLimitSeconds,
      py::arg("index_bounds") = std::pair<int, int>{qd.indexLow, qd.indexHigh},
      py::arg("vertex_rule") = qd.vertexRule, py::arg("geometry_rules") = qd.geometryRules,
      py::arg("relax") = qd.relaxTrials, py::arg("cluster_branches") = qd.clusterBranches,
      py::arg("arc_candidate") = qd.arcCandidate, py::arg("improve") = hd.improve,
      py::arg("untangler") = hex::untangleMethodName(id.method),
      py::arg("max_sweeps") = id.maxSweeps, py::arg("max_iterations") = id.maxIterations,
      py::arg("min_quality") = hd.minQuality, py::arg("output") = py::none(),
      py::arg("allow_invalid") = false, py::arg("retrace") = false, py::arg("sanitize") = true,
      py::arg("block_structured") = py::none(), py::arg("layout_output") = py::none(),
      py::arg("tolerance") = -1.0,
      py::arg("layout_retries") = pipeline::BlockStructuredOptions{}.layoutRetries,
      py::arg("layout_rules") = pipeline::BlockStructuredOptions{}.refinableLayout
                                    ? std::string("refinable")
                                    : std::string("chord"),
      py::arg("layout_cuts") = pipeline::BlockStructuredOptions{}.layoutCuts,
      py::arg("stricter_modes") = pipeline::BlockStructuredOptions{}.stricterModes,
      py::arg("meshability_retries") = hd.meshabilityRetries,
      R"doc(The whole job on a .hexex map: prepare (read, sanitize, trace walls if it has none,
T-mesh), quantize for `target` hexes (or coarsest=True) in `mode` ("fixed", "flexible",
"padded"), verify, place, untangle, measure and certify. Returns a HexMesh (vertices, hexes,
quality, block as NumPy arrays; report as a dict; valid). An invalid mesh is returned with
valid False (report["valid"]); `output` (.vtk, .vtu, .mesh, .msh) is written only if the mesh
is valid or allow_invalid. block_structured=LAYOUT (a hex count or "coarsest"): the
block-structured mesh of `flexhex hexmesh --block-structured LAYOUT --target N` — `block` is
then the layout hex of every hex, the report has layout_blocks, and layout_output writes the
layout; a refused mesh is retried at the same layout target first (padded mode if
stricter_modes, then at most layout_cuts meshability cuts, then fixed mode; as --layout-cuts
and --no-stricter-modes), then with the layout target x10 at most layout_retries times
(report["layout_attempts"], as --layout-retries); layout_rules "refinable" (default) or
"chord" as --layout-rules. meshability_retries: a refused mesh whose refused hexes sit on
collapsed arcs is quantized again with cuts at most this many times (report
["meshability_retries"], as --meshability-retries). tolerance >= 0: seam residuals up to it are rounding (as --tolerance). Raises
flexhex.Error for bad input or options.)doc");

  m.def("info", &info, py::arg("path"), py::arg("tolerance") = -1.0,
        R"doc(Reads and analyses a .hexex map; returns the dict `flexhex info --json` prints
(tets, vertices, singular_edges, features, aligned, ...). tolerance < 0: exact transitions.
Raises flexhex.Error.)doc");

  const sanitize::SanitizeOptions sd;
  m.def("sanitize", &sanitizeMap, py::arg("path"), py::arg("output"), py::kw_only(),
        py::arg("max_residual") = sd.maxRelativeResidual,
        py::arg("max_deviation") = sd.maxAlignmentDeviation, py::arg("tolerance") = -1.0,
        py::arg("snap_tolerance") = sd.coincidentTolerance,
        R"doc(Makes an approximately seamless map exactly seamless and aligned and writes it to
`output` (.hexex), as `flexhex sanitize`; an exact map is written unchanged. Returns the dict
`flexhex sanitize --json` prints (sanitized, residual_before, faces_snapped, ...). Raises
flexhex.Error (code NOT_SEAMLESS / NOT_ALIGNED) if the map is too far from seamless; then
nothing is written.)doc");
  m.def("trace", &traceMap, py::arg("path"), py::arg("output"), py::kw_only(),
        py::arg("sanitize") = true, py::arg("tolerance") = -1.0,
        R"doc(Traces the motorcycle complex from scratch (the file's walls are ignored; an inexact
map is sanitized first unless sanitize=False) and writes the refined map with walls and
features to `output` (.hexex), as `flexhex trace`. Returns the dict `flexhex trace --json`
prints (refined_tets, wall_facets, blocks, ...).)doc");

  const generate::PrismOptions pd;
  m.def("generate_prism", &generatePrism, py::arg("path"), py::arg("valence") = pd.valence,
        py::kw_only(), py::arg("side") = pd.side, py::arg("height") = pd.height,
        py::arg("subdivision") = pd.subdivision, py::arg("walls") = true,
        py::arg("features") = true,
        R"doc(Writes an exact seamless map of k = valence quadrant sectors around one interior
singular edge chain (valence 3..6) to `path` (.hexex), as `flexhex generate prism`.)doc");
  m.def("generate_box", &generateBox, py::arg("path"),
        py::arg("size") = std::array<int, 3>{1, 1, 1}, py::kw_only(), py::arg("walls") = true,
        py::arg("features") = true,
        R"doc(Writes the identity map of an nx×ny×nz box to `path` (.hexex).)doc");

  m.attr("__version__") = FLEXHEX_VERSION;
}

// flexhex bench LIST... [--modes ...] [--targets ...] [--solver S] [--time-limit S] [--hexmesh]
//               [--tolerance EPS] [--shard I/N] -o OUT.csv
// flexhex bench --merge A.csv B.csv ... -o ALL.csv
//
// Runs `flexhex quantize --json` (or `hexmesh --json`) once per input × mode × objective × target
// (the grid; --shard: one slice of it, bench_shards.hpp) in a child process (so that a crash or
// timeout costs one row, and the peak memory is per run), and writes one CSV row per run.
#include <fmt/format.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "bench_shards.hpp"
#include "cli_common.hpp"
#include "flexhex/core/stopwatch.hpp"
#include "flexhex/io/text_file.hpp"
#include "flexhex/quant/quantize_limits.hpp"
#include "option_checks.hpp"

namespace flexhex::cli {
namespace {

namespace fs = std::filesystem;

struct BenchOptions {
  std::vector<std::string> lists;
  std::vector<std::string> modes{std::string(quant::toString(quant::QuantizeOptions{}.mode))};
  std::vector<std::string> targets{"1"};
  std::string solver = std::string(quant::toString(quant::QuantizeOptions{}.solver));
  std::vector<std::string> objectives{
      std::string(quant::toString(quant::QuantizeOptions{}.objective))};
  double timeLimit = quant::QuantizeOptions{}.timeLimitSeconds;
  double maxHexes = quant::QuantizeOptions{}.maxHexes;
  int relaxTrials = quant::QuantizeOptions{}.relaxTrials;
  int clusterBranches = quant::QuantizeOptions{}.clusterBranches;
  bool verify = true;
  bool hexmesh = false;            ///< run `hexmesh` (the whole job) instead of `quantize`
  double tolerance = -1;           ///< --tolerance, passed on (negative: not given)
  std::string csv;                 ///< -o/--output
  bool quiet = false;              ///< no per-run line on stderr
  std::string shard;               ///< "I/N" or "slurm" (bench_shards.hpp); empty: the whole grid
  std::vector<std::string> merge;  ///< CSVs to merge instead of running
};

/// Inputs from a list argument: a .hexex file, a directory (its .hexex files, recursively),
/// an index.tsv (first column, relative to its folder) or a text file with one path per line.
std::vector<fs::path> expandList(const std::string& arg) {
  const fs::path p(arg);
  std::vector<fs::path> out;
  if (fs::is_directory(p)) {
    for (const auto& e : fs::recursive_directory_iterator(p))
      if (e.path().extension() == ".hexex") out.push_back(e.path());
    std::sort(out.begin(), out.end());
    return out;
  }
  if (p.extension() == ".hexex") return {p};
  std::ifstream in(p);
  if (!in) throw core::Error(core::ErrorCode::kIo, "cannot open list", {arg, 0});
  const bool tsv = p.extension() == ".tsv";
  std::string line;
  bool first = true;
  while (std::getline(in, line)) {
    if (tsv && first) {
      first = false;
      continue;  // header
    }
    if (line.empty() || line[0] == '#') continue;
    std::string entry = tsv ? line.substr(0, line.find('\t')) : line;
    fs::path e(entry);
    out.push_back(e.is_absolute() ? e : p.parent_path() / e);
  }
  return out;
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

struct RunOutcome {
  int exitCode = -1;
  std::string stdoutText, stderrText;
  double seconds = 0, cpuSeconds = 0;  ///< wall; user + system of the child
  long peakKiB = 0;
  bool timedOut = false;
};

/// Runs argv as a child process with a wall-clock limit, capturing output.
RunOutcome runChild(const std::vector<std::string>& argv, double limitSeconds) {
  RunOutcome r;
  const fs::path dir = fs::temp_directory_path();
  const std::string tag = std::to_string(::getpid());
  const fs::path outPath = dir / ("flexhex-bench-" + tag + ".out"),
                 errPath = dir / ("flexhex-bench-" + tag + ".err");
  core::Stopwatch watch;
  const pid_t pid = ::fork();
  if (pid < 0) throw core::Error(core::ErrorCode::kInternal, "fork failed");
  if (pid == 0) {
    if (!std::freopen(outPath.c_str(), "w", stdout) || !std::freopen(errPath.c_str(), "w", stderr))
      _exit(127);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execv(args[0], args.data());
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  while (true) {
    const pid_t done = ::wait4(pid, &status, WNOHANG, &usage);
    if (done == pid) break;
    if (watch.seconds() > limitSeconds) {
      ::kill(pid, SIGKILL);
      ::wait4(pid, &status, 0, &usage);
      r.timedOut = true;
      break;
    }
    ::usleep(20000);
  }
  r.seconds = watch.seconds();
  r.peakKiB = usage.ru_maxrss;
  r.cpuSeconds = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                 1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  r.exitCode =
      WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  auto slurp = [](const fs::path& f) {
    std::ifstream in(f);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  r.stdoutText = slurp(outPath);
  r.stderrText = slurp(errPath);
  fs::remove(outPath);
  fs::remove(errPath);
  return r;
}

/// One row of the grid: input × mode × objective × target, nested in that order.
struct GridRow {
  fs::path input;
  std::string mode, objective, target;
};

/// The CSV columns: name and value from a run's JSON (`field`: a top-level key; `nested`: a key
/// of an object; `stage`: a stage's seconds, from `seconds` (hexmesh) or `seconds_detail`
/// (quantize)). The timing columns are seconds, peak_memory_mb and *_seconds; surface_hausdorff
/// and surface_mean (hexmesh) are fractions of the input's bounding-box diagonal.
struct RunJson {
  const Json& j;
  [[nodiscard]] std::string field(const char* key) const {
    if (!j.is_object() || !j.contains(key) || j[key].is_null()) return "";
    return j[key].is_string() ? j[key].get<std::string>() : j[key].dump();
  }
  [[nodiscard]] std::string nested(const char* outer, const char* key) const {
    if (!j.is_object() || !j.contains(outer) || !j[outer].is_object() || !j[outer].contains(key))
      return "";
    return j[outer][key].dump();
  }
  [[nodiscard]] std::string stage(const char* key) const {
    if (!j.is_object() || !j.contains("seconds")) return "";
    if (j["seconds"].is_object()) return nested("seconds", key);
    // quantize: `seconds` is the quantization itself, the rest in seconds_detail.
    if (std::string_view(key) == "quantize") return j["seconds"].dump();
    return nested("seconds_detail", key);
  }
};

/// hexmesh: how many meshability retries ran (empty for quantize rows).
std::string meshabilityRuns(const Json& j) {
  if (!j.is_object() || !j.contains("meshability_retries")) return "";
  const Json& m = j["meshability_retries"];
  return m.contains("runs") && m["runs"].is_array() ? std::to_string(m["runs"].size()) : "";
}

constexpr const char* kCsvHeader =
    "row,grid_rows,file,mode,objective,target,hexes,objective_value,seconds,peak_memory_mb,"
    "status,solver,solver_status,lazy_iterations,constraints,zero_arcs,arcs,verified,d_feature,"
    "d_arc,placed_min_sj,placed_non_positive,min_sj,mean_sj,below_min_quality,valid_mesh,"
    "improve_seconds,certified_hexes,uncertified_hexes,negative_hexes,prepare_seconds,"
    "quantize_seconds,verify_seconds,place_seconds,certify_seconds,write_seconds,cpu_seconds,"
    "singular_curves,interior_singular_curves,input_singular_curves,arc_candidate_taken,surface_"
    "hausdorff,"
    "surface_mean,meshability_retries,meshability_kept,message\n";

ExitCode runBench(const BenchOptions& o, const std::string& self) {
  std::vector<fs::path> inputs;
  for (const std::string& l : o.lists) {
    std::vector<fs::path> more = expandList(l);
    inputs.insert(inputs.end(), more.begin(), more.end());
  }
  if (inputs.empty()) throw core::Error(core::ErrorCode::kInvalidArgument, "no inputs");
  std::vector<GridRow> grid;
  for (const fs::path& input : inputs)
    for (const std::string& mode : o.modes)
      for (const std::string& objective : o.objectives)
        for (const std::string& target : o.targets)
          grid.push_back({input, mode, objective, target});
  const BenchShard shard = o.shard.empty() ? BenchShard{} : parseBenchShard(o.shard);
  // Rows go to a temporary file beside the CSV (flushed per row, so an interrupted run leaves
  // its rows in ".NAME.tmp-*"); the CSV itself is replaced only when the run is complete.
  io::AtomicFile csvFile(o.csv);
  std::ostream& csv = csvFile.stream();
  csv << kCsvHeader;
  const std::string meshPath =
      (fs::temp_directory_path() / fmt::format("flexhex-bench-{}.vtk", ::getpid())).string();
  std::size_t failures = 0, runs = 0;
  for (std::size_t row = 0; row < grid.size(); ++row) {
    if (!shard.contains(row)) continue;
    const auto& [input, mode, objective, target] = grid[row];
    std::vector<std::string> argv{self,
                                  o.hexmesh ? "hexmesh" : "quantize",
                                  input.string(),
                                  "--json",
                                  "--quiet",
                                  "--mode",
                                  mode,
                                  "--solver",
                                  o.solver,
                                  "--objective",
                                  objective,
                                  "--time-limit",
                                  fmt::format("{}", o.timeLimit),
                                  "--max-hexes",
                                  fmt::format("{}", o.maxHexes),
                                  "--relax",
                                  fmt::format("{}", o.relaxTrials),
                                  "--cluster-branches",
                                  fmt::format("{}", o.clusterBranches)};
    if (o.tolerance >= 0) argv.insert(argv.end(), {"--tolerance", fmt::format("{}", o.tolerance)});
    if (o.hexmesh) {
      argv.insert(argv.end(), {"-o", meshPath});  // hexmesh always verifies
    } else {
      argv.push_back(o.verify ? "--verify" : "--no-verify");
    }
    if (target == "coarsest") {
      argv.push_back("--coarsest");
    } else {
      argv.push_back("--target");
      argv.push_back(target);
    }
    const RunOutcome r = runChild(argv, 2 * o.timeLimit + 60);
    ++runs;
    std::string status = "ok", message;
    Json j;
    if (r.timedOut) {
      status = "timeout";
    } else if (r.exitCode != 0 && r.exitCode != 5) {
      status = r.exitCode == static_cast<int>(ExitCode::kOutOfMemory)
                   ? std::string("out of memory")
                   : fmt::format("exit {}", r.exitCode);
      message = r.stderrText.substr(0, 300);
    } else {
      if (r.exitCode == 5) {
        status = "verification failed";
        message = r.stderrText.substr(0, 300);
      }
      try {
        j = Json::parse(r.stdoutText);
        if (r.exitCode == 5 && j.contains("valid") && !j["valid"].get<bool>())
          status = "invalid mesh";
      } catch (const std::exception&) {
        if (status == "ok") status = "bad output";
      }
    }
    if (status != "ok") ++failures;
    const RunJson v{j};
    for (char& c : message)
      if (c == '\n') c = ' ';
    csv << row << ',' << grid.size() << ',' << csvField(input.string()) << ',' << mode << ','
        << objective << ',' << target << ',' << v.field("hexes") << ',' << v.field("objective")
        << ',' << fmt::format("{:.3f}", r.seconds) << ','
        << fmt::format("{:.1f}", static_cast<double>(r.peakKiB) / 1024) << ',' << csvField(status)
        << ',' << v.field("solver") << ',' << v.field("solver_status") << ','
        << v.field("lazy_iterations") << ',' << v.field("constraints") << ','
        << v.field("zero_arcs") << ',' << v.field("arcs") << ',' << v.field("verified") << ','
        << v.field("d_feature") << ',' << v.field("d_arc") << ','
        << v.nested("placed", "min_scaled_jacobian") << ',' << v.nested("placed", "non_positive")
        << ',' << v.nested("quality", "min_scaled_jacobian") << ','
        << v.nested("quality", "mean_scaled_jacobian") << ',' << v.field("below_min_quality") << ','
        << v.field("valid") << ',' << v.nested("seconds", "improve") << ','
        << v.nested("jacobian_certificate", "certified") << ','
        << v.nested("jacobian_certificate", "uncertified") << ','
        << v.nested("jacobian_certificate", "negative") << ',' << v.stage("prepare") << ','
        << v.stage("quantize") << ',' << v.stage("verify") << ',' << v.stage("place") << ','
        << v.stage("certify") << ',' << v.stage("write") << ','
        << fmt::format("{:.3f}", r.cpuSeconds) << ',' << v.nested("singular_curves", "all") << ','
        << v.nested("singular_curves", "interior") << ',' << v.field("input_singular_curves") << ','
        << v.nested("arc_candidate", "taken") << ',' << v.nested("surface_distance", "hausdorff")
        << ',' << v.nested("surface_distance", "mean") << ',' << meshabilityRuns(v.j) << ','
        << v.nested("meshability_retries", "kept") << ',' << csvField(message) << '\n';
    csv.flush();
    if (!o.quiet)
      std::cerr << fmt::format("[row {}/{}] {} {} {} target {}: {} {} ({:.2f} s)\n", row + 1,
                               grid.size(), input.filename().string(), mode, objective, target,
                               status, v.field("hexes"), r.seconds);
  }
  csvFile.commit();
  if (o.hexmesh) fs::remove(meshPath);
  const std::string slice = o.shard.empty() ? std::string()
                                            : fmt::format(" (shard {}/{} of {} rows)", shard.index,
                                                          shard.count, grid.size());
  std::cout << fmt::format("{} runs{}, {} failed; wrote {}\n", runs, slice, failures, o.csv);
  return failures == 0 ? ExitCode::kOk : ExitCode::kValidation;
}

ExitCode runMerge(const BenchOptions& o) {
  std::vector<fs::path> inputs(o.merge.begin(), o.merge.end());
  const std::size_t rows = mergeBenchCsvs(inputs, o.csv);
  std::cout << fmt::format("merged {} rows from {} files; wrote {}\n", rows, inputs.size(), o.csv);
  return ExitCode::kOk;
}

}  // namespace

void addBenchCommand(CLI::App& app, CommandBody& selected, const std::string& self) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* cmd =
      app.add_subcommand("bench",
                         "Quantize (or mesh) many inputs × modes × targets, one CSV row per run; "
                         "--shard and --merge split the grid and join it again");
  CLI::Option* lists =
      cmd->add_option("lists", o->lists, ".hexex files, directories, index.tsv or list files");
  cmd->add_option("--modes", o->modes, "singularity modes (fixed flexible padded)")
      ->check(CLI::IsMember(quant::singularityModeNames()));
  cmd->add_option("--targets", o->targets, "target hex counts, or 'coarsest' (quantize --coarsest)")
      ->check(targetValue());
  cmd->add_option("--max-hexes", o->maxHexes, "passed on: refuse targets above this many hexes")
      ->check(finiteNumber(1, quant::kMaxHexesCeiling));
  cmd->add_option("--relax", o->relaxTrials, "passed on: drop-and-rerun trials (quantize --relax)")
      ->check(finiteNumber(0, 10000));
  cmd->add_option("--cluster-branches", o->clusterBranches,
                  "passed on: cluster branches (quantize --cluster-branches)")
      ->check(finiteNumber(-1, 10000));
  cmd->add_option("--solver", o->solver, "auto, isp, exact or brute")
      ->check(CLI::IsMember(quant::solverNames()));
  cmd->add_option("--objectives", o->objectives, "objectives: arc and/or feature")
      ->check(CLI::IsMember(quant::objectiveNames()));
  cmd->add_option("--time-limit", o->timeLimit, "seconds per run for the solver")
      ->check(positiveNumber());
  addOutputOption(cmd, o->csv, "output CSV file, one row per run", true, "--csv");
  addToleranceOption(cmd, o->tolerance, "passed on to every run");
  cmd->add_flag("-q,--quiet", o->quiet, "no line per run on stderr (runs are always quiet)");
  cmd->add_flag("!--no-verify", o->verify, "skip the independent hex-connectivity verification");
  cmd->add_flag("--hexmesh", o->hexmesh,
                "run the whole job (`hexmesh`: quantize, place, untangle) and record mesh quality");
  CLI::Option* shard = cmd->add_option(
      "--shard", o->shard,
      "run only shard I/N of the grid (rows r with r mod N = I, I 0-based), or 'slurm' (from the "
      "SLURM_ARRAY_TASK_* variables)");
  cmd->add_option("--merge", o->merge,
                  "merge bench CSVs (shards) into -o in the order of the whole grid, refusing "
                  "mismatched headers, duplicate and missing rows")
      ->excludes(lists)
      ->excludes(shard);
  cmd->callback([o, &selected, self] {
    if (o->merge.empty() && o->lists.empty())
      throw CLI::RequiredError("lists (inputs to run) or --merge CSV...");
    selected = [o, self] { return o->merge.empty() ? runBench(*o, self) : runMerge(*o); };
  });
}

}  // namespace flexhex::cli

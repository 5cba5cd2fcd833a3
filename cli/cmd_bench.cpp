// flexhex bench LIST... [--modes ...] [--targets ...] [--solver S] [--time-limit S] [--hexmesh]
//               [--tolerance EPS] -o OUT.csv
//
// Runs `flexhex quantize --json` (or `hexmesh --json`) once per input × mode × target in a child
// process (so that a crash or timeout costs one row, and the peak memory is per run), and writes
// one CSV row per run.
#include <fmt/format.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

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
  double tolerance = -1;  ///< --tolerance, passed on (negative: not given)
  bool verify = true;
  bool hexmesh = false;  ///< run `hexmesh` (the whole job) instead of `quantize`
  std::string csv;       ///< -o/--output
  bool quiet = false;    ///< no per-run line on stderr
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
  double seconds = 0;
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

ExitCode runBench(const BenchOptions& o, const std::string& self) {
  std::vector<fs::path> inputs;
  for (const std::string& l : o.lists) {
    std::vector<fs::path> more = expandList(l);
    inputs.insert(inputs.end(), more.begin(), more.end());
  }
  if (inputs.empty()) throw core::Error(core::ErrorCode::kInvalidArgument, "no inputs");
  // Rows go to a temporary file beside the CSV (flushed per row, so an interrupted run leaves
  // its rows in ".NAME.tmp-*"); the CSV itself is replaced only when the run is complete.
  io::AtomicFile csvFile(o.csv);
  std::ostream& csv = csvFile.stream();
  csv << "file,mode,objective,target,hexes,objective_value,seconds,peak_memory_mb,status,solver,"
         "solver_status,"
         "lazy_iterations,constraints,zero_arcs,arcs,verified,d_feature,d_arc,placed_min_sj,"
         "placed_non_positive,min_sj,mean_sj,below_min_quality,valid_mesh,improve_seconds,"
         "certified_hexes,uncertified_hexes,negative_hexes,message\n";
  const std::string meshPath =
      (fs::temp_directory_path() / fmt::format("flexhex-bench-{}.vtk", ::getpid())).string();
  std::size_t failures = 0, runs = 0;
  for (const fs::path& input : inputs) {
    for (const std::string& mode : o.modes) {
      for (const std::string& objective : o.objectives) {
        for (const std::string& target : o.targets) {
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
                                        fmt::format("{}", o.maxHexes)};
          if (o.tolerance >= 0)
            argv.insert(argv.end(), {"--tolerance", fmt::format("{}", o.tolerance)});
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
          auto field = [&](const char* key) -> std::string {
            if (!j.is_object() || !j.contains(key) || j[key].is_null()) return "";
            return j[key].is_string() ? j[key].get<std::string>() : j[key].dump();
          };
          auto nested = [&](const char* outer, const char* key) -> std::string {
            if (!j.is_object() || !j.contains(outer) || !j[outer].contains(key)) return "";
            return j[outer][key].dump();
          };
          for (char& c : message)
            if (c == '\n') c = ' ';
          csv << csvField(input.string()) << ',' << mode << ',' << objective << ',' << target << ','
              << field("hexes") << ',' << field("objective") << ','
              << fmt::format("{:.3f}", r.seconds) << ','
              << fmt::format("{:.1f}", static_cast<double>(r.peakKiB) / 1024) << ','
              << csvField(status) << ',' << field("solver") << ',' << field("solver_status") << ','
              << field("lazy_iterations") << ',' << field("constraints") << ','
              << field("zero_arcs") << ',' << field("arcs") << ',' << field("verified") << ','
              << field("d_feature") << ',' << field("d_arc") << ','
              << nested("placed", "min_scaled_jacobian") << ',' << nested("placed", "non_positive")
              << ',' << nested("quality", "min_scaled_jacobian") << ','
              << nested("quality", "mean_scaled_jacobian") << ',' << field("below_min_quality")
              << ',' << field("valid") << ',' << nested("seconds", "improve") << ','
              << nested("jacobian_certificate", "certified") << ','
              << nested("jacobian_certificate", "uncertified") << ','
              << nested("jacobian_certificate", "negative") << ',' << csvField(message) << '\n';
          csv.flush();
          if (!o.quiet)
            std::cerr << fmt::format("[{}] {} {} {} target {}: {} {} ({:.2f} s)\n", runs,
                                     input.filename().string(), mode, objective, target, status,
                                     field("hexes"), r.seconds);
        }
      }
    }
  }
  csvFile.commit();
  if (o.hexmesh) fs::remove(meshPath);
  std::cout << fmt::format("{} runs, {} failed; wrote {}\n", runs, failures, o.csv);
  return failures == 0 ? ExitCode::kOk : ExitCode::kValidation;
}

}  // namespace

void addBenchCommand(CLI::App& app, CommandBody& selected, const std::string& self) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* cmd =
      app.add_subcommand("bench", "Quantize many inputs × modes × targets, one CSV row per run");
  cmd->add_option("lists", o->lists, ".hexex files, directories, index.tsv or list files")
      ->required();
  cmd->add_option("--modes", o->modes, "singularity modes (fixed flexible padded)")
      ->check(CLI::IsMember(quant::singularityModeNames()));
  cmd->add_option("--targets", o->targets, "target hex counts, or 'coarsest' (quantize --coarsest)")
      ->check(targetValue());
  cmd->add_option("--max-hexes", o->maxHexes, "passed on: refuse targets above this many hexes")
      ->check(finiteNumber(1, quant::kMaxHexesCeiling));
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
  cmd->callback([o, &selected, self] { selected = [o, self] { return runBench(*o, self); }; });
}

}  // namespace flexhex::cli

// flexhex: command-line front end. Each subcommand lives in its own cmd_*.cpp.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <new>
#include <stdexcept>

#include <fmt/format.h>

#include "cli_common.hpp"
#include "flexhex/core/memory.hpp"
#include "flexhex/core/stopwatch.hpp"

namespace flexhex::cli {

ExitCode exitCodeFor(core::ErrorCode code) {
  using core::ErrorCode;
  switch (code) {
    case ErrorCode::kInvalidArgument:
      return ExitCode::kUsage;
    case ErrorCode::kIo:
      return ExitCode::kIo;
    case ErrorCode::kParse:
    case ErrorCode::kInvalidInput:
      return ExitCode::kBadInput;
    case ErrorCode::kNotSeamless:
    case ErrorCode::kNotAligned:
      return ExitCode::kNotSeamless;
    case ErrorCode::kInvalidStructure:
      return ExitCode::kValidation;
    case ErrorCode::kUnsupported:
      return ExitCode::kUnsupported;
    case ErrorCode::kInternal:
      return ExitCode::kInternal;
  }
  return ExitCode::kInternal;
}

void printJson(const Json& j) {
  std::cout << j.dump(2) << std::endl;
}

void addQuietFlag(CLI::App* cmd, bool& quiet) {
  cmd->add_flag("-q,--quiet", quiet,
                "no progress lines on stderr (stages as they start and end, lazy iterations)");
}

core::ProgressSink progressSink(bool quiet) {
  if (quiet) return {};
  static const core::Stopwatch sinceStart;  // first use: when the command starts its work
  return [](const core::ProgressEvent& e) {
    using Kind = core::ProgressEvent::Kind;
    std::string line = fmt::format("[{:8.2f} s] {}", sinceStart.seconds(), e.stage);
    if (e.kind == Kind::kStageStart) line += " …";
    if (e.kind == Kind::kStageEnd) line += fmt::format(" done ({:.3f} s)", e.seconds);
    if (e.kind == Kind::kIteration) line += fmt::format(": {}", e.detail);
    std::cerr << line << '\n' << std::flush;
  };
}

std::string selfPath(const char* argv0) {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(argv0) : exe.string();
}

}  // namespace flexhex::cli

int main(int argc, char** argv) {
  using namespace flexhex::cli;
  flexhex::core::useThrowingGmpAllocator();  // GMP out of memory: exit 8, not abort()
  flexhex::core::keepFreedMemory();          // large vectors reuse freed pages
  adviseHeapHugePages();                     // the first 64 MiB of heap on huge pages
  CLI::App app{"flexhex: hexahedral meshing from seamless maps with flexible singularities"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "flexhex 0.1.0");
  // Every option's default appears in --help (subcommands inherit option defaults); options
  // whose default means "not given" clear it (default_str("")).
  app.option_defaults()->always_capture_default();
  CommandBody selected;
  addInfoCommand(app, selected);
  addSanitizeCommand(app, selected);
  addGenerateCommand(app, selected);
  addSubdivideCommand(app, selected);
  addTraceCommand(app, selected);
  addTMeshCommand(app, selected);
  addQuantizeCommand(app, selected);
  addHexMeshCommand(app, selected);
  addBenchCommand(app, selected, selfPath(argv[0]));
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return static_cast<int>(ExitCode::kUsage);
  }
  try {
    return static_cast<int>(selected ? selected() : ExitCode::kUsage);
  } catch (const flexhex::core::Error& e) {
    std::cerr << "flexhex: " << e.what() << std::endl;
    return static_cast<int>(exitCodeFor(e.code()));
  } catch (const std::bad_alloc&) {
    // Not an internal error: the input or the target needs more memory than this process may
    // use (targets are checked up front against an estimate, but estimates can be exceeded).
    std::cerr << "flexhex: out of memory (the input or the target needs more memory than is "
                 "available; try a smaller --target or more memory)"
              << std::endl;
    return static_cast<int>(ExitCode::kOutOfMemory);
  } catch (const std::length_error& e) {
    // A container asked for more than it can hold: the same situation as bad_alloc.
    std::cerr << "flexhex: out of memory (" << e.what() << ")" << std::endl;
    return static_cast<int>(ExitCode::kOutOfMemory);
  } catch (const std::exception& e) {
    std::cerr << "flexhex: internal error: " << e.what() << std::endl;
    return static_cast<int>(ExitCode::kInternal);
  }
}

// Per-stage timings on fixed inputs: the largest shared samples (when ../shared/data exists)
// and generated maps. Run: build/bin/flexhex_bench [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "flexhex/analysis/map_analysis.hpp"
#include "flexhex/core/memory.hpp"
#include "flexhex/generate/shapes.hpp"
#include "flexhex/io/hexex_reader.hpp"
#include "flexhex/tmesh/build_from_walls.hpp"
#include "flexhex/tmesh/validate.hpp"

namespace {

using namespace flexhex;

// The samples with the most tets and the largest file.
const char* const kLargest[] = {"hexalab/2019_chamfer-l4.hexex", "hexme/s01b_cube.hexex",
                                "hexme/n09c_pyramid.hexex", "hexme/s13u_cube_rounded_2.hexex"};

std::filesystem::path samplePath(const std::string& name) {
  return std::filesystem::path(FLEXHEX_DATA_DIR) / "samples" / name;
}

void readSample(benchmark::State& state, const std::string& name) {
  if (!std::filesystem::exists(samplePath(name))) return state.SkipWithError("no shared data");
  for (auto _ : state) benchmark::DoNotOptimize(io::readHexex(samplePath(name)));
}

void analyzeSample(benchmark::State& state, const std::string& name) {
  if (!std::filesystem::exists(samplePath(name))) return state.SkipWithError("no shared data");
  const mesh::SeamlessMap map = io::readHexex(samplePath(name));
  for (auto _ : state) benchmark::DoNotOptimize(analysis::analyzeMap(map));
}

void tmeshSample(benchmark::State& state, const std::string& name) {
  if (!std::filesystem::exists(samplePath(name))) return state.SkipWithError("no shared data");
  const mesh::SeamlessMap map = io::readHexex(samplePath(name));
  const analysis::MapAnalysis a = analysis::analyzeMap(map);
  for (auto _ : state) benchmark::DoNotOptimize(tmesh::buildFromWalls(map, a));
}

void validateSample(benchmark::State& state, const std::string& name) {
  if (!std::filesystem::exists(samplePath(name))) return state.SkipWithError("no shared data");
  const mesh::SeamlessMap map = io::readHexex(samplePath(name));
  const analysis::MapAnalysis a = analysis::analyzeMap(map);
  const tmesh::TMesh tm = tmesh::buildFromWalls(map, a);
  for (auto _ : state) benchmark::DoNotOptimize(tmesh::validate(map, a, tm));
}

void tmeshGeneratedBox(benchmark::State& state) {
  generate::BoxOptions o;
  o.nx = o.ny = o.nz = static_cast<int>(state.range(0));
  o.withWalls = true;
  for (int c = 1; c < o.nx; ++c) o.wallPlanesU.push_back(c);
  const mesh::SeamlessMap map = generate::box(o);
  const analysis::MapAnalysis a = analysis::analyzeMap(map);
  for (auto _ : state) benchmark::DoNotOptimize(tmesh::buildFromWalls(map, a));
  state.counters["tets"] = static_cast<double>(map.mesh.numTets());
}

int registerAll() {
  for (const char* name : kLargest) {
    benchmark::RegisterBenchmark((std::string("Read/") + name).c_str(), readSample, name)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark((std::string("Analyze/") + name).c_str(), analyzeSample, name)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark((std::string("TMesh/") + name).c_str(), tmeshSample, name)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark((std::string("Validate/") + name).c_str(), validateSample, name)
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::RegisterBenchmark("TMesh/generated_box", tmeshGeneratedBox)
      ->Arg(8)
      ->Arg(16)
      ->Unit(benchmark::kMillisecond);
  return 0;
}
const int kRegistered = registerAll();

}  // namespace

int main(int argc, char** argv) {
  // As the CLI does: GMP's small blocks from the pooled allocator, so in-process timings match
  // the commands'.
  flexhex::core::useThrowingGmpAllocator();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

// Tracing the motorcycle complex (issue #9) against `info`'s analysis on the same input: the
// largest samples with their walls ignored, and generated prisms of growing size (linearity).
// Run: build/bin/flexhex_bench --benchmark_filter='trace|analyze'
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "flexhex/analysis/map_analysis.hpp"
#include "flexhex/generate/shapes.hpp"
#include "flexhex/io/hexex_reader.hpp"
#include "flexhex/trace/trace.hpp"

namespace {

using namespace flexhex;

const char* const kInputs[] = {"hexalab/2019_chamfer-l4.hexex", "hexme/n08c_pentapyr.hexex"};

std::filesystem::path samplePath(const std::string& name) {
  return std::filesystem::path(FLEXHEX_DATA_DIR) / "samples" / name;
}

void traceSample(benchmark::State& state, const std::string& name) {
  if (!std::filesystem::exists(samplePath(name))) return state.SkipWithError("no shared data");
  const mesh::SeamlessMap map = io::readHexex(samplePath(name));
  const analysis::MapAnalysis a = analysis::analyzeMap(map);
  for (auto _ : state) benchmark::DoNotOptimize(trace::traceMotorcycleComplex(map, a));
  state.counters["tets"] = static_cast<double>(map.mesh.numTets());
}

void analyzeSampleForTrace(benchmark::State& state, const std::string& name) {
  if (!std::filesystem::exists(samplePath(name))) return state.SkipWithError("no shared data");
  const mesh::SeamlessMap map = io::readHexex(samplePath(name));
  for (auto _ : state) benchmark::DoNotOptimize(analysis::analyzeMap(map));
}

/// A valence-5 prism without walls, subdivided s times per unit: 5·side²·height·6·s³ tets.
void tracePrism(benchmark::State& state) {
  generate::PrismOptions p;
  p.valence = 5;
  p.subdivision = static_cast<int>(state.range(0));
  const mesh::SeamlessMap map = generate::singularPrism(p);
  const analysis::MapAnalysis a = analysis::analyzeMap(map);
  for (auto _ : state) benchmark::DoNotOptimize(trace::traceMotorcycleComplex(map, a));
  state.counters["tets"] = static_cast<double>(map.mesh.numTets());
  state.SetComplexityN(static_cast<benchmark::IterationCount>(map.mesh.numTets()));
}

BENCHMARK_CAPTURE(traceSample, chamfer, kInputs[0])->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(traceSample, pentapyr, kInputs[1])->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(analyzeSampleForTrace, chamfer, kInputs[0])->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(analyzeSampleForTrace, pentapyr, kInputs[1])->Unit(benchmark::kMillisecond);
BENCHMARK(tracePrism)
    ->Arg(2)
    ->Arg(4)
    ->Arg(8)
    ->Arg(12)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oN);

}  // namespace

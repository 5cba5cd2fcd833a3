// Sanitization (issue #9) against `info`'s analysis on the same perturbed input: the largest
// samples with relative noise 1e-9 (as scripts/perturb_hexex.py writes them) and generated
// prisms of growing size (linearity). Run:
//   build/bin/flexhex_bench --benchmark_filter=Sanitize
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <random>
#include <string>

#include "flexhex/analysis/map_analysis.hpp"
#include "flexhex/generate/shapes.hpp"
#include "flexhex/io/hexex_reader.hpp"
#include "flexhex/sanitize/sanitize.hpp"

namespace {

using namespace flexhex;

const char* const kInputs[] = {"hexalab/2019_chamfer-l4.hexex", "hexme/s13u_cube_rounded_2.hexex"};

/// p·(1 + e), |e| ≤ 1e-9, through a 17-digit decimal (what the reader makes of the script's
/// output); walls dropped.
mesh::SeamlessMap perturbed(mesh::SeamlessMap m) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> unit(-1e-9, 1e-9);
  char buf[64];
  for (core::TetId t : m.mesh.tets()) {
    mesh::TetParams q = m.params[t];
    for (auto& p : q) {
      for (int i = 0; i < 3; ++i) {
        const double d = p[i].get_d() * (1.0 + unit(rng));
        std::snprintf(buf, sizeof buf, "%.17g", d);
        p[i] = core::parseRational(buf).value();
      }
    }
    m.params.set(t, q);
  }
  mesh::refreshDoubleParams(m);
  m.walls.clear();
  m.exactSyntax = false;
  return m;
}

std::filesystem::path samplePath(const std::string& name) {
  return std::filesystem::path(FLEXHEX_DATA_DIR) / "samples" / name;
}

void sanitizeSample(benchmark::State& state, const std::string& name) {
  if (!std::filesystem::exists(samplePath(name))) return state.SkipWithError("no shared data");
  const mesh::SeamlessMap in = perturbed(io::readHexex(samplePath(name)));
  for (auto _ : state) benchmark::DoNotOptimize(sanitize::sanitizeMap(in));
  state.counters["tets"] = static_cast<double>(in.mesh.numTets());
}

/// What `info --tolerance` does with the same input (the reference for "≤ 3× info").
void analyzePerturbedSample(benchmark::State& state, const std::string& name) {
  if (!std::filesystem::exists(samplePath(name))) return state.SkipWithError("no shared data");
  const mesh::SeamlessMap in = perturbed(io::readHexex(samplePath(name)));
  analysis::AnalysisOptions o;
  o.requireAligned = false;
  o.transitions.tolerance = 1e-3;
  for (auto _ : state) benchmark::DoNotOptimize(analysis::analyzeMap(in, o));
}

void sanitizeGeneratedPrism(benchmark::State& state) {
  generate::PrismOptions p;
  p.valence = 5;
  p.side = 4;
  p.height = 4;
  p.subdivision = static_cast<int>(state.range(0));
  const mesh::SeamlessMap in = perturbed(generate::singularPrism(p));
  for (auto _ : state) benchmark::DoNotOptimize(sanitize::sanitizeMap(in));
  state.counters["tets"] = static_cast<double>(in.mesh.numTets());
  state.SetComplexityN(static_cast<benchmark::IterationCount>(in.mesh.numTets()));
}

}  // namespace

BENCHMARK_CAPTURE(sanitizeSample, chamfer, kInputs[0])->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(sanitizeSample, rounded2, kInputs[1])->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(analyzePerturbedSample, chamfer, kInputs[0])->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(analyzePerturbedSample, rounded2, kInputs[1])->Unit(benchmark::kMillisecond);
BENCHMARK(sanitizeGeneratedPrism)
    ->Arg(1)
    ->Arg(2)
    ->Arg(3)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oN);

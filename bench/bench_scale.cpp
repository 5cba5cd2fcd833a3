// Scale benchmarks (issue #12 item 4): the per-tet stages on one sample subdivided 1:8 zero,
// one and two times (mesh::subdivide: 1.9k, 15k, 122k tets), so the growth in tets is seen in
// one run. The 10^6-tet level and peak memory per stage are measured process by process with
// scripts/scale_bench.sh (docs/results/scale.md); a Google Benchmark loop at 10^6 tets would
// take minutes per repetition.
// Run: build/bin/flexhex_bench --benchmark_filter=Scale
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <random>
#include <string>

#include "flexhex/analysis/map_analysis.hpp"
#include "flexhex/io/hexex_reader.hpp"
#include "flexhex/io/hexex_writer.hpp"
#include "flexhex/mesh/subdivide.hpp"
#include "flexhex/sanitize/sanitize.hpp"
#include "flexhex/tmesh/build_from_walls.hpp"
#include "flexhex/tmesh/validate.hpp"
#include "flexhex/trace/trace.hpp"

namespace {

using namespace flexhex;

const char* const kSample = "hexalab/2017_femur-shell0.hexex";

std::filesystem::path samplePath() {
  return std::filesystem::path(FLEXHEX_DATA_DIR) / "samples" / kSample;
}

/// The sample subdivided `levels` times, with its analysis; built once per level and kept
/// (the benchmarks of one level share it).
struct Input {
  mesh::SeamlessMap map;
  analysis::MapAnalysis analysis;
};

const Input* input(int levels) {
  static std::map<int, std::unique_ptr<Input>> cache;
  if (!std::filesystem::exists(samplePath())) return nullptr;
  auto& slot = cache[levels];
  if (!slot) {
    slot = std::make_unique<Input>();
    slot->map = io::readHexex(samplePath());
    if (levels > 0) {
      mesh::SubdivideOptions o;
      o.levels = levels;
      slot->map = mesh::subdivide(slot->map, o);
    }
    slot->analysis = analysis::analyzeMap(slot->map);
  }
  return slot.get();
}

void setCounters(benchmark::State& state, const Input& in) {
  const auto tets = static_cast<double>(in.map.mesh.numTets());
  state.counters["tets"] = tets;
  state.counters["us_per_tet"] = benchmark::Counter(
      tets * 1e-6, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void scaleParse(benchmark::State& state) {
  const Input* in = input(static_cast<int>(state.range(0)));
  if (!in) return state.SkipWithError("no shared data");
  const std::string text = io::formatHexex(in->map);
  for (auto _ : state) benchmark::DoNotOptimize(io::parseHexex(text, "subdivided"));
  setCounters(state, *in);
}

void scaleAnalyze(benchmark::State& state) {
  const Input* in = input(static_cast<int>(state.range(0)));
  if (!in) return state.SkipWithError("no shared data");
  for (auto _ : state) benchmark::DoNotOptimize(analysis::analyzeMap(in->map));
  setCounters(state, *in);
}

void scaleTMeshValidate(benchmark::State& state) {
  const Input* in = input(static_cast<int>(state.range(0)));
  if (!in) return state.SkipWithError("no shared data");
  for (auto _ : state) {
    const tmesh::TMesh tm = tmesh::buildFromWalls(in->map, in->analysis);
    benchmark::DoNotOptimize(tmesh::validate(in->map, in->analysis, tm));
  }
  setCounters(state, *in);
}

void scaleTrace(benchmark::State& state) {
  const Input* in = input(static_cast<int>(state.range(0)));
  if (!in) return state.SkipWithError("no shared data");
  for (auto _ : state)
    benchmark::DoNotOptimize(trace::traceMotorcycleComplex(in->map, in->analysis));
  setCounters(state, *in);
}

/// p·(1 + e), |e| ≤ 1e-9, through a 17-digit decimal, walls dropped: what the reader makes of
/// scripts/perturb_hexex.py's output (the same rule as bench_sanitize.cpp).
mesh::SeamlessMap perturbed(mesh::SeamlessMap m) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> unit(-1e-9, 1e-9);
  char buf[64];
  for (core::TetId t : m.mesh.tets()) {
    mesh::TetParams q = m.params[t];
    for (auto& p : q) {
      for (int i = 0; i < 3; ++i) {
        std::snprintf(buf, sizeof buf, "%.17g", p[i].get_d() * (1.0 + unit(rng)));
        p[i] = core::parseRational(buf).value();
      }
    }
    m.params.set(t, q);
  }
  mesh::refreshDoubleParams(m);
  m.walls.clear();
  m.wallDistances.clear();
  m.exactSyntax = false;
  return m;
}

void scaleSanitize(benchmark::State& state) {
  const Input* in = input(static_cast<int>(state.range(0)));
  if (!in) return state.SkipWithError("no shared data");
  const mesh::SeamlessMap noisy = perturbed(in->map);
  for (auto _ : state) benchmark::DoNotOptimize(sanitize::sanitizeMap(noisy));
  setCounters(state, *in);
}

void levels(benchmark::internal::Benchmark* b) {
  b->ArgName("levels")->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
}

BENCHMARK(scaleParse)->Name("Scale/parse")->Apply(levels);
BENCHMARK(scaleAnalyze)->Name("Scale/analyze")->Apply(levels);
BENCHMARK(scaleTMeshValidate)->Name("Scale/tmesh_validate")->Apply(levels);
BENCHMARK(scaleTrace)->Name("Scale/trace")->Apply(levels);
BENCHMARK(scaleSanitize)->Name("Scale/sanitize")->Apply(levels);

}  // namespace

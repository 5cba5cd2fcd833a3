// Hex-mesh stages (connectivity, placement, untangling) on fixed quantizations of shared
// samples, at 10⁴ and 10⁵ hexes (fixed mode). Run:
//   build/bin/flexhex_bench --benchmark_filter=HexMesh
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <string>

#include "flexhex/hex/hex_connectivity.hpp"
#include "flexhex/hex/placement.hpp"
#include "flexhex/hex/quality.hpp"
#include "flexhex/hex/untangle.hpp"
#include "flexhex/pipeline/hex_mesh_job.hpp"

namespace {

using namespace flexhex;

const char* const kInputs[] = {"hexalab/2019_chamfer-l4.hexex", "hexme/n09c_pyramid.hexex"};

struct Quantized {
  pipeline::Prepared input;
  quant::Quantization q;
};

/// Prepared and quantized once per (input, target), outside the timed loops.
std::shared_ptr<Quantized> quantized(const std::string& name, double target) {
  const auto path = std::filesystem::path(FLEXHEX_DATA_DIR) / "samples" / name;
  if (!std::filesystem::exists(path)) return nullptr;
  auto out = std::make_shared<Quantized>();
  out->input = pipeline::prepare(path);
  quant::QuantizeOptions o;
  o.targetHexes = target;
  out->q = quant::quantize(out->input.map, out->input.tm, o).q;
  return out;
}

void connectivity(benchmark::State& state, const std::string& name) {
  const auto s = quantized(name, static_cast<double>(state.range(0)));
  if (!s) return state.SkipWithError("no shared data");
  for (auto _ : state) benchmark::DoNotOptimize(hex::buildHexConnectivity(s->input.tm, s->q));
}

void placement(benchmark::State& state, const std::string& name) {
  const auto s = quantized(name, static_cast<double>(state.range(0)));
  if (!s) return state.SkipWithError("no shared data");
  const hex::HexConnectivity c = hex::buildHexConnectivity(s->input.tm, s->q);
  for (auto _ : state)
    benchmark::DoNotOptimize(hex::placeHexMesh(s->input.map, s->input.tm, s->q, c));
  state.counters["hexes"] = static_cast<double>(c.hexes.size());
}

void untangle(benchmark::State& state, const std::string& name) {
  const auto s = quantized(name, static_cast<double>(state.range(0)));
  if (!s) return state.SkipWithError("no shared data");
  const hex::HexConnectivity c = hex::buildHexConnectivity(s->input.tm, s->q);
  const hex::PlacedHexMesh placed = hex::placeHexMesh(s->input.map, s->input.tm, s->q, c);
  double minBefore = hex::measureQuality(placed.mesh).minScaledJacobian, minAfter = 0;
  for (auto _ : state) {
    state.PauseTiming();
    hex::PlacedHexMesh copy = placed;
    state.ResumeTiming();
    const hex::ImproveReport r = hex::improveHexMesh(copy, s->input.map, s->input.tm);
    minAfter = r.minScaledJacobianAfter;
  }
  state.counters["min_sj_before"] = minBefore;
  state.counters["min_sj_after"] = minAfter;
}

int registerAll() {
  for (const char* name : kInputs) {
    benchmark::RegisterBenchmark((std::string("HexMesh/connectivity/") + name).c_str(),
                                 connectivity, name)
        ->Arg(10000)
        ->Arg(100000)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark((std::string("HexMesh/placement/") + name).c_str(), placement,
                                 name)
        ->Arg(10000)
        ->Arg(100000)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark((std::string("HexMesh/untangle/") + name).c_str(), untangle, name)
        ->Arg(10000)
        ->Arg(100000)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1);
  }
  return 0;
}
const int kRegistered = registerAll();

}  // namespace

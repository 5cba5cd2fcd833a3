// Per-hex kernels of the untangler: the energy with its gradient (9 points, and the 27 of the
// lattice) and the scaled Jacobian, on 4096 jittered unit cubes. Run:
//   build/bin/flexhex_bench --benchmark_filter='HexEnergy|ScaledJacobian'
#include <benchmark/benchmark.h>

#include <array>
#include <random>
#include <vector>

#include "flexhex/hex/detail/hex_energy.hpp"
#include "flexhex/hex/quality.hpp"
#include "flexhex/mesh/hex_mesh.hpp"

namespace {

using namespace flexhex;
using Corners = std::array<core::Vec3d, 8>;

/// Unit cubes with every corner moved by up to 0.2 per coordinate (a few corners inverted).
const std::vector<Corners>& jitteredCubes() {
  static const std::vector<Corners> cubes = [] {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> jitter(-0.2, 0.2);
    std::vector<Corners> out(4096);
    for (Corners& c : out)
      for (std::size_t k = 0; k < 8; ++k)
        c[k] = core::Vec3d(mesh::kHexCornerOffsets[k][0] + jitter(rng),
                           mesh::kHexCornerOffsets[k][1] + jitter(rng),
                           mesh::kHexCornerOffsets[k][2] + jitter(rng));
    return out;
  }();
  return cubes;
}

void energy(benchmark::State& state, hex::EnergyPoints points) {
  const auto& cubes = jitteredCubes();
  std::array<core::Vec3d, 8> g;
  double minDet = 0;
  for (auto _ : state)
    for (const Corners& c : cubes) {
      benchmark::DoNotOptimize(hex::hexEnergy(c, 1.0, 1e-10, &g, &minDet, points));
      benchmark::DoNotOptimize(g);
    }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(cubes.size()));
}

void scaledJacobian(benchmark::State& state) {
  const auto& cubes = jitteredCubes();
  for (auto _ : state)
    for (const Corners& c : cubes) benchmark::DoNotOptimize(hex::scaledJacobian(c));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(cubes.size()));
}

}  // namespace

BENCHMARK_CAPTURE(energy, corners_and_centre, hex::EnergyPoints::kCornersAndCentre)
    ->Name("HexEnergy/gradient9");
BENCHMARK_CAPTURE(energy, lattice, hex::EnergyPoints::kLattice)->Name("HexEnergy/gradient27");
BENCHMARK(scaledJacobian)->Name("ScaledJacobian");

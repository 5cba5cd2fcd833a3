// The certificate of det J > 0 (hex/jacobian_certificate.hpp) and the hex-mesh writers, on a
// jittered grid of n³ hexes (no shared data needed). Run:
//   build/bin/flexhex_bench --benchmark_filter='Certify|WriteHexMesh'
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <filesystem>
#include <random>
#include <string>

#include "flexhex/hex/jacobian_certificate.hpp"
#include "flexhex/io/hex_mesh_writer.hpp"

namespace {

using namespace flexhex;

/// n³ unit hexes, every vertex moved by up to `jitter` per axis (0.2: all certified at the
/// root; 0.35: a few hexes need subdivision or are inverted).
mesh::HexMesh jitteredGrid(int n, double jitter) {
  mesh::HexMesh m;
  const int nv = n + 1;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> d(-jitter, jitter);
  for (int k = 0; k < nv; ++k)
    for (int j = 0; j < nv; ++j)
      for (int i = 0; i < nv; ++i) m.positions.emplace_back(i + d(rng), j + d(rng), k + d(rng));
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        mesh::HexMesh::Hex h{};
        for (std::size_t c = 0; c < 8; ++c) {
          const auto& o = mesh::kHexCornerOffsets[c];
          h[c] = static_cast<std::uint32_t>((i + o[0]) + nv * ((j + o[1]) + nv * (k + o[2])));
        }
        m.hexes.push_back(h);
        m.hexTag.push_back(i % 7);
      }
  return m;
}

void certify(benchmark::State& state) {
  const mesh::HexMesh m =
      jitteredGrid(static_cast<int>(state.range(0)), static_cast<double>(state.range(1)) / 100);
  hex::MeshJacobianCertificate r;
  for (auto _ : state) {
    r = hex::certifyMeshJacobians(m);
    benchmark::DoNotOptimize(r.certified);
  }
  state.counters["hexes"] = static_cast<double>(m.numHexes());
  state.counters["subdivided"] = static_cast<double>(r.subdivided);
  state.counters["uncertified"] = static_cast<double>(r.uncertified);
  state.counters["negative"] = static_cast<double>(r.negative);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(m.numHexes()));
}
BENCHMARK(certify)->Name("Certify")->Args({47, 20})->Args({47, 35})->Unit(benchmark::kMillisecond);

void writeHexMesh(benchmark::State& state) {
  const mesh::HexMesh m = jitteredGrid(47, 0.2);  // 103 823 hexes
  const std::vector<io::HexCellField> fields{
      {"scaled_jacobian", std::vector<double>(m.numHexes(), 0.75)}};
  const auto format = static_cast<io::HexMeshFormat>(state.range(0));
  const auto path = std::filesystem::temp_directory_path() /
                    ("flexhex_bench_" + std::to_string(::getpid()) + ".out");
  for (auto _ : state) io::writeHexMesh(m, path.string(), format, fields);
  state.counters["bytes"] = static_cast<double>(std::filesystem::file_size(path));
  std::filesystem::remove(path);
}
BENCHMARK(writeHexMesh)
    ->Name("WriteHexMesh")
    ->ArgName("format")  // 0 VTK ASCII, 1 VTK binary, 2 VTU, 3 MEDIT, 4 Gmsh
    ->DenseRange(0, 4)
    ->Unit(benchmark::kMillisecond);

}  // namespace

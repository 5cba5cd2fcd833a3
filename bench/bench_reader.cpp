// Reader throughput on a pathological but valid input: many walls at a vertex of high degree
// (the wall lookup used to walk the vertex star per wall, quadratic in the input).
#include <benchmark/benchmark.h>

#include <string>

#include "flexhex/io/hexex_reader.hpp"

namespace {

std::string fanWithWalls(int fan, int walls) {
  std::string text = std::to_string(fan + 2) + "\n0 0 1\n0 0 0\n";
  for (int i = 0; i < fan; ++i) text += std::to_string(i) + " 0 0\n";
  text += std::to_string(fan) + "\n";
  for (int i = 0; i < fan; ++i)
    text += "0 1 " + std::to_string(2 + i) + " " + std::to_string(2 + (i + 1) % fan) +
            " 0 0 0 1 0 0 0 1 0 0 0 1\n";
  text += std::to_string(walls) + "\n";
  const std::string wall = "0 1 " + std::to_string(fan + 1) + " 0\n";
  for (int i = 0; i < walls; ++i) text += wall;
  return text;
}

void readFanWithWalls(benchmark::State& state) {
  const std::string text = fanWithWalls(4000, static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(flexhex::io::parseHexex(text, "fan"));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}
BENCHMARK(readFanWithWalls)->Arg(40000)->Arg(400000)->Unit(benchmark::kMillisecond);

}  // namespace

// ISP and the exact solver on synthetic quantization programs of planar T-meshes (guillotine
// partitions of a square: T-junctions, consistency rows, feature rows, path forms). Run:
//   build/bin/flexhex_bench --benchmark_filter=Solve
// Counters: objective, lower bound (exact), LPs and MIPs per solve.
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <random>
#include <set>
#include <tuple>
#include <vector>

#include "flexhex/solve/integer_program.hpp"
#include "flexhex/solve/solver.hpp"

namespace {

using flexhex::solve::IntegerProgram;
using flexhex::solve::LinearTerm;
using flexhex::solve::RowSense;

/// A planar T-mesh: the unit square cut recursively (guillotine cuts at random positions) into
/// `patches` rectangles. Arcs are the segments between consecutive T-nodes on every cut line;
/// each patch needs equal arc-length sums on opposite sides (2 rows per patch). Targets ℓ are
/// the arc lengths × `scale` (consistent, as seamless lengths are; many slim ones at small
/// scale). Structure: each boundary side and every third cut line has length ≥ 1. Objective:
/// per cut line (Σ its arcs − its length)² with weight 1 (feature-like paths, non-separable)
/// plus λ Σ (q − ℓ)², λ = 0.1. About 3 variables per patch.
struct Rect {
  double x0, y0, x1, y1;
};

IntegerProgram partitionProgram(int patches, double scale, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> where(0.25, 0.75);
  std::vector<Rect> rects{{0, 0, 1, 1}};
  struct Cut {
    bool horizontal;
    double at, from, to;
  };
  std::vector<Cut> cuts{{true, 0, 0, 1}, {true, 1, 0, 1}, {false, 0, 0, 1}, {false, 1, 0, 1}};
  while (static_cast<int>(rects.size()) < patches) {
    // Split the largest rectangle across its longer side.
    std::size_t big = 0;
    for (std::size_t r = 1; r < rects.size(); ++r)
      if ((rects[r].x1 - rects[r].x0) * (rects[r].y1 - rects[r].y0) >
          (rects[big].x1 - rects[big].x0) * (rects[big].y1 - rects[big].y0))
        big = r;
    Rect a = rects[big], b = rects[big];
    if (a.x1 - a.x0 >= a.y1 - a.y0) {
      const double x = a.x0 + where(rng) * (a.x1 - a.x0);
      a.x1 = b.x0 = x;
      cuts.push_back({false, x, a.y0, a.y1});
    } else {
      const double y = a.y0 + where(rng) * (a.y1 - a.y0);
      a.y1 = b.y0 = y;
      cuts.push_back({true, y, a.x0, a.x1});
    }
    rects[big] = a;
    rects.push_back(b);
  }
  // T-nodes on a line: the corners of every rectangle touching it.
  std::map<std::pair<bool, double>, std::set<double>> nodes;
  for (const Rect& r : rects)
    for (const double y : {r.y0, r.y1}) nodes[{true, y}].insert({r.x0, r.x1});
  for (const Rect& r : rects)
    for (const double x : {r.x0, r.x1}) nodes[{false, x}].insert({r.y0, r.y1});
  std::map<std::tuple<bool, double, double>, std::uint32_t> arcIndex;
  IntegerProgram p;
  const auto arcsOn = [&](bool horizontal, double at, double from, double to) {
    std::vector<LinearTerm> terms;
    const std::set<double>& line = nodes[{horizontal, at}];
    for (auto it = line.lower_bound(from); it != line.end() && *it < to; ++it) {
      const double next = *std::next(it);
      const auto [slot, fresh] =
          arcIndex.try_emplace({horizontal, at, *it}, static_cast<std::uint32_t>(p.numVars));
      if (fresh) {
        ++p.numVars;
        p.varTarget.push_back((next - *it) * scale);
      }
      terms.push_back({slot->second, 1});
    }
    return terms;
  };
  for (const Rect& r : rects) {
    std::vector<LinearTerm> bottom = arcsOn(true, r.y0, r.x0, r.x1);
    for (const LinearTerm& t : arcsOn(true, r.y1, r.x0, r.x1)) bottom.push_back({t.var, -1});
    p.rows.push_back({bottom, RowSense::kEqual, 0});
    std::vector<LinearTerm> left = arcsOn(false, r.x0, r.y0, r.y1);
    for (const LinearTerm& t : arcsOn(false, r.x1, r.y0, r.y1)) left.push_back({t.var, -1});
    p.rows.push_back({left, RowSense::kEqual, 0});
  }
  for (std::size_t c = 0; c < cuts.size(); ++c) {
    const Cut& cut = cuts[c];
    std::vector<LinearTerm> terms = arcsOn(cut.horizontal, cut.at, cut.from, cut.to);
    if (c < 4 || c % 3 == 0) p.rows.push_back({terms, RowSense::kGreaterEqual, 1});
    p.objective.push_back({terms, (cut.to - cut.from) * scale, 1.0});
  }
  for (std::uint32_t a = 0; a < p.numVars; ++a)
    p.objective.push_back({{{a, 1}}, p.varTarget[a], 0.1});
  return p;
}

void report(benchmark::State& state, const flexhex::solve::SolveResult& r) {
  state.counters["objective"] = r.objective;
  state.counters["lowerBound"] = std::isfinite(r.lowerBound) ? r.lowerBound : 0.0;
  state.counters["LPs"] = static_cast<double>(r.lpSolves);
  state.counters["MIPs"] = static_cast<double>(r.mipSolves);
  state.counters["optimal"] = r.status == flexhex::solve::SolveStatus::kOptimal ? 1 : 0;
  if (r.status != flexhex::solve::SolveStatus::kOptimal &&
      r.status != flexhex::solve::SolveStatus::kFeasible)
    state.SkipWithError(r.message.c_str());
}

/// Arguments: number of patches, scale (≈ √(target quad count)).
void solvePartition(benchmark::State& state, const char* solver) {
  const IntegerProgram p =
      partitionProgram(static_cast<int>(state.range(0)), static_cast<double>(state.range(1)), 42);
  state.counters["vars"] = static_cast<double>(p.numVars);
  state.counters["rows"] = static_cast<double>(p.rows.size());
  flexhex::solve::SolveOptions options;
  options.timeLimitSeconds = 120;
  flexhex::solve::SolveResult last;
  for (auto _ : state) {
    auto s = std::string(solver) == "isp" ? flexhex::solve::makeIspSolver()
                                          : flexhex::solve::makeExactSolver();
    last = s->solve(p, options);
    benchmark::DoNotOptimize(last.x.data());
  }
  report(state, last);
}

void BM_SolveIsp(benchmark::State& state) {
  solvePartition(state, "isp");
}
void BM_SolveExact(benchmark::State& state) {
  solvePartition(state, "exact");
}

// ~300 variables at a coarse and a finer scale; ~2 000 variables (the scale ISP's LPs must
// handle at a few ms each).
BENCHMARK(BM_SolveIsp)->Args({100, 8})->Args({100, 30})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SolveIsp)->Args({650, 20})->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_SolveExact)->Args({100, 8})->Args({100, 30})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SolveExact)->Args({650, 20})->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

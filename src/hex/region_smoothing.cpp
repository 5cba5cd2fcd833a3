// Laplacian re-initialisation of a region for the untangler's escape (region_smoothing.hpp).
#include "flexhex/hex/detail/region_smoothing.hpp"

#include <algorithm>
#include <array>
#include <utility>

#include "flexhex/hex/detail/hex_topology.hpp"

namespace flexhex::hex {

using detail::kHexEdges;

std::size_t smoothRegion(PlacedHexMesh& placed, const FeatureProjectors& features,
                         const std::vector<std::uint8_t>& region, int iterations) {
  auto& x = placed.mesh.positions;
  // The moving vertices, numbered, and their neighbours through hex edges (each edge is seen
  // from up to 4 hexes: duplicates removed).
  std::vector<std::int64_t> local(x.size(), -1);
  std::vector<std::uint32_t> moving;
  for (std::uint32_t v = 0; v < x.size(); ++v)
    if (region[v] && placed.constraint[v] != VertexConstraint::kFeatureNode) {
      local[v] = static_cast<std::int64_t>(moving.size());
      moving.push_back(v);
    }
  std::vector<std::vector<std::uint32_t>> neighbours(moving.size());
  for (const auto& h : placed.mesh.hexes)
    for (const auto& [a, b] : kHexEdges) {
      const std::uint32_t va = h[static_cast<std::size_t>(a)];
      const std::uint32_t vb = h[static_cast<std::size_t>(b)];
      if (va == vb) continue;
      if (local[va] >= 0) neighbours[static_cast<std::size_t>(local[va])].push_back(vb);
      if (local[vb] >= 0) neighbours[static_cast<std::size_t>(local[vb])].push_back(va);
    }
  for (auto& n : neighbours) {
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
  }
  std::vector<core::Vec3d> next(moving.size());
  for (int it = 0; it < iterations; ++it) {
    for (std::size_t i = 0; i < moving.size(); ++i) {
      core::Vec3d sum(0, 0, 0);
      for (std::uint32_t w : neighbours[i]) sum += x[w];
      next[i] = neighbours[i].empty() ? x[moving[i]]
                                      : sum * (1.0 / static_cast<double>(neighbours[i].size()));
    }
    for (std::size_t i = 0; i < moving.size(); ++i) {
      const std::uint32_t v = moving[i];
      switch (placed.constraint[v]) {
        case VertexConstraint::kFeatureCurve:
          x[v] = features.onCurve(placed.curve[v], next[i]);
          break;
        case VertexConstraint::kSurface:
          x[v] = features.onSurface(placed.surface[v], next[i]);
          break;
        case VertexConstraint::kFree:
        case VertexConstraint::kFeatureNode:
          x[v] = next[i];
          break;
      }
    }
  }
  return moving.size();
}

}  // namespace flexhex::hex

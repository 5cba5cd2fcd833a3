#include "flexhex/hex/hex_connectivity.hpp"

#include <string>

#include "flexhex/core/error.hpp"
#include "flexhex/hex/detail/union_find.hpp"
#include "flexhex/quant/integer_grid_graph.hpp"

namespace flexhex::hex {
namespace {

using core::Vec3i;

using detail::UnionFind;

/// Index of grid point p in a block of extent e (row-major, x fastest).
std::size_t pointIndex(const Vec3i& p, const Vec3i& e) {
  return static_cast<std::size_t>(p[0] + (e[0] + 1) * (p[1] + (e[1] + 1) * p[2]));
}

}  // namespace

HexConnectivity buildHexConnectivity(const tmesh::TMesh& tm, const quant::Quantization& q) {
  if (q.size() != tm.arcs.size())
    throw core::Error(core::ErrorCode::kInvalidArgument, "wrong number of arc lengths");
  UnionFind uf;
  // Element points (resolution 1), in element-local order.
  core::IdVector<core::NodeId, std::uint32_t> nodePoint(tm.nodes.size());
  for (auto& p : nodePoint) p = uf.add();
  core::IdVector<core::ArcId, std::vector<std::uint32_t>> arcPoints(tm.arcs.size());
  for (core::ArcId a : tm.arcs.ids()) {
    const long n = std::max(0L, q[a] - 1);
    for (long t = 0; t < n; ++t) arcPoints[a].push_back(uf.add());
  }
  core::IdVector<core::PatchId, std::pair<long, long>> patchSize(tm.patches.size());
  core::IdVector<core::PatchId, std::vector<std::uint32_t>> patchPoints(tm.patches.size());
  for (core::PatchId p : tm.patches.ids()) {
    long w = 0, h = 0;
    for (const tmesh::SideArc& sa : tm.patches[p].sides[0]) w += q[sa.arc];
    for (const tmesh::SideArc& sa : tm.patches[p].sides[1]) h += q[sa.arc];
    patchSize[p] = {w, h};
    const long n = std::max(0L, w - 1) * std::max(0L, h - 1);
    for (long k = 0; k < n; ++k) patchPoints[p].push_back(uf.add());
  }

  HexConnectivity out;
  struct BlockGrid {
    Vec3i extent;
    std::vector<std::uint32_t> point;  // union-find id per grid point
  };
  core::IdVector<core::BlockId, BlockGrid> grids(tm.blocks.size());
  for (core::BlockId b : tm.blocks.ids()) {
    const tmesh::Block& block = tm.blocks[b];
    const std::vector<Vec3i> coords = quant::blockNodeCoordinates(tm, b, q, 1);
    BlockGrid& grid = grids[b];
    grid.extent = quant::blockExtent(tm, b, q);
    const Vec3i& e = grid.extent;
    const std::size_t n = static_cast<std::size_t>((e[0] + 1) * (e[1] + 1) * (e[2] + 1));
    grid.point.resize(n);
    for (auto& id : grid.point) id = uf.add();
    std::vector<std::uint8_t> covered(n, 0);
    auto attach = [&](const Vec3i& p, std::uint32_t elementPoint) {
      const std::size_t i = pointIndex(p, e);
      uf.unite(grid.point[i], elementPoint);
      covered[i] = 1;
    };
    for (std::uint32_t k = 0; k < block.nodes.size(); ++k)
      attach(coords[k], nodePoint[block.nodes[k].node]);
    for (const tmesh::BlockArc& ba : block.arcs) {
      const Vec3i d = ba.direction.vector<long>();
      const auto& pts = arcPoints[ba.arc];
      for (std::size_t t = 0; t < pts.size(); ++t)
        attach(coords[ba.from] + d * static_cast<long>(t + 1), pts[t]);
    }
    for (const tmesh::BlockPatch& bp : block.patches) {
      const auto [w, h] = patchSize[bp.patch];
      const Vec3i ds = bp.dirS.vector<long>(), dt = bp.dirT.vector<long>();
      const auto& pts = patchPoints[bp.patch];
      for (long t = 1; t < h; ++t)
        for (long s = 1; s < w; ++s)
          attach(coords[bp.corner] + ds * s + dt * t,
                 pts[static_cast<std::size_t>((s - 1) + (w - 1) * (t - 1))]);
    }
    // Every grid point on the box boundary lies on some element of the block.
    for (long z = 0; z <= e[2]; ++z)
      for (long y = 0; y <= e[1]; ++y)
        for (long x = 0; x <= e[0]; ++x) {
          const bool onBoundary = x == 0 || y == 0 || z == 0 || x == e[0] || y == e[1] || z == e[2];
          if (onBoundary && !covered[pointIndex(Vec3i(x, y, z), e)]) {
            throw core::Error(core::ErrorCode::kInternal,
                              "block " + std::to_string(b.index()) +
                                  ": a boundary grid point lies on no T-mesh element");
          }
        }
  }

  // Compact the classes to vertex ids, remembering each vertex's lowest-dimensional origin.
  std::vector<HexVertexId> vertexOfRoot(uf.size());
  auto vertexOf = [&](std::uint32_t id, VertexOrigin origin) {
    HexVertexId& v = vertexOfRoot[uf.find(id)];
    if (!v.isValid())
      v = out.vertexOrigin.push_back(origin);
    else if (origin < out.vertexOrigin[v])
      out.vertexOrigin[v] = origin;
    return v;
  };
  out.nodeVertex.resize(tm.nodes.size());
  for (core::NodeId n : tm.nodes.ids())
    out.nodeVertex[n] = vertexOf(nodePoint[n], VertexOrigin::kNode);
  out.arcVertices.resize(tm.arcs.size());
  for (core::ArcId a : tm.arcs.ids())
    for (std::uint32_t id : arcPoints[a])
      out.arcVertices[a].push_back(vertexOf(id, VertexOrigin::kArc));
  out.patchVertices.resize(tm.patches.size());
  for (core::PatchId p : tm.patches.ids())
    for (std::uint32_t id : patchPoints[p])
      out.patchVertices[p].push_back(vertexOf(id, VertexOrigin::kPatch));

  for (core::BlockId b : tm.blocks.ids()) {
    const BlockGrid& grid = grids[b];
    const Vec3i& e = grid.extent;
    auto at = [&](long x, long y, long z) {
      return vertexOf(grid.point[pointIndex(Vec3i(x, y, z), e)], VertexOrigin::kBlockInterior);
    };
    for (long z = 0; z < e[2]; ++z)
      for (long y = 0; y < e[1]; ++y)
        for (long x = 0; x < e[0]; ++x) {
          out.hexes.push_back({at(x, y, z), at(x + 1, y, z), at(x + 1, y + 1, z), at(x, y + 1, z),
                               at(x, y, z + 1), at(x + 1, y, z + 1), at(x + 1, y + 1, z + 1),
                               at(x, y + 1, z + 1)});
          out.hexBlock.push_back(b);
          out.hexCell.emplace_back(x, y, z);
        }
  }
  out.numVertices = out.vertexOrigin.size();
  return out;
}

std::vector<HexVertexId> HexConnectivity::arcChain(const tmesh::TMesh& tm, core::ArcId a) const {
  std::vector<HexVertexId> chain{nodeVertex[tm.arcs[a].from]};
  const auto& inner = arcVertices[a];
  chain.insert(chain.end(), inner.begin(), inner.end());
  chain.push_back(nodeVertex[tm.arcs[a].to]);
  return chain;
}

HexVertexId HexConnectivity::patchPoint(const tmesh::TMesh& tm, const quant::Quantization& q,
                                        core::PatchId p, long s, long t) const {
  const tmesh::Patch& patch = tm.patches[p];
  long w = 0, h = 0;
  for (const tmesh::SideArc& sa : patch.sides[0]) w += q[sa.arc];
  for (const tmesh::SideArc& sa : patch.sides[1]) h += q[sa.arc];
  if (s > 0 && s < w && t > 0 && t < h)
    return patchVertices[p][static_cast<std::size_t>((s - 1) + (w - 1) * (t - 1))];
  // On the boundary: walk the side that contains (s, t).
  const int side = t == 0 ? 0 : s == w ? 1 : t == h ? 2 : 3;
  long pos = side == 0 || side == 2 ? s : t;
  for (const tmesh::SideArc& sa : patch.sides[side]) {
    const long len = q[sa.arc];
    if (pos <= len) {
      const std::vector<HexVertexId> chain = arcChain(tm, sa.arc);
      return chain[static_cast<std::size_t>(sa.forward ? pos : len - pos)];
    }
    pos -= len;
  }
  throw core::Error(core::ErrorCode::kInternal, "patch point outside its patch");
}

}  // namespace flexhex::hex

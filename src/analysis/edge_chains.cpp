#include "flexhex/analysis/detail/edge_chains.hpp"

namespace flexhex::analysis {

std::vector<EdgeChain> traceEdgeChains(
    const mesh::TetMesh& mesh, const std::vector<core::EdgeId>& edges,
    const core::IdVector<core::VertexId, std::vector<core::EdgeId>>& incident,
    const core::IdVector<core::VertexId, std::uint8_t>& isBreak,
    core::IdVector<core::EdgeId, std::uint32_t>& chainOf) {
  chainOf.assign(mesh.numEdges(), kNoChain);
  std::vector<EdgeChain> chains;
  auto otherEnd = [&](core::EdgeId e, core::VertexId v) {
    const auto& ev = mesh.edgeVertices(e);
    return ev[0] == v ? ev[1] : ev[0];
  };
  auto trace = [&](core::VertexId start, core::EdgeId first) {
    EdgeChain c;
    c.vertices.push_back(start);
    const auto id = static_cast<std::uint32_t>(chains.size());
    core::EdgeId e = first;
    core::VertexId v = start;
    while (true) {
      chainOf[e] = id;
      c.edges.push_back(e);
      v = otherEnd(e, v);
      c.vertices.push_back(v);
      if (isBreak[v] || v == start) break;
      const auto& inc = incident[v];
      const core::EdgeId next = inc[0] == e ? inc[1] : inc[0];
      if (chainOf[next] != kNoChain) break;
      e = next;
    }
    c.closed = c.vertices.front() == c.vertices.back() && !isBreak[start];
    chains.push_back(std::move(c));
  };
  for (core::VertexId v : mesh.vertices()) {
    if (!isBreak[v]) continue;
    for (core::EdgeId e : incident[v])
      if (chainOf[e] == kNoChain) trace(v, e);
  }
  for (core::EdgeId e : edges)
    if (chainOf[e] == kNoChain) trace(mesh.edgeVertices(e)[0], e);
  return chains;
}

}  // namespace flexhex::analysis

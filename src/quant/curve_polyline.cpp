// A critical curve's arcs walked as one polyline.
#include "flexhex/quant/detail/curve_polyline.hpp"

#include <cstdint>
#include <map>

namespace flexhex::quant {

std::optional<CurvePolylinePoints> walkCurvePolyline(const mesh::TetMesh& mesh,
                                                     const tmesh::TMesh& tm,
                                                     const std::vector<tmesh::ArcId>& arcs) {
  std::map<std::uint32_t, std::vector<std::size_t>> atNode;  // node → indices into arcs
  for (std::size_t i = 0; i < arcs.size(); ++i) {
    atNode[tm.arcs[arcs[i]].from.index()].push_back(i);
    atNode[tm.arcs[arcs[i]].to.index()].push_back(i);
  }
  CurvePolylinePoints out;
  out.closed = true;
  tmesh::NodeId start = tm.arcs[arcs.front()].from;
  for (const auto& [n, list] : atNode) {
    if (list.size() > 2) return std::nullopt;
    if (list.size() == 1) {
      start = tmesh::NodeId(n);
      out.closed = false;
    }
  }
  std::vector<std::uint8_t> used(arcs.size(), 0);
  out.points.push_back(mesh.position(tm.nodes[start].vertex));
  tmesh::NodeId at = start;
  for (std::size_t step = 0; step < arcs.size(); ++step) {
    std::optional<std::size_t> next;
    for (std::size_t i : atNode[at.index()])
      if (!used[i]) next = i;
    if (!next) return std::nullopt;
    used[*next] = 1;
    const tmesh::Arc& a = tm.arcs[arcs[*next]];
    const bool forward = a.from == at;
    for (std::size_t k = 1; k < a.vertices.size(); ++k)
      out.points.push_back(mesh.position(a.vertices[forward ? k : a.vertices.size() - 1 - k]));
    at = forward ? a.to : a.from;
  }
  return out;
}

}  // namespace flexhex::quant

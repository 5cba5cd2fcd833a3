#include "flexhex/mesh/components.hpp"

#include <limits>
#include <unordered_set>

namespace flexhex::mesh {

TetComponents tetComponents(const TetMesh& mesh, const IdVector<FaceId, std::uint8_t>& separates) {
  constexpr std::uint32_t kUnset = std::numeric_limits<std::uint32_t>::max();
  TetComponents out;
  out.componentOfTet.assign(mesh.numTets(), kUnset);
  std::vector<TetId> stack;
  for (TetId seed : mesh.tets()) {
    if (out.componentOfTet[seed] != kUnset) continue;
    const auto c = static_cast<std::uint32_t>(out.count++);
    out.componentOfTet[seed] = c;
    stack.assign(1, seed);
    while (!stack.empty()) {
      const TetId t = stack.back();
      stack.pop_back();
      for (int f = 0; f < 4; ++f) {
        if (!separates.empty() && separates[mesh.tetFace(t, f)]) continue;
        const HalfFaceId o = mesh.opposite(TetMesh::halfFace(t, f));
        if (!o.isValid()) continue;
        const TetId u = TetMesh::tetOf(o);
        if (out.componentOfTet[u] != kUnset) continue;
        out.componentOfTet[u] = c;
        stack.push_back(u);
      }
    }
  }
  return out;
}

BoundaryComponents boundaryComponents(const TetMesh& mesh) {
  constexpr std::uint32_t kUnset = std::numeric_limits<std::uint32_t>::max();
  BoundaryComponents out;
  out.componentOfFace.assign(mesh.numFaces(), kUnset);
  std::vector<FaceId> stack;
  std::uint32_t count = 0;
  for (FaceId seed : mesh.faces()) {
    if (!mesh.isBoundary(seed) || out.componentOfFace[seed] != kUnset) continue;
    const std::uint32_t c = count++;
    out.componentOfFace[seed] = c;
    stack.assign(1, seed);
    std::unordered_set<std::uint32_t> verts, edges;
    long faces = 0;
    while (!stack.empty()) {
      const FaceId f = stack.back();
      stack.pop_back();
      ++faces;
      const auto& fv = mesh.faceVertices(f);
      for (VertexId v : fv) verts.insert(v.index());
      for (int i = 0; i < 3; ++i) {
        const EdgeId e = mesh.findEdge(fv[i], fv[(i + 1) % 3]);
        edges.insert(e.index());
        for (FaceId g : mesh.edgeFaces(e)) {
          if (!g.isValid() || !mesh.isBoundary(g) || out.componentOfFace[g] != kUnset) continue;
          out.componentOfFace[g] = c;
          stack.push_back(g);
        }
      }
    }
    out.eulerCharacteristic.push_back(static_cast<long>(verts.size()) -
                                      static_cast<long>(edges.size()) + faces);
  }
  return out;
}

}  // namespace flexhex::mesh

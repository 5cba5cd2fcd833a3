#include "flexhex/io/tmesh_vtk.hpp"

#include "flexhex/io/vtk_writer.hpp"

namespace flexhex::io {

std::vector<std::string> writeTMeshVtk(const mesh::SeamlessMap& map, const tmesh::TMesh& tm,
                                       const std::string& prefix, double scale) {
  const mesh::TetMesh& mesh = map.mesh;
  std::vector<std::string> written;
  auto base = [&] {
    VtkGrid g;
    g.points.assign(mesh.positions().begin(), mesh.positions().end());
    return g;
  };
  {
    VtkGrid g = base();
    VtkCellField arc{"arc", {}}, kind{"kind", {}}, index{"index", {}}, length{"length", {}};
    for (core::ArcId a : tm.arcs.ids()) {
      const tmesh::Arc& A = tm.arcs[a];
      for (core::EdgeId e : A.edges) {
        const auto& v = mesh.edgeVertices(e);
        g.addCell(VtkCellType::kLine, {v[0].index(), v[1].index()});
        arc.values.push_back(a.index());
        kind.values.push_back((A.isSingular() ? 1 : 0) + (A.isFeature() ? 2 : 0));
        index.values.push_back(A.singularIndex);
        length.values.push_back(A.length.get_d() * scale);
      }
    }
    g.cellFields = {std::move(arc), std::move(kind), std::move(index), std::move(length)};
    written.push_back(prefix + "_arcs.vtk");
    writeVtk(g, written.back(), "flexhex T-mesh arcs");
  }
  {
    VtkGrid g = base();
    VtkCellField patch{"patch", {}}, boundary{"boundary", {}}, surface{"feature_surface", {}};
    for (core::PatchId p : tm.patches.ids()) {
      const tmesh::Patch& P = tm.patches[p];
      for (core::FaceId f : P.faces) {
        const auto& v = mesh.faceVertices(f);
        g.addCell(VtkCellType::kTriangle, {v[0].index(), v[1].index(), v[2].index()});
        patch.values.push_back(p.index());
        boundary.values.push_back(P.isBoundary() ? 1 : 0);
        surface.values.push_back(
            P.featureSurface.isValid() ? static_cast<double>(P.featureSurface.index()) : -1.0);
      }
    }
    g.cellFields = {std::move(patch), std::move(boundary), std::move(surface)};
    written.push_back(prefix + "_patches.vtk");
    writeVtk(g, written.back(), "flexhex T-mesh patches");
  }
  {
    VtkGrid g = base();
    VtkCellField node{"node", {}}, flags{"flags", {}};
    for (core::NodeId n : tm.nodes.ids()) {
      g.addCell(VtkCellType::kVertex, {tm.nodes[n].vertex.index()});
      node.values.push_back(n.index());
      flags.values.push_back(tm.nodes[n].flags);
    }
    g.cellFields = {std::move(node), std::move(flags)};
    written.push_back(prefix + "_nodes.vtk");
    writeVtk(g, written.back(), "flexhex T-mesh nodes");
  }
  {
    VtkGrid g = base();
    VtkCellField block{"block", {}};
    for (core::TetId t : mesh.tets()) {
      const auto& v = mesh.tetVertices(t);
      g.addCell(VtkCellType::kTetra, {v[0].index(), v[1].index(), v[2].index(), v[3].index()});
      block.values.push_back(tm.blockOfTet[t].index());
    }
    g.cellFields = {std::move(block)};
    written.push_back(prefix + "_blocks.vtk");
    writeVtk(g, written.back(), "flexhex T-mesh blocks");
  }
  return written;
}

}  // namespace flexhex::io

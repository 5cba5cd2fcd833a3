#include "flexhex/io/analysis_vtk.hpp"

#include "flexhex/io/vtk_writer.hpp"
#include "flexhex/mesh/components.hpp"

namespace flexhex::io {
namespace {

VtkGrid withMeshPoints(const mesh::TetMesh& mesh) {
  VtkGrid g;
  g.points.assign(mesh.positions().begin(), mesh.positions().end());
  return g;
}

}  // namespace

std::vector<std::string> writeAnalysisVtk(const mesh::SeamlessMap& map,
                                          const analysis::MapAnalysis& a,
                                          const std::string& prefix) {
  const mesh::TetMesh& mesh = map.mesh;
  std::vector<std::string> written;

  {
    core::IdVector<core::FaceId, std::uint8_t> isWall(mesh.numFaces(), 0);
    for (core::FaceId f : map.walls) isWall[f] = 1;
    const mesh::TetComponents blocks = mesh::tetComponents(mesh, isWall);
    VtkGrid g = withMeshPoints(mesh);
    VtkCellField block{"block", {}}, volume{"param_volume", {}};
    for (core::TetId t : mesh.tets()) {
      const auto& v = mesh.tetVertices(t);
      g.addCell(VtkCellType::kTetra, {v[0].index(), v[1].index(), v[2].index(), v[3].index()});
      block.values.push_back(blocks.componentOfTet[t]);
      volume.values.push_back(mesh::parametricVolume6(map, t).get_d() / 6);
    }
    g.cellFields = {std::move(block), std::move(volume)};
    written.push_back(prefix + "_tets.vtk");
    writeVtk(g, written.back(), "flexhex tets");
  }
  {
    VtkGrid g = withMeshPoints(mesh);
    VtkCellField index{"index", {}}, curve{"curve", {}}, boundary{"boundary", {}};
    for (core::EdgeId e : a.singularities.edges) {
      const auto& v = mesh.edgeVertices(e);
      g.addCell(VtkCellType::kLine, {v[0].index(), v[1].index()});
      index.values.push_back(a.singularities.index[e]);
      curve.values.push_back(a.singularities.curveOfEdge[e].index());
      boundary.values.push_back(mesh.isBoundary(e) ? 1 : 0);
    }
    g.cellFields = {std::move(index), std::move(curve), std::move(boundary)};
    written.push_back(prefix + "_singular_edges.vtk");
    writeVtk(g, written.back(), "flexhex singular edges");
  }
  {
    VtkGrid g = withMeshPoints(mesh);
    VtkCellField curve{"curve", {}}, flags{"flags", {}};
    for (core::EdgeId e : a.features.edges) {
      const auto& v = mesh.edgeVertices(e);
      g.addCell(VtkCellType::kLine, {v[0].index(), v[1].index()});
      curve.values.push_back(a.features.curveOfEdge[e].index());
      flags.values.push_back(a.features.edgeFlags[e]);
    }
    g.cellFields = {std::move(curve), std::move(flags)};
    written.push_back(prefix + "_feature_edges.vtk");
    writeVtk(g, written.back(), "flexhex feature edges");
  }
  {
    VtkGrid g = withMeshPoints(mesh);
    VtkCellField surface{"surface", {}}, flags{"flags", {}};
    for (core::FaceId f : a.features.faces) {
      const auto& v = mesh.faceVertices(f);
      g.addCell(VtkCellType::kTriangle, {v[0].index(), v[1].index(), v[2].index()});
      surface.values.push_back(a.features.surfaceOfFace[f].index());
      flags.values.push_back(a.features.faceFlags[f]);
    }
    g.cellFields = {std::move(surface), std::move(flags)};
    written.push_back(prefix + "_feature_faces.vtk");
    writeVtk(g, written.back(), "flexhex feature faces");
  }
  if (!map.walls.empty()) {
    VtkGrid g = withMeshPoints(mesh);
    for (core::FaceId f : map.walls) {
      const auto& v = mesh.faceVertices(f);
      g.addCell(VtkCellType::kTriangle, {v[0].index(), v[1].index(), v[2].index()});
    }
    written.push_back(prefix + "_walls.vtk");
    writeVtk(g, written.back(), "flexhex wall facets");
  }
  return written;
}

}  // namespace flexhex::io

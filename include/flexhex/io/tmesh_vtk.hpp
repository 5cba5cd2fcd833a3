#pragma once
/// VTK views of a T-mesh, for ParaView:
///   PREFIX_arcs.vtk     arc edges; cell data: arc, kind (0 regular, 1 singular, 2 feature,
///                       3 singular feature), index (singular index), length (ℓ × scale)
///   PREFIX_patches.vtk  patch faces; cell data: patch, boundary, feature_surface (−1: none)
///   PREFIX_nodes.vtk    node vertices; cell data: node, flags (tmesh::NodeFlag bits)
///   PREFIX_blocks.vtk   tets; cell data: block

#include <string>
#include <vector>

#include "flexhex/tmesh/tmesh.hpp"

namespace flexhex::io {

std::vector<std::string> writeTMeshVtk(const mesh::SeamlessMap& map, const tmesh::TMesh& tm,
                                       const std::string& prefix, double scale = 1.0);

}  // namespace flexhex::io

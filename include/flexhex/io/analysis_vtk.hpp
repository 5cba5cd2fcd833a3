#pragma once
/// VTK views of an input map and its analysis, for ParaView:
///   PREFIX_tets.vtk             tets; cell data: block (wall component), param_volume
///   PREFIX_singular_edges.vtk   singular edges; cell data: index, curve, boundary
///   PREFIX_feature_edges.vtk    feature edges; cell data: curve, flags
///   PREFIX_feature_faces.vtk    feature faces; cell data: surface, flags
///   PREFIX_walls.vtk            wall facets (only if the map has walls)

#include <string>
#include <vector>

#include "flexhex/analysis/map_analysis.hpp"

namespace flexhex::io {

/// Writes the files above; returns their paths.
std::vector<std::string> writeAnalysisVtk(const mesh::SeamlessMap& map,
                                          const analysis::MapAnalysis& analysis,
                                          const std::string& prefix);

}  // namespace flexhex::io

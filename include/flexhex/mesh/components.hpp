#pragma once
/// Connected components of tets across faces, optionally blocked at separating faces.

#include <cstdint>
#include <vector>

#include "flexhex/mesh/tet_mesh.hpp"

namespace flexhex::mesh {

struct TetComponents {
  IdVector<TetId, std::uint32_t> componentOfTet;
  std::size_t count = 0;
};

/// Components of tets connected through interior faces f with !separates[f]. `separates` may
/// be empty (no separating faces). O(#tets).
TetComponents tetComponents(const TetMesh& mesh, const IdVector<FaceId, std::uint8_t>& separates);

/// Components of the boundary surface (boundary faces connected across boundary edges) and
/// the Euler characteristic V − E + F of each.
struct BoundaryComponents {
  IdVector<FaceId, std::uint32_t> componentOfFace;  ///< UINT32_MAX for interior faces
  std::vector<long> eulerCharacteristic;
};
BoundaryComponents boundaryComponents(const TetMesh& mesh);

}  // namespace flexhex::mesh

#pragma once
/// A tet mesh with a seamless map (per-tet corner parameters), optional motorcycle-complex
/// wall facets and explicit feature markers: the validated input of every stage (DESIGN §2).

#include <array>
#include <string>
#include <vector>

#include "flexhex/core/rational.hpp"
#include "flexhex/mesh/param_store.hpp"
#include "flexhex/mesh/tet_mesh.hpp"

namespace flexhex::mesh {

using core::Rational;
using core::Vec3Q;

using TetParamsD = std::array<Vec3d, 4>;

/// Features marked explicitly in the input (the boundary and sharp singular edges are added
/// by the analysis, not here). Each list is sorted and free of duplicates.
struct ExplicitFeatures {
  std::vector<VertexId> vertices;
  std::vector<EdgeId> edges;
  std::vector<FaceId> faces;
};

struct SeamlessMap {
  TetMesh mesh;
  /// Exact corner parameters, 4 per tet (packed: read them with `params[t]`, `param`, or
  /// `params.load` in loops; write with `params.set`).
  ParamStore params;
  /// The same parameters rounded to double.
  IdVector<TetId, TetParamsD> paramsD;
  /// Motorcycle-complex wall facets (sorted, unique). Empty for plain files.
  std::vector<FaceId> walls;
  /// Spawn distance of each wall facet (parallel to `walls`), or empty if unknown. Written to
  /// .hexex files; the reader does not keep the column (no stage uses it).
  std::vector<double> wallDistances;
  ExplicitFeatures features;
  /// True if every parameter was written as an integer or num/den (exact input); false if any
  /// used decimal notation (usually only approximately seamless).
  bool exactSyntax = true;
  /// True if the file carried a walls section (even an empty one).
  bool hasWallSection = false;
  /// The file the map was read from (for messages); empty if built in memory.
  std::string source;

  /// Parameter of tet t's local corner c.
  [[nodiscard]] const Vec3Q param(TetId t, int corner) const { return params.corner(t, corner); }
  /// Parameter of vertex v in tet t's chart (v must be a corner of t).
  [[nodiscard]] const Vec3Q param(TetId t, VertexId v) const {
    return params.corner(t, mesh.localCorner(t, v));
  }
};

/// Exact parametric volume ×6 of t in its own chart.
Rational parametricVolume6(const SeamlessMap& map, TetId t);
/// The same for the parameters of tet t in a store (int64 fast path read from the slots).
Rational parametricVolume6(const ParamStore& params, TetId t);
/// The same for corner parameters p: (p1 − p0) × (p2 − p0) · (p3 − p0).
Rational parametricVolume6(const TetParams& p);

/// Rebuilds the double mirror from the exact parameters.
void refreshDoubleParams(SeamlessMap& map);

}  // namespace flexhex::mesh

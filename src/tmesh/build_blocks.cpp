// T-mesh step 1: blocks = tet components separated by walls; a transition-free chart per block.
#include <string>

#include "build_detail.hpp"
#include "flexhex/core/format.hpp"
#include "flexhex/mesh/param_volume.hpp"

namespace flexhex::tmesh::detail {

std::string BuildContext::edgeName(EdgeId e) const {
  return mesh::edgeName(mesh(), e);
}

std::string BuildContext::faceName(FaceId f) const {
  return mesh::faceName(mesh(), f);
}

void BuildContext::fail(core::ErrorCode code, const std::string& message) const {
  throw core::Error(code, "T-mesh from walls: " + message, {map.source, 0});
}

void buildBlocks(BuildContext& ctx) {
  const mesh::TetMesh& mesh = ctx.mesh();
  TMesh& tm = ctx.tm;
  ctx.isWall.assign(mesh.numFaces(), 0);
  for (FaceId f : ctx.map.walls) ctx.isWall[f] = 1;
  for (FaceId f : mesh.faces())
    if (mesh.isBoundary(f)) ctx.isWall[f] = 1;

  // A wall sheet must end on other walls or on the boundary; a free border would leave both
  // sides of the sheet in one block, which is reported more clearly here than as a bad box.
  for (EdgeId e : mesh.edges()) {
    if (mesh.isBoundary(e)) continue;
    int walls = 0;
    for (FaceId f : mesh.edgeFaces(e)) walls += ctx.isWall[f];
    if (walls == 1) {
      ctx.fail(core::ErrorCode::kInvalidInput,
               "the wall sheet ends inside the volume at " + ctx.edgeName(e) +
                   " (walls must end on other walls or on the boundary)");
    }
  }
  // Every feature face must lie on a wall (features are carried by T-mesh elements).
  for (FaceId f : ctx.map.features.faces) {
    if (!ctx.isWall[f]) {
      ctx.fail(
          core::ErrorCode::kInvalidInput,
          "feature " + ctx.faceName(f) + " is not a wall facet (no T-mesh patch can carry it)");
    }
  }

  tm.blockOfTet.assign(mesh.numTets(), BlockId::invalid());
  tm.tetToBlock.assignIdentity(mesh.numTets());
  std::vector<TetId> stack;
  std::vector<FaceId> inconsistentFaces;
  for (TetId seed : mesh.tets()) {
    if (tm.blockOfTet[seed].isValid()) continue;
    const BlockId b = tm.blocks.emplace_back();
    tm.blockOfTet[seed] = b;
    tm.blocks[b].tets.push_back(seed);
    stack.assign(1, seed);
    bool toroidal = false;
    while (!stack.empty()) {
      const TetId t = stack.back();
      stack.pop_back();
      for (int lf = 0; lf < 4; ++lf) {
        const FaceId f = mesh.tetFace(t, lf);
        if (ctx.isWall[f]) continue;
        const core::HalfFaceId o = mesh.opposite(mesh::TetMesh::halfFace(t, lf));
        const TetId u = mesh::TetMesh::tetOf(o);
        // chart(u) → chart(t) → block chart. Across most faces the transition is the
        // identity and u simply shares t's entry (no exact arithmetic).
        const bool plain = ctx.analysis.transitions.isIdentityAcross(o);
        if (!tm.blockOfTet[u].isValid()) {
          tm.blockOfTet[u] = b;
          if (plain)
            tm.tetToBlock.copy(u, t);
          else
            tm.tetToBlock.set(u, ctx.analysis.transitions.across(o).then(tm.tetToBlock[t]));
          tm.blocks[b].tets.push_back(u);
          stack.push_back(u);
        } else if (plain ? !tm.tetToBlock.sameAs(u, t)
                         : !tm.tetToBlock.equals(
                               u, ctx.analysis.transitions.across(o).then(tm.tetToBlock[t]))) {
          toroidal = true;
          inconsistentFaces.push_back(f);
        }
      }
    }
    if (toroidal) tm.diagnostics.toroidalBlocks.push_back(b);
  }
  if (!tm.diagnostics.toroidalBlocks.empty()) {
    const BlockId b = tm.diagnostics.toroidalBlocks.front();
    ctx.fail(core::ErrorCode::kUnsupported,
             std::to_string(tm.diagnostics.toroidalBlocks.size()) +
                 " block(s) have no transition-free chart (toroidal, or a singular edge inside "
                 "the block); first: block " +
                 std::to_string(b.index()) + " with " + std::to_string(tm.blocks[b].tets.size()) +
                 " tets, inconsistent across " + ctx.faceName(inconsistentFaces.front()) +
                 ". Splitting such blocks with an extra wall is not implemented.");
  }

  // Boxes: bounding box of the block in its chart, which must be filled exactly.
  mesh::TetParams corners;  // reused across tets
  for (BlockId b : tm.blocks.ids()) {
    Block& block = tm.blocks[b];
    bool first = true;
    mesh::Volume6Sum volumeSum;  // exact, on machine words where the packed values allow
    for (TetId t : block.tets) {
      volumeSum.add(ctx.map.params, t);
      ctx.map.params.load(t, corners);
      for (int c = 0; c < 4; ++c) {
        const Vec3Q p = tm.tetToBlock.apply(t, corners[c]);
        if (first) {
          block.boxMin = p;
          block.boxMax = p;
          first = false;
        }
        for (int i = 0; i < 3; ++i) {
          if (p[i] < block.boxMin[i]) block.boxMin[i] = p[i];
          if (p[i] > block.boxMax[i]) block.boxMax[i] = p[i];
        }
      }
    }
    const Rational volume6 = volumeSum.value();
    const Vec3Q ext = block.boxMax - block.boxMin;
    const Rational boxVolume6 = ext[0] * ext[1] * ext[2] * 6;
    if (volume6 != boxVolume6) {
      ctx.fail(core::ErrorCode::kInvalidInput,
               "block " + std::to_string(b.index()) + " (" + std::to_string(block.tets.size()) +
                   " tets) is not a parametric box: its tets have volume " +
                   core::formatNumber(volume6.get_d() / 6) + " but its bounding box " +
                   core::formatNumber(boxVolume6.get_d() / 6) + " (a wall is missing?)");
    }
    // Every wall half-face of the block lies in a box side plane.
    for (TetId t : block.tets) {
      for (int lf = 0; lf < 4; ++lf) {
        const FaceId f = mesh.tetFace(t, lf);
        if (!ctx.isWall[f]) continue;
        const auto& v = mesh.faceVertices(f);
        const Vec3Q p0 = ctx.positionInBlock(t, v[0]);
        const Vec3Q p1 = ctx.positionInBlock(t, v[1]);
        const Vec3Q p2 = ctx.positionInBlock(t, v[2]);
        bool onSide = false;
        for (int i = 0; i < 3 && !onSide; ++i) {
          onSide = p0[i] == p1[i] && p0[i] == p2[i] &&
                   (p0[i] == block.boxMin[i] || p0[i] == block.boxMax[i]);
        }
        if (!onSide) {
          ctx.fail(core::ErrorCode::kInvalidInput,
                   "wall " + ctx.faceName(f) + " of block " + std::to_string(b.index()) +
                       " does not lie on a side of the block's parametric box");
        }
      }
    }
  }
}

}  // namespace flexhex::tmesh::detail

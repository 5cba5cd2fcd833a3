// T-mesh step 2: where wall sheets continue flat across an edge, the two wall faces belong to
// one patch; every other wall edge is an arc edge.
#include <cmath>
#include <numeric>
#include <string>

#include "build_detail.hpp"

namespace flexhex::tmesh::detail {
namespace {

/// Two wall faces meeting flat at an edge, with the half-faces that face the same side.
struct FlatJoint {
  FaceId a, b;
  core::HalfFaceId sameSideA, sameSideB;
};

}  // namespace

void buildPatches(BuildContext& ctx) {
  const mesh::TetMesh& mesh = ctx.mesh();
  TMesh& tm = ctx.tm;
  const auto& sing = ctx.analysis.singularities;
  const auto& feat = ctx.analysis.features;
  ctx.isArcEdge.assign(mesh.numEdges(), 0);

  std::vector<FlatJoint> joints;
  std::vector<std::size_t> wallAt;  // positions in the fan's face list
  for (EdgeId e : mesh.edges()) {
    const auto fan = mesh.edgeFan(e);
    const auto faces = mesh.edgeFaces(e);
    wallAt.clear();
    for (std::size_t k = 0; k < faces.size(); ++k)
      if (ctx.isWall[faces[k]]) wallAt.push_back(k);
    if (wallAt.empty()) continue;
    if (wallAt.size() == 1) {
      ctx.fail(core::ErrorCode::kInvalidInput,
               "the wall sheet ends inside the volume at " + ctx.edgeName(e) +
                   " (walls must end on other walls or on the boundary)");
    }
    bool flat = false;
    if (wallAt.size() == 2) {
      // Angle from wall face i to wall face j through fan tets i .. j-1.
      const std::size_t i = wallAt[0], j = wallAt[1];
      double gap = 0;
      for (std::size_t k = i; k < j; ++k) gap += analysis::dihedralQuarterTurns(ctx.map, fan[k], e);
      const double total = sing.angleQuarterTurns[e];
      // Flat: a half turn on each side (interior) or on the one side (boundary).
      flat = std::abs(gap - 2) < 0.25 && (mesh.isBoundary(e) || std::abs(total - gap - 2) < 0.25);
      if (flat && !sing.isSingular(e) && !feat.isFeature(e)) {
        const core::HalfFaceId ha =
            mesh::TetMesh::halfFace(fan[i], mesh.localFace(fan[i], faces[i]));
        const core::HalfFaceId hb =
            mesh::TetMesh::halfFace(fan[j - 1], mesh.localFace(fan[j - 1], faces[j]));
        joints.push_back({faces[i], faces[j], ha, hb});
        continue;
      }
    }
    ctx.isArcEdge[e] = 1;
  }

  // Every singular and feature edge must be an arc edge (on the wall network).
  for (EdgeId e : sing.edges) {
    if (!ctx.isArcEdge[e]) {
      ctx.fail(
          core::ErrorCode::kInvalidInput,
          "singular " + ctx.edgeName(e) + " does not lie on a wall (no T-mesh arc can carry it)");
    }
  }
  for (EdgeId e : feat.edges) {
    if (!ctx.isArcEdge[e]) {
      ctx.fail(
          core::ErrorCode::kInvalidInput,
          "feature " + ctx.edgeName(e) + " does not lie on a wall (no T-mesh arc can carry it)");
    }
  }

  // Patches: flood fill over flat joints, propagating which half-face is on side 0.
  std::vector<std::vector<std::uint32_t>> jointsOfFace(mesh.numFaces());
  for (std::uint32_t k = 0; k < joints.size(); ++k) {
    jointsOfFace[joints[k].a.index()].push_back(k);
    jointsOfFace[joints[k].b.index()].push_back(k);
  }
  tm.patchOfFace.assign(mesh.numFaces(), PatchId::invalid());
  ctx.side0HalfFace.assign(mesh.numFaces(), core::HalfFaceId::invalid());
  auto otherHalf = [&](FaceId f, core::HalfFaceId h) {
    const auto& hf = mesh.faceHalfFaces(f);
    return hf[0] == h ? hf[1] : hf[0];
  };
  std::vector<FaceId> stack;
  for (FaceId seed : mesh.faces()) {
    if (!ctx.isWall[seed] || tm.patchOfFace[seed].isValid()) continue;
    const PatchId p = tm.patches.emplace_back();
    tm.patchOfFace[seed] = p;
    ctx.side0HalfFace[seed] = mesh.faceHalfFaces(seed)[0];
    stack.assign(1, seed);
    while (!stack.empty()) {
      const FaceId f = stack.back();
      stack.pop_back();
      tm.patches[p].faces.push_back(f);
      for (std::uint32_t k : jointsOfFace[f.index()]) {
        const FlatJoint& j = joints[k];
        const bool fIsA = j.a == f;
        const FaceId g = fIsA ? j.b : j.a;
        const core::HalfFaceId hf = fIsA ? j.sameSideA : j.sameSideB;
        const core::HalfFaceId hg = fIsA ? j.sameSideB : j.sameSideA;
        const core::HalfFaceId side0 = ctx.side0HalfFace[f] == hf ? hg : otherHalf(g, hg);
        if (!tm.patchOfFace[g].isValid()) {
          tm.patchOfFace[g] = p;
          ctx.side0HalfFace[g] = side0;
          stack.push_back(g);
        } else if (ctx.side0HalfFace[g] != side0) {
          ctx.fail(core::ErrorCode::kInvalidInput, "patch " + std::to_string(p.index()) +
                                                       " is one-sided (its sides swap at " +
                                                       ctx.faceName(g) + ")");
        }
      }
    }
  }
}

}  // namespace flexhex::tmesh::detail

// T-mesh step 3: nodes where arc edges end, branch, turn or change their incident patches;
// arcs as the maximal chains of arc edges between nodes.
#include <algorithm>
#include <string>

#include "build_detail.hpp"

namespace flexhex::tmesh::detail {
namespace {

/// Patches of the wall faces at e, ascending.
std::vector<PatchId> patchesAtEdge(const BuildContext& ctx, EdgeId e) {
  std::vector<PatchId> out;
  for (FaceId f : ctx.mesh().edgeFaces(e))
    if (ctx.isWall[f]) out.push_back(ctx.tm.patchOfFace[f]);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

/// Direction of e (from `from` to its other end) in the chart of the block on side 0 of one of
/// its wall faces, if e is axis aligned there.
std::optional<core::Vec3Q> edgeVectorInPatchChart(const BuildContext& ctx, EdgeId e, VertexId from,
                                                  FaceId wallFace) {
  const core::HalfFaceId h = ctx.side0HalfFace[wallFace];
  const TetId t = mesh::TetMesh::tetOf(h);
  const auto& ev = ctx.mesh().edgeVertices(e);
  const VertexId to = ev[0] == from ? ev[1] : ev[0];
  return ctx.positionInBlock(t, to) - ctx.positionInBlock(t, from);
}

Rational axisLength(const core::Vec3Q& d) {
  Rational len = 0;
  for (int i = 0; i < 3; ++i) len += abs(d[i]);
  return len;
}

int nonZeroAxes(const core::Vec3Q& d) {
  int n = 0;
  for (int i = 0; i < 3; ++i) n += sgn(d[i]) != 0;
  return n;
}

}  // namespace

void buildArcsAndNodes(BuildContext& ctx) {
  const mesh::TetMesh& mesh = ctx.mesh();
  TMesh& tm = ctx.tm;
  const auto& sing = ctx.analysis.singularities;
  const auto& feat = ctx.analysis.features;

  core::IdVector<EdgeId, std::vector<PatchId>> edgePatches(mesh.numEdges());
  core::IdVector<VertexId, std::vector<EdgeId>> arcEdgesAt(mesh.numVertices());
  for (EdgeId e : mesh.edges()) {
    if (!ctx.isArcEdge[e]) continue;
    edgePatches[e] = patchesAtEdge(ctx, e);
    for (VertexId v : mesh.edgeVertices(e)) arcEdgesAt[v].push_back(e);
  }
  auto firstWallFace = [&](EdgeId e) {
    for (FaceId f : mesh.edgeFaces(e))
      if (ctx.isWall[f]) return f;
    return FaceId::invalid();
  };

  tm.nodeOfVertex.assign(mesh.numVertices(), NodeId::invalid());
  auto makeNode = [&](VertexId v) {
    if (tm.nodeOfVertex[v].isValid()) return;
    Node n;
    n.vertex = v;
    if (feat.isFeature(v) || feat.isCurveBreak[v]) n.flags |= kNodeFeature;
    if (feat.isSingularBreak[v]) n.flags |= kNodeSingularBreak;
    if (sing.isNode[v]) n.flags |= kNodeSingular;
    if (mesh.isBoundary(v)) n.flags |= kNodeBoundary;
    tm.nodeOfVertex[v] = tm.nodes.push_back(std::move(n));
  };
  for (VertexId v : mesh.vertices()) {
    const auto& inc = arcEdgesAt[v];
    if (inc.empty()) {
      if (feat.isFeature(v)) {
        ctx.fail(core::ErrorCode::kInvalidInput,
                 "feature vertex " + std::to_string(v.index()) + " does not lie on a T-mesh arc");
      }
      continue;
    }
    bool isNode = inc.size() != 2 || feat.isFeature(v) || feat.isCurveBreak[v] || sing.isNode[v];
    if (!isNode) isNode = edgePatches[inc[0]] != edgePatches[inc[1]];
    if (!isNode)
      isNode = sing.index[inc[0]] != sing.index[inc[1]] ||
               feat.curveOfEdge[inc[0]] != feat.curveOfEdge[inc[1]];
    if (!isNode) {
      // Same patches on both sides: compare directions in the chart of a common patch.
      const FaceId wall = firstWallFace(inc[0]);
      FaceId wall1 = FaceId::invalid();
      for (FaceId f : mesh.edgeFaces(inc[1]))
        if (ctx.isWall[f] && ctx.tm.patchOfFace[f] == ctx.tm.patchOfFace[wall]) wall1 = f;
      const auto d0 = edgeVectorInPatchChart(ctx, inc[0], v, wall);
      const auto d1 = edgeVectorInPatchChart(ctx, inc[1], v, wall1.isValid() ? wall1 : wall);
      bool straight = true;
      for (int i = 0; i < 3; ++i) straight = straight && sgn((*d0)[i]) == -sgn((*d1)[i]);
      isNode = !straight;
    }
    if (isNode) makeNode(v);
  }

  // Arcs.
  tm.arcOfEdge.assign(mesh.numEdges(), ArcId::invalid());
  auto otherEnd = [&](EdgeId e, VertexId v) {
    const auto& ev = mesh.edgeVertices(e);
    return ev[0] == v ? ev[1] : ev[0];
  };
  auto trace = [&](VertexId start, EdgeId first) {
    Arc arc;
    const ArcId id = ArcId::fromIndex(tm.arcs.size());
    arc.vertices.push_back(start);
    std::vector<Rational> prefix;
    Rational length = 0;
    EdgeId e = first;
    VertexId v = start;
    while (true) {
      tm.arcOfEdge[e] = id;
      arc.edges.push_back(e);
      const core::Vec3Q d = *edgeVectorInPatchChart(ctx, e, v, firstWallFace(e));
      if (nonZeroAxes(d) != 1) {
        ctx.fail(core::ErrorCode::kInvalidInput,
                 ctx.edgeName(e) + " where walls meet is not along a parametric axis");
      }
      prefix.push_back(length);
      length += axisLength(d);
      v = otherEnd(e, v);
      arc.vertices.push_back(v);
      if (tm.nodeOfVertex[v].isValid()) break;
      const auto& inc = arcEdgesAt[v];
      e = inc[0] == e ? inc[1] : inc[0];
    }
    arc.from = tm.nodeOfVertex[start];
    arc.to = tm.nodeOfVertex[v];
    arc.length = length;
    arc.singularIndex = sing.index[first];
    arc.onBoundary = true;
    for (EdgeId ae : arc.edges) arc.onBoundary = arc.onBoundary && mesh.isBoundary(ae);
    arc.featureCurve = feat.curveOfEdge[first];
    arc.patches = edgePatches[first];
    tm.nodes[arc.from].arcs.push_back(id);
    if (arc.to != arc.from) tm.nodes[arc.to].arcs.push_back(id);
    tm.arcs.push_back(std::move(arc));
    ctx.arcPrefix.push_back(std::move(prefix));
  };
  for (NodeId n : tm.nodes.ids()) {
    const VertexId v = tm.nodes[n].vertex;
    for (EdgeId e : arcEdgesAt[v])
      if (!tm.arcOfEdge[e].isValid()) trace(v, e);
  }
  // Closed arcs without any node: give each a node so that every arc has two ends.
  for (EdgeId e : mesh.edges()) {
    if (!ctx.isArcEdge[e] || tm.arcOfEdge[e].isValid()) continue;
    const VertexId v = mesh.edgeVertices(e)[0];
    makeNode(v);
    ++tm.diagnostics.closedArcsSplit;
    trace(v, e);
  }
}

}  // namespace flexhex::tmesh::detail

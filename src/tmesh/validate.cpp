#include "flexhex/tmesh/validate.hpp"

#include <algorithm>
#include <string>

#include "flexhex/core/error.hpp"
#include "flexhex/mesh/param_volume.hpp"

namespace flexhex::tmesh {
namespace {

using core::HalfFaceId;
using mesh::TetMesh;

class Validator {
 public:
  Validator(const mesh::SeamlessMap& map, const analysis::MapAnalysis& a, const TMesh& tm,
            std::size_t max)
      : map_(map), a_(a), tm_(tm), max_(max) {}

  ValidationReport run() {
    checkEmbedding();
    checkBlocks();
    checkPatches();
    checkArcs();
    checkBlockIncidences();
    return std::move(report_);
  }

 private:
  const TetMesh& mesh() const { return map_.mesh; }

  void problem(const std::string& what) {
    ++report_.count;
    if (report_.problems.size() < max_) report_.problems.push_back(what);
  }

  Vec3Q inBlock(TetId t, VertexId v) const { return tm_.tetToBlock.apply(t, map_.param(t, v)); }

  bool isWall(FaceId f) const { return tm_.patchOfFace[f].isValid(); }

  void checkEmbedding() {
    if (tm_.blockOfTet.size() != mesh().numTets() || tm_.patchOfFace.size() != mesh().numFaces() ||
        tm_.arcOfEdge.size() != mesh().numEdges() ||
        tm_.nodeOfVertex.size() != mesh().numVertices()) {
      problem("embedding arrays do not match the tet mesh sizes");
      return;
    }
    std::size_t tets = 0;
    for (BlockId b : tm_.blocks.ids()) {
      for (TetId t : tm_.blocks[b].tets) {
        ++tets;
        if (tm_.blockOfTet[t] != b)
          problem("tet " + std::to_string(t.index()) + " listed in a block it does not map to");
      }
    }
    if (tets != mesh().numTets()) problem("blocks do not partition the tets");
    for (TetId t : mesh().tets())
      if (!tm_.blockOfTet[t].isValid())
        problem("tet " + std::to_string(t.index()) + " is in no block");
    // Both directions of every embedding map.
    core::IdVector<VertexId, NodeId> nodeAt(mesh().numVertices());
    for (NodeId n : tm_.nodes.ids()) nodeAt[tm_.nodes[n].vertex] = n;
    for (VertexId v : mesh().vertices())
      if (tm_.nodeOfVertex[v] != nodeAt[v])
        problem("node/vertex maps disagree at vertex " + std::to_string(v.index()));
    core::IdVector<EdgeId, ArcId> arcAt(mesh().numEdges());
    for (ArcId a : tm_.arcs.ids())
      for (EdgeId e : tm_.arcs[a].edges) arcAt[e] = a;
    for (EdgeId e : mesh().edges())
      if (tm_.arcOfEdge[e] != arcAt[e])
        problem("arc/edge maps disagree at edge " + std::to_string(e.index()));
    core::IdVector<FaceId, PatchId> patchAt(mesh().numFaces());
    for (PatchId p : tm_.patches.ids())
      for (FaceId f : tm_.patches[p].faces) patchAt[f] = p;
    for (FaceId f : mesh().faces())
      if (tm_.patchOfFace[f] != patchAt[f])
        problem("patch/face maps disagree at face " + std::to_string(f.index()));
    // Patch faces are exactly the walls and the boundary.
    core::IdVector<FaceId, std::uint8_t> wall(mesh().numFaces(), 0);
    for (FaceId f : map_.walls) wall[f] = 1;
    for (FaceId f : mesh().faces()) {
      const bool expected = wall[f] || mesh().isBoundary(f);
      if (expected != isWall(f)) {
        problem(std::string(expected ? "wall or boundary face outside every patch"
                                     : "non-wall face in a patch") +
                " (face " + std::to_string(f.index()) + ")");
      }
    }
    for (FaceId f : a_.features.faces)
      if (!isWall(f)) problem("feature face " + std::to_string(f.index()) + " lies on no patch");
  }

  void checkBlocks() {
    for (BlockId b : tm_.blocks.ids()) {
      const Block& block = tm_.blocks[b];
      const std::string name = "block " + std::to_string(b.index());
      mesh::Volume6Sum volumeSum;  // exact, on machine words where the packed values allow
      for (TetId t : block.tets) {
        volumeSum.add(map_.params, t);
        for (VertexId v : mesh().tetVertices(t)) {
          const Vec3Q p = inBlock(t, v);
          for (int i = 0; i < 3; ++i)
            if (p[i] < block.boxMin[i] || p[i] > block.boxMax[i])
              problem(name + ": a tet corner lies outside its box");
        }
        // Transition-free: across every non-wall face inside the block the charts agree.
        for (int lf = 0; lf < 4; ++lf) {
          const FaceId f = mesh().tetFace(t, lf);
          if (isWall(f)) continue;
          const HalfFaceId o = mesh().opposite(TetMesh::halfFace(t, lf));
          const TetId u = TetMesh::tetOf(o);
          if (tm_.blockOfTet[u] != b)
            problem(name + ": a non-wall face separates it from another block");
          else if (a_.transitions.isIdentityAcross(o)
                       ? !tm_.tetToBlock.sameAs(t, u)
                       : !tm_.tetToBlock.equals(u,
                                                a_.transitions.across(o).then(tm_.tetToBlock[t])))
            problem(name + ": its chart is not transition-free");
        }
      }
      const Vec3Q ext = block.boxMax - block.boxMin;
      for (int i = 0; i < 3; ++i)
        if (sgn(ext[i]) <= 0) problem(name + ": box has non-positive extent");
      if (volumeSum.value() != ext[0] * ext[1] * ext[2] * 6)
        problem(name + ": tets do not fill its box exactly");
    }
  }

  void checkPatches() {
    const auto& feat = a_.features;
    for (PatchId p : tm_.patches.ids()) {
      const Patch& patch = tm_.patches[p];
      const std::string name = "patch " + std::to_string(p.index());
      // Opposite sides: exactly equal parametric length, equal to W and H.
      std::array<Rational, 4> len;
      for (int s = 0; s < 4; ++s) {
        len[s] = 0;
        for (const SideArc& sa : patch.sides[s]) len[s] += tm_.arcs[sa.arc].length;
        if (patch.sides[s].empty()) problem(name + ": side " + std::to_string(s) + " has no arc");
      }
      if (len[0] != len[2] || len[0] != patch.width)
        problem(name + ": sides 0 and 2 differ in length");
      if (len[1] != len[3] || len[1] != patch.height)
        problem(name + ": sides 1 and 3 differ in length");
      // Sides are chains of collinear arcs in the half-0 block chart.
      const Block& b0 = tm_.blocks[patch.blocks[0]];
      const BlockPatch& bp = b0.patches[patch.blockPatch[0]];
      if (bp.patch != p || bp.half != 0) problem(name + ": block incidence does not point back");
      const Vec3Q& origin = b0.nodes[bp.corner].position;
      const Vec3Q s = bp.dirS.vector<Rational>(), t = bp.dirT.vector<Rational>();
      const std::array<Vec3Q, 4> starts{origin, origin + s * patch.width, origin + t * patch.height,
                                        origin};
      const std::array<Vec3Q, 4> dirs{s, t, s, t};
      for (int side = 0; side < 4; ++side) {
        Vec3Q at = starts[side];
        for (const SideArc& sa : patch.sides[side]) {
          const Arc& arc = tm_.arcs[sa.arc];
          const Vec3Q next = at + dirs[side] * arc.length;
          // The arc's end vertices must sit at `at` and `next` in the block chart.
          const VertexId first = tm_.nodes[sa.forward ? arc.from : arc.to].vertex;
          const VertexId last = tm_.nodes[sa.forward ? arc.to : arc.from].vertex;
          if (!positionInBlockIs(patch.blocks[0], first, at) ||
              !positionInBlockIs(patch.blocks[0], last, next))
            problem(name + ": side " + std::to_string(side) +
                    " is not a straight chain of its arcs");
          at = next;
        }
      }
      if (patch.isBoundary() && !patch.transition.isIdentity())
        problem(name + ": boundary patch with a transition");
      // Half 1's frame is half 0's mapped through the transition.
      if (!patch.isBoundary()) {
        const Block& b1 = tm_.blocks[patch.blocks[1]];
        const BlockPatch& bp1 = b1.patches[patch.blockPatch[1]];
        if (bp1.patch != p || bp1.half != 1)
          problem(name + ": half-1 block incidence does not point back");
        if (bp1.dirS != patch.transition.apply(bp.dirS) ||
            bp1.dirT != patch.transition.apply(bp.dirT) ||
            b1.nodes[bp1.corner].position != patch.transition.apply(origin))
          problem(name + ": half-1 frame is not the transition of the half-0 frame");
      }
      // Arc::patches lists every patch whose sides contain the arc.
      for (const auto& side : patch.sides)
        for (const SideArc& sa : side) {
          const auto& ps = tm_.arcs[sa.arc].patches;
          if (!std::binary_search(ps.begin(), ps.end(), p))
            problem(name + ": an arc of its sides does not list it");
        }
      // One transition between the halves; the other side sees its inverse.
      for (FaceId f : patch.faces) {
        const auto& hf = mesh().faceHalfFaces(f);
        if (patch.isBoundary() != mesh().isBoundary(f))
          problem(name + ": boundary and interior faces mixed");
        if (patch.isBoundary()) continue;
        for (int k = 0; k < 2; ++k) {
          const HalfFaceId h = hf[k];
          const TetId t0 = TetMesh::tetOf(h), t1 = TetMesh::tetOf(hf[1 - k]);
          const Transition tr =
              tm_.tetToBlock[t0].inverse().then(a_.transitions.across(h)).then(tm_.tetToBlock[t1]);
          // Which side is half 0: the half-face whose tet is in blocks[0] and maps the frame.
          const bool fromHalf0 = tm_.blockOfTet[t0] == patch.blocks[0] &&
                                 (tr == patch.transition || tm_.blockOfTet[t1] != patch.blocks[0]);
          if (fromHalf0) {
            if (tr != patch.transition) problem(name + ": transition differs across its faces");
          } else if (tr != patch.transition.inverse()) {
            problem(name + ": the two half-patch transitions are not inverse");
          }
        }
      }
      // No singular or feature edge inside the patch; one feature surface at most.
      for (FaceId f : patch.faces) {
        if (feat.surfaceOfFace[f] != patch.featureSurface)
          problem(name + ": crosses a feature-surface border");
        const auto& v = mesh().faceVertices(f);
        for (int i = 0; i < 3; ++i) {
          const EdgeId e = mesh().findEdge(v[i], v[(i + 1) % 3]);
          if (tm_.arcOfEdge[e].isValid()) continue;
          if (a_.singularities.isSingular(e)) problem(name + ": contains a singular edge inside");
          if (feat.isFeature(e)) problem(name + ": contains a feature edge inside");
        }
      }
    }
  }

  bool positionInBlockIs(BlockId b, VertexId v, const Vec3Q& p) const {
    for (TetId t : mesh().vertexTets(v))
      if (tm_.blockOfTet[t] == b && inBlock(t, v) == p) return true;
    return false;
  }

  void checkArcs() {
    const auto& sing = a_.singularities;
    const auto& feat = a_.features;
    for (EdgeId e : sing.edges)
      if (!tm_.arcOfEdge[e].isValid())
        problem("singular edge " + std::to_string(e.index()) + " lies on no arc");
    for (EdgeId e : feat.edges)
      if (!tm_.arcOfEdge[e].isValid())
        problem("feature edge " + std::to_string(e.index()) + " lies on no arc");
    for (ArcId a : tm_.arcs.ids()) {
      const Arc& arc = tm_.arcs[a];
      const std::string name = "arc " + std::to_string(a.index());
      if (arc.vertices.size() != arc.edges.size() + 1 || arc.edges.empty()) {
        problem(name + ": malformed chain");
        continue;
      }
      if (tm_.nodes[arc.from].vertex != arc.vertices.front() ||
          tm_.nodes[arc.to].vertex != arc.vertices.back())
        problem(name + ": does not start and end at its nodes");
      for (std::size_t k = 1; k + 1 < arc.vertices.size(); ++k)
        if (tm_.nodeOfVertex[arc.vertices[k]].isValid()) problem(name + ": passes through a node");
      Rational length = 0;
      for (std::size_t k = 0; k < arc.edges.size(); ++k) {
        const EdgeId e = arc.edges[k];
        const auto& ev = mesh().edgeVertices(e);
        if (!((ev[0] == arc.vertices[k] && ev[1] == arc.vertices[k + 1]) ||
              (ev[1] == arc.vertices[k] && ev[0] == arc.vertices[k + 1])))
          problem(name + ": edges and vertices disagree");
        if (sing.index[e] != arc.singularIndex) problem(name + ": singular index changes along it");
        if (feat.curveOfEdge[e] != arc.featureCurve)
          problem(name + ": feature curve changes along it");
        const TetId t = mesh().edgeFan(e).front();
        const Vec3Q d = map_.param(t, ev[1]) - map_.param(t, ev[0]);
        int nonzero = 0;
        for (int i = 0; i < 3; ++i) {
          nonzero += sgn(d[i]) != 0;
          length += abs(d[i]);
        }
        if (nonzero != 1) problem(name + ": an edge is not axis aligned");
      }
      if (length != arc.length) problem(name + ": stored length is not its parametric length");
    }
  }

  void checkBlockIncidences() {
    for (BlockId b : tm_.blocks.ids()) {
      const Block& block = tm_.blocks[b];
      const std::string name = "block " + std::to_string(b.index());
      for (const BlockNode& bn : block.nodes)
        if (!positionInBlockIs(b, tm_.nodes[bn.node].vertex, bn.position))
          problem(name + ": a node is not where it says");
      for (const BlockArc& ba : block.arcs) {
        const Arc& arc = tm_.arcs[ba.arc];
        const Vec3Q expected =
            block.nodes[ba.from].position + ba.direction.vector<Rational>() * arc.length;
        if (block.nodes[ba.from].node != arc.from || block.nodes[ba.to].node != arc.to ||
            block.nodes[ba.to].position != expected)
          problem(name + ": arc " + std::to_string(ba.arc.index()) +
                  " is not straight between its nodes");
      }
      for (int c = 0; c < kBoxCorners; ++c) {
        Vec3Q p;
        for (int i = 0; i < 3; ++i) p[i] = (c >> i) & 1 ? block.boxMax[i] : block.boxMin[i];
        if (block.nodes[block.corners[c]].position != p)
          problem(name + ": corner " + std::to_string(c) + " misplaced");
      }
      for (int k = 0; k < kBoxEdges; ++k) {
        Rational total = 0;
        const int axis = k / 4, a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
        const Rational& c1 = k & 1 ? block.boxMax[a1] : block.boxMin[a1];
        const Rational& c2 = k & 2 ? block.boxMax[a2] : block.boxMin[a2];
        for (std::uint32_t ai : block.boxEdges[k]) {
          const BlockArc& ba = block.arcs[ai];
          const Vec3Q& p = block.nodes[ba.from].position;
          if (core::axisIndex(ba.direction.axis()) != axis || p[a1] != c1 || p[a2] != c2)
            problem(name + ": an arc listed on box edge " + std::to_string(k) + " is not on it");
          total += tm_.arcs[ba.arc].length;
        }
        if (total != block.boxMax[axis] - block.boxMin[axis])
          problem(name + ": box edge " + std::to_string(k) + " not covered");
      }
      std::size_t sidePatches = 0;
      for (int side = 0; side < 6; ++side) {
        const Direction d = Direction::fromIndex(side);
        const int axis = core::axisIndex(d.axis());
        for (std::uint32_t pi : block.boxSides[side]) {
          ++sidePatches;
          const BlockPatch& bp = block.patches[pi];
          const Rational& plane = d.isPositive() ? block.boxMax[axis] : block.boxMin[axis];
          if (bp.side != d || block.nodes[bp.corner].position[axis] != plane ||
              bp.dirS.axis() == d.axis() || bp.dirT.axis() == d.axis() ||
              bp.dirS.axis() == bp.dirT.axis())
            problem(name + ": a patch listed on box side " + std::to_string(side) +
                    " is not on it");
        }
      }
      if (sidePatches != block.patches.size()) problem(name + ": patches not all on box sides");
    }
  }

  const mesh::SeamlessMap& map_;
  const analysis::MapAnalysis& a_;
  const TMesh& tm_;
  std::size_t max_;
  ValidationReport report_;
};

}  // namespace

ValidationReport validate(const mesh::SeamlessMap& map, const analysis::MapAnalysis& analysis,
                          const TMesh& tmesh, std::size_t maxProblems) {
  return Validator(map, analysis, tmesh, maxProblems).run();
}

void validateOrThrow(const mesh::SeamlessMap& map, const analysis::MapAnalysis& analysis,
                     const TMesh& tmesh) {
  const ValidationReport r = validate(map, analysis, tmesh);
  if (r.ok()) return;
  std::string msg = "T-mesh validation found " + std::to_string(r.count) + " problem(s):";
  for (const std::string& p : r.problems) msg += "\n  " + p;
  throw core::Error(core::ErrorCode::kInvalidStructure, msg, {map.source, 0});
}

}  // namespace flexhex::tmesh

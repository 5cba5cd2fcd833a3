// T-mesh step 4: what each block sees of its boundary (nodes, arcs, patch halves, keyed by
// position in the block chart), box corners/edges/sides, patch frames, sides and transitions.
#include <algorithm>
#include <map>
#include <string>

#include "build_detail.hpp"

namespace flexhex::tmesh::detail {
namespace {

using core::Axis;
using core::HalfFaceId;

std::optional<Direction> directionOf(const Vec3Q& d) {
  int axis = -1;
  for (int i = 0; i < 3; ++i) {
    if (sgn(d[i]) == 0) continue;
    if (axis >= 0) return std::nullopt;
    axis = i;
  }
  if (axis < 0) return std::nullopt;
  return Direction(core::axisFromIndex(axis), sgn(d[axis]) > 0);
}

/// Per patch half seen from one block: the faces' corner positions, for the rectangle.
struct HalfPatchScratch {
  PatchId patch;
  std::uint8_t half = 0;
  int normalAxis = -1;
  Rational plane;
  Vec3Q lo, hi;
  Rational area2;  ///< twice the sum of face areas in the plane
  bool empty = true;
};

Rational planarArea2(const Vec3Q& a, const Vec3Q& b, const Vec3Q& c, int i, int j) {
  const Rational x = (b[i] - a[i]) * (c[j] - a[j]) - (b[j] - a[j]) * (c[i] - a[i]);
  return abs(x);
}

class BlockIncidenceBuilder {
 public:
  BlockIncidenceBuilder(BuildContext& ctx, BlockId b)
      : ctx_(ctx), b_(b), block_(ctx.tm.blocks[b]) {}

  void run() {
    collectNodes();
    collectArcs();
    collectPatchHalves();
    findCorners();
    findBoxEdges();
  }

 private:
  const mesh::TetMesh& mesh() const { return ctx_.mesh(); }
  std::string blockName() const { return "block " + std::to_string(b_.index()); }

  std::uint32_t nodeAt(const Vec3Q& p, const std::string& what) const {
    const auto it = nodeAtPosition_.find(p);
    if (it == nodeAtPosition_.end()) {
      ctx_.fail(core::ErrorCode::kInvalidInput,
                what + " of " + blockName() + " is not at a T-mesh node");
    }
    return it->second;
  }

  void collectNodes() {
    std::map<NodeId, int> seen;
    for (TetId t : block_.tets) {
      for (VertexId v : mesh().tetVertices(t)) {
        const NodeId n = ctx_.tm.nodeOfVertex[v];
        if (!n.isValid()) continue;
        Vec3Q p = ctx_.positionInBlock(t, v);
        auto [it, inserted] =
            nodeAtPosition_.try_emplace(p, static_cast<std::uint32_t>(block_.nodes.size()));
        if (inserted) {
          block_.nodes.push_back({n, std::move(p)});
          if (++seen[n] > 1) selfAdjacent_ = true;
        } else if (block_.nodes[it->second].node != n) {
          ctx_.fail(core::ErrorCode::kInternal, "two nodes at one position of " + blockName());
        }
      }
    }
  }

  void collectArcs() {
    std::map<std::pair<ArcId, Vec3Q>, std::uint32_t, ArcKeyLess> seen;
    std::map<ArcId, int> count;
    for (TetId t : block_.tets) {
      for (int le = 0; le < 6; ++le) {
        const EdgeId e = mesh().tetEdge(t, le);
        const ArcId a = ctx_.tm.arcOfEdge[e];
        if (!a.isValid()) continue;
        const Arc& arc = ctx_.tm.arcs[a];
        const auto k = static_cast<std::size_t>(std::find(arc.edges.begin(), arc.edges.end(), e) -
                                                arc.edges.begin());
        const Vec3Q p0 = ctx_.positionInBlock(t, arc.vertices[k]);
        const Vec3Q p1 = ctx_.positionInBlock(t, arc.vertices[k + 1]);
        const std::optional<Direction> d = directionOf(p1 - p0);
        if (!d)
          ctx_.fail(core::ErrorCode::kInvalidInput, "arc edge not axis aligned in " + blockName());
        const Vec3Q dv = d->vector<Rational>();
        Vec3Q start = p0 - dv * ctx_.arcPrefix[a][k];
        if (seen.contains({a, start})) continue;
        const Vec3Q end = start + dv * arc.length;
        BlockArc ba;
        ba.arc = a;
        ba.direction = *d;
        ba.from = nodeAt(start, "start of arc " + std::to_string(a.index()));
        ba.to = nodeAt(end, "end of arc " + std::to_string(a.index()));
        if (block_.nodes[ba.from].node != arc.from || block_.nodes[ba.to].node != arc.to) {
          ctx_.fail(core::ErrorCode::kInvalidInput,
                    "arc " + std::to_string(a.index()) + " is not straight in " + blockName());
        }
        seen.emplace(std::pair(a, std::move(start)),
                     static_cast<std::uint32_t>(block_.arcs.size()));
        block_.arcs.push_back(ba);
        if (++count[a] > 1) selfAdjacent_ = true;
      }
    }
  }

  void collectPatchHalves() {
    std::map<std::pair<PatchId, std::uint8_t>, HalfPatchScratch> halves;
    for (TetId t : block_.tets) {
      for (int lf = 0; lf < 4; ++lf) {
        const FaceId f = mesh().tetFace(t, lf);
        if (!ctx_.isWall[f]) continue;
        const HalfFaceId h = mesh::TetMesh::halfFace(t, lf);
        const PatchId p = ctx_.tm.patchOfFace[f];
        const std::uint8_t half = ctx_.side0HalfFace[f] == h ? 0 : 1;
        HalfPatchScratch& s = halves[{p, half}];
        s.patch = p;
        s.half = half;
        const auto& v = mesh().faceVertices(f);
        const Vec3Q q0 = ctx_.positionInBlock(t, v[0]);
        const Vec3Q q1 = ctx_.positionInBlock(t, v[1]);
        const Vec3Q q2 = ctx_.positionInBlock(t, v[2]);
        int axis = -1;
        for (int i = 0; i < 3; ++i)
          if (q0[i] == q1[i] && q0[i] == q2[i]) axis = i;
        if (s.empty) {
          s.normalAxis = axis;
          s.plane = q0[axis];
          s.lo = q0;
          s.hi = q0;
          s.area2 = 0;
          s.empty = false;
        } else if (axis != s.normalAxis || q0[axis] != s.plane) {
          ctx_.fail(core::ErrorCode::kInvalidInput,
                    "patch " + std::to_string(p.index()) + " is not planar in " + blockName());
        }
        for (const Vec3Q* q : {&q0, &q1, &q2}) {
          for (int i = 0; i < 3; ++i) {
            if ((*q)[i] < s.lo[i]) s.lo[i] = (*q)[i];
            if ((*q)[i] > s.hi[i]) s.hi[i] = (*q)[i];
          }
        }
        s.area2 += planarArea2(q0, q1, q2, (axis + 1) % 3, (axis + 2) % 3);
      }
    }
    std::map<PatchId, int> count;
    for (auto& [key, s] : halves) {
      const int k = s.normalAxis;
      const int i = (k + 1) % 3, j = (k + 2) % 3;
      if (s.area2 != (s.hi[i] - s.lo[i]) * (s.hi[j] - s.lo[j]) * 2) {
        ctx_.fail(core::ErrorCode::kInvalidInput,
                  "patch " + std::to_string(s.patch.index()) + " is not a rectangle in " +
                      blockName() + " (a feature or singular curve ends inside it?)");
      }
      BlockPatch bp;
      bp.patch = s.patch;
      bp.half = s.half;
      const bool atMax = s.plane == block_.boxMax[k];
      if (!atMax && s.plane != block_.boxMin[k]) {
        ctx_.fail(core::ErrorCode::kInternal, "patch off the box sides of " + blockName());
      }
      bp.side = Direction(core::axisFromIndex(k), atMax);
      bp.dirS = Direction(core::axisFromIndex(i), true);
      bp.dirT = Direction(core::axisFromIndex(j), true);
      bp.corner = nodeAt(s.lo, "corner of patch " + std::to_string(s.patch.index()));
      const auto index = static_cast<std::uint32_t>(block_.patches.size());
      block_.boxSides[bp.side.index()].push_back(index);
      Patch& patch = ctx_.tm.patches[s.patch];
      patch.blocks[s.half] = b_;
      patch.blockPatch[s.half] = index;
      block_.patches.push_back(bp);
      halfExtent_.push_back(s.hi - s.lo);
      if (++count[s.patch] > 1) selfAdjacent_ = true;
    }
    if (selfAdjacent_) ctx_.tm.diagnostics.selfAdjacentBlocks.push_back(b_);
  }

  void findCorners() {
    for (int c = 0; c < kBoxCorners; ++c) {
      Vec3Q p;
      for (int a = 0; a < 3; ++a) p[a] = (c >> a) & 1 ? block_.boxMax[a] : block_.boxMin[a];
      block_.corners[c] = nodeAt(p, "box corner " + std::to_string(c));
    }
  }

  void findBoxEdges() {
    for (std::uint32_t ai = 0; ai < block_.arcs.size(); ++ai) {
      const BlockArc& ba = block_.arcs[ai];
      const int a = core::axisIndex(ba.direction.axis());
      const Vec3Q& p = block_.nodes[ba.from].position;
      const int a1 = (a + 1) % 3, a2 = (a + 2) % 3;
      const bool on1 = p[a1] == block_.boxMin[a1] || p[a1] == block_.boxMax[a1];
      const bool on2 = p[a2] == block_.boxMin[a2] || p[a2] == block_.boxMax[a2];
      if (!on1 || !on2) continue;
      const int k =
          4 * a + (p[a1] == block_.boxMax[a1] ? 1 : 0) + (p[a2] == block_.boxMax[a2] ? 2 : 0);
      block_.boxEdges[k].push_back(ai);
    }
    for (int k = 0; k < kBoxEdges; ++k) {
      auto& list = block_.boxEdges[k];
      const int a = k / 4;
      auto low = [&](std::uint32_t ai) -> const Rational& {
        const BlockArc& ba = block_.arcs[ai];
        return ba.direction.isPositive() ? block_.nodes[ba.from].position[a]
                                         : block_.nodes[ba.to].position[a];
      };
      std::sort(list.begin(), list.end(),
                [&](std::uint32_t x, std::uint32_t y) { return low(x) < low(y); });
      Rational at = block_.boxMin[a];
      for (std::uint32_t ai : list) {
        if (low(ai) != at) {
          ctx_.fail(core::ErrorCode::kInvalidInput, "box edge " + std::to_string(k) + " of " +
                                                        blockName() + " is not covered by arcs");
        }
        at += ctx_.tm.arcs[block_.arcs[ai].arc].length;
      }
      if (at != block_.boxMax[a]) {
        ctx_.fail(core::ErrorCode::kInvalidInput, "box edge " + std::to_string(k) + " of " +
                                                      blockName() + " is not covered by arcs");
      }
    }
  }

  struct ArcKeyLess {
    bool operator()(const std::pair<ArcId, Vec3Q>& x, const std::pair<ArcId, Vec3Q>& y) const {
      if (x.first != y.first) return x.first < y.first;
      return Vec3QLess()(x.second, y.second);
    }
  };

 public:
  /// Extent (hi − lo) of each collected patch half, parallel to block.patches.
  std::vector<Vec3Q> halfExtent_;

 private:
  BuildContext& ctx_;
  BlockId b_;
  Block& block_;
  std::map<Vec3Q, std::uint32_t, Vec3QLess> nodeAtPosition_;
  bool selfAdjacent_ = false;
};

/// Sides of a patch from its half-0 block: the block's arcs along the rectangle's edges.
void buildPatchSides(BuildContext& ctx, PatchId p, const Vec3Q& extent) {
  Patch& patch = ctx.tm.patches[p];
  const Block& block = ctx.tm.blocks[patch.blocks[0]];
  const BlockPatch& bp = block.patches[patch.blockPatch[0]];
  const int s = core::axisIndex(bp.dirS.axis()), t = core::axisIndex(bp.dirT.axis());
  const Vec3Q& origin = block.nodes[bp.corner].position;
  patch.width = extent[s];
  patch.height = extent[t];
  const int k = core::axisIndex(bp.side.axis());
  // side: (running axis, fixed axis, fixed value)
  const std::array<std::tuple<int, int, Rational>, 4> sides{{{s, t, origin[t]},
                                                             {t, s, origin[s] + patch.width},
                                                             {s, t, origin[t] + patch.height},
                                                             {t, s, origin[s]}}};
  for (int side = 0; side < 4; ++side) {
    const auto& [run, fixed, value] = sides[side];
    std::vector<std::pair<Rational, SideArc>> found;
    for (const BlockArc& ba : block.arcs) {
      if (core::axisIndex(ba.direction.axis()) != run) continue;
      const Vec3Q& a = block.nodes[ba.from].position;
      const Vec3Q& b = block.nodes[ba.to].position;
      if (a[k] != origin[k] || a[fixed] != value) continue;
      const Rational lo = std::min(a[run], b[run]), hi = std::max(a[run], b[run]);
      const Rational& start = origin[run];
      const Rational end = start + (run == s ? patch.width : patch.height);
      if (lo < start || hi > end) continue;
      found.push_back({lo, SideArc{ba.arc, ba.direction.isPositive()}});
    }
    std::sort(found.begin(), found.end(),
              [](const auto& x, const auto& y) { return x.first < y.first; });
    Rational at = origin[run];
    for (const auto& [lo, sa] : found) {
      if (lo != at) {
        ctx.fail(core::ErrorCode::kInvalidInput, "side " + std::to_string(side) + " of patch " +
                                                     std::to_string(p.index()) +
                                                     " is not a chain of arcs");
      }
      at += ctx.tm.arcs[sa.arc].length;
      patch.sides[side].push_back(sa);
    }
    if (at != origin[run] + (run == s ? patch.width : patch.height)) {
      ctx.fail(core::ErrorCode::kInvalidInput, "side " + std::to_string(side) + " of patch " +
                                                   std::to_string(p.index()) +
                                                   " is not covered by arcs");
    }
  }
}

}  // namespace

void buildIncidences(BuildContext& ctx) {
  TMesh& tm = ctx.tm;
  for (Patch& p : tm.patches) p.blocks = {BlockId::invalid(), BlockId::invalid()};
  std::vector<std::vector<Vec3Q>> extents(tm.blocks.size());
  for (BlockId b : tm.blocks.ids()) {
    BlockIncidenceBuilder builder(ctx, b);
    builder.run();
    extents[b.index()] = std::move(builder.halfExtent_);
  }

  const auto& feat = ctx.analysis.features;
  for (PatchId p : tm.patches.ids()) {
    Patch& patch = tm.patches[p];
    if (!patch.blocks[0].isValid()) ctx.fail(core::ErrorCode::kInternal, "patch without a block");
    // Transition between the two block charts, the same across every face of the patch.
    if (patch.blocks[1].isValid()) {
      bool first = true;
      for (FaceId f : patch.faces) {
        const HalfFaceId h0 = ctx.side0HalfFace[f];
        const HalfFaceId h1 = ctx.mesh().opposite(h0);
        const TetId t0 = mesh::TetMesh::tetOf(h0), t1 = mesh::TetMesh::tetOf(h1);
        Transition tr = tm.tetToBlock[t0]
                            .inverse()
                            .then(ctx.analysis.transitions.across(h0))
                            .then(tm.tetToBlock[t1]);
        if (first) {
          patch.transition = std::move(tr);
          first = false;
        } else if (tr != patch.transition) {
          ctx.fail(core::ErrorCode::kInvalidInput,
                   "patch " + std::to_string(p.index()) +
                       " has no single transition between its blocks");
        }
      }
      // Half 1's frame is half 0's frame mapped through the transition.
      Block& b1 = tm.blocks[patch.blocks[1]];
      BlockPatch& bp1 = b1.patches[patch.blockPatch[1]];
      const Block& b0 = tm.blocks[patch.blocks[0]];
      const BlockPatch& bp0 = b0.patches[patch.blockPatch[0]];
      bp1.dirS = patch.transition.apply(bp0.dirS);
      bp1.dirT = patch.transition.apply(bp0.dirT);
      const Vec3Q corner = patch.transition.apply(b0.nodes[bp0.corner].position);
      auto it = std::find_if(b1.nodes.begin(), b1.nodes.end(),
                             [&](const BlockNode& n) { return n.position == corner; });
      if (it == b1.nodes.end()) {
        ctx.fail(core::ErrorCode::kInvalidInput,
                 "patch " + std::to_string(p.index()) +
                     ": its transition does not map its corner onto a node");
      }
      bp1.corner = static_cast<std::uint32_t>(it - b1.nodes.begin());
    }
    buildPatchSides(ctx, p, extents[patch.blocks[0].index()][patch.blockPatch[0]]);
    // Feature surface: all faces of the patch on one feature surface, or none.
    const core::FeatureSurfaceId fs = feat.surfaceOfFace[patch.faces.front()];
    for (FaceId f : patch.faces) {
      if (feat.surfaceOfFace[f] != fs) {
        ctx.fail(core::ErrorCode::kInvalidInput,
                 "patch " + std::to_string(p.index()) +
                     " crosses the border of a feature surface at " + ctx.faceName(f));
      }
    }
    patch.featureSurface = fs;
  }

  // T-junction nodes: on some block's boundary but not one of its corners.
  for (const Block& block : tm.blocks) {
    std::vector<std::uint8_t> isCorner(block.nodes.size(), 0);
    for (std::uint32_t c : block.corners) isCorner[c] = 1;
    for (std::size_t i = 0; i < block.nodes.size(); ++i)
      if (!isCorner[i]) tm.nodes[block.nodes[i].node].flags |= kNodeTJunction;
  }
}

}  // namespace flexhex::tmesh::detail

// Initial hex vertex positions through the seamless map (DESIGN §3.5 steps 2–3).
#include "flexhex/hex/placement.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "flexhex/core/error.hpp"
#include "flexhex/hex/detail/simplex_locator.hpp"
#include "flexhex/hex/feature_projection.hpp"
#include "flexhex/quant/integer_grid_graph.hpp"

namespace flexhex::hex {
namespace {

using core::Vec3d;

/// Constraint ranks, most constrained first (see placement.hpp).
enum Rank : std::uint8_t {
  kFeatureNodeRank,
  kFeatureCurveRank,
  kSurfaceRank,
  kNodeRank,
  kArcRank,
  kPatchRank,
  kBlockRank,
  kNoRank,
};

Vec3d lerp(const Vec3d& a, const Vec3d& b, double f) {
  return a + (b - a) * f;
}

class Placer {
 public:
  Placer(const mesh::SeamlessMap& map, const tmesh::TMesh& tm, const quant::Quantization& q,
         const HexConnectivity& c, const GridRefinement* refinement)
      : map_(map),
        tm_(tm),
        q_(q),
        c_(c),
        refinement_(refinement),
        rank_(c.numVertices, kNoRank),
        sum_(c.numVertices, Vec3d(0, 0, 0)),
        count_(c.numVertices, 0) {
    out_.constraint.assign(c.numVertices, VertexConstraint::kFree);
    out_.curve.assign(c.numVertices, core::FeatureCurveId());
    out_.surface.assign(c.numVertices, core::FeatureSurfaceId());
  }

  PlacedHexMesh run() {
    forEachPoint([&](HexVertexId v, Rank r, const auto&) { offer(v, r); });
    forEachPoint([&](HexVertexId v, Rank r, const auto& position) {
      // Interior block points are met once per incident hex; take each position once.
      if (r == rank_[v] && !(r == kBlockRank && count_[v] > 0)) add(v, position());
    });
    // The mesh keeps the connectivity's ids as its plain vertex and hex indices.
    out_.mesh.positions.resize(c_.numVertices);
    std::optional<FeatureProjectors> features;
    for (HexVertexId v : count_.ids()) {
      core::require(count_[v] > 0, "hex vertex " + std::to_string(v.index()) + " was not placed");
      Vec3d x = sum_[v] * (1.0 / count_[v]);
      // An average of several points of a curved feature lies off it: project it back.
      if (count_[v] > 1 && (rank_[v] == kFeatureCurveRank || rank_[v] == kSurfaceRank)) {
        if (!features) features.emplace(map_, tm_);
        x = rank_[v] == kFeatureCurveRank ? features->onCurve(out_.curve[v.index()], x)
                                          : features->onSurface(out_.surface[v.index()], x);
      }
      out_.mesh.positions[v.index()] = x;
    }
    out_.mesh.hexes.reserve(c_.hexes.size());
    for (HexId h : c_.hexes.ids()) {
      mesh::HexMesh::Hex hex{};
      for (std::size_t k = 0; k < 8; ++k) hex[k] = c_.hexes[h][k].index();
      out_.mesh.hexes.push_back(hex);
      out_.mesh.hexTag.push_back(static_cast<std::int32_t>(c_.hexBlock[h].index()));
    }
    return std::move(out_);
  }

 private:
  /// Calls visit(vertex, rank, positionFn) for every grid point of every element.
  template <class Visit>
  void forEachPoint(Visit&& visit) {
    for (core::NodeId n : tm_.nodes.ids()) {
      const HexVertexId v = c_.nodeVertex[n];
      visit(v, nodeRank(n, v), [&] { return map_.mesh.position(tm_.nodes[n].vertex); });
    }
    for (core::ArcId a : tm_.arcs.ids()) {
      const std::vector<HexVertexId>& points = c_.arcVertices[a];
      for (std::size_t t = 0; t < points.size(); ++t)
        visit(points[t], arcRank(a, points[t]), [&, t] { return arcPoint(a, t + 1); });
    }
    for (core::PatchId p : tm_.patches.ids()) {
      const std::vector<HexVertexId>& points = c_.patchVertices[p];
      if (points.empty()) continue;
      const long w = sideLength(p, 0);
      for (std::size_t k = 0; k < points.size(); ++k) {
        const long s = static_cast<long>(k) % (w - 1) + 1;
        const long t = static_cast<long>(k) / (w - 1) + 1;
        visit(points[k], patchRank(p, points[k]), [&, s, t] { return patchPoint(p, s, t); });
      }
    }
    for (HexId h : c_.hexes.ids()) {
      for (std::size_t k = 0; k < 8; ++k) {
        const HexVertexId v = c_.hexes[h][k];
        if (c_.vertexOrigin[v] != VertexOrigin::kBlockInterior) continue;
        const core::Vec3i g = c_.hexCell[h] + core::Vec3i(mesh::kHexCornerOffsets[k][0],
                                                          mesh::kHexCornerOffsets[k][1],
                                                          mesh::kHexCornerOffsets[k][2]);
        const core::BlockId b = c_.hexBlock[h];
        visit(v, kBlockRank, [&, b, g] { return blockPoint(b, g); });
      }
    }
  }

  void offer(HexVertexId v, Rank r) { rank_[v] = std::min(rank_[v], r); }

  void add(HexVertexId v, const Vec3d& p) {
    sum_[v] += p;
    ++count_[v];
  }

  Rank nodeRank(core::NodeId n, HexVertexId v) {
    const tmesh::Node& node = tm_.nodes[n];
    if (node.flags & tmesh::kNodeFeature) return bind(v, kFeatureNodeRank);
    for (core::ArcId a : node.arcs)
      if (tm_.arcs[a].isFeature()) return bindCurve(v, tm_.arcs[a].featureCurve);
    // On a feature surface (boundary or interior) or at least on the boundary.
    for (core::ArcId a : node.arcs)
      for (core::PatchId p : tm_.arcs[a].patches)
        if (tm_.patches[p].featureSurface.isValid())
          return bindSurface(v, tm_.patches[p].featureSurface);
    if (node.flags & tmesh::kNodeBoundary) return bindSurface(v, core::FeatureSurfaceId());
    return kNodeRank;
  }

  Rank arcRank(core::ArcId a, HexVertexId v) {
    const tmesh::Arc& arc = tm_.arcs[a];
    if (arc.isFeature()) return bindCurve(v, arc.featureCurve);
    for (core::PatchId p : arc.patches)
      if (tm_.patches[p].featureSurface.isValid())
        return bindSurface(v, tm_.patches[p].featureSurface);
    if (arc.onBoundary) return bindSurface(v, core::FeatureSurfaceId());
    return kArcRank;
  }

  Rank patchRank(core::PatchId p, HexVertexId v) {
    const tmesh::Patch& patch = tm_.patches[p];
    if (patch.featureSurface.isValid() || patch.isBoundary())
      return bindSurface(v, patch.featureSurface);
    return kPatchRank;
  }

  // Record the binding that goes with a rank if it is the best one seen so far.
  Rank bind(HexVertexId v, Rank r) {
    if (r < rank_[v]) out_.constraint[v.index()] = VertexConstraint::kFeatureNode;
    return r;
  }
  Rank bindCurve(HexVertexId v, core::FeatureCurveId c) {
    if (kFeatureCurveRank < rank_[v]) {
      out_.constraint[v.index()] = VertexConstraint::kFeatureCurve;
      out_.curve[v.index()] = c;
    }
    return kFeatureCurveRank;
  }
  Rank bindSurface(HexVertexId v, core::FeatureSurfaceId s) {
    if (kSurfaceRank < rank_[v]) {
      out_.constraint[v.index()] = VertexConstraint::kSurface;
      out_.surface[v.index()] = s;
    }
    return kSurfaceRank;
  }

  long sideLength(core::PatchId p, int side) const {
    long n = 0;
    for (const tmesh::SideArc& sa : tm_.patches[p].sides[static_cast<std::size_t>(side)])
      n += q_[sa.arc];
    return n;
  }

  /// Parametric length of a mesh edge (any chart: transitions are isometries).
  double edgeLength(core::EdgeId e) const {
    const core::TetId t = map_.mesh.edgeFan(e).front();
    const auto& ev = map_.mesh.edgeVertices(e);
    const auto& pd = map_.paramsD[t];
    const Vec3d d = pd[static_cast<std::size_t>(map_.mesh.localCorner(t, ev[1]))] -
                    pd[static_cast<std::size_t>(map_.mesh.localCorner(t, ev[0]))];
    return std::sqrt(core::dot(d, d));
  }

  Vec3d arcPoint(core::ArcId a, std::size_t t) {
    const tmesh::Arc& arc = tm_.arcs[a];
    std::vector<double>& cumulative = arcCumulative_[a];
    if (cumulative.empty()) {
      cumulative.push_back(0);
      for (core::EdgeId e : arc.edges) cumulative.push_back(cumulative.back() + edgeLength(e));
    }
    const double fraction = refinement_ ? refinedFraction(refinement_->arc[a], static_cast<long>(t))
                                        : static_cast<double>(t) / static_cast<double>(q_[a]);
    const double target = cumulative.back() * fraction;
    const std::size_t i = std::min<std::size_t>(
        static_cast<std::size_t>(std::upper_bound(cumulative.begin(), cumulative.end(), target) -
                                 cumulative.begin()),
        cumulative.size() - 1);
    const std::size_t k = std::max<std::size_t>(i, 1) - 1;
    const double span = cumulative[k + 1] - cumulative[k];
    const double f = span > 0 ? std::clamp((target - cumulative[k]) / span, 0.0, 1.0) : 0.0;
    return lerp(map_.mesh.position(arc.vertices[k]), map_.mesh.position(arc.vertices[k + 1]), f);
  }

  /// Corners of tet t in the chart of its block, converted (exactly, then to double) once:
  /// a tet can serve a block locator and several patch locators.
  const std::array<Vec3d, 4>& blockChartCorners(core::TetId t) {
    if (!chartCornersDone_[t]) {
      for (int c = 0; c < 4; ++c)
        chartCorners_[t][static_cast<std::size_t>(c)] =
            core::toDouble(tm_.tetToBlock.apply(t, map_.param(t, c)));
      chartCornersDone_[t] = 1;
    }
    return chartCorners_[t];
  }

  Vec3d patchPoint(core::PatchId p, long s, long t) {
    const tmesh::Patch& patch = tm_.patches[p];
    const tmesh::Block& block = tm_.blocks[patch.blocks[0]];
    const tmesh::BlockPatch& bp = block.patches[patch.blockPatch[0]];
    const auto axisS = static_cast<std::size_t>(core::axisIndex(bp.dirS.axis()));
    const auto axisT = static_cast<std::size_t>(core::axisIndex(bp.dirT.axis()));
    std::optional<PatchLocation>& loc = patchLocators_[p];
    if (!loc) {
      std::vector<SimplexLocator<2>::Simplex> triangles;
      std::vector<std::array<core::VertexId, 3>> vertices;
      for (core::FaceId f : patch.faces) {
        const core::HalfFaceId hf = tm_.side0HalfFace[f];
        const core::TetId tet = mesh::TetMesh::tetOf(hf);
        const std::array<Vec3d, 4>& x = blockChartCorners(tet);
        const auto& fc =
            mesh::kFaceCorners[static_cast<std::size_t>(mesh::TetMesh::localFaceOf(hf))];
        SimplexLocator<2>::Simplex tri{};
        std::array<core::VertexId, 3> vs{};
        for (std::size_t i = 0; i < 3; ++i) {
          const Vec3d& xi = x[static_cast<std::size_t>(fc[i])];
          tri[i] = {xi[axisS], xi[axisT]};
          vs[i] = map_.mesh.tetVertices(tet)[static_cast<std::size_t>(fc[i])];
        }
        triangles.push_back(tri);
        vertices.push_back(vs);
      }
      loc.emplace(PatchLocation{SimplexLocator<2>(std::move(triangles)), std::move(vertices),
                                sideLength(p, 0), sideLength(p, 1)});
    }
    const Vec3d corner = core::toDouble(block.nodes[bp.corner].position);
    const double fs = refinement_ ? refinedFraction(refinement_->patch[p][0], s)
                                  : static_cast<double>(s) / static_cast<double>(loc->width);
    const double ft = refinement_ ? refinedFraction(refinement_->patch[p][1], t)
                                  : static_cast<double>(t) / static_cast<double>(loc->height);
    const Vec3d x = corner + bp.dirS.vector<double>() * (fs * core::toDouble(patch.width)) +
                    bp.dirT.vector<double>() * (ft * core::toDouble(patch.height));
    const auto hit = loc->locator.locate({x[axisS], x[axisT]});
    core::require(hit.simplex >= 0, "patch " + std::to_string(p.index()) + " has no faces");
    if (hit.outside > 1e-9) ++out_.offElement;
    Vec3d pos(0, 0, 0);
    for (std::size_t i = 0; i < 3; ++i)
      pos += map_.mesh.position(loc->vertices[static_cast<std::size_t>(hit.simplex)][i]) *
             hit.weights[i];
    return pos;
  }

  Vec3d blockPoint(core::BlockId b, const core::Vec3i& g) {
    const tmesh::Block& block = tm_.blocks[b];
    std::optional<BlockLocation>& loc = blockLocators_[b];
    if (!loc) {
      std::vector<SimplexLocator<3>::Simplex> tets;
      for (core::TetId t : block.tets) {
        const std::array<Vec3d, 4>& x = blockChartCorners(t);
        SimplexLocator<3>::Simplex s{};
        for (std::size_t i = 0; i < 4; ++i) s[i] = {x[i][0], x[i][1], x[i][2]};
        tets.push_back(s);
      }
      loc.emplace(
          BlockLocation{SimplexLocator<3>(std::move(tets)), quant::blockExtent(tm_, b, q_)});
    }
    const Vec3d lo = core::toDouble(block.boxMin), hi = core::toDouble(block.boxMax);
    std::array<double, 3> x{};
    for (std::size_t a = 0; a < 3; ++a) {
      const double f = refinement_
                           ? refinedFraction(refinement_->block[b][a], g[a])
                           : static_cast<double>(g[a]) / static_cast<double>(loc->extent[a]);
      x[a] = lo[a] + (hi[a] - lo[a]) * f;
    }
    const auto hit = loc->locator.locate(x);
    core::require(hit.simplex >= 0, "block " + std::to_string(b.index()) + " has no tets");
    if (hit.outside > 1e-9) ++out_.offElement;
    const core::TetId t = block.tets[static_cast<std::size_t>(hit.simplex)];
    Vec3d pos(0, 0, 0);
    for (std::size_t i = 0; i < 4; ++i)
      pos += map_.mesh.position(map_.mesh.tetVertices(t)[i]) * hit.weights[i];
    return pos;
  }

  struct PatchLocation {
    SimplexLocator<2> locator;
    std::vector<std::array<core::VertexId, 3>> vertices;  ///< per triangle
    long width = 0, height = 0;                           ///< quantized W × H
  };
  struct BlockLocation {
    SimplexLocator<3> locator;
    core::Vec3i extent;  ///< quantized extents
  };

  const mesh::SeamlessMap& map_;
  const tmesh::TMesh& tm_;
  const quant::Quantization& q_;
  const HexConnectivity& c_;
  const GridRefinement* refinement_;  ///< null: uniform t/q fractions
  core::IdVector<HexVertexId, Rank> rank_;
  core::IdVector<HexVertexId, Vec3d> sum_;
  core::IdVector<HexVertexId, int> count_;
  core::IdVector<core::ArcId, std::vector<double>> arcCumulative_{tm_.arcs.size()};
  core::IdVector<core::PatchId, std::optional<PatchLocation>> patchLocators_{tm_.patches.size()};
  core::IdVector<core::BlockId, std::optional<BlockLocation>> blockLocators_{tm_.blocks.size()};
  core::IdVector<core::TetId, std::array<Vec3d, 4>> chartCorners_{map_.mesh.numTets()};
  core::IdVector<core::TetId, std::uint8_t> chartCornersDone_{map_.mesh.numTets(), 0};
  PlacedHexMesh out_;
};

}  // namespace

PlacedHexMesh placeHexMesh(const mesh::SeamlessMap& map, const tmesh::TMesh& tm,
                           const quant::Quantization& q, const HexConnectivity& connectivity,
                           const GridRefinement* refinement) {
  core::require(q.size() == tm.arcs.size(), "quantization has the wrong number of arcs");
  core::require(!refinement || (refinement->arc.size() == tm.arcs.size() &&
                                refinement->patch.size() == tm.patches.size() &&
                                refinement->block.size() == tm.blocks.size()),
                "grid refinement does not match the T-mesh");
  return Placer(map, tm, q, connectivity, refinement).run();
}

}  // namespace flexhex::hex

#include "flexhex/quant/critical_entities.hpp"

#include <algorithm>
#include <map>
#include <set>

namespace flexhex::quant {

std::string_view toString(EntityKind kind) {
  switch (kind) {
    case EntityKind::kFeatureNode:
      return "feature node";
    case EntityKind::kFeatureCurve:
      return "feature curve";
    case EntityKind::kFeatureSurface:
      return "feature surface";
    case EntityKind::kSingularNode:
      return "singular node";
    case EntityKind::kSingularCurve:
      return "singular curve";
  }
  return "?";
}

bool CriticalEntities::areAdjacent(std::int32_t a, std::int32_t b) const {
  const auto& adj = entities[static_cast<std::size_t>(a)].adjacent;
  return std::binary_search(adj.begin(), adj.end(), static_cast<std::uint32_t>(b));
}

CriticalEntities findCriticalEntities(const tmesh::TMesh& tm, SingularityMode mode) {
  CriticalEntities out;
  out.ownerOfNode.assign(tm.nodes.size(), kNoEntity);
  out.ownerOfArc.assign(tm.arcs.size(), kNoEntity);
  out.ownerOfPatch.assign(tm.patches.size(), kNoEntity);
  const bool fixed = mode == SingularityMode::kFixed;
  auto add = [&](EntityKind kind) {
    out.entities.push_back({kind, {}, {}, {}, {}});
    return static_cast<std::int32_t>(out.entities.size() - 1);
  };

  // A feature curve broken only where a singular edge touches it is one curve when
  // singularities may move: its break node is no feature node and its two parts share the
  // length row (in fixed mode the touching curve's end is a critical singular node anyway).
  auto singularBreak = [&](NodeId n) {
    return !fixed && (tm.nodes[n].flags & tmesh::kNodeSingularBreak) != 0;
  };
  std::map<std::uint32_t, std::uint32_t> joined;  // feature curve → representative
  auto representative = [&](std::uint32_t c) {
    while (joined.contains(c) && joined[c] != c) c = joined[c];
    return c;
  };
  for (NodeId n : tm.nodes.ids()) {
    if (!singularBreak(n)) continue;
    std::vector<std::uint32_t> curves;
    for (ArcId a : tm.nodes[n].arcs)
      if (tm.arcs[a].isFeature()) curves.push_back(representative(tm.arcs[a].featureCurve.index()));
    for (std::uint32_t c : curves) joined.try_emplace(c, c);
    for (std::uint32_t c : curves) joined[representative(c)] = representative(curves.front());
  }

  // 0D: feature nodes, then (fixed mode) singular nodes.
  for (NodeId n : tm.nodes.ids()) {
    const std::uint8_t f = tm.nodes[n].flags;
    const bool feature = (f & tmesh::kNodeFeature) && !singularBreak(n);
    const bool singular = fixed && (f & tmesh::kNodeSingular);
    if (!feature && !singular) continue;
    const std::int32_t e = add(feature ? EntityKind::kFeatureNode : EntityKind::kSingularNode);
    out.entities[static_cast<std::size_t>(e)].nodes.push_back(n);
    out.ownerOfNode[n] = e;
  }

  // 1D: feature curves (by analysis curve), then interior singular curves (fixed mode). A
  // singular arc on a feature curve belongs to the feature curve.
  std::map<std::uint32_t, std::int32_t> featureCurve;
  for (ArcId a : tm.arcs.ids()) {
    const tmesh::Arc& arc = tm.arcs[a];
    std::int32_t e = kNoEntity;
    if (arc.isFeature()) {
      auto [it, inserted] =
          featureCurve.try_emplace(representative(arc.featureCurve.index()), kNoEntity);
      if (inserted) it->second = add(EntityKind::kFeatureCurve);
      e = it->second;
    }
    if (e != kNoEntity) {
      out.entities[static_cast<std::size_t>(e)].arcs.push_back(a);
      out.ownerOfArc[a] = e;
    }
  }
  if (fixed) {
    // Singular curves: connected chains of non-feature singular arcs through nodes that are
    // not critical themselves.
    core::IdVector<ArcId, std::uint8_t> done(tm.arcs.size(), 0);
    for (ArcId start : tm.arcs.ids()) {
      const tmesh::Arc& sa = tm.arcs[start];
      if (!sa.isSingular() || sa.isFeature() || done[start]) continue;
      const std::int32_t e = add(EntityKind::kSingularCurve);
      std::vector<ArcId> stack{start};
      done[start] = 1;
      while (!stack.empty()) {
        const ArcId a = stack.back();
        stack.pop_back();
        out.entities[static_cast<std::size_t>(e)].arcs.push_back(a);
        out.ownerOfArc[a] = e;
        for (NodeId n : {tm.arcs[a].from, tm.arcs[a].to}) {
          if (out.ownerOfNode[n] != kNoEntity) continue;  // a critical node ends the curve
          for (ArcId b : tm.nodes[n].arcs) {
            const tmesh::Arc& ab = tm.arcs[b];
            if (!done[b] && ab.isSingular() && !ab.isFeature() &&
                ab.singularIndex == sa.singularIndex) {
              done[b] = 1;
              stack.push_back(b);
            }
          }
        }
      }
    }
  }
  // Interior nodes of curves: non-critical nodes all of whose owned arcs belong to one curve.
  for (NodeId n : tm.nodes.ids()) {
    if (out.ownerOfNode[n] != kNoEntity) continue;
    std::int32_t curve = kNoEntity;
    int count = 0;
    for (ArcId a : tm.nodes[n].arcs) {
      const std::int32_t e = out.ownerOfArc[a];
      if (e == kNoEntity || !out.entities[static_cast<std::size_t>(e)].isCurve()) continue;
      if (curve == kNoEntity || curve == e) {
        curve = e;
        ++count;
      } else {
        count = -100;  // two curves meet here without a node: leave it to the curves' closures
      }
    }
    if (curve != kNoEntity && count > 0) {
      out.entities[static_cast<std::size_t>(curve)].nodes.push_back(n);
      out.ownerOfNode[n] = curve;
    }
  }

  // 2D: feature surfaces own their patches, the non-curve arcs on them and the remaining nodes.
  std::map<std::uint32_t, std::int32_t> surfaceEntity;
  for (PatchId p : tm.patches.ids()) {
    const tmesh::Patch& patch = tm.patches[p];
    if (!patch.featureSurface.isValid()) continue;
    auto [it, inserted] = surfaceEntity.try_emplace(patch.featureSurface.index(), kNoEntity);
    if (inserted) it->second = add(EntityKind::kFeatureSurface);
    out.entities[static_cast<std::size_t>(it->second)].patches.push_back(p);
    out.ownerOfPatch[p] = it->second;
  }
  for (ArcId a : tm.arcs.ids()) {
    if (out.ownerOfArc[a] != kNoEntity) continue;
    for (PatchId p : tm.arcs[a].patches) {
      if (out.ownerOfPatch[p] == kNoEntity) continue;
      out.ownerOfArc[a] = out.ownerOfPatch[p];
      out.entities[static_cast<std::size_t>(out.ownerOfPatch[p])].arcs.push_back(a);
      break;
    }
  }
  for (NodeId n : tm.nodes.ids()) {
    if (out.ownerOfNode[n] != kNoEntity) continue;
    for (ArcId a : tm.nodes[n].arcs) {
      const std::int32_t e = out.ownerOfArc[a];
      if (e == kNoEntity ||
          out.entities[static_cast<std::size_t>(e)].kind != EntityKind::kFeatureSurface)
        continue;
      // The node lies on the surface only if the arc lies on it (not merely ends there).
      out.ownerOfNode[n] = e;
      out.entities[static_cast<std::size_t>(e)].nodes.push_back(n);
      break;
    }
  }

  // Adjacency: entities whose closures share an element.
  const std::size_t m = out.entities.size();
  core::IdVector<NodeId, std::set<std::int32_t>> atNode(tm.nodes.size());
  core::IdVector<ArcId, std::set<std::int32_t>> atArc(tm.arcs.size());
  for (std::size_t i = 0; i < m; ++i) {
    const auto e = static_cast<std::int32_t>(i);
    const CriticalEntity& ent = out.entities[i];
    for (NodeId n : ent.nodes) atNode[n].insert(e);
    for (ArcId a : ent.arcs) {
      atArc[a].insert(e);
      atNode[tm.arcs[a].from].insert(e);
      atNode[tm.arcs[a].to].insert(e);
    }
    for (PatchId p : ent.patches) {
      for (const auto& side : tm.patches[p].sides) {
        for (const tmesh::SideArc& sa : side) {
          atArc[sa.arc].insert(e);
          atNode[tm.arcs[sa.arc].from].insert(e);
          atNode[tm.arcs[sa.arc].to].insert(e);
        }
      }
    }
  }
  std::vector<std::set<std::uint32_t>> adj(m);
  for (std::size_t i = 0; i < m; ++i) adj[i].insert(static_cast<std::uint32_t>(i));
  auto link = [&](const std::set<std::int32_t>& s) {
    for (std::int32_t a : s)
      for (std::int32_t b : s)
        adj[static_cast<std::size_t>(a)].insert(static_cast<std::uint32_t>(b));
  };
  for (const auto& s : atNode) link(s);
  for (const auto& s : atArc) link(s);
  for (std::size_t i = 0; i < m; ++i) out.entities[i].adjacent.assign(adj[i].begin(), adj[i].end());
  return out;
}

}  // namespace flexhex::quant

#include "flexhex/quant/topology.hpp"

#include <algorithm>
#include <deque>
#include <map>
#include <numeric>
#include <optional>
#include <queue>
#include <unordered_map>

#include "flexhex/core/error.hpp"
#include "flexhex/quant/detail/arc_path.hpp"

namespace flexhex::quant {
namespace {

using core::TetId;
using core::VertexId;
using mesh::TetMesh;
/// Letters: +(p + 1) crosses cut patch p from its half-0 side to its half-1 side, −(p + 1) back.
using Word = std::vector<int>;

void appendReduced(Word& w, const Word& add) {
  for (int letter : add) {
    if (!w.empty() && w.back() == -letter) {
      w.pop_back();
    } else {
      w.push_back(letter);
    }
  }
}

Word inverse(const Word& w) {
  Word r(w.rbegin(), w.rend());
  for (int& l : r) l = -l;
  return r;
}

bool isMPrimeInterior(const tmesh::Patch& p) {
  return !p.isBoundary() && !p.featureSurface.isValid();
}

/// Crossings through the star of an arc or node in M′, from one block incidence to another.
class StarCrossings {
 public:
  StarCrossings(const mesh::SeamlessMap& map, const tmesh::TMesh& tm, const IntegerGridGraph& g,
                const core::IdVector<PatchId, std::uint8_t>& cut)
      : map_(map), tm_(tm), g_(g), cut_(cut) {}

  /// The cut letters crossed moving from incidence `from` to `to` of element e inside M′, or
  /// nullopt if a feature surface (or the boundary) separates them.
  std::optional<Word> crossing(ElementIndex e, std::uint32_t from, std::uint32_t to) {
    if (from == to) return Word{};
    if (g_.kind(e) == ElementKind::kPatch) {
      const PatchId p = g_.patch(e);
      const tmesh::Patch& patch = tm_.patches[p];
      if (!isMPrimeInterior(patch)) return std::nullopt;
      if (!cut_[p]) return Word{};
      const std::uint8_t half = patchHalf(from);
      return Word{half == 0 ? static_cast<int>(p.index() + 1) : -static_cast<int>(p.index() + 1)};
    }
    const Star& star = starOf(e);
    const auto a = star.sectorOfIncidence.find(from);
    const auto b = star.sectorOfIncidence.find(to);
    if (a == star.sectorOfIncidence.end() || b == star.sectorOfIncidence.end()) return std::nullopt;
    // Breadth-first search over the sectors.
    std::vector<int> prev(star.adjacent.size(), -2), prevLetter(star.adjacent.size(), 0);
    std::deque<int> queue{a->second};
    prev[static_cast<std::size_t>(a->second)] = -1;
    while (!queue.empty()) {
      const int x = queue.front();
      queue.pop_front();
      if (x == b->second) break;
      for (const auto& [y, letter] : star.adjacent[static_cast<std::size_t>(x)]) {
        if (prev[static_cast<std::size_t>(y)] != -2) continue;
        prev[static_cast<std::size_t>(y)] = x;
        prevLetter[static_cast<std::size_t>(y)] = letter;
        queue.push_back(y);
      }
    }
    if (prev[static_cast<std::size_t>(b->second)] == -2) return std::nullopt;
    Word w;
    for (int y = b->second; prev[static_cast<std::size_t>(y)] >= 0;
         y = prev[static_cast<std::size_t>(y)])
      if (prevLetter[static_cast<std::size_t>(y)] != 0)
        w.push_back(prevLetter[static_cast<std::size_t>(y)]);
    std::reverse(w.begin(), w.end());
    Word reduced;
    appendReduced(reduced, w);
    return reduced;
  }

 private:
  struct Star {
    std::unordered_map<std::uint32_t, int> sectorOfIncidence;
    std::vector<std::vector<std::pair<int, int>>> adjacent;  ///< (sector, letter or 0)
  };

  std::uint8_t patchHalf(std::uint32_t incidence) const {
    const Incidence& inc = g_.incidence(incidence);
    return tm_.blocks[inc.block].patches[inc.local].half;
  }

  const Star& starOf(ElementIndex e) {
    auto it = cache_.find(e);
    if (it != cache_.end()) return it->second;
    return cache_.emplace(e, buildStar(e)).first->second;
  }

  Star buildStar(ElementIndex e) {
    const TetMesh& mesh = map_.mesh;
    const bool isArc = g_.kind(e) == ElementKind::kArc;
    std::vector<TetId> tets;
    VertexId anchor;  // the vertex whose block position identifies the incidence
    core::EdgeId edge;
    if (isArc) {
      const tmesh::Arc& arc = tm_.arcs[g_.arc(e)];
      edge = arc.edges.front();
      anchor = arc.vertices.front();
      tets.assign(mesh.edgeFan(edge).begin(), mesh.edgeFan(edge).end());
    } else {
      anchor = tm_.nodes[g_.node(e)].vertex;
      tets.assign(mesh.vertexTets(anchor).begin(), mesh.vertexTets(anchor).end());
    }
    std::unordered_map<std::uint32_t, int> index;  // tet → position in `tets`
    for (std::size_t k = 0; k < tets.size(); ++k) index[tets[k].index()] = static_cast<int>(k);
    // Faces of the star: faces of star tets containing the edge (arc) or the vertex (node).
    auto inStar = [&](TetId t, int lf) {
      if (isArc) {
        const auto& ev = mesh.edgeVertices(edge);
        const int c0 = mesh.localCorner(t, ev[0]), c1 = mesh.localCorner(t, ev[1]);
        return lf != c0 && lf != c1;
      }
      return lf != mesh.localCorner(t, anchor);
    };
    std::vector<int> parent(tets.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](int x) {
      while (parent[static_cast<std::size_t>(x)] != x)
        x = parent[static_cast<std::size_t>(x)] =
            parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
      return x;
    };
    struct WallLink {
      int a, b, letter;  // letter for a → b
      bool blocked;
    };
    std::vector<WallLink> walls;
    for (std::size_t k = 0; k < tets.size(); ++k) {
      const TetId t = tets[k];
      for (int lf = 0; lf < 4; ++lf) {
        if (!inStar(t, lf)) continue;
        const core::HalfFaceId h = TetMesh::halfFace(t, lf);
        const core::HalfFaceId o = mesh.opposite(h);
        if (!o.isValid()) continue;
        const auto it = index.find(TetMesh::tetOf(o).index());
        if (it == index.end()) continue;
        const int other = it->second;
        if (other < static_cast<int>(k)) continue;  // each face once
        const core::FaceId f = mesh.tetFace(t, lf);
        const PatchId p = tm_.patchOfFace[f];
        if (!p.isValid()) {
          parent[static_cast<std::size_t>(find(static_cast<int>(k)))] = find(other);
          continue;
        }
        int letter = 0;
        if (cut_[p]) {
          const bool fromHalf0 = tm_.side0HalfFace[f] == h;
          letter = fromHalf0 ? static_cast<int>(p.index() + 1) : -static_cast<int>(p.index() + 1);
        }
        walls.push_back({static_cast<int>(k), other, letter, !isMPrimeInterior(tm_.patches[p])});
      }
    }
    Star star;
    std::map<int, int> sectorOfRoot;
    std::vector<int> sectorOfTet(tets.size());
    for (std::size_t k = 0; k < tets.size(); ++k) {
      const int r = find(static_cast<int>(k));
      auto [it, inserted] = sectorOfRoot.try_emplace(r, static_cast<int>(sectorOfRoot.size()));
      sectorOfTet[k] = it->second;
      if (!inserted) continue;
      // Map the new sector to its block incidence through the anchor's block position.
      const TetId t = tets[k];
      const BlockId b = tm_.blockOfTet[t];
      const tmesh::Block& block = tm_.blocks[b];
      const core::Vec3Q pos = tm_.tetToBlock.apply(t, map_.param(t, anchor));
      if (isArc) {
        for (std::uint32_t ai = 0; ai < block.arcs.size(); ++ai) {
          const tmesh::BlockArc& ba = block.arcs[ai];
          if (ba.arc == g_.arc(e) && block.nodes[ba.from].position == pos)
            star.sectorOfIncidence[g_.arcIncidence(b, ai)] = it->second;
        }
      } else {
        for (std::uint32_t ni = 0; ni < block.nodes.size(); ++ni)
          if (block.nodes[ni].node == g_.node(e) && block.nodes[ni].position == pos)
            star.sectorOfIncidence[g_.nodeIncidence(b, ni)] = it->second;
      }
    }
    star.adjacent.resize(sectorOfRoot.size());
    for (const WallLink& w : walls) {
      if (w.blocked) continue;
      const int x = sectorOfTet[static_cast<std::size_t>(w.a)],
                y = sectorOfTet[static_cast<std::size_t>(w.b)];
      star.adjacent[static_cast<std::size_t>(x)].push_back({y, w.letter});
      star.adjacent[static_cast<std::size_t>(y)].push_back({x, -w.letter});
    }
    return star;
  }

  const mesh::SeamlessMap& map_;
  const tmesh::TMesh& tm_;
  const IntegerGridGraph& g_;
  const core::IdVector<PatchId, std::uint8_t>& cut_;
  std::unordered_map<ElementIndex, Star> cache_;
};

struct TState {
  ElementIndex element = 0;
  LocalBox box;
  std::uint32_t incidence = 0;  ///< the block incidence the state is seen from
  std::int32_t parent = -1;
  std::uint32_t fromIncidence = 0;
  LocalBox fromBox;
  Word word;
};

std::vector<LinkStep> stepsTo(const std::vector<TState>& states, std::int32_t i) {
  std::vector<std::int32_t> chain;
  for (std::int32_t k = i; k >= 0; k = states[static_cast<std::size_t>(k)].parent)
    chain.push_back(k);
  std::reverse(chain.begin(), chain.end());
  std::vector<LinkStep> steps;
  for (std::size_t m = 1; m < chain.size(); ++m) {
    const TState& prev = states[static_cast<std::size_t>(chain[m - 1])];
    const TState& s = states[static_cast<std::size_t>(chain[m])];
    steps.push_back({s.fromIncidence, s.incidence, prev.element, s.element, s.fromBox, s.box});
  }
  return steps;
}

}  // namespace

core::IdVector<PatchId, std::uint8_t> cutSurface(const tmesh::TMesh& tm) {
  core::IdVector<PatchId, std::uint8_t> cut(tm.patches.size(), 1);
  // Spanning forest of the block dual graph through M′-interior patches.
  core::IdVector<BlockId, std::vector<std::pair<BlockId, PatchId>>> dual(
      tm.blocks.size());  // (block, patch)
  for (PatchId p : tm.patches.ids()) {
    const tmesh::Patch& patch = tm.patches[p];
    if (!isMPrimeInterior(patch)) continue;
    dual[patch.blocks[0]].push_back({patch.blocks[1], p});
    dual[patch.blocks[1]].push_back({patch.blocks[0], p});
  }
  core::IdVector<BlockId, std::uint8_t> seen(tm.blocks.size(), 0);
  for (BlockId root : tm.blocks.ids()) {
    if (seen[root]) continue;
    seen[root] = 1;
    std::deque<BlockId> queue{root};
    while (!queue.empty()) {
      const BlockId b = queue.front();
      queue.pop_front();
      for (const auto& [c, p] : dual[b]) {
        if (seen[c]) continue;
        seen[c] = 1;
        cut[p] = 0;
        queue.push_back(c);
      }
    }
  }
  // Prune dead ends: a cut patch with an arc that no other cut patch touches.
  core::IdVector<ArcId, int> cutAtArc(tm.arcs.size(), 0);
  for (PatchId p : tm.patches.ids())
    if (cut[p])
      for (const auto& side : tm.patches[p].sides)
        for (const tmesh::SideArc& sa : side) ++cutAtArc[sa.arc];
  bool changed = true;
  while (changed) {
    changed = false;
    for (PatchId p : tm.patches.ids()) {
      if (!cut[p]) continue;
      bool deadEnd = false;
      for (const auto& side : tm.patches[p].sides)
        for (const tmesh::SideArc& sa : side) deadEnd = deadEnd || cutAtArc[sa.arc] == 1;
      if (!deadEnd) continue;
      cut[p] = 0;
      changed = true;
      for (const auto& side : tm.patches[p].sides)
        for (const tmesh::SideArc& sa : side) --cutAtArc[sa.arc];
    }
  }
  for (PatchId p : tm.patches.ids())
    if (!isMPrimeInterior(tm.patches[p])) cut[p] = 0;
  return cut;
}

std::vector<StructureViolation> findTopologyViolations(const mesh::SeamlessMap& map,
                                                       const tmesh::TMesh& tm,
                                                       const IntegerGridGraph& g) {
  std::vector<StructureViolation> out;
  const core::IdVector<PatchId, std::uint8_t> cut = cutSurface(tm);
  if (std::none_of(cut.begin(), cut.end(), [](std::uint8_t c) { return c != 0; })) return out;
  StarCrossings star(map, tm, g, cut);
  std::unordered_map<ElementIndex, std::vector<LocalBox>> analysed;
  constexpr std::size_t kMaxLoopsPerRegion = 16;

  // Roots: the cut patches' interiors and the arcs and nodes around them, seen from half 0.
  std::vector<std::pair<ElementIndex, std::uint32_t>> roots;
  for (PatchId p : tm.patches.ids()) {
    if (!cut[p]) continue;
    const tmesh::Patch& patch = tm.patches[p];
    const BlockId b0 = patch.blocks[0];
    roots.push_back({g.patchElement(p), g.patchIncidence(b0, patch.blockPatch[0])});
    for (const auto& side : patch.sides) {
      for (const tmesh::SideArc& sa : side) {
        for (std::uint32_t i : g.incidencesOf(g.arcElement(sa.arc)))
          if (g.incidence(i).block == b0) {
            roots.push_back({g.arcElement(sa.arc), i});
            break;
          }
        for (NodeId n : {tm.arcs[sa.arc].from, tm.arcs[sa.arc].to})
          for (std::uint32_t i : g.incidencesOf(g.nodeElement(n)))
            if (g.incidence(i).block == b0) {
              roots.push_back({g.nodeElement(n), i});
              break;
            }
      }
    }
  }

  for (const auto& [rootElement, rootIncidence] : roots) {
    for (const LocalBox& piece : subtractAll(g.interior(rootElement), analysed[rootElement])) {
      if (piece.isEmpty()) continue;
      std::vector<TState> states;
      std::unordered_map<ElementIndex, std::vector<std::pair<LocalBox, std::int32_t>>> reached;
      states.push_back({rootElement, piece, rootIncidence, -1, rootIncidence, piece, {}});
      reached[rootElement].push_back({piece, 0});
      std::deque<std::int32_t> queue{0};
      std::size_t loops = 0;
      while (!queue.empty() && loops < kMaxLoopsPerRegion) {
        const std::int32_t si = queue.front();
        queue.pop_front();
        const TState s = states[static_cast<std::size_t>(si)];
        for (std::uint32_t i : g.incidencesOf(s.element)) {
          const std::optional<Word> c = star.crossing(s.element, s.incidence, i);
          if (!c) continue;
          Word word = s.word;
          appendReduced(word, *c);
          const Incidence& from = g.incidence(i);
          const Box3 x = from.placement.toBlock(s.box);
          for (const Link& link : g.links(i)) {
            const Box3 y = intersect(x, link.overlap);
            if (y.isEmpty()) continue;
            const Incidence& to = g.incidence(link.to);
            TState next{to.element, to.placement.toLocal(y),   link.to, si,
                        i,          from.placement.toLocal(y), word};
            auto& seen = reached[next.element];
            std::vector<LocalBox> seenBoxes;
            for (const auto& [box, ti] : seen) {
              seenBoxes.push_back(box);
              const LocalBox common = intersect(next.box, box);
              if (common.isEmpty() || loops >= kMaxLoopsPerRegion) continue;
              const TState& t = states[static_cast<std::size_t>(ti)];
              const std::optional<Word> close =
                  star.crossing(next.element, next.incidence, t.incidence);
              if (!close) continue;
              Word loop = word;
              appendReduced(loop, *close);
              appendReduced(loop, inverse(t.word));
              if (loop.empty()) continue;
              // An incontractible loop (as far as free reduction tells): constrain its zero arcs.
              std::vector<LinkStep> steps = stepsTo(states, si);
              steps.push_back({i, link.to, s.element, next.element, next.fromBox, common});
              std::vector<LinkStep> back = stepsTo(states, ti);
              for (auto it = back.rbegin(); it != back.rend(); ++it)
                steps.push_back({it->toIncidence, it->fromIncidence, it->toElement, it->fromElement,
                                 it->toBox, it->fromBox});
              StructureViolation v;
              v.kind = ConstraintKind::kTopology;
              v.arcPath = arcPathOfLinkSteps(tm, g, steps);
              v.zeroArcs = zeroArcsOn(v.arcPath, g.q());
              v.description = "a zero region closes a loop crossing " +
                              std::to_string(loop.size()) + " cut patch(es) (incontractible in M')";
              out.push_back(std::move(v));
              ++loops;
            }
            for (const LocalBox& rest : subtractAll(next.box, seenBoxes)) {
              TState r = next;
              r.box = rest;
              const auto ri = static_cast<std::int32_t>(states.size());
              seen.push_back({rest, ri});
              states.push_back(std::move(r));
              queue.push_back(ri);
            }
          }
        }
      }
      for (const auto& [e, list] : reached)
        for (const auto& [box, ti] : list) analysed[e].push_back(box);
    }
  }
  return out;
}

}  // namespace flexhex::quant

#include "flexhex/hex/verify.hpp"

#include <algorithm>
#include <string>
#include <unordered_map>

#include "flexhex/hex/detail/hex_topology.hpp"
#include "flexhex/hex/detail/union_find.hpp"
#include "flexhex/hex/detail/vertex_key_counts.hpp"
#include "flexhex/mesh/components.hpp"
#include "flexhex/quant/integer_grid_graph.hpp"
#include "flexhex/quant/object_angles.hpp"
#include "flexhex/tmesh/singular_curves.hpp"

namespace flexhex::hex {
namespace {

using Edge = std::array<HexVertexId, 2>;
using Quad = std::array<HexVertexId, 4>;
using EdgeCounts = detail::VertexKeyCounts<2>;
using QuadCounts = detail::VertexKeyCounts<4>;

constexpr std::array<std::array<int, 4>, 6> kHexQuads{
    {{0, 1, 2, 3}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}};
using detail::kHexEdges;

Edge edgeKey(HexVertexId a, HexVertexId b) {
  return a < b ? Edge{a, b} : Edge{b, a};
}
Quad quadKey(Quad q) {
  // A sorting network: 6 M keys at 10⁶ hexes, each built twice (VertexKeyCounts).
  auto order = [&q](std::size_t i, std::size_t j) {
    if (q[j] < q[i]) std::swap(q[i], q[j]);
  };
  order(0, 1);
  order(2, 3);
  order(0, 2);
  order(1, 3);
  order(1, 2);
  return q;
}

template <class Key>
std::vector<std::pair<Key, std::size_t>> countRuns(std::vector<Key> keys) {
  std::sort(keys.begin(), keys.end());
  std::vector<std::pair<Key, std::size_t>> out;
  for (std::size_t i = 0; i < keys.size();) {
    std::size_t j = i;
    while (j < keys.size() && keys[j] == keys[i]) ++j;
    out.push_back({keys[i], j - i});
    i = j;
  }
  return out;
}

class Verifier {
 public:
  Verifier(const mesh::SeamlessMap& map, const tmesh::TMesh& tm, const quant::Quantization& q,
           const HexConnectivity& c, const VerifyOptions& o)
      : map_(map), tm_(tm), q_(q), o_(o), c_(c) {}

  HexVerification run() {
    r_.hexes = c_.hexes.size();
    r_.vertices = c_.numVertices;
    const long long expected = quant::hexCount(tm_, q_);
    if (static_cast<long long>(c_.hexes.size()) != expected)
      problem("hex count " + std::to_string(c_.hexes.size()) +
              " differs from V_q = " + std::to_string(expected));
    if (c_.hexes.empty()) problem("the quantization has no hexes");
    checkHexes();
    checkQuadsAndBoundary();
    checkEdges();
    countSingularCurves();
    checkFeatures();
    checkEntitySeparation();
    checkVertexCorners();
    if (o_.mode == quant::SingularityMode::kPadded) checkPadding();
    return std::move(r_);
  }

 private:
  void problem(const std::string& s) {
    ++r_.count;
    if (r_.problems.size() < o_.maxProblems) r_.problems.push_back(s);
  }

  void checkHexes() {
    for (HexId h : c_.hexes.ids()) {
      Hex k = c_.hexes[h];
      std::sort(k.begin(), k.end());
      if (std::adjacent_find(k.begin(), k.end()) != k.end())
        problem("hex " + std::to_string(h.index()) + " (block " +
                std::to_string(c_.hexBlock[h].index()) +
                ") is degenerate: two corners are one vertex");
    }
    const detail::VertexKeyCounts<8> sorted(c_.numVertices, [&](auto sink) {
      for (Hex k : c_.hexes) {
        std::sort(k.begin(), k.end());
        sink(k);
      }
    });
    sorted.forEach([&](const Hex&, std::size_t n) {
      if (n > 1) problem(std::to_string(n) + " hexes have the same 8 vertices");
    });
    // Every T-mesh node must survive as a vertex of some hex.
    core::IdVector<HexVertexId, std::uint8_t> used(c_.numVertices, 0);
    for (const Hex& h : c_.hexes)
      for (HexVertexId v : h) used[v] = 1;
    for (core::NodeId n : c_.nodeVertex.ids())
      if (!used[c_.nodeVertex[n]])
        problem("T-mesh node " + std::to_string(n.index()) + " is in no hex");
    usedVertices_ = static_cast<std::size_t>(std::count(used.begin(), used.end(), 1));
  }

  void checkQuadsAndBoundary() {
    quads_ = QuadCounts(c_.numVertices, [&](auto sink) {
      for (const Hex& h : c_.hexes)
        for (const auto& f : kHexQuads) sink(quadKey({h[f[0]], h[f[1]], h[f[2]], h[f[3]]}));
    });
    r_.quads = quads_.size();
    quads_.forEach([&](const Quad&, std::size_t n) {
      if (n > 2) problem("a quad is shared by " + std::to_string(n) + " hexes");
    });
    // Boundary quads, with their cyclic corner order (from the hex).
    for (const Hex& h : c_.hexes)
      for (const auto& f : kHexQuads) {
        const Quad cyc{h[f[0]], h[f[1]], h[f[2]], h[f[3]]};
        if (quads_.count(quadKey(cyc)) == 1) boundary_.push_back(cyc);
      }
    r_.boundaryQuads = boundary_.size();
    boundaryEdges_ = EdgeCounts(c_.numVertices, [&](auto sink) {
      for (const Quad& b : boundary_)
        for (int i = 0; i < 4; ++i) sink(edgeKey(b[i], b[(i + 1) % 4]));
    });
    boundaryEdges_.forEach([&](const Edge&, std::size_t n) {
      if (n != 2)
        problem("a boundary edge is in " + std::to_string(n) +
                " boundary quads (not a closed 2-manifold)");
    });
    // Vertex links: the boundary quads around a vertex form one cycle.
    std::unordered_map<HexVertexId, std::vector<Edge>> link;
    for (const Quad& b : boundary_)
      for (int i = 0; i < 4; ++i) link[b[i]].push_back(edgeKey(b[(i + 1) % 4], b[(i + 3) % 4]));
    for (const auto& [v, edges] : link) {
      std::unordered_map<HexVertexId, std::vector<HexVertexId>> adj;
      for (const Edge& e : edges) {
        adj[e[0]].push_back(e[1]);
        adj[e[1]].push_back(e[0]);
      }
      bool cycle = true;
      for (const auto& [u, nb] : adj) cycle = cycle && nb.size() == 2;
      // Connected?
      std::vector<HexVertexId> stack{adj.begin()->first};
      std::unordered_map<HexVertexId, bool> seen{{adj.begin()->first, true}};
      while (!stack.empty()) {
        const HexVertexId u = stack.back();
        stack.pop_back();
        for (HexVertexId w : adj[u])
          if (!seen[w]) {
            seen[w] = true;
            stack.push_back(w);
          }
      }
      if (!cycle || seen.size() != adj.size())
        problem("the boundary is not a manifold at hex vertex " + std::to_string(v.index()));
    }
    // Components and Euler characteristics, compared with the input boundary.
    detail::UnionFind components(c_.numVertices);
    auto find = [&](HexVertexId v) { return components.find(v.index()); };
    for (const Quad& b : boundary_)
      for (int i = 1; i < 4; ++i) components.unite(b[i].index(), b[0].index());
    std::map<std::uint32_t, std::array<long, 3>> vef;  // root → V, E, F
    for (const auto& [v, p] : link) ++vef[find(v)][0];
    boundaryEdges_.forEach([&](const Edge& e, std::size_t) { ++vef[find(e[0])][1]; });
    for (const Quad& b : boundary_) ++vef[find(b[0])][2];
    for (const auto& [root, c] : vef) r_.boundaryEuler.push_back(c[0] - c[1] + c[2]);
    std::sort(r_.boundaryEuler.begin(), r_.boundaryEuler.end());
    std::vector<long> input = mesh::boundaryComponents(map_.mesh).eulerCharacteristic;
    std::sort(input.begin(), input.end());
    if (r_.boundaryEuler != input) {
      auto list = [](const std::vector<long>& v) {
        std::string s;
        for (long x : v) s += (s.empty() ? "" : " ") + std::to_string(x);
        return s;
      };
      problem("boundary components' Euler characteristics (" + list(r_.boundaryEuler) +
              ") differ from the input's (" + list(input) + ")");
    }
  }

  void checkEdges() {
    edges_ = EdgeCounts(c_.numVertices, [&](auto sink) {
      for (const Hex& h : c_.hexes)
        for (const auto& e : kHexEdges) sink(edgeKey(h[e[0]], h[e[1]]));
    });
    r_.edges = edges_.size();
    // Volume Euler characteristic against the tet mesh's.
    r_.volumeEuler = static_cast<long>(usedVertices_) - static_cast<long>(edges_.size()) +
                     static_cast<long>(quads_.size()) - static_cast<long>(c_.hexes.size());
    const auto& m = map_.mesh;
    long usedTetVertices = 0;  // inputs may list vertices that belong to no tet
    for (core::VertexId v : m.vertices()) usedTetVertices += !m.vertexTets(v).empty();
    const long tetEuler = usedTetVertices - static_cast<long>(m.numEdges()) +
                          static_cast<long>(m.numFaces()) - static_cast<long>(m.numTets());
    if (r_.volumeEuler != tetEuler)
      problem("the hex mesh's Euler characteristic " + std::to_string(r_.volumeEuler) +
              " differs from the input's " + std::to_string(tetEuler));
    // Per hex edge, the summed index of the arcs that map onto it (fixed mode: its expected
    // index — a singular arc may collapse onto a regular one; two singular arcs merging is a
    // separation failure and shows up as a wrong sum) and how far outside the bounds the
    // worst of its singular arcs already is in the input.
    std::map<Edge, int> arcIndex, inputExcess;
    for (core::ArcId a : tm_.arcs.ids()) {
      const int arcIdx = tm_.arcs[a].singularIndex;
      if (arcIdx == 0) continue;
      const int excess = outsideBounds(arcIdx);
      const std::vector<HexVertexId> chain = c_.arcChain(tm_, a);
      for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
        if (chain[k] == chain[k + 1]) continue;
        const Edge e = edgeKey(chain[k], chain[k + 1]);
        arcIndex[e] += arcIdx;
        int& worst = inputExcess[e];
        worst = std::max(worst, excess);
      }
    }
    edges_.forEach([&](const Edge& e, std::size_t valence) {
      const bool onBoundary = boundaryEdges_.count(e) > 0;
      const int index = static_cast<int>(valence) - (onBoundary ? 2 : 4);
      ++(onBoundary ? r_.boundaryValence : r_.interiorValence)[static_cast<int>(valence)];
      if (const int excess = outsideBounds(index); excess > 0) {
        // Paper §4.3.2: singularities that are out of bounds in the input may stay so, but
        // never get worse — a hex edge may be as far out as the worst input arc on it.
        const auto it = inputExcess.find(e);
        if (it != inputExcess.end() && excess <= it->second) {
          ++r_.inputOutOfBoundsEdges;
        } else {
          problem(std::string(onBoundary ? "boundary" : "interior") + " hex edge of valence " +
                  std::to_string(valence) + " (index " + std::to_string(index) +
                  ") is outside the index bounds");
        }
      }
      if (o_.mode == quant::SingularityMode::kFixed) {
        const auto it = arcIndex.find(e);
        const int expected = it == arcIndex.end() ? 0 : it->second;
        if (index != expected)
          problem("fixed singularities: hex edge (" + std::to_string(e[0].index()) + ", " +
                  std::to_string(e[1].index()) + ") has index " + std::to_string(index) +
                  ", its arcs " + std::to_string(expected));
      }
    });
  }

  /// Distance of an index (quarter turns) to [indexLow, indexHigh]; 0 inside.
  [[nodiscard]] int outsideBounds(int index) const {
    return index < o_.indexLow ? o_.indexLow - index
                               : (index > o_.indexHigh ? index - o_.indexHigh : 0);
  }

  void countSingularCurves() {
    struct Irregular {
      Edge e;
      std::size_t valence;
      bool boundary;
    };
    std::vector<Irregular> irregular;
    edges_.forEach([&](const Edge& e, std::size_t valence) {
      const bool onBoundary = boundaryEdges_.count(e) > 0;
      if (valence != (onBoundary ? 2u : 4u)) irregular.push_back({e, valence, onBoundary});
    });
    // Edges join into one curve through a vertex with exactly two irregular edges of one kind.
    std::unordered_map<HexVertexId, std::vector<std::size_t>> incident;
    for (std::size_t k = 0; k < irregular.size(); ++k)
      for (HexVertexId v : irregular[k].e) incident[v].push_back(k);
    detail::UnionFind curves(irregular.size());
    for (const auto& [v, inc] : incident) {
      if (inc.size() != 2) continue;
      const Irregular& a = irregular[inc[0]];
      const Irregular& b = irregular[inc[1]];
      if (a.valence == b.valence && a.boundary == b.boundary)
        curves.unite(static_cast<std::uint32_t>(inc[0]), static_cast<std::uint32_t>(inc[1]));
    }
    for (std::size_t k = 0; k < irregular.size(); ++k) {
      if (curves.find(static_cast<std::uint32_t>(k)) != k) continue;
      ++r_.singularCurves;
      r_.interiorSingularCurves += !irregular[k].boundary;
    }
  }

  void checkFeatures() {
    // Curves: the hex edges along the arcs of each feature curve form one chain. A curve is a
    // critical entity: in flexible modes the parts of a curve broken only where a singular
    // edge touches it are one (quant/critical_entities.hpp).
    const quant::CriticalEntities ce = quant::findCriticalEntities(tm_, o_.mode);
    std::map<std::uint32_t, std::vector<Edge>> curveEdges;
    for (core::ArcId a : tm_.arcs.ids()) {
      if (!tm_.arcs[a].isFeature()) continue;
      auto& list = curveEdges[static_cast<std::uint32_t>(ce.ownerOfArc[a])];  // always owned
      const std::vector<HexVertexId> chain = c_.arcChain(tm_, a);
      for (std::size_t k = 0; k + 1 < chain.size(); ++k)
        if (chain[k] != chain[k + 1]) list.push_back(edgeKey(chain[k], chain[k + 1]));
    }
    for (const auto& [curve, list] : curveEdges) {
      const std::string name = "feature curve (entity " + std::to_string(curve) + ")";
      if (list.empty()) {
        problem(name + " collapsed to a point");
        continue;
      }
      std::map<HexVertexId, int> degree;
      for (const Edge& e : list) {
        ++degree[e[0]];
        ++degree[e[1]];
      }
      const auto runs = countRuns(list);
      bool ok = runs.size() == list.size();  // no hex edge twice
      int ends = 0;
      for (const auto& [v, d] : degree) {
        ok = ok && d <= 2;
        ends += d == 1;
      }
      if (!ok || (ends != 0 && ends != 2)) problem(name + " is not a simple chain of hex edges");
    }
    // Surfaces: quads of their patches, all of them faces of hexes.
    std::map<std::uint32_t, std::size_t> surfaceQuads;
    for (core::PatchId p : tm_.patches.ids()) {
      const tmesh::Patch& patch = tm_.patches[p];
      if (!patch.featureSurface.isValid()) continue;
      long w = 0, h = 0;
      for (const tmesh::SideArc& sa : patch.sides[0]) w += q_[sa.arc];
      for (const tmesh::SideArc& sa : patch.sides[1]) h += q_[sa.arc];
      std::size_t& count = surfaceQuads[patch.featureSurface.index()];
      for (long t = 0; t < h; ++t)
        for (long s = 0; s < w; ++s) {
          const Quad quad{c_.patchPoint(tm_, q_, p, s, t), c_.patchPoint(tm_, q_, p, s + 1, t),
                          c_.patchPoint(tm_, q_, p, s + 1, t + 1),
                          c_.patchPoint(tm_, q_, p, s, t + 1)};
          const std::size_t n = quads_.count(quadKey(quad));
          if (n == 0)
            problem("a quad of feature surface " + std::to_string(patch.featureSurface.index()) +
                    " is no hex face");
          if (patch.isBoundary() && n != 1)
            problem("a boundary quad is shared by " + std::to_string(n) + " hexes");
          ++count;
        }
    }
    for (const tmesh::Patch& p : tm_.patches)
      if (p.featureSurface.isValid() && !surfaceQuads.contains(p.featureSurface.index()))
        surfaceQuads[p.featureSurface.index()] = 0;
    for (const auto& [s, n] : surfaceQuads)
      if (n == 0) problem("feature surface " + std::to_string(s) + " has no quad");
  }

  void checkEntitySeparation() {
    const quant::CriticalEntities ce = quant::findCriticalEntities(tm_, o_.mode);
    core::IdVector<HexVertexId, std::vector<std::int32_t>> atVertex(c_.numVertices);
    auto touch = [&](HexVertexId v, std::int32_t e) {
      auto& list = atVertex[v];
      if (list.empty() || list.back() != e) list.push_back(e);
    };
    for (std::size_t i = 0; i < ce.entities.size(); ++i) {
      const auto e = static_cast<std::int32_t>(i);
      const quant::CriticalEntity& ent = ce.entities[i];
      for (core::NodeId n : ent.nodes) touch(c_.nodeVertex[n], e);
      for (core::ArcId a : ent.arcs)
        for (HexVertexId v : c_.arcChain(tm_, a)) touch(v, e);
      for (core::PatchId p : ent.patches) {
        for (HexVertexId v : c_.patchVertices[p]) touch(v, e);
        for (const auto& side : tm_.patches[p].sides)
          for (const tmesh::SideArc& sa : side)
            for (HexVertexId v : c_.arcChain(tm_, sa.arc)) touch(v, e);
      }
    }
    for (HexVertexId v : atVertex.ids()) {
      auto& list = atVertex[v];
      std::sort(list.begin(), list.end());
      list.erase(std::unique(list.begin(), list.end()), list.end());
      for (std::size_t a = 0; a < list.size(); ++a)
        for (std::size_t b = a + 1; b < list.size(); ++b)
          if (!ce.areAdjacent(list[a], list[b])) {
            problem(
                std::string(quant::toString(ce.entities[static_cast<std::size_t>(list[a])].kind)) +
                " " + std::to_string(list[a]) + " and " +
                std::string(quant::toString(ce.entities[static_cast<std::size_t>(list[b])].kind)) +
                " " + std::to_string(list[b]) + " share hex vertex " + std::to_string(v.index()) +
                " but are not adjacent");
          }
    }
  }

  /// Padding preservation: interior singular curves stay inside. Along each curve's hex edge
  /// chain no edge is a boundary edge and no vertex a boundary vertex, except the chain's ends
  /// where the input curve already meets the boundary; a curve with a boundary end must keep at
  /// least one hex edge (otherwise it vanished into the boundary); no interior singular node is
  /// a boundary vertex.
  void checkPadding() {
    core::IdVector<HexVertexId, std::uint8_t> onBoundary(c_.numVertices, 0);
    for (const Quad& b : boundary_)
      for (HexVertexId v : b) onBoundary[v] = 1;
    auto boundaryNode = [&](core::NodeId n) {
      return (tm_.nodes[n].flags & tmesh::kNodeBoundary) != 0;
    };
    std::size_t curveIndex = 0;
    for (const tmesh::ArcCurve& curve : tmesh::interiorSingularCurves(tm_)) {
      const std::string name = "padding: interior singular curve " + std::to_string(curveIndex++) +
                               " (arcs " + std::to_string(curve.arcs.front().index()) + "…)";
      std::vector<HexVertexId> chain;
      for (std::size_t i = 0; i < curve.arcs.size(); ++i) {
        std::vector<HexVertexId> part = c_.arcChain(tm_, curve.arcs[i]);
        if (tm_.arcs[curve.arcs[i]].from != curve.nodes[i]) std::reverse(part.begin(), part.end());
        for (HexVertexId v : part)
          if (chain.empty() || chain.back() != v) chain.push_back(v);
      }
      const bool frontFree = !curve.closed && boundaryNode(curve.nodes.front());
      const bool backFree = !curve.closed && boundaryNode(curve.nodes.back());
      if (chain.size() == 1 && (frontFree || backFree)) {
        problem(name + " collapses onto the boundary at hex vertex " +
                std::to_string(chain[0].index()));
        continue;
      }
      bool reported = false;
      for (std::size_t k = 0; k + 1 < chain.size() && !reported; ++k) {
        if (boundaryEdges_.count(edgeKey(chain[k], chain[k + 1])) > 0) {
          problem(name + " lies on a boundary hex edge");
          reported = true;
        }
      }
      for (std::size_t k = 0; k < chain.size() && !reported; ++k) {
        if ((k == 0 && frontFree) || (k + 1 == chain.size() && backFree)) continue;
        if (onBoundary[chain[k]]) {
          problem(name + " reaches the boundary at hex vertex " + std::to_string(chain[k].index()));
          reported = true;
        }
      }
    }
    for (core::NodeId n : tm_.nodes.ids()) {
      const std::uint8_t f = tm_.nodes[n].flags;
      if ((f & tmesh::kNodeSingular) && !(f & tmesh::kNodeBoundary) && onBoundary[c_.nodeVertex[n]])
        problem("padding: interior singular node " + std::to_string(n.index()) +
                " is on the boundary");
    }
  }

  void checkVertexCorners() {
    // A hex vertex shares the object's solid angle Ω among its hex corners; a non-degenerate
    // corner covers less than 2π, so it needs more than Ω / 2π corners. Ω is the smallest over
    // the T-mesh points merged into the vertex (where the vertex can at best be placed).
    const quant::ObjectAngles angles = quant::computeObjectAngles(map_, tm_);
    core::IdVector<HexVertexId, double> omega(c_.numVertices, 4 * 3.14159265358979323846);
    auto lower = [&](HexVertexId v, double w) { omega[v] = std::min(omega[v], w); };
    for (core::NodeId n : c_.nodeVertex.ids()) lower(c_.nodeVertex[n], angles.node[n]);
    for (core::ArcId a : c_.arcVertices.ids())
      for (HexVertexId v : c_.arcVertices[a]) lower(v, angles.arc[a]);
    for (core::PatchId p : c_.patchVertices.ids())
      for (HexVertexId v : c_.patchVertices[p]) lower(v, angles.patch[p]);
    core::IdVector<HexVertexId, int> corners(c_.numVertices, 0);
    for (const Hex& h : c_.hexes)
      for (HexVertexId v : h) ++corners[v];
    for (HexVertexId v : corners.ids()) {
      if (corners[v] == 0) continue;
      const int needed = quant::minimumHexCorners(omega[v]);
      if (corners[v] < needed) {
        problem("hex vertex " + std::to_string(v.index()) + " has " + std::to_string(corners[v]) +
                " hex corner(s) for a solid angle of " + std::to_string(omega[v]) + " (needs " +
                std::to_string(needed) + "): its hexes would be degenerate there");
      }
    }
  }

  const mesh::SeamlessMap& map_;
  const tmesh::TMesh& tm_;
  const quant::Quantization& q_;
  const VerifyOptions& o_;
  const HexConnectivity& c_;
  HexVerification r_;
  std::size_t usedVertices_ = 0;
  QuadCounts quads_;
  EdgeCounts edges_, boundaryEdges_;
  std::vector<Quad> boundary_;
};

}  // namespace

HexVerification verifyQuantization(const mesh::SeamlessMap& map, const tmesh::TMesh& tm,
                                   const quant::Quantization& q, const VerifyOptions& options) {
  return Verifier(map, tm, q, buildHexConnectivity(tm, q), options).run();
}

HexVerification verifyQuantization(const mesh::SeamlessMap& map, const tmesh::TMesh& tm,
                                   const quant::Quantization& q, const HexConnectivity& c,
                                   const VerifyOptions& options) {
  return Verifier(map, tm, q, c, options).run();
}

}  // namespace flexhex::hex

#include "flexhex/quant/integer_grid_graph.hpp"

#include <algorithm>
#include <string>

#include "flexhex/core/error.hpp"

namespace flexhex::quant {
namespace {

using core::toDouble;
using tmesh::Block;

}  // namespace

std::vector<Vec3i> blockNodeCoordinates(const tmesh::TMesh& tm, BlockId b, const Quantization& q,
                                        long resolution) {
  const Block& block = tm.blocks[b];
  const std::size_t n = block.nodes.size();
  std::vector<std::vector<std::pair<std::uint32_t, bool>>> adjacent(
      n);  // (arc incidence, node is 'from')
  for (std::uint32_t k = 0; k < block.arcs.size(); ++k) {
    adjacent[block.arcs[k].from].push_back({k, true});
    adjacent[block.arcs[k].to].push_back({k, false});
  }
  std::vector<Vec3i> coords(n);
  std::vector<std::uint8_t> known(n, 0);
  std::vector<std::uint32_t> stack{block.corners[0]};
  coords[block.corners[0]] = Vec3i(0, 0, 0);
  known[block.corners[0]] = 1;
  while (!stack.empty()) {
    const std::uint32_t u = stack.back();
    stack.pop_back();
    for (const auto& [k, isFrom] : adjacent[u]) {
      const tmesh::BlockArc& ba = block.arcs[k];
      const long len = q[ba.arc];
      if (len < 0)
        throw core::Error(core::ErrorCode::kInvalidArgument,
                          "negative arc length in a quantization");
      const Vec3i step = ba.direction.vector<long>() * (resolution * len);
      const std::uint32_t v = isFrom ? ba.to : ba.from;
      const Vec3i expected = isFrom ? coords[u] + step : coords[u] - step;
      if (!known[v]) {
        known[v] = 1;
        coords[v] = expected;
        stack.push_back(v);
      } else if (!(coords[v] == expected)) {
        throw core::Error(core::ErrorCode::kInvalidArgument,
                          "inconsistent quantization: node coordinates of block " +
                              std::to_string(b.index()) + " disagree along arc " +
                              std::to_string(ba.arc.index()));
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!known[i]) {
      throw core::Error(core::ErrorCode::kInternal, "block " + std::to_string(b.index()) +
                                                        ": boundary arc graph is not connected");
    }
  }
  return coords;
}

Vec3i blockExtent(const tmesh::TMesh& tm, BlockId b, const Quantization& q) {
  const Block& block = tm.blocks[b];
  Vec3i ext(0, 0, 0);
  for (int axis = 0; axis < 3; ++axis)
    for (std::uint32_t k : block.boxEdges[4 * axis]) ext[axis] += q[block.arcs[k].arc];
  return ext;
}

long long hexCount(const tmesh::TMesh& tm, const Quantization& q) {
  // Checked arithmetic: huge targets once wrapped around silently (1e20 gave 7.77e18 hexes,
  // 1e40 gave 3). quantize_limits.hpp refuses such targets up front; this is the backstop.
  long long total = 0;
  for (BlockId b : tm.blocks.ids()) {
    const Vec3i e = blockExtent(tm, b, q);
    long long xy = 0, xyz = 0;
    if (__builtin_mul_overflow(static_cast<long long>(e[0]), static_cast<long long>(e[1]), &xy) ||
        __builtin_mul_overflow(xy, static_cast<long long>(e[2]), &xyz) ||
        __builtin_add_overflow(total, xyz, &total)) {
      throw core::Error(core::ErrorCode::kInvalidArgument,
                        "the hex count of the quantization overflows 64 bits (block " +
                            std::to_string(b.index()) + ")");
    }
  }
  return total;
}

IntegerGridGraph::IntegerGridGraph(const tmesh::TMesh& tm, const Quantization& q, long resolution)
    : resolution_(resolution),
      q_(q),
      numNodes_(static_cast<std::uint32_t>(tm.nodes.size())),
      numArcs_(static_cast<std::uint32_t>(tm.arcs.size())) {
  if (q.size() != tm.arcs.size()) {
    throw core::Error(core::ErrorCode::kInvalidArgument,
                      "quantization has the wrong number of arcs");
  }
  const long R = resolution;
  const std::size_t numElements = tm.nodes.size() + tm.arcs.size() + tm.patches.size();
  interior_.resize(numElements);
  for (NodeId n : tm.nodes.ids()) interior_[nodeElement(n)] = LocalBox{0, {0, 0}, {0, 0}};
  for (ArcId a : tm.arcs.ids()) interior_[arcElement(a)] = LocalBox{1, {1, 0}, {R * q[a] - 1, 0}};
  patchSize_.resize(tm.patches.size());
  for (PatchId p : tm.patches.ids()) {
    long w = 0, h = 0;
    for (const tmesh::SideArc& sa : tm.patches[p].sides[0]) w += q[sa.arc];
    for (const tmesh::SideArc& sa : tm.patches[p].sides[1]) h += q[sa.arc];
    patchSize_[p] = {w, h};
    interior_[patchElement(p)] = LocalBox{2, {1, 1}, {R * w - 1, R * h - 1}};
  }

  nodeCoords_.resize(tm.blocks.size());
  blockNodeInc_.resize(tm.blocks.size());
  blockArcInc_.resize(tm.blocks.size());
  blockPatchInc_.resize(tm.blocks.size());
  std::vector<std::vector<std::uint32_t>> byElement(numElements);
  core::IdVector<BlockId, std::vector<std::uint32_t>> byBlock(tm.blocks.size());
  for (BlockId b : tm.blocks.ids()) {
    const Block& block = tm.blocks[b];
    nodeCoords_[b] = blockNodeCoordinates(tm, b, q, R);
    const std::vector<Vec3i>& coords = nodeCoords_[b];
    auto addIncidence = [&](Incidence inc) {
      const auto index = static_cast<std::uint32_t>(incidences_.size());
      inc.block = b;
      inc.box = inc.placement.toBlock(interior_[inc.element]);
      byElement[inc.element].push_back(index);
      if (!interior_[inc.element].isEmpty()) byBlock[b].push_back(index);
      incidences_.push_back(inc);
      return index;
    };
    for (std::uint32_t k = 0; k < block.nodes.size(); ++k) {
      Incidence inc;
      inc.element = nodeElement(block.nodes[k].node);
      inc.local = k;
      inc.placement = Placement{0, coords[k], {}};
      inc.seamlessCentre = toDouble(block.nodes[k].position);
      blockNodeInc_[b].push_back(addIncidence(inc));
    }
    for (std::uint32_t k = 0; k < block.arcs.size(); ++k) {
      const tmesh::BlockArc& ba = block.arcs[k];
      Incidence inc;
      inc.element = arcElement(ba.arc);
      inc.local = k;
      inc.placement = Placement{1, coords[ba.from], {ba.direction, ba.direction}};
      const core::Vec3Q mid = block.nodes[ba.from].position +
                              ba.direction.vector<core::Rational>() * (tm.arcs[ba.arc].length / 2);
      inc.seamlessCentre = toDouble(mid);
      blockArcInc_[b].push_back(addIncidence(inc));
    }
    for (std::uint32_t k = 0; k < block.patches.size(); ++k) {
      const tmesh::BlockPatch& bp = block.patches[k];
      const tmesh::Patch& patch = tm.patches[bp.patch];
      Incidence inc;
      inc.element = patchElement(bp.patch);
      inc.local = k;
      inc.placement = Placement{2, coords[bp.corner], {bp.dirS, bp.dirT}};
      const core::Vec3Q centre = block.nodes[bp.corner].position +
                                 bp.dirS.vector<core::Rational>() * (patch.width / 2) +
                                 bp.dirT.vector<core::Rational>() * (patch.height / 2);
      inc.seamlessCentre = toDouble(centre);
      blockPatchInc_[b].push_back(addIncidence(inc));
    }
  }

  elementIncOffsets_.assign(numElements + 1, 0);
  for (std::size_t e = 0; e < numElements; ++e)
    elementIncOffsets_[e + 1] =
        elementIncOffsets_[e] + static_cast<std::uint32_t>(byElement[e].size());
  for (const auto& list : byElement)
    elementIncList_.insert(elementIncList_.end(), list.begin(), list.end());

  // Links: pairs of incidences of one block whose interior boxes meet.
  std::vector<std::vector<Link>> linksOf(incidences_.size());
  for (const auto& members : byBlock) {
    for (std::size_t x = 0; x < members.size(); ++x) {
      for (std::size_t y = x + 1; y < members.size(); ++y) {
        const std::uint32_t i = members[x], j = members[y];
        const Box3 overlap = intersect(incidences_[i].box, incidences_[j].box);
        if (overlap.isEmpty()) continue;
        linksOf[i].push_back({j, overlap});
        linksOf[j].push_back({i, overlap});
      }
    }
  }
  linkOffsets_.assign(incidences_.size() + 1, 0);
  for (std::size_t i = 0; i < incidences_.size(); ++i)
    linkOffsets_[i + 1] = linkOffsets_[i] + static_cast<std::uint32_t>(linksOf[i].size());
  for (auto& list : linksOf) links_.insert(links_.end(), list.begin(), list.end());
}

ElementKind IntegerGridGraph::kind(ElementIndex e) const {
  if (e < numNodes_) return ElementKind::kNode;
  if (e < numNodes_ + numArcs_) return ElementKind::kArc;
  return ElementKind::kPatch;
}

std::span<const std::uint32_t> IntegerGridGraph::incidencesOf(ElementIndex e) const {
  return {elementIncList_.data() + elementIncOffsets_[e],
          elementIncOffsets_[e + 1] - elementIncOffsets_[e]};
}

std::span<const Link> IntegerGridGraph::links(std::uint32_t i) const {
  return {links_.data() + linkOffsets_[i], linkOffsets_[i + 1] - linkOffsets_[i]};
}

}  // namespace flexhex::quant

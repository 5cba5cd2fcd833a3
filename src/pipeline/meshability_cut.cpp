// Meshability cuts (pipeline/meshability_cut.hpp).
#include "flexhex/pipeline/meshability_cut.hpp"

#include <algorithm>
#include <set>

#include "flexhex/core/error.hpp"
#include "flexhex/hex/hex_connectivity.hpp"

namespace flexhex::pipeline {

std::vector<hex::HexId> refusedHexes(const hex::HexQuality& quality,
                                     const hex::MeshJacobianCertificate& certificate,
                                     bool certificateRequired, double minQuality) {
  const std::vector<double>& sj = quality.scaledJacobian;
  const std::vector<hex::JacobianVerdict>& verdict = certificate.verdict;
  std::vector<hex::HexId> out;
  for (std::size_t h = 0; h < std::max(sj.size(), verdict.size()); ++h) {
    const bool below = h < sj.size() && sj[h] < minQuality;
    const bool uncertified =
        certificateRequired && h < verdict.size() && verdict[h] != hex::JacobianVerdict::kPositive;
    if (below || uncertified) out.push_back(hex::HexId::fromIndex(static_cast<std::uint32_t>(h)));
  }
  return out;
}

std::vector<quant::Constraint> meshabilityCuts(const tmesh::TMesh& tm, const quant::Quantization& q,
                                               const std::vector<hex::HexId>& blocks) {
  const hex::HexConnectivity coarse = hex::buildHexConnectivity(tm, q);
  // Zero arcs by the corner they collapse into (both nodes meet there).
  std::vector<std::vector<core::ArcId>> zeroAt(coarse.numVertices);
  for (core::ArcId a : tm.arcs.ids())
    if (q[a] == 0) zeroAt[coarse.nodeVertex[tm.arcs[a].from].index()].push_back(a);
  std::vector<quant::Constraint> cuts;
  std::set<std::vector<std::uint32_t>> seen;
  for (hex::HexId b : blocks) {
    if (b.index() >= coarse.hexes.size())
      throw core::Error(core::ErrorCode::kInvalidArgument,
                        "meshability cut: the layout has no block " + std::to_string(b.index()));
    std::vector<core::ArcId> arcs;
    for (hex::HexVertexId v : coarse.hexes[b])
      arcs.insert(arcs.end(), zeroAt[v.index()].begin(), zeroAt[v.index()].end());
    if (arcs.empty()) continue;
    quant::Constraint c = quant::atLeastOne(std::move(arcs), quant::ConstraintKind::kMeshability);
    std::vector<std::uint32_t> key;
    for (const quant::ArcTerm& t : c.terms) key.push_back(t.arc.index());
    if (seen.insert(std::move(key)).second) cuts.push_back(std::move(c));
  }
  return cuts;
}

}  // namespace flexhex::pipeline

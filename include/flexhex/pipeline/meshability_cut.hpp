#pragma once
/// Meshability cuts (docs/design.md "Block-structured meshes", same-target rungs, and
/// "Meshability retries"): when a mesh (or the refinement of a block-structured layout) is
/// refused, the layout is quantized again at the same target with a row that forbids what it
/// collapsed where the refused hexes are. Shared by the plain and the block-structured job, so
/// it knows neither (the block-structured job maps its fine hexes to blocks itself).
///
/// A layout hex's corners are the grid points where T-mesh nodes meet; where q_a = 0 an arc's
/// two nodes meet in one corner (a merge of the map's structure: singular arcs, feature
/// curves, patches). The cut for a refused block b is Σ q_a ≥ 1 over the zero arcs collapsed
/// into b's 8 corners: the next layout must separate at least one of those merges. It is a
/// heuristic no-good, not derived from the geometry like the structure rules: a layout that
/// keeps all of them collapsed could be meshable with other arc lengths elsewhere, and a
/// separated merge need not make the block meshable. It only ever removes the layout that was
/// refused (its q violates the row), so the lazy loop at the same target must find another,
/// which still passes every structure rule and the independent verifier.

#include <cstddef>
#include <vector>

#include "flexhex/hex/hex_connectivity.hpp"
#include "flexhex/hex/jacobian_certificate.hpp"
#include "flexhex/hex/quality.hpp"
#include "flexhex/quant/constraint.hpp"
#include "flexhex/quant/quantization.hpp"
#include "flexhex/tmesh/tmesh.hpp"

namespace flexhex::pipeline {

/// The hexes that make a mesh invalid: scaled Jacobian below minQuality, or (if the
/// certificate is required) not certified positive. Ascending.
[[nodiscard]] std::vector<hex::HexId> refusedHexes(const hex::HexQuality& quality,
                                                   const hex::MeshJacobianCertificate& certificate,
                                                   bool certificateRequired, double minQuality);

/// One row per refused block with at least one zero arc in its corners (identical rows once);
/// empty if no refused block has one (nothing is collapsed there, e.g. s17u_sphere's layout
/// corner on a smooth feature curve): the refusal is then not the collapse's, and no cut is
/// made. Throws core::Error(kInvalidArgument) for a block the layout does not have.
[[nodiscard]] std::vector<quant::Constraint> meshabilityCuts(const tmesh::TMesh& tm,
                                                             const quant::Quantization& q,
                                                             const std::vector<hex::HexId>& blocks);

}  // namespace flexhex::pipeline

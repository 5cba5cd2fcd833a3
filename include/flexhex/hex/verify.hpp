#pragma once
/// Independent verification of a quantization through the hex connectivity it implies
/// (issue #5 item 6; DESIGN §3.5 step 1). It shares no search code with the lazy loop: it
/// builds the explicit grid (hex_connectivity.hpp) and checks the hex complex itself:
///  - the number of hexes is V_q, no hex is degenerate (repeated corner), no two hexes coincide;
///  - every quad is in at most two hexes; the boundary quads form closed 2-manifolds (every
///    boundary edge in exactly two boundary quads, every boundary vertex link one cycle), with
///    as many components as the input boundary and the same Euler characteristics; the
///    volume's Euler characteristic equals the input's; every T-mesh node is in some hex;
///  - every feature curve becomes a non-empty chain of hex edges (a path, or a cycle for a
///    closed curve) and every feature surface a non-empty set of quads;
///  - critical entities that are not adjacent in the input share no hex vertex;
///  - every hex edge's valence is within the index bounds (interior valence 3 ↔ −1 … 6 ↔ +2,
///    boundary valence 1 ↔ −1 …), or no farther outside them than the worst input singular
///    arc that maps onto it (paper §4.3.2: out-of-bounds input singularities may remain, but
///    never get worse); in fixed-singularity mode every hex edge on an input arc has
///    exactly the valence of the arc's singularity and every other hex edge is regular.

#include <map>
#include <string>
#include <vector>

#include "flexhex/hex/hex_connectivity.hpp"
#include "flexhex/quant/critical_entities.hpp"
#include "flexhex/quant/quantization.hpp"

namespace flexhex::hex {

struct VerifyOptions {
  quant::SingularityMode mode = quant::SingularityMode::kFixed;
  int indexLow = -1, indexHigh = 2;  ///< quarter turns
  std::size_t maxProblems = 20;
};

struct HexVerification {
  std::size_t count = 0;  ///< problems found
  std::vector<std::string> problems;
  std::size_t hexes = 0, vertices = 0, edges = 0, quads = 0, boundaryQuads = 0;
  std::vector<long> boundaryEuler;  ///< sorted
  long volumeEuler = 0;
  std::map<int, std::size_t> interiorValence, boundaryValence;  ///< valence → hex edges
  /// Hex edges outside the index bounds that were accepted because an input singular arc on
  /// them is already that far outside (e.g. convex edges, index −1, with bounds 0 … 2).
  std::size_t inputOutOfBoundsEdges = 0;
  /// Singular curves of the hex mesh, counted as analysis::computeSingularities counts the
  /// input's: maximal chains of irregular hex edges (interior valence ≠ 4, boundary ≠ 2), broken
  /// where a vertex has other than two such edges or the two differ in valence or side.
  std::size_t singularCurves = 0, interiorSingularCurves = 0;
  [[nodiscard]] bool ok() const { return count == 0; }
};

HexVerification verifyQuantization(const mesh::SeamlessMap& map, const tmesh::TMesh& tm,
                                   const quant::Quantization& q, const VerifyOptions& options = {});
/// The same checks on a connectivity already built from (tm, q) by buildHexConnectivity
/// (the hexmesh job builds it once for the verification and the placement).
HexVerification verifyQuantization(const mesh::SeamlessMap& map, const tmesh::TMesh& tm,
                                   const quant::Quantization& q, const HexConnectivity& c,
                                   const VerifyOptions& options);

}  // namespace flexhex::hex

#pragma once
/// Untangling and smoothing of a placed hex mesh (DESIGN §3.5 step 4), with features kept:
/// feature nodes stay fixed, feature-curve vertices slide along their curve, surface vertices
/// on their feature (or boundary) surface, interior vertices move freely.
///
/// Energy (after Garanzha et al., "Foldover-free maps in 50 lines of code", 2021): for every
/// corner (and the centre) of every hex, with J the corner's edge matrix divided by the hex's
/// reference size s (the cube root of its block's object volume per hex),
///     f(J) = ½ · |J|²_F / (3 χ(det J, ε)^{2/3}) + ½ · (det² J + 1) / (2 χ(det J, ε)),
///     χ(D, ε) = (D + √(D² + 4ε²)) / 2,
/// a shape term (1 for a cube corner) and a volume term (1 at the reference volume). χ keeps f
/// finite for inverted corners, so an inverted start can be optimised; ε shrinks as the mesh
/// untangles, and f grows without bound as a corner approaches inversion once ε is small.
/// Minimisation is Gauss–Seidel over the vertices of poor hexes and their neighbours: a
/// gradient step (exact gradient, hex_energy.hpp) with backtracking, projected onto the
/// vertex's feature. The energy is evaluated at the 8 corners and the centre of each hex.
///
/// No guarantee: a mesh whose bad hexes have only fixed corners (e.g. a one-hex triangular
/// prism, whose layout forces a flat corner) cannot be repaired; the report says so.

#include <cstddef>

#include "flexhex/hex/placement.hpp"
#include "flexhex/mesh/seamless_map.hpp"
#include "flexhex/tmesh/tmesh.hpp"

namespace flexhex::hex {

struct ImproveOptions {
  int maxSweeps = 200;
  /// Hexes whose scaled Jacobian is below this are worked on, with their neighbourhood.
  double goodScaledJacobian = 0.3;
};

struct ImproveReport {
  double minScaledJacobianBefore = 0, minScaledJacobianAfter = 0;
  std::size_t invertedBefore = 0, invertedAfter = 0;  ///< hexes with scaled Jacobian ≤ 0
  int sweeps = 0;
  std::size_t movableVertices = 0;
  double seconds = 0;
};

ImproveReport improveHexMesh(PlacedHexMesh& placed, const mesh::SeamlessMap& map,
                             const tmesh::TMesh& tm, const ImproveOptions& options = {});

}  // namespace flexhex::hex

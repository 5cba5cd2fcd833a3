// The untangling energy of a hex and its gradient (derivation in the comments).
#include "flexhex/hex/detail/hex_energy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "flexhex/hex/quality.hpp"
#include "flexhex/mesh/hex_mesh.hpp"

namespace flexhex::hex {
namespace {

using core::Vec3d;

using Columns = std::array<Vec3d, 3>;

/// ±1: the sign of corner k in the centre's principal axis a (and of corner k's own edge a).
double axisSign(std::size_t k, std::size_t a) {
  return mesh::kHexCornerOffsets[k][a] ? 1.0 : -1.0;
}

/// f(J) and, if wanted, ∂f/∂(columns of J).
double pointEnergy(const Columns& j, double eps, Columns* g, double& det) {
  const Vec3d& a = j[0];
  const Vec3d& b = j[1];
  const Vec3d& d = j[2];
  det = core::tripleProduct(a, b, d);
  const double frob = core::dot(a, a) + core::dot(b, b) + core::dot(d, d);
  const double r = std::sqrt(det * det + 4 * eps * eps);
  const double chi = 0.5 * (det + r);
  const double chi23 = std::cbrt(chi * chi);
  const double f = frob / (6 * chi23) + (det * det + 1) / (4 * chi);
  if (g) {
    // dχ/dD = χ / r; ∂f/∂F = 1/(6χ^{2/3});
    // ∂f/∂D = −F/9 · χ^{−5/3} · χ' + D/(2χ) − (D²+1) χ'/(4χ²).
    const double dchi = chi / r;
    const double dfdF = 1 / (6 * chi23);
    const double dfdD = -frob / 9 / (chi23 * chi) * dchi + det / (2 * chi) -
                        (det * det + 1) * dchi / (4 * chi * chi);
    // ∂F/∂a = 2a; ∂D/∂a = b × d, ∂D/∂b = d × a, ∂D/∂d = a × b.
    (*g)[0] = a * (2 * dfdF) + core::cross(b, d) * dfdD;
    (*g)[1] = b * (2 * dfdF) + core::cross(d, a) * dfdD;
    (*g)[2] = d * (2 * dfdF) + core::cross(a, b) * dfdD;
  }
  return f;
}

/// The trilinear map's partial derivatives at a point t of the unit cube as weights of the
/// corners: column a = Σ_k w[a][k] x_k, w[a][k] = ±1 (by corner k's offset along a) × the
/// linear weights of k along the other two axes at t.
using PointWeights = std::array<std::array<double, 8>, 3>;

PointWeights pointWeights(const std::array<double, 3>& t) {
  PointWeights w{};
  for (std::size_t a = 0; a < 3; ++a)
    for (std::size_t k = 0; k < 8; ++k) {
      double c = axisSign(k, a);
      for (std::size_t b = 0; b < 3; ++b)
        if (b != a) c *= mesh::kHexCornerOffsets[k][b] ? t[b] : 1 - t[b];
      w[a][k] = c;
    }
  return w;
}

/// The 18 points of the 3×3×3 lattice {0, ½, 1}³ that are neither corners nor the centre: the
/// 12 edge midpoints and the 6 face centres.
const std::array<PointWeights, 18>& interiorPointWeights() {
  static const std::array<PointWeights, 18> table = [] {
    std::array<PointWeights, 18> out{};
    std::size_t n = 0;
    for (int i = 0; i < 27; ++i) {
      const std::array<int, 3> d{i % 3, (i / 3) % 3, i / 9};
      const int halves = (d[0] == 1) + (d[1] == 1) + (d[2] == 1);
      if (halves == 0 || halves == 3) continue;
      out[n++] = pointWeights({0.5 * d[0], 0.5 * d[1], 0.5 * d[2]});
    }
    return out;
  }();
  return table;
}

Columns columnsAt(const PointWeights& w, const std::array<Vec3d, 8>& corners, double inv) {
  Columns j;
  for (std::size_t a = 0; a < 3; ++a) {
    Vec3d c(0, 0, 0);
    for (std::size_t k = 0; k < 8; ++k)
      if (w[a][k] != 0) c += corners[k] * w[a][k];
    j[a] = c * inv;
  }
  return j;
}

}  // namespace

double hexEnergy(const std::array<Vec3d, 8>& corners, double size, double eps,
                 std::array<Vec3d, 8>* gradient, double* minDet, EnergyPoints points) {
  const double inv = 1.0 / size;
  HexJacobians j = hexJacobians(corners);
  for (std::size_t i = 0; i < 3; ++i) j[8][i] *= 0.25;  // principal axes → derivatives
  if (gradient) gradient->fill(Vec3d(0, 0, 0));
  double e = 0;
  double smallest = std::numeric_limits<double>::infinity();
  Columns g;
  for (std::size_t p = 0; p < 9; ++p) {
    for (Vec3d& col : j[p]) col *= inv;
    double det = 0;
    e += pointEnergy(j[p], eps, gradient ? &g : nullptr, det);
    smallest = std::min(smallest, det);
    if (!gradient) continue;
    if (p < 8) {
      // Column a = −sign(p, a) · (x_{n_a} − x_p) / size, pointing along local +a.
      for (std::size_t a = 0; a < 3; ++a) {
        const Vec3d d = g[a] * (-axisSign(p, a) * inv);
        (*gradient)[static_cast<std::size_t>(mesh::kHexCornerNeighbour[p][a])] += d;
        (*gradient)[p] -= d;
      }
    } else {
      // Column a = Σ_k sign(k, a) · x_k / (4 size).
      for (std::size_t a = 0; a < 3; ++a)
        for (std::size_t k = 0; k < 8; ++k) (*gradient)[k] += g[a] * (axisSign(k, a) * 0.25 * inv);
    }
  }
  if (points == EnergyPoints::kLattice) {
    for (const PointWeights& w : interiorPointWeights()) {
      double det = 0;
      e += pointEnergy(columnsAt(w, corners, inv), eps, gradient ? &g : nullptr, det);
      smallest = std::min(smallest, det);
      if (!gradient) continue;
      for (std::size_t a = 0; a < 3; ++a)
        for (std::size_t k = 0; k < 8; ++k)
          if (w[a][k] != 0) (*gradient)[k] += g[a] * (w[a][k] * inv);
    }
  }
  if (minDet) *minDet = smallest;
  return e;
}

std::vector<double> hexReferenceSizes(const PlacedHexMesh& placed, const mesh::SeamlessMap& map,
                                      const tmesh::TMesh& tm) {
  std::vector<double> volume(tm.blocks.size(), 0.0);
  std::vector<double> hexesInBlock(tm.blocks.size(), 0.0);
  for (core::BlockId b : tm.blocks.ids())
    for (core::TetId t : tm.blocks[b].tets)
      volume[b.index()] += std::abs(map.mesh.signedVolume6(t)) / 6.0;
  for (std::int32_t tag : placed.mesh.hexTag) hexesInBlock[static_cast<std::size_t>(tag)] += 1;
  std::vector<double> size(placed.mesh.hexes.size());
  for (std::size_t h = 0; h < size.size(); ++h) {
    const auto b = static_cast<std::size_t>(placed.mesh.hexTag[h]);
    size[h] = std::cbrt(std::max(volume[b], 1e-300) / hexesInBlock[b]);
  }
  return size;
}

double hexMinNormalizedDet(const std::array<Vec3d, 8>& corners, double size, EnergyPoints points) {
  HexJacobians j = hexJacobians(corners);
  const double inv = 1.0 / size;
  double m = std::numeric_limits<double>::infinity();
  for (std::size_t p = 0; p < 9; ++p) {
    const double scale = (p < 8 ? inv : 0.25 * inv);
    m = std::min(m, core::tripleProduct(j[p][0], j[p][1], j[p][2]) * (scale * scale * scale));
  }
  if (points == EnergyPoints::kLattice)
    for (const PointWeights& w : interiorPointWeights()) {
      const Columns c = columnsAt(w, corners, inv);
      m = std::min(m, core::tripleProduct(c[0], c[1], c[2]));
    }
  return m;
}

}  // namespace flexhex::hex

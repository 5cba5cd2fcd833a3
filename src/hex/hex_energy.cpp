// The untangling energy of a hex and its gradient (derivation in the comments).
#include "flexhex/hex/detail/hex_energy.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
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

/// y[i] = x[i]^(−1/3) for i < n (see inverseCbrt).
void inverseCbrts(const double* x, double* y, std::size_t n) {
  constexpr std::uint64_t kSeed = 0x553ef00000000000;  // ≈ (4/3 · 1023 − 0.0037) · 2^52
  for (std::size_t i = 0; i < n; ++i)
    y[i] = std::bit_cast<double>(kSeed - std::bit_cast<std::uint64_t>(x[i]) / 3);
  for (int step = 0; step < 2; ++step)
    for (std::size_t i = 0; i < n; ++i) {
      const double r = 1 - x[i] * (y[i] * y[i] * y[i]);
      y[i] += y[i] * (r * (1.0 / 3 + r * (2.0 / 9 + r * (14.0 / 81 + r * (35.0 / 243)))));
    }
  for (std::size_t i = 0; i < n; ++i)
    if (!(x[i] >= std::numeric_limits<double>::min() && x[i] <= std::numeric_limits<double>::max()))
      y[i] = 1 / std::cbrt(x[i]);
}

/// Up to 125 points' Jacobians (9 without a lattice's further points, 27 with kLattice) and, per
/// point, the energy f and its derivatives in F = |J|²_F and D = det J.
constexpr std::size_t kMaxPoints = 125;

struct Points {
  // j is left uninitialised: the points below n are written before they are read, and zeroing
  // all 27 points' columns (Vec3d zero-initialises) was 7% of the untangler's time.
  Points() {}  // NOLINT(modernize-use-equals-default): = default would zero j
  std::size_t n = 0;
  union {
    std::array<Columns, kMaxPoints> j;
  };
  std::array<double, kMaxPoints> det, frob, chi, r, f, dfdF, dfdD;
};

/// f, ∂f/∂F and ∂f/∂D at every point, one loop per step: the points are independent, so the
/// steps of different points overlap (the cube root's iterations made one point at a time
/// latency bound).
void pointTerms(Points& p, double eps, bool wantGradient) {
  const std::size_t n = p.n;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3d& a = p.j[i][0];
    const Vec3d& b = p.j[i][1];
    const Vec3d& d = p.j[i][2];
    p.det[i] = core::tripleProduct(a, b, d);
    p.frob[i] = core::dot(a, a) + core::dot(b, b) + core::dot(d, d);
  }
  for (std::size_t i = 0; i < n; ++i) {
    p.r[i] = std::sqrt(p.det[i] * p.det[i] + 4 * eps * eps);
    p.chi[i] = 0.5 * (p.det[i] + p.r[i]);
  }
  std::array<double, kMaxPoints> y;
  inverseCbrts(p.chi.data(), y.data(), n);  // χ^{−1/3}
  for (std::size_t i = 0; i < n; ++i) {
    const double det = p.det[i];
    const double chi23inv = y[i] * y[i];  // χ^{−2/3}
    const double chiInv = chi23inv * y[i];
    p.f[i] = p.frob[i] * chi23inv / 6 + (det * det + 1) * chiInv / 4;
    if (!wantGradient) continue;
    // dχ/dD = χ / r; ∂f/∂F = 1/(6χ^{2/3});
    // ∂f/∂D = −F/9 · χ^{−5/3} · χ' + D/(2χ) − (D²+1) χ'/(4χ²)
    //       = −F/9 · χ^{−2/3}/r + D/(2χ) − (D²+1)/(4χr).
    const double rInv = 1 / p.r[i];
    p.dfdF[i] = chi23inv / 6;
    p.dfdD[i] =
        -p.frob[i] / 9 * chi23inv * rInv + det * chiInv / 2 - (det * det + 1) * chiInv * rInv / 4;
  }
}

/// ∂f/∂(columns of J) at point i: ∂F/∂a = 2a; ∂D/∂a = b × d, ∂D/∂b = d × a, ∂D/∂d = a × b.
Columns columnGradient(const Points& p, std::size_t i) {
  const Vec3d& a = p.j[i][0];
  const Vec3d& b = p.j[i][1];
  const Vec3d& d = p.j[i][2];
  const double twoF = 2 * p.dfdF[i];
  const double dD = p.dfdD[i];
  return {a * twoF + core::cross(b, d) * dD, b * twoF + core::cross(d, a) * dD,
          d * twoF + core::cross(a, b) * dD};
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

/// The 116 points of the 5×5×5 lattice {0, ¼, ½, ¾, 1}³ that are neither corners nor the
/// centre (kDenseLattice).
const std::array<PointWeights, 116>& denseInteriorPointWeights() {
  static const std::array<PointWeights, 116> table = [] {
    std::array<PointWeights, 116> out{};
    std::size_t n = 0;
    for (int i = 0; i < 125; ++i) {
      const std::array<int, 3> d{i % 5, (i / 5) % 5, i / 25};
      const bool corner = (d[0] % 4 == 0) && (d[1] % 4 == 0) && (d[2] % 4 == 0);
      const bool centre = d[0] == 2 && d[1] == 2 && d[2] == 2;
      if (corner || centre) continue;
      out[n++] = pointWeights({0.25 * d[0], 0.25 * d[1], 0.25 * d[2]});
    }
    return out;
  }();
  return table;
}

/// The points beyond the 9 of the scaled Jacobian for `points`.
const PointWeights* extraPoints(EnergyPoints points, std::size_t& n) {
  switch (points) {
    case EnergyPoints::kLattice:
      n = interiorPointWeights().size();
      return interiorPointWeights().data();
    case EnergyPoints::kDenseLattice:
      n = denseInteriorPointWeights().size();
      return denseInteriorPointWeights().data();
    case EnergyPoints::kCornersAndCentre:
      break;
  }
  n = 0;
  return nullptr;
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

double inverseCbrt(double x) {
  double y = 0;
  inverseCbrts(&x, &y, 1);
  return y;
}

double hexEnergy(const std::array<Vec3d, 8>& corners, double size, double eps,
                 std::array<Vec3d, 8>* gradient, double* minDet, EnergyPoints points) {
  const double inv = 1.0 / size;
  Points p;
  // The normalised Jacobians of quality.cpp's hexJacobians, computed here so that the loops
  // unroll over the constant corner tables (the call and copy were a third of this function).
  p.j[8].fill(Vec3d(0, 0, 0));
  for (std::size_t i = 0; i < 8; ++i)
    for (std::size_t a = 0; a < 3; ++a) {
      // Corner i's edge along a, signed to point along local +a.
      const Vec3d e =
          corners[static_cast<std::size_t>(mesh::kHexCornerNeighbour[i][a])] - corners[i];
      p.j[i][a] = e * (mesh::kHexCornerOffsets[i][a] ? -inv : inv);
      // The centre's derivative along a: the mean of the 4 edges along a.
      if (mesh::kHexCornerOffsets[i][a] == 0) p.j[8][a] += e;
    }
  for (Vec3d& col : p.j[8]) col *= 0.25 * inv;
  p.n = 9;
  std::size_t extra = 0;
  const PointWeights* weights = extraPoints(points, extra);
  for (std::size_t i = 0; i < extra; ++i) p.j[p.n++] = columnsAt(weights[i], corners, inv);
  pointTerms(p, eps, gradient != nullptr);
  double e = 0;
  double smallest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.n; ++i) {
    e += p.f[i];
    smallest = std::min(smallest, p.det[i]);
  }
  if (minDet) *minDet = smallest;
  if (!gradient) return e;
  gradient->fill(Vec3d(0, 0, 0));
  for (std::size_t i = 0; i < 8; ++i) {
    // Column a = −sign(i, a) · (x_{n_a} − x_i) / size, pointing along local +a.
    const Columns g = columnGradient(p, i);
    for (std::size_t a = 0; a < 3; ++a) {
      const Vec3d d = g[a] * (-axisSign(i, a) * inv);
      (*gradient)[static_cast<std::size_t>(mesh::kHexCornerNeighbour[i][a])] += d;
      (*gradient)[i] -= d;
    }
  }
  {
    // Column a = Σ_k sign(k, a) · x_k / (4 size).
    const Columns g = columnGradient(p, 8);
    for (std::size_t a = 0; a < 3; ++a)
      for (std::size_t k = 0; k < 8; ++k) (*gradient)[k] += g[a] * (axisSign(k, a) * 0.25 * inv);
  }
  for (std::size_t i = 9; i < p.n; ++i) {
    const PointWeights& w = weights[i - 9];
    const Columns g = columnGradient(p, i);
    for (std::size_t a = 0; a < 3; ++a)
      for (std::size_t k = 0; k < 8; ++k)
        if (w[a][k] != 0) (*gradient)[k] += g[a] * (w[a][k] * inv);
  }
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
  std::size_t extra = 0;
  const PointWeights* weights = extraPoints(points, extra);
  for (std::size_t i = 0; i < extra; ++i) {
    const Columns c = columnsAt(weights[i], corners, inv);
    m = std::min(m, core::tripleProduct(c[0], c[1], c[2]));
  }
  return m;
}

}  // namespace flexhex::hex

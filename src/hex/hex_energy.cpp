// The untangling energy of a hex and its gradient (derivation in the comments).
#include "flexhex/hex/hex_energy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "flexhex/mesh/hex_mesh.hpp"

namespace flexhex::hex {
namespace {

using core::Vec3d;

/// For each corner: its neighbours along local +x, +y, +z, ordered so that a right-handed
/// hex has positive determinant at every corner.
constexpr std::array<std::array<int, 3>, 8> kCornerFrames{
    {{1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7}, {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}}};

/// ±1: the sign of corner k in the centre's principal axis a.
double axisSign(std::size_t k, std::size_t a) {
  return mesh::kHexCornerOffsets[k][a] ? 1.0 : -1.0;
}

using Columns = std::array<Vec3d, 3>;

std::array<Columns, 9> jacobians(const std::array<Vec3d, 8>& c, double inv) {
  std::array<Columns, 9> j;
  for (std::size_t k = 0; k < 8; ++k)
    for (std::size_t i = 0; i < 3; ++i)
      j[k][i] = (c[static_cast<std::size_t>(kCornerFrames[k][i])] - c[k]) * inv;
  for (std::size_t a = 0; a < 3; ++a) {
    Vec3d axis(0, 0, 0);
    for (std::size_t k = 0; k < 8; ++k) axis += c[k] * axisSign(k, a);
    j[8][a] = axis * (0.25 * inv);
  }
  return j;
}

/// f(J) and, if wanted, ∂f/∂(columns of J).
double pointEnergy(const Columns& j, double eps, Columns* g) {
  const Vec3d& a = j[0];
  const Vec3d& b = j[1];
  const Vec3d& d = j[2];
  const double det = core::tripleProduct(a, b, d);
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

}  // namespace

double hexEnergy(const std::array<Vec3d, 8>& corners, double size, double eps,
                 std::array<Vec3d, 8>* gradient) {
  const double inv = 1.0 / size;
  const std::array<Columns, 9> j = jacobians(corners, inv);
  if (gradient) gradient->fill(Vec3d(0, 0, 0));
  double e = 0;
  Columns g;
  for (std::size_t p = 0; p < 9; ++p) {
    e += pointEnergy(j[p], eps, gradient ? &g : nullptr);
    if (!gradient) continue;
    if (p < 8) {
      // Column i = (x_{n_i} − x_p) / size.
      for (std::size_t i = 0; i < 3; ++i) {
        (*gradient)[static_cast<std::size_t>(kCornerFrames[p][i])] += g[i] * inv;
        (*gradient)[p] -= g[i] * inv;
      }
    } else {
      // Column a = Σ_k ±x_k / (4 size).
      for (std::size_t a = 0; a < 3; ++a)
        for (std::size_t k = 0; k < 8; ++k) (*gradient)[k] += g[a] * (axisSign(k, a) * 0.25 * inv);
    }
  }
  return e;
}

double hexMinNormalizedDet(const std::array<Vec3d, 8>& corners, double size) {
  double m = std::numeric_limits<double>::infinity();
  for (const Columns& j : jacobians(corners, 1.0 / size))
    m = std::min(m, core::tripleProduct(j[0], j[1], j[2]));
  return m;
}

}  // namespace flexhex::hex

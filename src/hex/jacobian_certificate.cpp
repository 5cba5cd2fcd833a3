// Certified positivity of a trilinear hex's Jacobian determinant (jacobian_certificate.hpp).
//
// Derivation of the Bernstein coefficients. With P_ijk the corner at local offsets (i, j, k)
// and B_0(t) = 1 − t, B_1(t) = t, the trilinear map is
//   x(u, v, w) = Σ_ijk P_ijk B_i(u) B_j(v) B_k(w).
// Since B_0' = −1 and B_1' = +1, its partial derivatives are bilinear in the other two variables:
//   x_u = Σ_jk U_jk B_j(v) B_k(w),   U_jk = P_1jk − P_0jk   (the four edges along u),
//   x_v = Σ_ik V_ik B_i(u) B_k(w),   V_ik = P_i1k − P_i0k   (along v),
//   x_w = Σ_ij W_ij B_i(u) B_j(v),   W_ij = P_ij1 − P_ij0   (along w).
// The determinant is trilinear in its columns, so
//   det J = Σ det[U_jk, V_i'k', W_i''j''] · B_i'(u) B_i''(u) · B_j(v) B_j''(v) · B_k(w) B_k'(w)
// over all 2⁶ index choices. Each pair is a degree-2 Bernstein polynomial β_0 = (1 − t)²,
// β_1 = 2 t (1 − t), β_2 = t²:  B_0 B_0 = β_0, B_1 B_1 = β_2, B_0 B_1 = B_1 B_0 = β_1 / 2.
// Collecting terms, the coefficient of β_a(u) β_b(v) β_c(w) is
//   b_abc = Σ_{i'+i''=a, j+j''=b, k+k'=c} ω(i',i'') ω(j,j'') ω(k,k') det[U_jk, V_i'k', W_i''j'']
// with ω(x, y) = 1 if x = y and 1/2 otherwise: per variable a weighted mean of the one or two
// choices that give that degree. For a = b = c = 0 only det[U_00, V_00, W_00] remains, the
// corner Jacobian at P_000; likewise every corner coefficient is the corner Jacobian there.
// Since the β's are non-negative and sum to 1 on [0, 1], det J lies between the smallest and
// the largest coefficient on the cube.
//
// Subdivision. Restricting a degree-2 Bernstein polynomial with coefficients (c0, c1, c2) on
// [0, 1] to [0, 1/2] and [1/2, 1] gives (c0, (c0+c1)/2, m) and (m, (c1+c2)/2, c2) with
// m = (c0 + 2 c1 + c2)/4 (de Casteljau at 1/2); per axis this is applied to the 9 rows of 3.
//
// Rounding error bound. For doubles, an edge difference has relative error ≤ u = 2⁻⁵³ and the
// triple product a · (b × c) of rounded inputs has absolute error ≤ γ_8 Σ_σ |a_σ1 b_σ2 c_σ3|
// ≤ γ_8 |a|₁ |b|₁ |c|₁ (Higham, Accuracy and Stability of Numerical Algorithms, §3.1), with
// γ_n = n u / (1 − n u). A coefficient is a weighted mean (weights powers of 2, exact) of at most
// 8 such products: ≤ (γ_8 + γ_7 + u) M with M = max|U|₁ max|V|₁ max|W|₁, and |b_abc| ≤ M. One
// subdivision level applies three de Casteljau steps, each a convex combination (which does not
// grow earlier errors) computed with 2 roundings of values bounded by M. Hence every
// coefficient at depth d is within E = (16 + 1 + 6 d) u M (1 + O(u)) of the exact one; we use
// E = (32 + 8 d_max) u M.
#include "flexhex/hex/jacobian_certificate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "flexhex/core/error.hpp"
#include "flexhex/core/stopwatch.hpp"
#include "flexhex/hex/quality.hpp"

namespace flexhex::hex {
namespace {

using core::Vec3d;
using Corners = std::array<Vec3d, 8>;

/// kCornerAt[i][j][k]: the VTK corner with local offsets (i, j, k).
constexpr auto kCornerAt = [] {
  std::array<std::array<std::array<int, 2>, 2>, 2> t{};
  for (std::size_t c = 0; c < 8; ++c) {
    const auto& o = mesh::kHexCornerOffsets[c];
    t[static_cast<std::size_t>(o[0])][static_cast<std::size_t>(o[1])]
     [static_cast<std::size_t>(o[2])] = static_cast<int>(c);
  }
  return t;
}();

/// The corner coefficients (degrees 0 or 2 per axis).
constexpr std::array<int, 8> kCornerCoefficients{0, 2, 6, 8, 18, 20, 24, 26};

const Vec3d& corner(const Corners& p, int i, int j, int k) {
  return p[static_cast<std::size_t>(kCornerAt[static_cast<std::size_t>(i)][static_cast<std::size_t>(
      j)][static_cast<std::size_t>(k)])];
}

double norm1(const Vec3d& v) {
  return std::abs(v[0]) + std::abs(v[1]) + std::abs(v[2]);
}

/// The edge vectors U_jk, V_ik, W_ij (see the derivation above), as [first][second] index.
struct Edges {
  std::array<std::array<Vec3d, 2>, 2> u, v, w;
};

Edges edges(const Corners& p) {
  Edges e;
  for (int s = 0; s < 2; ++s)
    for (int t = 0; t < 2; ++t) {
      const auto S = static_cast<std::size_t>(s), T = static_cast<std::size_t>(t);
      e.u[S][T] = corner(p, 1, s, t) - corner(p, 0, s, t);
      e.v[S][T] = corner(p, s, 1, t) - corner(p, s, 0, t);
      e.w[S][T] = corner(p, s, t, 1) - corner(p, s, t, 0);
    }
  return e;
}

JacobianBernstein coefficients(const Edges& e) {
  JacobianBernstein b{};
  constexpr double kOmega[2][2] = {{1.0, 0.5}, {0.5, 1.0}};
  for (std::size_t i1 = 0; i1 < 2; ++i1)
    for (std::size_t k1 = 0; k1 < 2; ++k1)
      for (std::size_t i2 = 0; i2 < 2; ++i2)
        for (std::size_t j2 = 0; j2 < 2; ++j2) {
          // V_i'k' × W_i''j'' once, dotted with the four U_jk.
          const Vec3d vw = cross(e.v[i1][k1], e.w[i2][j2]);
          const std::size_t a = i1 + i2;
          const double wu = kOmega[i1][i2];
          for (std::size_t j = 0; j < 2; ++j)
            for (std::size_t k = 0; k < 2; ++k) {
              const std::size_t bIndex = j + j2, c = k + k1;
              // det[U, V, W] = U · (V × W).
              b[a + 3 * bIndex + 9 * c] += wu * kOmega[j][j2] * kOmega[k][k1] * dot(e.u[j][k], vw);
            }
        }
  return b;
}

/// Splits `b` at 1/2 along axis `axis` (0: u, 1: v, 2: w) into its two halves.
void split(const JacobianBernstein& b, int axis, JacobianBernstein& lo, JacobianBernstein& hi) {
  const std::size_t stride = axis == 0 ? 1 : axis == 1 ? 3 : 9;
  for (std::size_t r = 0; r < 27; ++r) {
    if ((r / stride) % 3 != 0) continue;  // r: the degree-0 entry of a row along `axis`
    const double c0 = b[r], c1 = b[r + stride], c2 = b[r + 2 * stride];
    const double l1 = 0.5 * (c0 + c1), h1 = 0.5 * (c1 + c2), m = 0.5 * (l1 + h1);
    lo[r] = c0;
    lo[r + stride] = l1;
    lo[r + 2 * stride] = m;
    hi[r] = m;
    hi[r + stride] = h1;
    hi[r + 2 * stride] = c2;
  }
}

struct Box {
  JacobianBernstein b;
  int depth;
};

}  // namespace

JacobianBernstein jacobianBernstein(const Corners& corners) {
  return coefficients(edges(corners));
}

HexJacobianCertificate certifyHexJacobian(const Corners& corners,
                                          const JacobianCertificateOptions& options) {
  const Edges e = edges(corners);
  double mu = 0, mv = 0, mw = 0;
  for (std::size_t s = 0; s < 2; ++s)
    for (std::size_t t = 0; t < 2; ++t) {
      mu = std::max(mu, norm1(e.u[s][t]));
      mv = std::max(mv, norm1(e.v[s][t]));
      mw = std::max(mw, norm1(e.w[s][t]));
    }
  constexpr double kUnit = std::numeric_limits<double>::epsilon() / 2;
  const int maxDepth = std::max(0, options.maxDepth);
  const double bound = (32.0 + 8.0 * maxDepth) * kUnit * (mu * mv * mw);

  HexJacobianCertificate r;
  if (!std::isfinite(bound)) return r;  // non-finite coordinates: nothing can be certified
  const JacobianBernstein root = coefficients(e);
  if (*std::min_element(root.begin(), root.end()) > bound) {
    // The common case, decided without the octree (and without allocating).
    r.verdict = JacobianVerdict::kPositive;
    r.boxes = 1;
    return r;
  }
  bool undecided = false;
  // Depth-first over the octree; at most 7 siblings wait per level.
  std::vector<Box> stack;
  stack.push_back({root, 0});
  while (!stack.empty()) {
    const Box box = stack.back();
    stack.pop_back();
    ++r.boxes;
    r.maxDepth = std::max(r.maxDepth, box.depth);
    for (int c : kCornerCoefficients) {
      // A value of det J (a corner of the hex or of a sub-box) that is not above rounding.
      if (!(box.b[static_cast<std::size_t>(c)] > bound)) {
        r.verdict = JacobianVerdict::kNonPositive;
        return r;
      }
    }
    if (*std::min_element(box.b.begin(), box.b.end()) > bound) continue;  // certified here
    if (box.depth >= maxDepth || r.boxes + static_cast<int>(stack.size()) + 8 > options.maxBoxes) {
      undecided = true;  // keep looking at the other boxes: one may still show a negative value
      continue;
    }
    // Octants: split along u, then v, then w.
    std::array<JacobianBernstein, 2> halves;
    split(box.b, 0, halves[0], halves[1]);
    std::array<JacobianBernstein, 4> quarters;
    for (std::size_t q = 0; q < 2; ++q) split(halves[q], 1, quarters[2 * q], quarters[2 * q + 1]);
    for (const JacobianBernstein& q : quarters) {
      stack.push_back({{}, box.depth + 1});
      stack.push_back({{}, box.depth + 1});
      split(q, 2, stack[stack.size() - 2].b, stack.back().b);
    }
  }
  r.verdict = undecided ? JacobianVerdict::kUndecided : JacobianVerdict::kPositive;
  return r;
}

MeshJacobianCertificate certifyMeshJacobians(const mesh::HexMesh& mesh,
                                             const JacobianCertificateOptions& options) {
  core::Stopwatch watch;
  MeshJacobianCertificate r;
  r.verdict.reserve(mesh.numHexes());
  for (std::size_t h = 0; h < mesh.numHexes(); ++h) {
    const HexJacobianCertificate c = certifyHexJacobian(hexCorners(mesh, h), options);
    r.verdict.push_back(c.verdict);
    if (c.boxes > 1) ++r.subdivided;
    r.maxDepth = std::max(r.maxDepth, c.maxDepth);
    switch (c.verdict) {
      case JacobianVerdict::kPositive:
        ++r.certified;
        break;
      case JacobianVerdict::kNonPositive:
        ++r.negative;
        break;
      case JacobianVerdict::kUndecided:
        ++r.uncertified;
        break;
    }
  }
  r.seconds = watch.seconds();
  return r;
}

}  // namespace flexhex::hex

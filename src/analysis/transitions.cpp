#include "flexhex/analysis/transitions.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "flexhex/core/common_denominator.hpp"
#include "flexhex/core/error.hpp"
#include "flexhex/core/format.hpp"
#include "flexhex/mesh/packed_common.hpp"

namespace flexhex::analysis {
namespace {

using core::Rotation;
using core::Vec3d;
using core::Vec3Q;

double residual(Rotation r, const Vec3d& a1, const Vec3d& a2, const Vec3d& b1, const Vec3d& b2) {
  const Vec3d d1 = r.apply(a1) - b1;
  const Vec3d d2 = r.apply(a2) - b2;
  double m = 0;
  for (int i = 0; i < 3; ++i) m = std::max({m, std::abs(d1[i]), std::abs(d2[i])});
  return m;
}

/// The six face corners over their common denominator on GMP integers (where FaceCornersWide
/// overflows its words):
/// edge vectors as integer numerators, compared without rational arithmetic.
class FaceCornersMpz {
 public:
  void assign(const std::array<const Vec3Q*, 6>& corners) {
    std::array<const core::Rational*, 18> values{};
    for (std::size_t j = 0; j < 6; ++j)
      for (std::size_t k = 0; k < 3; ++k) values[3 * j + k] = &(*corners[j])[k];
    common_.assign(values);
    // Edges a1 − a0, a2 − a0, b1 − b0, b2 − b0.
    static constexpr std::array<std::array<std::size_t, 2>, 4> kEdges{
        {{1, 0}, {2, 0}, {4, 3}, {5, 3}}};
    for (std::size_t e = 0; e < 4; ++e)
      for (std::size_t k = 0; k < 3; ++k)
        mpz_sub(edge_[e][k].get_mpz_t(), common_.num(3 * kEdges[e][0] + k).get_mpz_t(),
                common_.num(3 * kEdges[e][1] + k).get_mpz_t());
  }
  /// r·(a1 − a0) = b1 − b0 and r·(a2 − a0) = b2 − b0, exactly.
  [[nodiscard]] bool maps(Rotation r) const {
    const core::IntMatrix3& m = r.matrix();
    for (std::size_t e = 0; e < 2; ++e) {
      for (std::size_t i = 0; i < 3; ++i) {
        for (std::size_t j = 0; j < 3; ++j) {
          if (m[i][j] == 0) continue;
          const mpz_srcptr a = edge_[e][j].get_mpz_t(), b = edge_[2 + e][i].get_mpz_t();
          if (mpz_cmpabs(a, b) != 0 || mpz_sgn(a) * m[i][j] != mpz_sgn(b)) return false;
        }
      }
    }
    return true;
  }
  /// b0 − r·a0.
  [[nodiscard]] Vec3Q translation(Rotation r) {
    const core::IntMatrix3& m = r.matrix();
    Vec3Q t;
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = 0; j < 3; ++j) {
        if (m[i][j] == 0) continue;
        if (m[i][j] > 0)
          mpz_sub(scratch_.get_mpz_t(), common_.num(9 + i).get_mpz_t(), common_.num(j).get_mpz_t());
        else
          mpz_add(scratch_.get_mpz_t(), common_.num(9 + i).get_mpz_t(), common_.num(j).get_mpz_t());
        if (mpz_sgn(scratch_.get_mpz_t()) != 0) t[i] = core::makeRational(scratch_, common_.den());
      }
    }
    return t;
  }

 private:
  core::CommonDenominator common_;
  std::array<std::array<mpz_class, 3>, 4> edge_;
  mpz_class scratch_;
};

/// The six face corners read from the packed store over their common denominator on machine
/// words (mesh/packed_common.hpp): the exact test and the translation without GMP or loading
/// rationals. Declines for GMP fallback values and numbers beyond the word capacity.
class FaceCornersWide {
 public:
  /// Corners ca of ta and cb of tb (the face's vertices in the same order).
  bool assign(const mesh::ParamStore& params, core::TetId ta, const std::array<int, 3>& ca,
              core::TetId tb, const std::array<int, 3>& cb) {
    std::array<std::pair<core::TetId, std::size_t>, 18> refs;
    for (std::size_t j = 0; j < 3; ++j) {
      for (std::size_t k = 0; k < 3; ++k) {
        refs[3 * j + k] = {ta, static_cast<std::size_t>(3 * ca[j]) + k};
        refs[9 + 3 * j + k] = {tb, static_cast<std::size_t>(3 * cb[j]) + k};
      }
    }
    if (!common_.assign(params, refs)) return false;
    // Edges a1 − a0, a2 − a0, b1 − b0, b2 − b0 (values 3j + k; b from 9).
    static constexpr std::array<std::array<std::size_t, 2>, 4> kEdges{
        {{1, 0}, {2, 0}, {4, 3}, {5, 3}}};
    for (std::size_t e = 0; e < 4; ++e)
      for (std::size_t k = 0; k < 3; ++k)
        if (!sub(common_.num(3 * kEdges[e][0] + k), common_.num(3 * kEdges[e][1] + k), edge_[e][k]))
          return false;
    return true;
  }
  /// r·(a1 − a0) = b1 − b0 and r·(a2 − a0) = b2 − b0, exactly.
  [[nodiscard]] bool maps(Rotation r) const {
    const core::IntMatrix3& m = r.matrix();
    for (std::size_t e = 0; e < 2; ++e)
      for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t j = 0; j < 3; ++j)
          if (m[i][j] != 0 && !equalTimesSign(edge_[e][j], m[i][j], edge_[2 + e][i])) return false;
    return true;
  }
  /// b0 − r·a0 (false only if the words overflow, which the edges already rule out).
  bool translation(Rotation r, Vec3Q& out) {
    const core::IntMatrix3& m = r.matrix();
    for (std::size_t i = 0; i < 3; ++i) {
      out[i] = 0;
      for (std::size_t j = 0; j < 3; ++j) {
        if (m[i][j] == 0) continue;
        const bool ok = m[i][j] > 0 ? sub(common_.num(9 + i), common_.num(j), scratch_)
                                    : add(common_.num(9 + i), common_.num(j), scratch_);
        if (!ok) return false;
        if (!scratch_.isZero())
          out[i] = core::toRational(scratch_, common_.shift(), common_.odd(), 1,
                                    common_.oddFactors(), common_.oddFactorsComplete());
      }
    }
    return true;
  }

 private:
  mesh::PackedCommon common_;
  std::array<std::array<core::WideInt, 3>, 4> edge_;
  core::WideInt scratch_;
};

std::string describeFace(const mesh::TetMesh& mesh, FaceId f) {
  return mesh::faceName(mesh, f);
}

}  // namespace

FaceTransitions computeTransitions(const mesh::SeamlessMap& map, const TransitionOptions& options) {
  const mesh::TetMesh& mesh = map.mesh;
  FaceTransitions out;
  out.perHalfFace_.assignIdentity(4 * mesh.numTets());
  std::vector<SeamProblem> failures;
  FaceCornersWide packed;  // reused
  FaceCornersMpz general;  // reused: its integers stop allocating once grown
  mesh::TetParams pa, pb;  // likewise

  for (FaceId f : mesh.faces()) {
    if (mesh.isBoundary(f)) continue;
    const auto& hf = mesh.faceHalfFaces(f);
    const core::TetId ta = mesh::TetMesh::tetOf(hf[0]);
    const core::TetId tb = mesh::TetMesh::tetOf(hf[1]);
    const auto& v = mesh.faceVertices(f);
    const int a0 = mesh.localCorner(ta, v[0]), a1 = mesh.localCorner(ta, v[1]),
              a2 = mesh.localCorner(ta, v[2]);
    const int b0 = mesh.localCorner(tb, v[0]), b1 = mesh.localCorner(tb, v[1]),
              b2 = mesh.localCorner(tb, v[2]);
    // Most faces lie inside a chart: equal corner parameters on both sides make the identity
    // the only exact transition (two independent edges fix no other rotation), which the
    // table stores by default — no rotation search, no exact arithmetic.
    if (map.params.sameCorner(ta, a0, tb, b0) && map.params.sameCorner(ta, a1, tb, b1) &&
        map.params.sameCorner(ta, a2, tb, b2))
      continue;
    const auto& da = map.paramsD[ta];
    const auto& db = map.paramsD[tb];

    // Pick the candidate rotation in double precision, then confirm it exactly.
    const Vec3d ea1 = da[a1] - da[a0], ea2 = da[a2] - da[a0];
    const Vec3d eb1 = db[b1] - db[b0], eb2 = db[b2] - db[b0];
    Rotation best;
    double bestResidual = std::numeric_limits<double>::infinity();
    for (int i = 0; i < Rotation::kCount; ++i) {
      const Rotation r = Rotation::fromIndex(i);
      const double res = residual(r, ea1, ea2, eb1, eb2);
      if (res < bestResidual) {
        bestResidual = res;
        best = r;
      }
    }
    // Machine words straight from the packed store (every packed and pool value); GMP
    // integers over the common denominator of the loaded rationals where the words overflow.
    const bool wide = packed.assign(map.params, ta, {a0, a1, a2}, tb, {b0, b1, b2});
    const auto assignGeneral = [&] {
      map.params.load(ta, pa);
      map.params.load(tb, pb);
      general.assign({&pa[a0], &pa[a1], &pa[a2], &pb[b0], &pb[b1], &pb[b2]});
    };
    if (!wide) assignGeneral();
    auto exactFor = [&](Rotation r) { return wide ? packed.maps(r) : general.maps(r); };
    bool exact = exactFor(best);
    if (!exact) {
      // Double rounding may have hidden the exact match among near-ties: try all.
      for (int i = 0; i < Rotation::kCount && !exact; ++i) {
        if (exactFor(Rotation::fromIndex(i))) {
          best = Rotation::fromIndex(i);
          exact = true;
        }
      }
    }
    if (!exact) {
      const double res = std::max(bestResidual, 0.0);
      if (!options.tolerance || res > *options.tolerance) {
        failures.push_back({f, res});
        continue;
      }
      out.inexactFaces_.push_back({f, res});
      out.maxResidual_ = std::max(out.maxResidual_, res);
    }
    Vec3Q translation;
    if (!wide || !packed.translation(best, translation)) {
      if (wide) assignGeneral();  // the words overflowed (not seen on any sample)
      translation = general.translation(best);
    }
    if (best.isIdentity() && translation == Vec3Q(0, 0, 0)) continue;  // the table's default
    Transition t(best, std::move(translation));
    if (!t.isIdentity()) ++out.nonIdentity_;
    out.perHalfFace_.set(hf[1], t.inverse());
    out.perHalfFace_.set(hf[0], t);
  }

  if (!failures.empty()) {
    double worst = 0;
    for (const auto& p : failures) worst = std::max(worst, p.residual);
    // %g, not std::to_string's %f: a residual of 1e-30 must not print as 0.000000.
    const auto g = [](double v) { return core::formatNumber(v); };
    std::string msg = std::to_string(failures.size()) +
                      " interior faces have no exact transition " + "(largest residual " +
                      g(worst) + ")";
    if (options.tolerance) msg += " within the tolerance " + g(*options.tolerance);
    msg += ":";
    for (std::size_t i = 0; i < failures.size() && i < options.maxReported; ++i) {
      msg +=
          "\n  " + describeFace(mesh, failures[i].face) + ": residual " + g(failures[i].residual);
    }
    if (failures.size() > options.maxReported) msg += "\n  ...";
    if (!options.tolerance) {
      msg +=
          "\n(decimal inputs are usually seamless only up to rounding; a tolerance option "
          "accepts them approximately)";
    }
    throw core::Error(core::ErrorCode::kNotSeamless, msg, {map.source, 0});
  }
  return out;
}

}  // namespace flexhex::analysis

#include "flexhex/sanitize/sanitize.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "flexhex/analysis/map_analysis.hpp"
#include "flexhex/core/error.hpp"
#include "flexhex/core/format.hpp"
#include "flexhex/core/rational_snap.hpp"
#include "flexhex/core/stopwatch.hpp"
#include "sanitize_support.hpp"
#include "scalar_system.hpp"

namespace flexhex::sanitize {
namespace {

using core::Direction;
using core::EdgeId;
using core::ErrorCode;
using core::FaceId;
using core::Rational;
using core::Rotation;
using core::TetId;
using core::Vec3d;
using core::VertexId;
using detail::AffineUnionFind;
using detail::AxisFit;
using detail::dominantAxis;
using detail::edgeName;
using detail::faceName;
using detail::LinearForm;
using detail::maxAbs;
using detail::Problems;
using detail::roundToGrid;
using mesh::TetMesh;

/// Snapped transition of one interior face, from the chart of faceHalfFaces(f)[0]'s tet (a)
/// to the chart of [1]'s tet (b).
struct FaceSnap {
  Rotation rotation;
  Vec3d translation{0, 0, 0};      ///< double estimate, mean over the three corners
  std::int64_t firstUnknown = -1;  ///< 3 unknowns from here, or −1 if glued exactly
};

std::uint32_t slot(TetId t, int corner, int coord) {
  return static_cast<std::uint32_t>(12 * t.index() + 3 * corner + coord);
}

class Sanitizer {
 public:
  /// `exempt` (empty, or one flag per tet): tets whose coordinates are neither equated nor
  /// rounded to dyadics (the second attempt, after the first inverted them).
  Sanitizer(const mesh::SeamlessMap& in, const SanitizeOptions& o,
            std::vector<std::uint8_t> exempt = {})
      : in_(in),
        mesh_(in.mesh),
        o_(o),
        exempt_(std::move(exempt)),
        snaps_(mesh_.numFaces()),
        edgeIndex_(mesh_.numEdges(), 0),
        uf_(12 * mesh_.numTets()) {
    if (exempt_.empty()) exempt_.assign(mesh_.numTets(), 0);
  }

  /// Step 1 only; afterwards facesSnapped() tells whether the input was exact face by face.
  void snap() {
    core::Stopwatch watch;
    computeScale();
    snapFaces();
    report_.snapSeconds = watch.seconds();
  }
  [[nodiscard]] std::size_t facesSnapped() const { return report_.facesSnapped; }

  /// The sanitized map, or std::nullopt if snapping (coincidences, dyadic rounding) inverted
  /// tets or moved their corners by more than 4 tolerances (listed by rejected()) or made the
  /// exact analysis fail; without snapping a failure throws.
  std::optional<SanitizeResult> finish() {
    core::Stopwatch watch;
    checkEdges();
    gluePerFace();
    alignFeatureFaces();
    alignEdges();
    equateCoincident();
    report_.constraintSeconds = watch.seconds();
    return rebuild();
  }
  [[nodiscard]] const std::vector<TetId>& rejected() const { return rejected_; }

  [[nodiscard]] bool snapping() const {
    return o_.coincidentTolerance > 0 || o_.roundTolerance > 0;
  }

 private:
  void computeScale() {
    scale_ = 1;
    for (TetId t : mesh_.tets())
      for (const Vec3d& p : in_.paramsD[t]) scale_ = std::max(scale_, maxAbs(p));
  }

  /// A relative misfit is accepted below its bound, or if the absolute misfit is below
  /// absoluteTolerance · scale (elements tiny in parameter space next to the noise).
  [[nodiscard]] bool withinBound(double relative, double bound, double absolute) const {
    return relative <= bound || absolute <= o_.absoluteTolerance * scale_;
  }

  /// Rotation across half-face h (from its tet's chart to the other side's).
  [[nodiscard]] Rotation rotationAcross(core::HalfFaceId h) const {
    const FaceId f = mesh_.faceOf(h);
    const Rotation r = snaps_[f].rotation;
    return mesh_.faceHalfFaces(f)[0] == h ? r : r.inverse();
  }

  void snapFaces() {
    Problems problems(
        ErrorCode::kNotSeamless,
        "the map is too far from seamless to snap: faces whose residual exceeds " +
            core::formatNumber(o_.maxRelativeResidual, 3) + " of the face size and " +
            core::formatNumber(
                o_.residualTolerance ? *o_.residualTolerance : o_.absoluteTolerance * scale_, 3) +
            " absolute",
        in_, o_.maxReported);
    for (FaceId f : mesh_.faces()) {
      if (mesh_.isBoundary(f)) continue;
      const auto& hf = mesh_.faceHalfFaces(f);
      const TetId a = TetMesh::tetOf(hf[0]), b = TetMesh::tetOf(hf[1]);
      const auto& v = mesh_.faceVertices(f);
      std::array<int, 3> ca{}, cb{};
      for (int k = 0; k < 3; ++k) {
        ca[k] = mesh_.localCorner(a, v[k]);
        cb[k] = mesh_.localCorner(b, v[k]);
      }
      const auto& pa = in_.paramsD[a];
      const auto& pb = in_.paramsD[b];
      const std::array<Vec3d, 2> ea{pa[ca[1]] - pa[ca[0]], pa[ca[2]] - pa[ca[0]]};
      const std::array<Vec3d, 2> eb{pb[cb[1]] - pb[cb[0]], pb[cb[2]] - pb[cb[0]]};
      const double size = std::max({maxAbs(ea[0]), maxAbs(ea[1]), maxAbs(eb[0]), maxAbs(eb[1]),
                                    maxAbs(ea[1] - ea[0]), maxAbs(eb[1] - eb[0])});
      Rotation best;
      double bestResidual = std::numeric_limits<double>::infinity();
      for (int i = 0; i < Rotation::kCount; ++i) {
        const Rotation r = Rotation::fromIndex(i);
        const double res = std::max(maxAbs(r.apply(ea[0]) - eb[0]), maxAbs(r.apply(ea[1]) - eb[1]));
        if (res < bestResidual) {
          bestResidual = res;
          best = r;
        }
      }
      const double relative =
          size > 0 ? bestResidual / size : std::numeric_limits<double>::infinity();
      report_.residualBefore = std::max(report_.residualBefore, bestResidual);
      report_.relativeResidualBefore = std::max(report_.relativeResidualBefore, relative);
      const bool accepted =
          o_.residualTolerance
              ? relative <= o_.maxRelativeResidual || bestResidual <= *o_.residualTolerance
              : withinBound(relative, o_.maxRelativeResidual, bestResidual);
      if (!accepted) {
        problems.add(faceName(mesh_, f) + ": residual " + core::formatNumber(bestResidual, 3) +
                     " (relative " + core::formatNumber(relative, 3) + ")");
        continue;
      }
      FaceSnap& s = snaps_[f];
      s.rotation = best;
      Vec3d t(0, 0, 0);
      for (int k = 0; k < 3; ++k) t += pb[cb[k]] - best.apply(pa[ca[k]]);
      s.translation = t * (1.0 / 3.0);
      // Was the input exact here already?
      const auto& qa = in_.params[a];
      const auto& qb = in_.params[b];
      const bool exact = best.apply(qa[ca[1]] - qa[ca[0]]) == qb[cb[1]] - qb[cb[0]] &&
                         best.apply(qa[ca[2]] - qa[ca[0]]) == qb[cb[2]] - qb[cb[0]];
      if (!exact) ++report_.facesSnapped;
      const bool glued =
          best.isIdentity() && maxAbs(s.translation) <= o_.identityTolerance * scale_;
      if (!glued) {
        s.firstUnknown = static_cast<std::int64_t>(unknownEstimates_.size());
        for (int i = 0; i < 3; ++i) unknownEstimates_.push_back(s.translation[i]);
        ++report_.seamFaces;
      }
    }
    problems.throwIfAny();
  }

  /// Step 2: indices from angles, holonomy of the snapped rotations, direction of singular
  /// edges.
  void checkEdges() {
    Problems problems(ErrorCode::kNotAligned,
                      "rotations inconsistent with the parametric angle, or singular edges not "
                      "axis-aligned",
                      in_, o_.maxReported);
    for (EdgeId e : mesh_.edges()) {
      const auto fan = mesh_.edgeFan(e);
      double turns = 0;
      for (TetId t : fan) turns += analysis::dihedralQuarterTurns(in_, t, e);
      const bool boundary = mesh_.isBoundary(e);
      const long index = std::lround(turns) - (boundary ? 2 : 4);
      edgeIndex_[e] = static_cast<std::int8_t>(std::clamp(index, -100L, 100L));
      if (boundary) continue;
      const auto faces = mesh_.edgeFaces(e);
      Rotation h;
      for (std::size_t k = 0; k < fan.size(); ++k) {
        const FaceId f = faces[(k + 1) % fan.size()];
        h = h.then(rotationAcross(TetMesh::halfFace(fan[k], mesh_.localFace(fan[k], f))));
      }
      if (index == 0) {
        if (!h.isIdentity())
          problems.add(edgeName(mesh_, e) +
                       ": angle 360° but the snapped rotations around it "
                       "compose to a non-identity rotation");
        continue;
      }
      const auto& ev = mesh_.edgeVertices(e);
      const Vec3d d = in_.paramsD[fan[0]][mesh_.localCorner(fan[0], ev[1])] -
                      in_.paramsD[fan[0]][mesh_.localCorner(fan[0], ev[0])];
      const auto [axis, deviation, perpendicular] = dominantAxis(d);
      if (!withinBound(deviation, o_.maxAlignmentDeviation, perpendicular)) {
        problems.add("singular " + edgeName(mesh_, e) + " (index " + std::to_string(index) +
                     ") is not near a parametric axis (deviation " +
                     core::formatNumber(deviation, 3) + ")");
        continue;
      }
      const Direction dir(core::axisFromIndex(axis), d[axis] > 0);
      const std::optional<int> q = h.quarterTurnsAbout(dir);
      const int m = static_cast<int>(((index % 4) + 4) % 4);
      if (!q || (*q != m && *q != (4 - m) % 4)) {
        problems.add(edgeName(mesh_, e) + ": index " + std::to_string(index) +
                     " but the snapped rotations around it do not turn about the edge by that");
        continue;
      }
      alignEdge_.push_back({e, fan[0], axis});
    }
    problems.throwIfAny();
  }

  /// Step 3a: corners of a shared vertex across every interior face.
  void gluePerFace() {
    for (FaceId f : mesh_.faces()) {
      if (mesh_.isBoundary(f)) continue;
      const auto& hf = mesh_.faceHalfFaces(f);
      const TetId a = TetMesh::tetOf(hf[0]), b = TetMesh::tetOf(hf[1]);
      const FaceSnap& s = snaps_[f];
      const core::IntMatrix3& m = s.rotation.matrix();
      for (VertexId v : mesh_.faceVertices(f)) {
        const int ca = mesh_.localCorner(a, v), cb = mesh_.localCorner(b, v);
        for (int i = 0; i < 3; ++i) {
          int j = 0;
          while (m[i][j] == 0) ++j;
          const LinearForm t =
              s.firstUnknown < 0
                  ? LinearForm()
                  : LinearForm::unknown(static_cast<std::uint32_t>(s.firstUnknown + i));
          // x_b[i] = m[i][j]·x_a[j] + t[i].
          uf_.unite(slot(b, cb, i), slot(a, ca, j), m[i][j], t);
        }
      }
    }
  }

  [[nodiscard]] bool isFeatureFace(FaceId f) const {
    return mesh_.isBoundary(f) ||
           std::binary_search(in_.features.faces.begin(), in_.features.faces.end(), f);
  }

  /// Step 3b: boundary and explicit feature faces in an axis plane.
  void alignFeatureFaces() {
    Problems problems(ErrorCode::kNotAligned, "feature faces not near a parametric axis plane", in_,
                      o_.maxReported);
    for (FaceId f : mesh_.faces()) {
      if (!isFeatureFace(f)) continue;
      const TetId t = TetMesh::tetOf(mesh_.faceHalfFaces(f)[0]);
      const auto& v = mesh_.faceVertices(f);
      std::array<int, 3> c{};
      for (int k = 0; k < 3; ++k) c[k] = mesh_.localCorner(t, v[k]);
      const auto& p = in_.paramsD[t];
      std::array<double, 3> spread{};
      for (int i = 0; i < 3; ++i) {
        const double lo = std::min({p[c[0]][i], p[c[1]][i], p[c[2]][i]});
        const double hi = std::max({p[c[0]][i], p[c[1]][i], p[c[2]][i]});
        spread[i] = hi - lo;
      }
      const int axis =
          static_cast<int>(std::min_element(spread.begin(), spread.end()) - spread.begin());
      double other = 0;
      for (int i = 0; i < 3; ++i)
        if (i != axis) other = std::max(other, spread[i]);
      const double deviation =
          other > 0 ? spread[axis] / other : std::numeric_limits<double>::infinity();
      if (!withinBound(deviation, o_.maxAlignmentDeviation, spread[axis])) {
        problems.add("feature " + faceName(mesh_, f) + " (deviation " +
                     core::formatNumber(deviation, 3) + ")");
        continue;
      }
      if (!analysis::faceNormalAxis(in_, f, t)) ++report_.featureFacesMadePlanar;
      uf_.unite(slot(t, c[1], axis), slot(t, c[0], axis), 1, LinearForm());
      uf_.unite(slot(t, c[2], axis), slot(t, c[0], axis), 1, LinearForm());
    }
    problems.throwIfAny();
  }

  /// Whether e is a feature edge by the analysis' definition (features.hpp): explicit, sharp
  /// boundary, implied (≠ 0, ≠ 2 feature faces) or a crease (two feature faces whose normals
  /// differ: an odd number of quarter turns between them).
  [[nodiscard]] bool isFeatureEdge(EdgeId e) const {
    if (std::binary_search(in_.features.edges.begin(), in_.features.edges.end(), e)) return true;
    if (mesh_.isBoundary(e) && edgeIndex_[e] != 0) return true;
    const auto faces = mesh_.edgeFaces(e);
    std::vector<std::size_t> at;
    for (std::size_t k = 0; k < faces.size(); ++k)
      if (isFeatureFace(faces[k])) at.push_back(k);
    if (at.empty()) return false;
    if (at.size() != 2) return true;
    // Face k lies between fan[k−1] and fan[k]: the tets between the two are fan[at0..at1−1].
    const auto fan = mesh_.edgeFan(e);
    double turns = 0;
    for (std::size_t k = at[0]; k < at[1]; ++k)
      turns += analysis::dihedralQuarterTurns(in_, fan[k], e);
    return std::lround(turns) % 2 != 0;
  }

  /// Step 3c: feature and singular edges along an axis.
  void alignEdges() {
    Problems problems(ErrorCode::kNotAligned, "feature edges not near a parametric axis", in_,
                      o_.maxReported);
    for (EdgeId e : mesh_.edges()) {
      if (!isFeatureEdge(e)) continue;
      const TetId t = mesh_.edgeFan(e).front();
      const auto& ev = mesh_.edgeVertices(e);
      const Vec3d d =
          in_.paramsD[t][mesh_.localCorner(t, ev[1])] - in_.paramsD[t][mesh_.localCorner(t, ev[0])];
      const auto [axis, deviation, perpendicular] = dominantAxis(d);
      if (!withinBound(deviation, o_.maxAlignmentDeviation, perpendicular)) {
        problems.add("feature " + edgeName(mesh_, e) + " (deviation " +
                     core::formatNumber(deviation, 3) + ")");
        continue;
      }
      alignEdge_.push_back({e, t, axis});
    }
    problems.throwIfAny();
    std::sort(alignEdge_.begin(), alignEdge_.end(),
              [](const EdgeAlign& x, const EdgeAlign& y) { return x.edge < y.edge; });
    EdgeId last = EdgeId::invalid();
    for (const EdgeAlign& a : alignEdge_) {
      if (a.edge == last) continue;  // singular and feature
      last = a.edge;
      const auto& ev = mesh_.edgeVertices(a.edge);
      const int c0 = mesh_.localCorner(a.tet, ev[0]), c1 = mesh_.localCorner(a.tet, ev[1]);
      if (!analysis::edgeDirection(in_, a.edge, a.tet)) ++report_.edgesAligned;
      for (int i = 0; i < 3; ++i)
        if (i != a.axis) uf_.unite(slot(a.tet, c1, i), slot(a.tet, c0, i), 1, LinearForm());
    }
  }

  /// Step 3d: corners of one tet whose coordinate agrees up to noise were on one iso-plane of
  /// the noise-free map; equating them makes that plane a union of mesh faces again (a plane
  /// made of faces is connected through their edges, so pairs within tets suffice).
  void equateCoincident() {
    if (!(o_.coincidentTolerance > 0)) return;
    const double tol = o_.coincidentTolerance * scale_;
    for (TetId t : mesh_.tets()) {
      if (exempt_[t.index()]) continue;
      const auto& p = in_.paramsD[t];
      for (int c0 = 0; c0 < 4; ++c0)
        for (int c1 = c0 + 1; c1 < 4; ++c1)
          for (int i = 0; i < 3; ++i)
            if (std::abs(p[c1][i] - p[c0][i]) <= tol) {
              uf_.unite(slot(t, c1, i), slot(t, c0, i), 1, LinearForm());
              ++report_.coincidences;
            }
    }
  }

  /// A free value: the coarsest dyadic within roundTolerance · scale, else the grid.
  [[nodiscard]] Rational roundFree(double x, bool snap) {
    if (snap && o_.roundTolerance > 0) {
      const double tol = o_.roundTolerance * scale_;
      if (std::optional<Rational> q = core::coarsestDyadicIn(x - tol, x + tol, o_.gridBits)) {
        ++report_.valuesRounded;
        return std::move(*q);
      }
    }
    return roundToGrid(x, o_.gridBits);
  }

  /// Steps 4 and 5: solve, assign, rebuild, verify.
  std::optional<SanitizeResult> rebuild() {
    core::Stopwatch watch;
    const std::size_t n = unknownEstimates_.size();
    detail::Eliminator elim(n);
    for (const LinearForm& eq : uf_.equations()) elim.add(eq);
    uf_.equations().clear();
    std::vector<Rational> freeValues(n);
    for (std::size_t v = 0; v < n; ++v)
      if (!elim.isPivot(static_cast<std::uint32_t>(v)))
        freeValues[v] = roundFree(unknownEstimates_[v], true);
    const std::vector<Rational> t = elim.solve(freeValues);
    std::vector<double> td(n);
    for (std::size_t v = 0; v < n; ++v) td[v] = t[v].get_d();
    report_.unknowns = n;
    report_.rank = elim.rank();
    report_.pinnedClasses = uf_.numPins();

    // Estimate of each free class: mean of its corners' estimates mapped to the root.
    const std::size_t slots = uf_.size();
    std::vector<double> sum(slots, 0.0);
    std::vector<std::uint32_t> count(slots, 0);
    for (TetId tet : mesh_.tets()) {
      for (int c = 0; c < 4; ++c) {
        for (int i = 0; i < 3; ++i) {
          const auto found = uf_.find(slot(tet, c, i));
          const double x = in_.paramsD[tet][c][i];
          sum[found.root] += found.sign * (x - found.offset->evaluate(td));
          ++count[found.root];
        }
      }
    }
    // Classes with a corner in an exempt tet keep the grid.
    std::vector<std::uint8_t> gridOnly(slots, 0);
    for (TetId tet : mesh_.tets())
      if (exempt_[tet.index()])
        for (int c = 0; c < 4; ++c)
          for (int i = 0; i < 3; ++i) gridOnly[uf_.find(slot(tet, c, i)).root] = 1;
    std::vector<Rational> rootValue(slots);
    for (std::uint32_t r = 0; r < slots; ++r) {
      if (count[r] == 0) continue;
      if (const LinearForm* pin = uf_.pin(r)) {
        rootValue[r] = pin->evaluate(t);
      } else {
        rootValue[r] = roundFree(sum[r] / count[r], gridOnly[r] == 0);
      }
    }
    std::vector<std::uint8_t>().swap(gridOnly);

    SanitizeResult result;
    mesh::SeamlessMap& out = result.map;
    out.mesh = in_.mesh;
    out.params.resize(in_.params.size());  // every tet is set below
    out.features = in_.features;
    out.exactSyntax = true;
    out.hasWallSection = in_.hasWallSection;
    out.source = in_.source;
    report_.wallsDropped = in_.walls.size();
    mesh::TetParams values;  // reused: no allocation per value
    for (TetId tet : mesh_.tets()) {
      for (int c = 0; c < 4; ++c) {
        for (int i = 0; i < 3; ++i) {
          const auto found = uf_.find(slot(tet, c, i));
          const Rational& root = rootValue[found.root];
          Rational& x = values[c][i];
          if (found.offset->isZero()) {
            x = root;
            if (found.sign < 0) mpq_neg(x.get_mpq_t(), x.get_mpq_t());
          } else {
            x = root * found.sign + found.offset->evaluate(t);
          }
        }
      }
      out.params.set(tet, values);
    }
    // The scalar system is done: release it before the verification allocates its own.
    uf_ = AffineUnionFind(0);
    std::vector<Rational>().swap(rootValue);
    std::vector<double>().swap(sum);
    std::vector<std::uint32_t>().swap(count);
    mesh::refreshDoubleParams(out);
    // Chains of coincidences could drag a slightly tilted plane flat: a corner moved further
    // than the input's own misfit (the noise) plus a few snapping tolerances is refused like
    // an inverted tet.
    const double maxSnapMove = 2 * report_.residualBefore +
                               4 * std::max(o_.coincidentTolerance, o_.roundTolerance) * scale_;
    for (TetId tet : mesh_.tets()) {
      double moved = 0;
      for (int c = 0; c < 4; ++c)
        moved = std::max(moved, maxAbs(out.paramsD[tet][c] - in_.paramsD[tet][c]));
      report_.maxDisplacement = std::max(report_.maxDisplacement, moved);
      if (snapping() && moved > maxSnapMove) rejected_.push_back(tet);
    }

    Problems inverted(ErrorCode::kNotSeamless,
                      "snapping would leave tets with non-positive parametric volume (local "
                      "repair is not implemented)",
                      in_, o_.maxReported);
    for (TetId tet : mesh_.tets()) {
      const Rational vol = mesh::parametricVolume6(out, tet);
      if (sgn(vol) <= 0 && snapping()) rejected_.push_back(tet);
      if (sgn(vol) <= 0)
        inverted.add("tet " + std::to_string(tet.index()) + ": volume×6 " +
                     core::formatNumber(vol.get_d()) + " after, " +
                     core::formatNumber(mesh::parametricVolume6(in_, tet).get_d()) + " before");
    }
    if (!rejected_.empty()) return std::nullopt;
    inverted.throwIfAny();
    report_.solveSeconds = watch.seconds();
    watch.restart();
    try {
      (void)analysis::analyzeMap(out);  // exact, alignment required
    } catch (const core::Error& e) {
      if (snapping()) return std::nullopt;
      throw core::Error(
          ErrorCode::kInvalidStructure,
          "the sanitized map fails the exact analysis (the snapped structure does not fit the "
          "input's geometry, or a bug): " +
              e.message(),
          {in_.source, 0});
    }
    report_.verifySeconds = watch.seconds();
    report_.changed = true;
    report_.residualAfter = 0;
    result.report = report_;
    return result;
  }

  struct EdgeAlign {
    EdgeId edge;
    TetId tet;
    int axis;
  };

  const mesh::SeamlessMap& in_;
  const TetMesh& mesh_;
  const SanitizeOptions& o_;
  std::vector<std::uint8_t> exempt_;
  std::vector<TetId> rejected_;  ///< inverted or moved too far by snapping
  double scale_ = 1;
  core::IdVector<FaceId, FaceSnap> snaps_;
  core::IdVector<EdgeId, std::int8_t> edgeIndex_;
  std::vector<double> unknownEstimates_;
  std::vector<EdgeAlign> alignEdge_;
  AffineUnionFind uf_;
  SanitizeReport report_;
};

}  // namespace

SanitizeResult sanitizeMap(const mesh::SeamlessMap& in, const SanitizeOptions& options) {
  core::Stopwatch watch;
  if (options.gridBits < 1 || options.gridBits > 200 || !(options.maxRelativeResidual >= 0) ||
      !(options.identityTolerance >= 0) || !(options.maxAlignmentDeviation >= 0) ||
      !(options.absoluteTolerance >= 0) || !(options.coincidentTolerance >= 0) ||
      !(options.coincidentTolerance <= 1e-3) || !(options.roundTolerance >= 0) ||
      !(options.roundTolerance <= 1e-3) ||
      (options.residualTolerance &&
       !(*options.residualTolerance >= 0 && std::isfinite(*options.residualTolerance))))
    throw core::Error(ErrorCode::kInvalidArgument,
                      "sanitize: option out of range (tolerances must be finite and "
                      "non-negative, gridBits 1..200)");
  core::require(in.params.size() == in.mesh.numTets() && in.paramsD.size() == in.mesh.numTets(),
                "sanitize: one parameter set per tet");
  // An exactly seamless and aligned input is returned as it is. Files in num/den syntax
  // usually are exact: check that first; decimal files usually are not: snap first (cheap, in
  // double) and run the exact analysis only if every face turned out exact.
  const auto unchanged = [&]() -> std::optional<SanitizeResult> {
    try {
      (void)analysis::analyzeMap(in);
    } catch (const core::Error& e) {
      if (e.code() != ErrorCode::kNotSeamless && e.code() != ErrorCode::kNotAligned) throw;
      return std::nullopt;
    }
    SanitizeResult result{in, {}};
    result.report.seconds = watch.seconds();
    return result;
  };
  if (in.exactSyntax)
    if (auto r = unchanged()) return std::move(*r);
  std::optional<SanitizeResult> result;
  std::size_t exemptTets = 0;
  {
    Sanitizer sanitizer(in, options);
    sanitizer.snap();
    if (!in.exactSyntax && sanitizer.facesSnapped() == 0)
      if (auto r = unchanged()) return std::move(*r);
    result = sanitizer.finish();
    if (!result && !sanitizer.rejected().empty()) {
      // Second attempt: no snapping in the stars of the vertices of the inverted tets.
      std::vector<std::uint8_t> exempt(in.mesh.numTets(), 0);
      for (TetId t : sanitizer.rejected())
        for (VertexId v : in.mesh.tetVertices(t))
          for (TetId u : in.mesh.vertexTets(v)) exempt[u.index()] = 1;
      exemptTets = static_cast<std::size_t>(std::count(exempt.begin(), exempt.end(), 1));
      Sanitizer again(in, options, std::move(exempt));
      again.snap();
      result = again.finish();
    }
  }
  if (!result) {
    // Last resort: the plain method (grid rounding only), which throws what it cannot do.
    SanitizeOptions plain = options;
    plain.coincidentTolerance = 0;
    plain.roundTolerance = 0;
    Sanitizer sanitizer(in, plain);
    sanitizer.snap();
    result = sanitizer.finish();
    exemptTets = in.mesh.numTets();
  }
  result->report.snapExemptTets = exemptTets;
  result->report.seconds = watch.seconds();
  return std::move(*result);
}

}  // namespace flexhex::sanitize

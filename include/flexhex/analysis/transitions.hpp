#pragma once
/// Face transitions of a seamless map (DESIGN §3.2): for every interior face, the exact
/// transition between the charts of its two tets.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "flexhex/core/transition.hpp"
#include "flexhex/core/transition_table.hpp"
#include "flexhex/mesh/seamless_map.hpp"

namespace flexhex::analysis {

using core::FaceId;
using core::HalfFaceId;
using core::Transition;

struct TransitionOptions {
  /// Without a tolerance, a face whose corner parameters are not related by an exact
  /// transition makes computeTransitions throw kNotSeamless. With one, the best rotation is
  /// taken where its residual is at most `tolerance` (parameter units), and only larger
  /// residuals are errors. Meant for decimal inputs that are seamless up to rounding.
  std::optional<double> tolerance;
  /// Faces listed in the error message.
  std::size_t maxReported = 10;
};

/// A face that is not exactly seamless.
struct SeamProblem {
  FaceId face;
  double residual;  ///< max |R·(uA(pi) − uA(p0)) − (uB(pi) − uB(p0))| for the best R
};

class FaceTransitions {
 public:
  /// Transition from the chart of h's tet to the chart of the tet across h (identity for
  /// boundary half-faces). Built on demand from the compact table (see table()).
  [[nodiscard]] Transition across(HalfFaceId h) const { return perHalfFace_[h]; }
  [[nodiscard]] core::Rotation rotationAcross(HalfFaceId h) const {
    return perHalfFace_.rotation(h);
  }
  [[nodiscard]] const core::Vec3Q& translationAcross(HalfFaceId h) const {
    return perHalfFace_.translation(h);
  }
  [[nodiscard]] bool isIdentityAcross(HalfFaceId h) const { return perHalfFace_.isIdentity(h); }
  /// The per-half-face storage: a rotation index and a translation slot each.
  [[nodiscard]] const core::TransitionTable<HalfFaceId>& table() const { return perHalfFace_; }
  /// Interior faces whose transition is not the identity (the cut surface).
  [[nodiscard]] std::size_t numNonIdentity() const { return nonIdentity_; }
  /// 0 for exactly seamless maps.
  [[nodiscard]] double maxResidual() const { return maxResidual_; }
  [[nodiscard]] bool isExact() const { return inexactFaces_.empty(); }
  /// Faces accepted only thanks to the tolerance.
  [[nodiscard]] const std::vector<SeamProblem>& inexactFaces() const { return inexactFaces_; }

 private:
  friend FaceTransitions computeTransitions(const mesh::SeamlessMap&, const TransitionOptions&);
  core::TransitionTable<HalfFaceId> perHalfFace_;
  std::size_t nonIdentity_ = 0;
  double maxResidual_ = 0;
  std::vector<SeamProblem> inexactFaces_;
};

/// Computes all face transitions. Throws core::Error(kNotSeamless) naming the faces (their
/// vertex ids) and residuals when the map is not seamless (within the tolerance if given).
FaceTransitions computeTransitions(const mesh::SeamlessMap& map,
                                   const TransitionOptions& options = {});

}  // namespace flexhex::analysis

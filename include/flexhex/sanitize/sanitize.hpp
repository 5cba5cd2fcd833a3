#pragma once
/// Sanitization (DESIGN §3.3, issue #9): turns a map that is only approximately seamless
/// (decimal or perturbed parameters) into an exactly seamless, exactly aligned rational map.
///
/// Method (one pass, linear in the mesh plus a small exact elimination):
/// 1. every interior face's transition rotation is snapped to the nearest of the 24 (in
///    double); faces whose rotation is the identity and whose translation is below
///    `identityTolerance` are glued exactly (translation 0, the charts of the input are kept
///    as gauge); every other interior face gets three unknown translation components;
/// 2. the rotational holonomy around every interior edge is checked against its parametric
///    angle (identity for regular edges, a rotation about the edge's nearly axis-aligned
///    direction by ± its index for singular ones);
/// 3. each corner coordinate is a scalar; the transitions, feature planes (boundary and
///    explicit feature faces: normal coordinate equal) and feature / singular edges (the two
///    cross coordinates equal) relate scalars as x = ±y + (linear form in the unknown
///    translations). A union-find with such offsets merges them; closed cycles yield
///    homogeneous linear equations on the translations or pin a class (x = −x + L). Two
///    corners of one tet whose coordinate differs by at most `coincidentTolerance` are also
///    equated (x = y): they lay on one iso-plane before the noise, and tracing would otherwise
///    cut slivers between them (docs/design.md, "Snapping");
/// 4. the equations are eliminated exactly (sparse Gaussian elimination over Q); free
///    translations take their double estimate, each free class the average of its corners'
///    estimates, rounded to the coarsest dyadic within `roundTolerance` (else the grid
///    2^−gridBits); pivots and pinned classes follow exactly;
/// 5. the rebuilt map is verified with the exact analysis (no tolerance, alignment required)
///    and positive parametric volume of every tet. If the snapping of 3–4 inverted tets, it is
///    done again without it in the stars of their vertices, and if that still fails, with the
///    plain method (no coincidences, grid rounding). A map that fails is never returned.
///
/// Not covered (honest limits): no local repair of tets that the plain method would invert
/// (that is an error naming the tet); walls are dropped when the map changes (they are not
/// iso-surfaces of the new map; trace them anew).

#include <cstddef>
#include <optional>

#include "flexhex/mesh/seamless_map.hpp"

namespace flexhex::sanitize {

struct SanitizeOptions {
  /// Largest accepted seam residual of a face, relative to the face's longest parametric edge:
  /// max over the face's edge vectors of |R·eA − eB|∞ / max |e|∞ for the best rotation R.
  /// Faces above it are kNotSeamless (the map is too far from seamless to snap).
  double maxRelativeResidual = 1e-3;
  /// An identity-rotation face whose translation estimate is at most this, relative to the
  /// parameter scale (largest |parameter| of the map, at least 1), is glued with translation 0.
  double identityTolerance = 1e-5;
  /// Largest accepted deviation of a singular or feature edge from its axis (|perpendicular
  /// part| / |edge|) and of a feature face from its axis plane (spread of the normal coordinate
  /// / spread of the others). Above it: kNotAligned naming the edge or face.
  double maxAlignmentDeviation = 1e-3;
  /// Elements small in parameter space are also accepted when their absolute misfit (face
  /// residual, perpendicular part of an edge, normal spread of a face) is at most this times
  /// the parameter scale: relative noise on large coordinates would otherwise reject slivers.
  double absoluteTolerance = 1e-6;
  /// If set, a face whose absolute seam residual (parameter units, the measure of
  /// analysis::SeamProblem) is at most this is snapped whatever its relative residual; it
  /// replaces absoluteTolerance · scale for faces. The CLI's `--tolerance`, which means "a seam
  /// residual up to EPS is rounding" for every command that reads a map.
  std::optional<double> residualTolerance;
  /// Coordinates of two corners of one tet whose input values differ by at most this, relative
  /// to the parameter scale, are made exactly equal (both lay on one iso-plane before noise was
  /// added: without this, tracing cuts slivers between them). 0 disables it. The default is 5×
  /// the largest difference that relative noise 1e-9 makes (scripts/perturb_hexex.py).
  double coincidentTolerance = 1e-8;
  /// Free values (class values and free translations) are rounded to the coarsest dyadic
  /// n / 2^k within this, relative to the parameter scale: numbers stay short dyadics (the
  /// exact fast paths) and a value noise moved off a coarse dyadic returns to it. 0 rounds to
  /// the grid 2^−gridBits instead. Both tolerances must lie in [0, 1e-3].
  double roundTolerance = 1e-8;
  /// Free values that are not rounded as above (roundTolerance 0, or a tet it would invert)
  /// are rounded to multiples of 2^−gridBits.
  int gridBits = 40;
  /// Elements listed in an error message.
  std::size_t maxReported = 10;
};

struct SanitizeReport {
  /// False if the input was exactly seamless and aligned and is returned unchanged.
  bool changed = false;
  /// Largest absolute seam residual of the snapped rotations before (same measure as
  /// analysis::SeamProblem) and after sanitization (0 after: verified exactly).
  double residualBefore = 0;
  double relativeResidualBefore = 0;
  double residualAfter = 0;
  /// Largest |new − old| over all corner coordinates (double).
  double maxDisplacement = 0;
  /// Interior faces whose input parameters had no exact transition.
  std::size_t facesSnapped = 0;
  /// Interior faces with a non-identity transition in the output (the seams).
  std::size_t seamFaces = 0;
  /// Singular and feature edges not exactly axis-aligned in the input.
  std::size_t edgesAligned = 0;
  /// Feature faces (boundary and explicit) not exactly axis-planar in the input.
  std::size_t featureFacesMadePlanar = 0;
  /// Unknown translation components, equations eliminated (rank), classes pinned by
  /// singular holonomy.
  std::size_t unknowns = 0;
  std::size_t rank = 0;
  std::size_t pinnedClasses = 0;
  /// Coordinate pairs equated within tets (coincidentTolerance), free values rounded to a
  /// coarse dyadic (roundTolerance), and tets left out of both because snapping inverted tets
  /// near them (all tets if the plain method had to be used).
  std::size_t coincidences = 0;
  std::size_t valuesRounded = 0;
  std::size_t snapExemptTets = 0;
  /// Wall facets dropped because the map changed.
  std::size_t wallsDropped = 0;
  /// Wall-clock seconds in total and per step: snapping faces (incl. the exactness test),
  /// edge checks and constraints (union-find), elimination and rebuilding, verification
  /// (the exact analysis of the result).
  double seconds = 0;
  double snapSeconds = 0, constraintSeconds = 0, solveSeconds = 0, verifySeconds = 0;
};

struct SanitizeResult {
  mesh::SeamlessMap map;
  SanitizeReport report;
};

/// Sanitizes `in` (see the file comment). An input that already passes the exact analysis
/// (analysis::analyzeMap without tolerance, alignment required) is returned unchanged
/// (`changed == false`, the copy is bit-identical when written). Throws core::Error:
/// kNotSeamless naming faces whose residual exceeds the bound or a tet that would be inverted;
/// kNotAligned naming an edge whose rotations are inconsistent with its angle, or a singular /
/// feature edge or feature face not axis-aligned even approximately, or alignment constraints
/// that contradict each other; kInvalidStructure if the result fails its own verification.
SanitizeResult sanitizeMap(const mesh::SeamlessMap& in, const SanitizeOptions& options = {});

}  // namespace flexhex::sanitize

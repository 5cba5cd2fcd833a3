#include "flexhex/hex/quality.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "flexhex/core/error.hpp"

namespace flexhex::hex {
namespace {

using core::Vec3d;
using Corners = std::array<Vec3d, 8>;

/// A vector shorter than this fraction of the longest hex edge is taken as zero: corners meant to
/// coincide that went through different arithmetic differ by rounding noise, and normalising
/// that noise would give an arbitrary value instead of "degenerate".
constexpr double kZeroRelative = 1e-12;

constexpr const auto& kNeighbour = mesh::kHexCornerNeighbour;

double length(const Vec3d& v) {
  return std::sqrt(dot(v, v));
}

/// det[c1 c2 c3] / (|c1||c2||c3|), or 0 if a column is no longer than `zero`. Normalising the
/// columns first keeps the product of lengths from under- or overflowing.
double normalisedDeterminant(const std::array<Vec3d, 3>& cols, double zero) {
  std::array<Vec3d, 3> unit;
  for (int a = 0; a < 3; ++a) {
    const double len = length(cols[a]);
    if (!(len > zero)) return 0;
    unit[a] = cols[a] * (1 / len);
  }
  // Rounding can leave a rotated cube a few ulps above 1.
  return std::clamp(tripleProduct(unit[0], unit[1], unit[2]), -1.0, 1.0);
}

/// The trilinear map's partial derivatives at corner c: its three edges, each signed to point
/// along local +x, +y, +z (an edge leaving a corner with local coordinate 1 points along −).
std::array<Vec3d, 3> cornerColumns(const Corners& p, int c) {
  std::array<Vec3d, 3> cols;
  for (int a = 0; a < 3; ++a) {
    const Vec3d e = p[kNeighbour[c][a]] - p[c];
    cols[a] = mesh::kHexCornerOffsets[c][a] == 0 ? e : -e;
  }
  return cols;
}

/// Verdict's principal axes: the sum of the 4 hex edges along each local axis, i.e. 4 × the
/// partial derivatives at the centre. Summing edges rather than corners keeps translation out.
std::array<Vec3d, 3> centreColumns(const Corners& p) {
  std::array<Vec3d, 3> cols;
  for (int c = 0; c < 8; ++c)
    for (int a = 0; a < 3; ++a)
      if (mesh::kHexCornerOffsets[c][a] == 0) cols[a] += p[kNeighbour[c][a]] - p[c];
  return cols;
}

}  // namespace

HexJacobians hexJacobians(const Corners& corners) {
  HexJacobians j;
  for (int c = 0; c < 8; ++c) j[static_cast<std::size_t>(c)] = cornerColumns(corners, c);
  j[8] = centreColumns(corners);
  return j;
}

double scaledJacobian(const Corners& corners) {
  // Each of the 12 edges once: the edge from corner c along a (c at offset 0 along a) is also
  // the column a of the corner n at its other end, since −(p_c − p_n) = p_n − p_c exactly.
  // Same values as normalising each corner's columns separately, at 12 square roots instead
  // of 51.
  std::array<std::array<Vec3d, 3>, 8> unit;
  std::array<std::array<double, 3>, 8> len{};
  double longestEdge = 0;
  for (int c = 0; c < 8; ++c)
    for (int a = 0; a < 3; ++a) {
      if (mesh::kHexCornerOffsets[c][a] != 0) continue;
      const int n = kNeighbour[c][a];
      unit[c][a] = unit[n][a] = corners[n] - corners[c];
      len[c][a] = len[n][a] = length(unit[c][a]);
      longestEdge = std::max(longestEdge, len[c][a]);
    }
  const double zero = kZeroRelative * longestEdge;
  std::array<bool, 8> degenerate{};
  for (int c = 0; c < 8; ++c)
    for (int a = 0; a < 3; ++a) {
      if (mesh::kHexCornerOffsets[c][a] != 0) continue;
      const int n = kNeighbour[c][a];
      if (!(len[c][a] > zero)) {
        degenerate[c] = degenerate[n] = true;
        continue;
      }
      unit[c][a] = unit[n][a] = unit[c][a] * (1 / len[c][a]);
    }

  // The centre axes are sums of 4 edges, so their rounding noise is up to 4 times larger.
  double q = normalisedDeterminant(centreColumns(corners), 4 * zero);
  for (int c = 0; c < 8; ++c)
    q = std::min(q, degenerate[c]
                        ? 0.0
                        : std::clamp(tripleProduct(unit[c][0], unit[c][1], unit[c][2]), -1.0, 1.0));
  return q;
}

double minCornerJacobian(const Corners& corners) {
  double j = 0;
  for (int c = 0; c < 8; ++c) {
    const std::array<Vec3d, 3> cols = cornerColumns(corners, c);
    const double det = tripleProduct(cols[0], cols[1], cols[2]);
    j = c == 0 ? det : std::min(j, det);
  }
  return j;
}

std::size_t HexQuality::below(double threshold) const {
  return static_cast<std::size_t>(std::count_if(scaledJacobian.begin(), scaledJacobian.end(),
                                                [&](double q) { return q < threshold; }));
}

Corners hexCorners(const mesh::HexMesh& mesh, std::size_t h) {
  Corners corners;
  for (int c = 0; c < 8; ++c) {
    const auto v = mesh.hexes[h][c];
    if (v >= mesh.numVertices())
      throw core::Error(core::ErrorCode::kInvalidArgument,
                        "hex " + std::to_string(h) + " refers to vertex " + std::to_string(v) +
                            " but the mesh has " + std::to_string(mesh.numVertices()));
    corners[c] = mesh.positions[v];
  }
  return corners;
}

HexQuality measureQuality(const mesh::HexMesh& mesh) {
  std::vector<double> q;
  q.reserve(mesh.numHexes());
  for (std::size_t h = 0; h < mesh.numHexes(); ++h)
    q.push_back(scaledJacobian(hexCorners(mesh, h)));
  return summarizeQuality(std::move(q));
}

HexQuality summarizeQuality(std::vector<double> scaledJacobians) {
  HexQuality r;
  r.scaledJacobian = std::move(scaledJacobians);
  double sum = 0;
  for (std::size_t h = 0; h < r.scaledJacobian.size(); ++h) {
    const double q = r.scaledJacobian[h];
    sum += q;
    r.minScaledJacobian = h == 0 ? q : std::min(r.minScaledJacobian, q);
    if (q <= 0) ++r.nonPositive;
  }
  if (!r.scaledJacobian.empty())
    r.meanScaledJacobian = sum / static_cast<double>(r.scaledJacobian.size());
  return r;
}

}  // namespace flexhex::hex

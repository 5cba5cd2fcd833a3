#pragma once
// Internal to sanitize/: messages, rounding and axis fits shared by the sanitizer's steps.

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "flexhex/core/error.hpp"
#include "flexhex/core/rational.hpp"
#include "flexhex/mesh/seamless_map.hpp"

namespace flexhex::sanitize::detail {

using core::EdgeId;
using core::ErrorCode;
using core::FaceId;
using core::Rational;
using core::Vec3d;
using mesh::TetMesh;

using mesh::edgeName;
using mesh::faceName;

inline double maxAbs(const Vec3d& v) {
  return std::max({std::abs(v[0]), std::abs(v[1]), std::abs(v[2])});
}

/// x rounded to the nearest multiple of 2^−bits.
inline Rational roundToGrid(double x, int bits) {
  const double scaled = std::nearbyint(std::ldexp(x, bits));
  mpz_class den(1);
  den <<= static_cast<mp_bitcnt_t>(bits);
  Rational q{mpz_class(scaled), den};
  q.canonicalize();
  return q;
}

/// Collects messages and throws them as one error.
class Problems {
 public:
  Problems(ErrorCode code, std::string headline, const mesh::SeamlessMap& map, std::size_t max)
      : code_(code), headline_(std::move(headline)), map_(map), max_(max) {}
  void add(std::string what) {
    if (lines_.size() < max_) lines_.push_back(std::move(what));
    ++count_;
  }
  void throwIfAny() const {
    if (count_ == 0) return;
    std::string msg = headline_ + " (" + std::to_string(count_) + "):";
    for (const std::string& l : lines_) msg += "\n  " + l;
    if (count_ > lines_.size()) msg += "\n  ...";
    throw core::Error(code_, msg, {map_.source, 0});
  }

 private:
  ErrorCode code_;
  std::string headline_;
  const mesh::SeamlessMap& map_;
  std::size_t max_;
  std::vector<std::string> lines_;
  std::size_t count_ = 0;
};

/// The dominant axis of a parametric vector, how far the vector is from it relative to its
/// length (infinity for a zero vector) and the absolute length of its perpendicular part.
struct AxisFit {
  int axis = 0;
  double deviation = 0;
  double perpendicular = 0;
};

inline AxisFit dominantAxis(const Vec3d& d) {
  AxisFit fit;
  for (int i = 1; i < 3; ++i)
    if (std::abs(d[i]) > std::abs(d[fit.axis])) fit.axis = i;
  const double len2 = core::dot(d, d);
  fit.perpendicular = std::sqrt(std::max(len2 - d[fit.axis] * d[fit.axis], 0.0));
  fit.deviation =
      len2 > 0 ? fit.perpendicular / std::sqrt(len2) : std::numeric_limits<double>::infinity();
  return fit;
}

}  // namespace flexhex::sanitize::detail

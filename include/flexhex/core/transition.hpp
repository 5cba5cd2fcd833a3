#pragma once
/// Transitions between charts of a seamless map: u' = R·u + t with R ∈ Oct and an exact
/// rational translation t (paper eq. 1).

#include <ostream>

#include "flexhex/core/octahedral.hpp"
#include "flexhex/core/rational.hpp"

namespace flexhex::core {

class Transition {
 public:
  Transition() : translation_(Rational(0), Rational(0), Rational(0)) {}
  Transition(Rotation rotation, Vec3Q translation)
      : rotation_(rotation), translation_(std::move(translation)) {}

  static Transition identity() { return Transition(); }

  [[nodiscard]] Rotation rotation() const { return rotation_; }
  [[nodiscard]] const Vec3Q& translation() const { return translation_; }
  [[nodiscard]] bool isIdentity() const {
    return rotation_.isIdentity() && translation_[0] == 0 && translation_[1] == 0 &&
           translation_[2] == 0;
  }

  /// Maps a point: R·u + t.
  [[nodiscard]] Vec3Q apply(const Vec3Q& u) const { return rotation_.apply(u) + translation_; }
  /// Maps a vector (differences of points): R·v.
  template <class T>
  [[nodiscard]] Vec3<T> applyVector(const Vec3<T>& v) const {
    return rotation_.apply(v);
  }
  [[nodiscard]] Direction apply(Direction d) const { return rotation_.apply(d); }

  /// Apply this transition, then `next`.
  [[nodiscard]] Transition then(const Transition& next) const {
    return Transition(rotation_.then(next.rotation_),
                      next.rotation_.apply(translation_) + next.translation_);
  }
  [[nodiscard]] Transition inverse() const {
    const Rotation inv = rotation_.inverse();
    return Transition(inv, -inv.apply(translation_));
  }

  friend bool operator==(const Transition& a, const Transition& b) {
    return a.rotation_ == b.rotation_ && a.translation_ == b.translation_;
  }
  friend std::ostream& operator<<(std::ostream& os, const Transition& t) {
    return os << t.rotation_ << " + " << t.translation_;
  }

 private:
  Rotation rotation_;
  Vec3Q translation_;
};

}  // namespace flexhex::core

#pragma once
/// Compact storage of one transition per element (half-face, tet): a rotation index (1 byte)
/// and a slot (4 bytes) into a table of distinct exact translations, slot 0 being the zero
/// vector. Most elements of a seamless map carry the identity or share a few translations,
/// so this costs ~5 bytes per element instead of a Transition's ~300 (three mpq with their
/// limbs). Results are exact: only the storage differs from IdVector<Id, Transition>.

#include <cstdint>
#include <map>
#include <vector>

#include "flexhex/core/transition.hpp"

namespace flexhex::core {

namespace detail {
/// Lexicographic order of exact vectors (for de-duplicating translations).
struct Vec3QLess {
  bool operator()(const Vec3Q& a, const Vec3Q& b) const {
    for (std::size_t i = 0; i < 3; ++i) {
      const int c = cmp(a[i], b[i]);
      if (c != 0) return c < 0;
    }
    return false;
  }
};
}  // namespace detail

template <class IdT>
class TransitionTable {
 public:
  TransitionTable() { clear(); }

  /// n elements, all identity; drops every stored translation.
  void assignIdentity(std::size_t n) {
    clear();
    rotation_.assign(n, 0);
    slot_.assign(n, 0);
  }
  [[nodiscard]] std::size_t size() const { return rotation_.size(); }
  /// Distinct translations stored, the zero vector included.
  [[nodiscard]] std::size_t numTranslations() const { return translations_.size(); }

  [[nodiscard]] Rotation rotation(IdT i) const { return Rotation::fromIndex(rotation_[i.index()]); }
  [[nodiscard]] std::uint32_t slot(IdT i) const { return slot_[i.index()]; }
  [[nodiscard]] const Vec3Q& translation(IdT i) const { return translations_[slot_[i.index()]]; }
  [[nodiscard]] bool hasZeroTranslation(IdT i) const { return slot_[i.index()] == 0; }
  [[nodiscard]] bool isIdentity(IdT i) const {
    return rotation_[i.index()] == 0 && slot_[i.index()] == 0;
  }
  /// The transition of element i (built on demand: prefer rotation()/translation()/apply()
  /// in loops).
  [[nodiscard]] Transition operator[](IdT i) const {
    return Transition(rotation(i), translation(i));
  }

  /// R·u + t of element i.
  [[nodiscard]] Vec3Q apply(IdT i, const Vec3Q& u) const {
    Vec3Q p = rotation(i).apply(u);
    if (slot_[i.index()] != 0) p += translation(i);
    return p;
  }
  /// Whether elements i and j carry the same transition.
  [[nodiscard]] bool sameAs(IdT i, IdT j) const {
    return rotation_[i.index()] == rotation_[j.index()] &&
           (slot_[i.index()] == slot_[j.index()] || translation(i) == translation(j));
  }
  [[nodiscard]] bool equals(IdT i, const Transition& t) const {
    return rotation(i) == t.rotation() && translation(i) == t.translation();
  }

  /// Slot of translation t (zero → 0), stored once however often it is set.
  std::uint32_t slotOf(const Vec3Q& t) {
    if (t[0] == 0 && t[1] == 0 && t[2] == 0) return 0;
    const auto [it, inserted] =
        index_.try_emplace(t, static_cast<std::uint32_t>(translations_.size()));
    if (inserted) translations_.push_back(t);
    return it->second;
  }
  void set(IdT i, const Transition& t) { set(i, t.rotation(), slotOf(t.translation())); }
  void set(IdT i, Rotation r, std::uint32_t slot) {
    rotation_[i.index()] = static_cast<std::uint8_t>(r.index());
    slot_[i.index()] = slot;
  }
  /// Element i gets the transition of element j.
  void copy(IdT i, IdT j) { set(i, rotation(j), slot(j)); }

  /// Heap bytes held (approximate for the translations: three rationals of one limb each).
  [[nodiscard]] std::size_t bytes() const {
    return rotation_.capacity() + slot_.capacity() * sizeof(std::uint32_t) +
           translations_.capacity() * (sizeof(Vec3Q) + 6 * 16) + index_.size() * 200;
  }

 private:
  void clear() {
    rotation_.clear();
    slot_.clear();
    translations_.assign(1, Vec3Q(Rational(0), Rational(0), Rational(0)));
    index_.clear();
  }

  std::vector<std::uint8_t> rotation_;
  std::vector<std::uint32_t> slot_;
  std::vector<Vec3Q> translations_;
  std::map<Vec3Q, std::uint32_t, detail::Vec3QLess> index_;
};

}  // namespace flexhex::core

#pragma once
/// Strong, typed 32-bit element ids (DESIGN §2).
///
/// An id is constructed explicitly from an index, compares and hashes, and supports no
/// arithmetic: ids of different kinds (VertexId vs TetId) never convert into each other.
/// The default-constructed id is invalid.

#include <compare>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <iterator>
#include <limits>
#include <ostream>

namespace flexhex::core {

template <class Tag>
class Id {
 public:
  using ValueType = std::uint32_t;
  static constexpr ValueType kInvalidValue = std::numeric_limits<ValueType>::max();

  constexpr Id() = default;
  constexpr explicit Id(ValueType index) : value_(index) {}
  /// Construct from a size_t index; indices beyond 32 bits are a programming error.
  static constexpr Id fromIndex(std::size_t index) { return Id(static_cast<ValueType>(index)); }
  static constexpr Id invalid() { return Id(); }

  [[nodiscard]] constexpr bool isValid() const { return value_ != kInvalidValue; }
  [[nodiscard]] constexpr ValueType index() const { return value_; }

  friend constexpr auto operator<=>(Id, Id) = default;
  friend std::ostream& operator<<(std::ostream& os, Id id) {
    if (!id.isValid()) return os << "invalid";
    return os << id.value_;
  }

 private:
  ValueType value_ = kInvalidValue;
};

// Tet mesh elements.
struct VertexTag {};
struct EdgeTag {};
struct FaceTag {};
struct TetTag {};
struct HalfFaceTag {};
// T-mesh elements.
struct NodeTag {};
struct ArcTag {};
struct PatchTag {};
struct BlockTag {};
// Map analysis entities.
struct SingularCurveTag {};
struct FeatureCurveTag {};
struct FeatureSurfaceTag {};

using VertexId = Id<VertexTag>;
using EdgeId = Id<EdgeTag>;
using FaceId = Id<FaceTag>;
using TetId = Id<TetTag>;
/// A half-face is one side of a face, seen from one tet: index 4·tet + local face.
using HalfFaceId = Id<HalfFaceTag>;
using NodeId = Id<NodeTag>;
using ArcId = Id<ArcTag>;
using PatchId = Id<PatchTag>;
using BlockId = Id<BlockTag>;
using SingularCurveId = Id<SingularCurveTag>;
using FeatureCurveId = Id<FeatureCurveTag>;
using FeatureSurfaceId = Id<FeatureSurfaceTag>;

/// Iterable range [0, n) of ids of one kind.
template <class IdT>
class IdRange {
 public:
  class Iterator {
   public:
    using iterator_category = std::forward_iterator_tag;
    using value_type = IdT;
    using difference_type = std::ptrdiff_t;
    using pointer = const IdT*;
    using reference = IdT;
    constexpr Iterator() = default;
    constexpr explicit Iterator(typename IdT::ValueType v) : v_(v) {}
    constexpr IdT operator*() const { return IdT(v_); }
    constexpr Iterator& operator++() {
      ++v_;
      return *this;
    }
    constexpr Iterator operator++(int) {
      Iterator old = *this;
      ++v_;
      return old;
    }
    friend constexpr bool operator==(Iterator, Iterator) = default;

   private:
    typename IdT::ValueType v_ = 0;
  };
  constexpr explicit IdRange(std::size_t n) : n_(static_cast<typename IdT::ValueType>(n)) {}
  constexpr Iterator begin() const { return Iterator(0); }
  constexpr Iterator end() const { return Iterator(n_); }
  [[nodiscard]] constexpr std::size_t size() const { return n_; }

 private:
  typename IdT::ValueType n_;
};

template <class IdT>
constexpr IdRange<IdT> idRange(std::size_t n) {
  return IdRange<IdT>(n);
}

}  // namespace flexhex::core

template <class Tag>
struct std::hash<flexhex::core::Id<Tag>> {
  std::size_t operator()(flexhex::core::Id<Tag> id) const noexcept {
    return std::hash<std::uint32_t>()(id.index());
  }
};

#pragma once
/// Contiguous property arrays indexed by one id kind only (DESIGN §2).
///
/// `IdVector<VertexId, double>` can be indexed with a VertexId, never with a raw integer or
/// another id kind: indexing by the wrong kind does not compile (tested in tests/unit).

#include <cassert>
#include <concepts>
#include <cstddef>
#include <type_traits>
#include <utility>
#include <vector>

#include "flexhex/core/id.hpp"

namespace flexhex::core {

template <class IdT, class T>
class IdVector {
  static_assert(!std::is_same_v<T, bool>, "use std::uint8_t: std::vector<bool> has no references");

 public:
  using value_type = T;
  using iterator = typename std::vector<T>::iterator;
  using const_iterator = typename std::vector<T>::const_iterator;

  IdVector() = default;
  explicit IdVector(std::size_t n, const T& value = T()) : data_(n, value) {}

  T& operator[](IdT id) {
    assert(id.isValid() && id.index() < data_.size());
    return data_[id.index()];
  }
  const T& operator[](IdT id) const {
    assert(id.isValid() && id.index() < data_.size());
    return data_[id.index()];
  }
  /// Indexing by a raw integer is deliberately not allowed.
  template <std::integral I>
  T& operator[](I) = delete;
  template <std::integral I>
  const T& operator[](I) const = delete;

  /// Appends a value and returns the id it got.
  IdT push_back(T value) {
    data_.push_back(std::move(value));
    return IdT::fromIndex(data_.size() - 1);
  }
  template <class... Args>
  IdT emplace_back(Args&&... args) {
    data_.emplace_back(std::forward<Args>(args)...);
    return IdT::fromIndex(data_.size() - 1);
  }

  [[nodiscard]] std::size_t size() const { return data_.size(); }
  [[nodiscard]] bool empty() const { return data_.empty(); }
  void resize(std::size_t n, const T& value = T()) { data_.resize(n, value); }
  void reserve(std::size_t n) { data_.reserve(n); }
  void clear() { data_.clear(); }
  void assign(std::size_t n, const T& value) { data_.assign(n, value); }

  [[nodiscard]] IdRange<IdT> ids() const { return IdRange<IdT>(data_.size()); }
  [[nodiscard]] bool contains(IdT id) const { return id.isValid() && id.index() < data_.size(); }

  iterator begin() { return data_.begin(); }
  iterator end() { return data_.end(); }
  const_iterator begin() const { return data_.begin(); }
  const_iterator end() const { return data_.end(); }
  T* data() { return data_.data(); }
  const T* data() const { return data_.data(); }
  T& back() { return data_.back(); }
  const T& back() const { return data_.back(); }

  friend bool operator==(const IdVector&, const IdVector&) = default;

 private:
  std::vector<T> data_;
};

}  // namespace flexhex::core

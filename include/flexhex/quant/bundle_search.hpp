#pragma once
/// Dijkstra-style search over the bundled integer-grid graph: states are (element, box of
/// grid points); a link bundle carries a state into another incidence of the same block as
/// the box intersection. Each grid point is reached at most once (boxes already reached are
/// subtracted), so a search costs O(bundles touched · log) regardless of the hex count.

#include <cstdint>
#include <functional>
#include <queue>
#include <unordered_map>
#include <vector>

#include "flexhex/quant/integer_grid_graph.hpp"

namespace flexhex::quant {

struct SearchState {
  ElementIndex element = 0;
  LocalBox box;
  double distance = 0;
  std::int32_t parent = -1;  ///< state index, −1 for a start state
  /// The link used to get here: an incidence of the parent's element and one of this
  /// element, in the same block.
  std::uint32_t fromIncidence = 0, toIncidence = 0;
  /// The part of the parent's box that this link carried over (parent-local coordinates).
  LocalBox fromBox;
};

class BundleSearch {
 public:
  explicit BundleSearch(const IntegerGridGraph& graph) : graph_(graph) {}

  /// Adds a start state (its points count as reached).
  void addStart(ElementIndex e, const LocalBox& box);

  /// Runs the search. `canEnter(element)` filters elements; `onPop(stateIndex)` is called when
  /// a state is settled and returns whether to expand it.
  void run(const std::function<bool(ElementIndex)>& canEnter,
           const std::function<bool(std::int32_t)>& onPop);

  [[nodiscard]] const SearchState& state(std::int32_t i) const {
    return states_[static_cast<std::size_t>(i)];
  }
  [[nodiscard]] std::size_t numStates() const { return states_.size(); }
  /// State indices from a start state to i (inclusive).
  [[nodiscard]] std::vector<std::int32_t> pathTo(std::int32_t i) const;
  /// Boxes reached on an element so far (disjoint).
  [[nodiscard]] const std::vector<LocalBox>& reached(ElementIndex e) const;

 private:
  void push(SearchState s);

  const IntegerGridGraph& graph_;
  std::vector<SearchState> states_;
  std::unordered_map<ElementIndex, std::vector<LocalBox>> reached_;
  using QueueEntry = std::pair<double, std::int32_t>;
  std::priority_queue<QueueEntry, std::vector<QueueEntry>, std::greater<>> queue_;
  static const std::vector<LocalBox> kNone;
};

}  // namespace flexhex::quant

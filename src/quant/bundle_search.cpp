#include "flexhex/quant/bundle_search.hpp"

#include <algorithm>
#include <cmath>

namespace flexhex::quant {

const std::vector<LocalBox> BundleSearch::kNone;

void BundleSearch::push(SearchState s) {
  std::vector<LocalBox>& seen = reached_[s.element];
  for (LocalBox& piece : subtractAll(s.box, seen)) {
    SearchState p = s;
    p.box = piece;
    seen.push_back(piece);
    const auto index = static_cast<std::int32_t>(states_.size());
    states_.push_back(p);
    queue_.push({p.distance, index});
  }
}

void BundleSearch::addStart(ElementIndex e, const LocalBox& box) {
  if (box.isEmpty()) return;
  SearchState s;
  s.element = e;
  s.box = box;
  push(s);
}

void BundleSearch::run(const std::function<bool(ElementIndex)>& canEnter,
                       const std::function<bool(std::int32_t)>& onPop) {
  while (!queue_.empty()) {
    const auto [dist, index] = queue_.top();
    queue_.pop();
    if (!onPop(index)) continue;
    const SearchState s = states_[static_cast<std::size_t>(index)];
    for (std::uint32_t i : graph_.incidencesOf(s.element)) {
      const Incidence& from = graph_.incidence(i);
      const Box3 x = from.placement.toBlock(s.box);
      for (const Link& link : graph_.links(i)) {
        const Box3 y = intersect(x, link.overlap);
        if (y.isEmpty()) continue;
        const Incidence& to = graph_.incidence(link.to);
        if (!canEnter(to.element)) continue;
        SearchState next;
        next.element = to.element;
        next.box = to.placement.toLocal(y);
        const core::Vec3d d = to.seamlessCentre - from.seamlessCentre;
        next.distance = dist + std::sqrt(core::dot(d, d));
        next.parent = index;
        next.fromIncidence = i;
        next.toIncidence = link.to;
        next.fromBox = from.placement.toLocal(y);
        push(next);
      }
    }
  }
}

std::vector<std::int32_t> BundleSearch::pathTo(std::int32_t i) const {
  std::vector<std::int32_t> path;
  for (std::int32_t k = i; k >= 0; k = states_[static_cast<std::size_t>(k)].parent)
    path.push_back(k);
  std::reverse(path.begin(), path.end());
  return path;
}

const std::vector<LocalBox>& BundleSearch::reached(ElementIndex e) const {
  const auto it = reached_.find(e);
  return it == reached_.end() ? kNone : it->second;
}

}  // namespace flexhex::quant

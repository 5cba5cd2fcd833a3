#pragma once
/// A quantization: one integer length q_a ≥ 0 per T-mesh arc (paper §3, DESIGN §3.4).
///
/// Indexed by ArcId only, so that a per-arc array cannot be read with a patch, block or hex
/// index by mistake. A solver's variables are the arcs in id order: toQuantization and values
/// convert at that boundary (and at the Python binding's).

#include <vector>

#include "flexhex/core/id.hpp"
#include "flexhex/core/id_vector.hpp"

namespace flexhex::quant {

using Quantization = core::IdVector<core::ArcId, long>;
/// Real lengths per arc: the target lengths ℓ that a quantization rounds.
using ArcLengths = core::IdVector<core::ArcId, double>;

/// The quantization whose arc a has length x[a.index()].
inline Quantization toQuantization(const std::vector<long>& x) {
  Quantization q(x.size());
  for (core::ArcId a : q.ids()) q[a] = x[a.index()];
  return q;
}

/// The lengths in arc order, as a plain array (a solver's variables or targets).
template <class T>
std::vector<T> values(const core::IdVector<core::ArcId, T>& perArc) {
  return {perArc.begin(), perArc.end()};
}

}  // namespace flexhex::quant

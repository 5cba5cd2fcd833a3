#include "flexhex/mesh/packed_common.hpp"

#include <algorithm>
#include <numeric>

namespace flexhex::mesh {

using core::WideInt;

namespace {

/// GMP scratch for wide odd parts (the library is single-threaded).
struct WideScratch {
  mpz_class a, b, g;
};
WideScratch& wideScratch() {
  static thread_local WideScratch s;
  return s;
}

}  // namespace

bool PackedCommon::addWideOdd(const WideInt& o, int& slot) {
  for (int k = 0; k < numWideOdds_; ++k) {
    if (wideOdds_[static_cast<std::size_t>(k)] == o) {
      slot = static_cast<int>(kMaxValues) + k;
      return true;
    }
  }
  slot = static_cast<int>(kMaxValues) + numWideOdds_;
  wideOdds_[static_cast<std::size_t>(numWideOdds_++)] = o;
  // lcm(Q, o) = Q · (o / gcd(Q, o)), on GMP integers: wide odd parts are rare.
  WideScratch& s = wideScratch();
  odd_.toMpz(s.a.get_mpz_t());
  o.toMpz(s.b.get_mpz_t());
  mpz_gcd(s.g.get_mpz_t(), s.a.get_mpz_t(), s.b.get_mpz_t());
  mpz_divexact(s.b.get_mpz_t(), s.b.get_mpz_t(), s.g.get_mpz_t());
  mpz_mul(s.a.get_mpz_t(), s.a.get_mpz_t(), s.b.get_mpz_t());
  return odd_.setMpz(s.a.get_mpz_t());
}

bool PackedCommon::assign(const ParamStore& params,
                          std::span<const std::pair<core::TetId, std::size_t>> refs) {
  if (refs.size() > kMaxValues) return false;
  shift_ = 0;
  numSmallOdds_ = 0;
  numWideOdds_ = 0;
  odd_.setU128(1, false);
  // Pass 1: numerators, powers of two, odd parts and their lcm.
  for (std::size_t i = 0; i < refs.size(); ++i) {
    ParamStore::PackedValue v;
    std::uint64_t o = 1;
    if (params.packed(refs[i].first, refs[i].second, v)) {
      num_[i].setTwosComplement(v.lo, v.hi);
      shifts_[i] = v.shift;
      o = v.odd;
    } else {
      // A pool value: its words as they are stored.
      const ParamStore::WideValue w = params.fallbackValue(refs[i].first, refs[i].second);
      if (!num_[i].setWords(w.num, w.negative)) return false;
      if (w.shift > static_cast<std::uint64_t>(64 * WideInt::kCapacity)) return false;
      shifts_[i] = static_cast<int>(w.shift);
      if (w.odd.size() > 1) {
        if (!scratch_.setWords(w.odd, false) || !addWideOdd(scratch_, slot_[i])) return false;
        shift_ = std::max(shift_, shifts_[i]);
        continue;
      }
      o = w.odd[0];
    }
    shift_ = std::max(shift_, shifts_[i]);
    if (o == 1) {
      slot_[i] = -1;
      continue;
    }
    const auto end = smallOdds_.begin() + numSmallOdds_;
    const auto found = std::find(smallOdds_.begin(), end, o);
    slot_[i] = static_cast<int>(found - smallOdds_.begin());
    if (found != end) continue;
    smallOdds_[static_cast<std::size_t>(numSmallOdds_++)] = o;
    // lcm(Q, o) = Q · o / gcd(Q mod o, o).
    const std::uint64_t g = std::gcd(odd_.modU64(o), o);
    if (g != o && !mulU64(odd_, o / g, odd_)) return false;
  }
  // Pass 2: odd_ / each odd part, then num_i · (odd_ / o_i) · 2^(S − s_i).
  const bool oddIsOne = odd_.size() == 1 && odd_.word(0) == 1;
  for (int k = 0; k < numSmallOdds_; ++k)
    divExactU64(odd_, smallOdds_[static_cast<std::size_t>(k)],
                factors_[static_cast<std::size_t>(k)]);
  if (numWideOdds_ > 0) {
    WideScratch& w = wideScratch();
    odd_.toMpz(w.a.get_mpz_t());
    for (int k = 0; k < numWideOdds_; ++k) {
      wideOdds_[static_cast<std::size_t>(k)].toMpz(w.b.get_mpz_t());
      mpz_divexact(w.g.get_mpz_t(), w.a.get_mpz_t(), w.b.get_mpz_t());
      if (!factors_[kMaxValues + static_cast<std::size_t>(k)].setMpz(w.g.get_mpz_t())) return false;
    }
  }
  for (std::size_t i = 0; i < refs.size(); ++i) {
    WideInt& n = num_[i];
    if (!oddIsOne) {
      const WideInt& f = slot_[i] < 0 ? odd_ : factors_[static_cast<std::size_t>(slot_[i])];
      if (f.size() != 1 || f.word(0) != 1) {
        if (f.size() == 1) {
          if (!mulU64(n, f.word(0), n)) return false;
        } else {
          if (!mul(n, f, scratch_)) return false;
          n = scratch_;
        }
      }
    }
    if (!shiftLeft(n, shift_ - shifts_[i], n)) return false;
  }
  return true;
}

}  // namespace flexhex::mesh

#include "flexhex/mesh/param_store.hpp"

#include <algorithm>

namespace flexhex::mesh {
namespace {

static_assert(GMP_NUMB_BITS == 64, "numerators are packed as two 64-bit limbs");

__extension__ using UInt128 = unsigned __int128;

/// |z| as 128 bits, or false if it needs more.
bool magnitude128(mpz_srcptr z, UInt128& out) {
  const std::size_t n = mpz_size(z);
  if (n > 2) return false;
  out = n == 0 ? 0 : mpz_getlimbn(z, 0);
  if (n == 2) out |= static_cast<UInt128>(mpz_getlimbn(z, 1)) << 64;
  return true;
}

/// z = ±mag, writing the limbs in place (no allocation once z has two limbs).
void setMagnitude(mpz_ptr z, UInt128 mag, bool negative) {
  if (mag == 0) {
    mpz_set_ui(z, 0);
    return;
  }
  const int n = (mag >> 64) != 0 ? 2 : 1;
  mp_limb_t* limbs = mpz_limbs_write(z, n);
  limbs[0] = static_cast<mp_limb_t>(mag);
  if (n == 2) limbs[1] = static_cast<mp_limb_t>(mag >> 64);
  mpz_limbs_finish(z, negative ? -n : n);
}

int bitLength(std::uint64_t x) {
  return x == 0 ? 0 : 64 - __builtin_clzll(x);
}

std::span<const std::uint64_t> trimmed(std::span<const std::uint64_t> w) {
  std::size_t n = w.size();
  while (n > 0 && w[n - 1] == 0) --n;
  return w.first(n);
}

std::span<const std::uint64_t> limbsOf(mpz_srcptr z) {
  return {mpz_limbs_read(z), mpz_size(z)};
}

/// z = ±words (least significant first), in place.
void setLimbs(mpz_ptr z, std::span<const std::uint64_t> words, bool negative) {
  const auto n = static_cast<mp_size_t>(words.size());
  mp_limb_t* limbs = mpz_limbs_write(z, n);
  std::copy(words.begin(), words.end(), limbs);
  mpz_limbs_finish(z, negative ? -n : n);
}

constexpr std::uint64_t kSignBit = std::uint64_t{1} << 63;

}  // namespace

void ParamStore::resize(std::size_t tets) {
  for (std::size_t t = tets; t < tets_.size(); ++t)
    for (std::size_t i = 0; i < kValuesPerTet; ++i) dropWide(tets_[t], i);
  tets_.resize(tets);
}

void ParamStore::clear() {
  tets_.clear();
  wide_.clear();
  wideCount_ = 0;
  odds_.assign(1, 1);
  oddIndex_.clear();
}

core::TetId ParamStore::push_back(const TetParams& p) {
  const core::TetId t = core::TetId::fromIndex(size());
  tets_.emplace_back();
  set(t, p);
  return t;
}

void ParamStore::store(PackedTet& tet, std::size_t i, const core::Rational& q) {
  const mpz_srcptr n = q.get_num_mpz_t();
  const mpz_srcptr d = q.get_den_mpz_t();
  // den = 2^s · o with o odd.
  const mp_bitcnt_t s = mpz_scan1(d, 0);
  const std::size_t bits = mpz_sizeinbase(d, 2);
  UInt128 num = 0;
  bool fits = magnitude128(n, num) && (num >> 127) == 0 && s <= 127 && bits - s <= 64;
  std::uint32_t index = 0;
  if (fits && bits > s + 1) {  // an odd part > 1 below 2^64
    // The odd part from the limbs at bit s (the denominator itself may be wider than 128 bits).
    const std::size_t w = s / 64;
    const unsigned r = s % 64;
    std::uint64_t o = mpz_getlimbn(d, static_cast<mp_size_t>(w)) >> r;
    if (r != 0) o |= mpz_getlimbn(d, static_cast<mp_size_t>(w + 1)) << (64 - r);
    fits = oddCode(o, index);
  }
  if (!fits) {
    // The odd part's words, shifted down in a scratch integer (the library is single-threaded).
    static thread_local mpz_class odd;
    mpz_tdiv_q_2exp(odd.get_mpz_t(), d, s);
    storeWide(tet, i, sgn(q) < 0, limbsOf(n), s, limbsOf(odd.get_mpz_t()));
    return;
  }
  dropWide(tet, i);
  const UInt128 value = sgn(q) < 0 ? UInt128(0) - num : num;
  tet.num[2 * i] = static_cast<std::uint64_t>(value);
  tet.num[2 * i + 1] = static_cast<std::uint64_t>(value >> 64);
  tet.den[i] = static_cast<std::uint32_t>(s) | index << 7;
}

void ParamStore::storeWide(PackedTet& tet, std::size_t i, bool negative,
                           std::span<const std::uint64_t> num, std::uint64_t shift,
                           std::span<const std::uint64_t> odd) {
  num = trimmed(num);
  odd = trimmed(odd);
  const std::size_t words = 2 + num.size() + odd.size();
  std::uint64_t at = kNoEntry;
  if (tet.den[i] == kFallback) {
    const WideValue old = wideAt(tet.num[2 * i]);
    // Reused if large enough (it shrinks then; the words past the new value stay unused).
    if (old.num.size() + old.odd.size() >= num.size() + odd.size()) at = tet.num[2 * i];
  } else {
    ++wideCount_;
  }
  if (at == kNoEntry) {
    // Appended to the last block, or to a new one (blocks are never moved or grown past their
    // reserved size, so no entry is copied as the pool grows). Block sizes double from 64 words
    // up to kBlockWords, so a small input's pool stays small.
    if (wide_.empty() || wide_.back().size() + words > wide_.back().capacity()) {
      const std::size_t last = wide_.empty() ? 32 : wide_.back().capacity();
      wide_.emplace_back().reserve(std::max(std::min(kBlockWords, 2 * last), words));
    }
    std::vector<std::uint64_t>& block = wide_.back();
    at = (wide_.size() - 1) << 32 | block.size();
    block.resize(block.size() + words);
  }
  std::uint64_t* w = entry(at);
  w[0] = num.size() | static_cast<std::uint64_t>(odd.size()) << 32;
  w[1] = shift | (negative ? kSignBit : 0);
  std::copy(num.begin(), num.end(), w + 2);
  std::copy(odd.begin(), odd.end(), w + 2 + num.size());
  tet.den[i] = kFallback;
  tet.num[2 * i] = at;
  tet.num[2 * i + 1] = 0;
}

void ParamStore::dropWide(PackedTet& tet, std::size_t i) {
  if (tet.den[i] == kFallback) --wideCount_;  // its entry stays unused
}

ParamStore::WideValue ParamStore::wideAt(std::uint64_t offset) const {
  const std::uint64_t* w = entry(offset);
  const std::size_t n = w[0] & 0xffffffff, m = w[0] >> 32;
  WideValue v;
  v.num = {w + 2, n};
  v.odd = {w + 2 + n, m};
  v.negative = (w[1] & kSignBit) != 0;
  v.shift = w[1] & ~kSignBit;
  return v;
}

bool ParamStore::oddCode(std::uint64_t o, std::uint32_t& index) {
  const auto found = oddIndex_.find(o);
  if (found != oddIndex_.end()) {
    index = found->second;
    return true;
  }
  if (odds_.size() >= kMaxOdds) return false;  // index kMaxOdds could read as kFallback
  index = static_cast<std::uint32_t>(odds_.size());
  odds_.push_back(o);
  oddIndex_.emplace(o, index);
  return true;
}

void ParamStore::setPacked(core::TetId t, std::size_t i, bool negative, UInt128 mag, int shift,
                           std::uint64_t odd) {
  PackedTet& tet = tets_[t.index()];
  std::uint32_t index = 0;
  if (odd != 1 && !oddCode(odd, index)) {
    // Odd table full (2^25 distinct factors): the rational goes to the fallback table.
    core::Rational q;
    setMagnitude(q.get_num_mpz_t(), mag, negative);
    mpz_set_ui(q.get_den_mpz_t(), odd);
    mpz_mul_2exp(q.get_den_mpz_t(), q.get_den_mpz_t(), static_cast<mp_bitcnt_t>(shift));
    store(tet, i, q);
    return;
  }
  dropWide(tet, i);
  const UInt128 value = negative ? UInt128(0) - mag : mag;
  tet.num[2 * i] = static_cast<std::uint64_t>(value);
  tet.num[2 * i + 1] = static_cast<std::uint64_t>(value >> 64);
  tet.den[i] = static_cast<std::uint32_t>(shift) | index << 7;
}

void ParamStore::setWide(core::TetId t, std::size_t i, bool negative,
                         std::span<const std::uint64_t> num, std::uint64_t shift,
                         std::span<const std::uint64_t> odd) {
  num = trimmed(num);
  odd = trimmed(odd);
  if (num.size() <= 2 && odd.size() == 1 && shift <= 127) {
    const UInt128 mag = num.empty()       ? 0
                        : num.size() == 1 ? UInt128(num[0])
                                          : static_cast<UInt128>(num[1]) << 64 | num[0];
    if ((mag >> 127) == 0) {
      setPacked(t, i, negative, mag, static_cast<int>(shift), odd[0]);
      return;
    }
  }
  storeWide(tets_[t.index()], i, negative, num, shift, odd);
}

void ParamStore::read(const PackedTet& tet, std::size_t i, core::Rational& q) const {
  const std::uint32_t code = tet.den[i];
  if (code == kFallback) {
    const WideValue w = wideAt(tet.num[2 * i]);
    setLimbs(q.get_num_mpz_t(), w.num, w.negative);
    mpz_ptr d = q.get_den_mpz_t();
    setLimbs(d, w.odd, false);
    mpz_mul_2exp(d, d, static_cast<mp_bitcnt_t>(w.shift));
    return;
  }
  const UInt128 value = static_cast<UInt128>(tet.num[2 * i + 1]) << 64 | tet.num[2 * i];
  const bool negative = (tet.num[2 * i + 1] >> 63) != 0;
  setMagnitude(q.get_num_mpz_t(), negative ? UInt128(0) - value : value, negative);
  const int s = static_cast<int>(code & 0x7f);
  const std::uint64_t o = oddOf(code);
  mpz_ptr d = q.get_den_mpz_t();
  if (s + bitLength(o) <= 128) {
    setMagnitude(d, static_cast<UInt128>(o) << s, false);
  } else {
    mpz_set_ui(d, o);
    mpz_mul_2exp(d, d, static_cast<mp_bitcnt_t>(s));
  }
}

void ParamStore::load(core::TetId t, TetParams& out) const {
  const PackedTet& tet = tets_[t.index()];
  for (std::size_t i = 0; i < kValuesPerTet; ++i) read(tet, i, out[i / 3][i % 3]);
}

const core::Vec3Q ParamStore::corner(core::TetId t, int c) const {
  core::Vec3Q q;
  for (int k = 0; k < 3; ++k) read(tets_[t.index()], static_cast<std::size_t>(3 * c + k), q[k]);
  return q;
}

const core::Rational ParamStore::value(core::TetId t, int c, int axis) const {
  core::Rational q;
  read(tets_[t.index()], static_cast<std::size_t>(3 * c + axis), q);
  return q;
}

void ParamStore::set(core::TetId t, const TetParams& p) {
  for (std::size_t i = 0; i < kValuesPerTet; ++i) store(tets_[t.index()], i, p[i / 3][i % 3]);
}

void ParamStore::set(core::TetId t, int c, const core::Vec3Q& q) {
  for (int k = 0; k < 3; ++k) store(tets_[t.index()], static_cast<std::size_t>(3 * c + k), q[k]);
}

void ParamStore::set(core::TetId t, int c, int axis, const core::Rational& q) {
  store(tets_[t.index()], static_cast<std::size_t>(3 * c + axis), q);
}

bool ParamStore::smallDyadics(core::TetId t, std::span<std::int64_t, kValuesPerTet> out,
                              int& shift) const {
  const PackedTet& tet = tets_[t.index()];
  std::array<std::uint64_t, kValuesPerTet> mags{};
  int common = 0;
  for (std::size_t i = 0; i < kValuesPerTet; ++i) {
    const std::uint32_t code = tet.den[i];
    if (code > 62) return false;  // an odd factor, 2^63 or more, or a fallback
    const auto lo = tet.num[2 * i];
    const auto hi = tet.num[2 * i + 1];
    // |n| < 2^62: the high word is the sign extension and the low word in range.
    if (hi == 0 && lo < (std::uint64_t{1} << 62)) {
      mags[i] = lo;
    } else if (hi == ~std::uint64_t{0} && lo != 0 && 0 - lo < (std::uint64_t{1} << 62)) {
      mags[i] = 0 - lo;
    } else {
      return false;
    }
    common = std::max(common, static_cast<int>(code));
  }
  for (std::size_t i = 0; i < kValuesPerTet; ++i) {
    const int up = common - static_cast<int>(tet.den[i]);
    const std::uint64_t mag = mags[i];
    if (up > 0 && (mag >> (62 - up)) != 0) return false;  // mag · 2^up would reach 2^62
    const auto n = static_cast<std::int64_t>(mag << up);
    out[i] = tet.num[2 * i + 1] != 0 ? -n : n;
  }
  shift = common;
  return true;
}

bool ParamStore::sameCorner(core::TetId a, int ca, core::TetId b, int cb) const {
  const PackedTet& ta = tets_[a.index()];
  const PackedTet& tb = tets_[b.index()];
  for (int k = 0; k < 3; ++k) {
    const auto i = static_cast<std::size_t>(3 * ca + k), j = static_cast<std::size_t>(3 * cb + k);
    const std::uint32_t da = ta.den[i], db = tb.den[j];
    if (da == kFallback || db == kFallback) {
      // Pool entries in lowest terms compare by their words; a packed and a pool value are
      // reported different (they could be equal only once the odd table is full: callers
      // use sameCorner as a shortcut, where a false "different" costs time, not exactness).
      if (da != db) return false;
      const WideValue va = wideAt(ta.num[2 * i]), vb = wideAt(tb.num[2 * j]);
      if (va.negative != vb.negative || va.shift != vb.shift ||
          !std::ranges::equal(va.num, vb.num) || !std::ranges::equal(va.odd, vb.odd))
        return false;
      continue;
    }
    // Lowest terms in one odd table: equal values have equal words and codes.
    if (da != db || ta.num[2 * i] != tb.num[2 * j] || ta.num[2 * i + 1] != tb.num[2 * j + 1])
      return false;
  }
  return true;
}

bool operator==(const ParamStore& a, const ParamStore& b) {
  if (a.size() != b.size()) return false;
  core::Rational qa, qb;
  for (std::size_t t = 0; t < a.tets_.size(); ++t) {
    const ParamStore::PackedTet& ta = a.tets_[t];
    const ParamStore::PackedTet& tb = b.tets_[t];
    for (std::size_t i = 0; i < ParamStore::kValuesPerTet; ++i) {
      const std::uint32_t ca = ta.den[i], cb = tb.den[i];
      if (ca != ParamStore::kFallback && cb != ParamStore::kFallback) {
        // Packed values are in lowest terms: equal iff numerator, power of two and odd
        // factor are (the odd tables of two stores differ in order).
        if (ta.num[2 * i] != tb.num[2 * i] || ta.num[2 * i + 1] != tb.num[2 * i + 1] ||
            (ca & 0x7f) != (cb & 0x7f) || a.oddOf(ca) != b.oddOf(cb))
          return false;
        continue;
      }
      a.read(ta, i, qa);
      b.read(tb, i, qb);
      if (qa != qb) return false;
    }
  }
  return true;
}

}  // namespace flexhex::mesh

#include "flexhex/mesh/param_store.hpp"

#include <algorithm>

namespace flexhex::mesh {
namespace {

static_assert(GMP_NUMB_BITS == 64, "slots hold two 64-bit limbs");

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

}  // namespace

void ParamStore::resize(std::size_t tets) {
  slots_.resize(tets * kValuesPerTet);
}

void ParamStore::clear() {
  slots_.clear();
  fallback_.clear();
}

core::TetId ParamStore::push_back(const TetParams& p) {
  const core::TetId t = core::TetId::fromIndex(size());
  slots_.resize(slots_.size() + kValuesPerTet);
  set(t, p);
  return t;
}

void ParamStore::store(Slot& s, const core::Rational& q) {
  UInt128 num = 0, den = 0;
  if (magnitude128(q.get_num_mpz_t(), num) && (num >> 127) == 0 &&
      magnitude128(q.get_den_mpz_t(), den)) {
    s.num = sgn(q) < 0 ? -static_cast<Int128>(num) : static_cast<Int128>(num);
    s.den = den;
    return;
  }
  if (s.den == 0) {  // already a fallback: reuse its entry
    fallback_[static_cast<std::size_t>(s.num)] = q;
    return;
  }
  s.num = static_cast<Int128>(fallback_.size());
  s.den = 0;
  fallback_.push_back(q);
}

void ParamStore::read(const Slot& s, core::Rational& q) const {
  if (s.den == 0) {
    q = fallback_[static_cast<std::size_t>(s.num)];
    return;
  }
  const bool negative = s.num < 0;
  setMagnitude(q.get_num_mpz_t(),
               negative ? UInt128(0) - static_cast<UInt128>(s.num) : static_cast<UInt128>(s.num),
               negative);
  setMagnitude(q.get_den_mpz_t(), s.den, false);
}

void ParamStore::load(core::TetId t, TetParams& out) const {
  for (int c = 0; c < 4; ++c)
    for (int k = 0; k < 3; ++k) read(slots_[at(t, c, k)], out[c][k]);
}

const core::Vec3Q ParamStore::corner(core::TetId t, int c) const {
  core::Vec3Q q;
  for (int k = 0; k < 3; ++k) read(slots_[at(t, c, k)], q[k]);
  return q;
}

const core::Rational ParamStore::value(core::TetId t, int c, int axis) const {
  core::Rational q;
  read(slots_[at(t, c, axis)], q);
  return q;
}

void ParamStore::set(core::TetId t, const TetParams& p) {
  for (int c = 0; c < 4; ++c) set(t, c, p[c]);
}

void ParamStore::set(core::TetId t, int c, const core::Vec3Q& q) {
  for (int k = 0; k < 3; ++k) set(t, c, k, q[k]);
}

void ParamStore::set(core::TetId t, int c, int axis, const core::Rational& q) {
  store(slots_[at(t, c, axis)], q);
}

bool ParamStore::smallDyadics(core::TetId t, std::span<std::int64_t, kValuesPerTet> out,
                              int& shift) const {
  constexpr UInt128 kLimit = UInt128(1) << 62;
  const Slot* s = &slots_[at(t, 0, 0)];
  std::array<int, kValuesPerTet> shifts{};
  int common = 0;
  for (std::size_t i = 0; i < kValuesPerTet; ++i) {
    const UInt128 den = s[i].den;
    if (den == 0 || (den & (den - 1)) != 0 || den > kLimit) return false;
    const UInt128 mag =
        s[i].num < 0 ? UInt128(0) - static_cast<UInt128>(s[i].num) : static_cast<UInt128>(s[i].num);
    if (mag >= kLimit) return false;
    shifts[i] = __builtin_ctzll(static_cast<std::uint64_t>(den));
    common = std::max(common, shifts[i]);
  }
  for (std::size_t i = 0; i < kValuesPerTet; ++i) {
    const std::int64_t n = static_cast<std::int64_t>(s[i].num);
    const int up = common - shifts[i];
    const std::uint64_t mag =
        n < 0 ? 0 - static_cast<std::uint64_t>(n) : static_cast<std::uint64_t>(n);
    if (up > 0 && (mag >> (62 - up)) != 0) return false;  // mag · 2^up would reach 2^62
    out[i] = n < 0 ? -static_cast<std::int64_t>(mag << up) : static_cast<std::int64_t>(mag << up);
  }
  shift = common;
  return true;
}

bool operator==(const ParamStore& a, const ParamStore& b) {
  if (a.slots_.size() != b.slots_.size()) return false;
  core::Rational qa, qb;
  for (std::size_t i = 0; i < a.slots_.size(); ++i) {
    const ParamStore::Slot& sa = a.slots_[i];
    const ParamStore::Slot& sb = b.slots_[i];
    if (sa.den != 0 && sb.den != 0) {
      if (sa.num != sb.num || sa.den != sb.den) return false;
      continue;
    }
    a.read(sa, qa);
    b.read(sb, qb);
    if (qa != qb) return false;
  }
  return true;
}

}  // namespace flexhex::mesh

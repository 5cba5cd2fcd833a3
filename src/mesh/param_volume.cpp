#include "flexhex/mesh/param_volume.hpp"

#include <algorithm>
#include <cmath>

#include "flexhex/mesh/seamless_map.hpp"

namespace flexhex::mesh {
namespace {

using core::WideInt;

std::uint64_t hashOf(const WideInt& w) {
  std::uint64_t h = static_cast<std::uint64_t>(w.size());
  for (int i = 0; i < w.size(); ++i) h = (h ^ w.word(i)) * 0x100000001b3ULL;
  return h;
}

}  // namespace

bool PackedVolume6::assign(const ParamStore& params, core::TetId t) {
  std::array<std::pair<core::TetId, std::size_t>, ParamStore::kValuesPerTet> refs;
  for (std::size_t i = 0; i < refs.size(); ++i) refs[i] = {t, i};
  if (!common_.assign(params, refs)) return false;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t k = 0; k < 3; ++k)
      if (!sub(common_.num(3 * (i + 1) + k), common_.num(k), edge_[3 * i + k])) return false;
  // (e0 × e1) · e2, component by component.
  num_ = WideInt();
  for (std::size_t i = 0; i < 3; ++i) {
    const std::size_t j = (i + 1) % 3, k = (i + 2) % 3;
    if (!mul(edge_[j], edge_[3 + k], a_) || !mul(edge_[k], edge_[3 + j], b_) || !sub(a_, b_, a_) ||
        !mul(a_, edge_[6 + i], b_) || !add(num_, b_, num_))
      return false;
  }
  shift_ = 3 * common_.shift();
  return true;
}

Rational PackedVolume6::toRational() const {
  return core::toRational(num_, shift_, common_.odd(), 3, common_.oddFactors(),
                          common_.oddFactorsComplete());
}

void Volume6Sum::add(const ParamStore& params, core::TetId t) {
  if (!volume_.assign(params, t)) {
    rest_ += parametricVolume6(params, t);
    return;
  }
  if (volume_.num().isZero()) return;
  const std::uint64_t h = hashOf(volume_.odd());
  Bucket* bucket = nullptr;
  const auto range = index_.equal_range(h);
  for (auto it = range.first; it != range.second; ++it) {
    if (buckets_[it->second].odd == volume_.odd()) {
      bucket = &buckets_[it->second];
      break;
    }
  }
  if (bucket == nullptr) {
    index_.emplace(h, buckets_.size());
    bucket = &buckets_.emplace_back();
    bucket->odd = volume_.odd();
    bucket->shift = volume_.shift();
  }
  // acc / 2^T + N / 2^3S over the larger power of two.
  volume_.num().toMpz(term_.get_mpz_t());
  if (volume_.shift() > bucket->shift) {
    mpz_mul_2exp(bucket->acc.get_mpz_t(), bucket->acc.get_mpz_t(),
                 static_cast<mp_bitcnt_t>(volume_.shift() - bucket->shift));
    bucket->shift = volume_.shift();
  } else if (volume_.shift() < bucket->shift) {
    mpz_mul_2exp(term_.get_mpz_t(), term_.get_mpz_t(),
                 static_cast<mp_bitcnt_t>(bucket->shift - volume_.shift()));
  }
  mpz_add(bucket->acc.get_mpz_t(), bucket->acc.get_mpz_t(), term_.get_mpz_t());
}

Rational Volume6Sum::value() const {
  Rational sum = rest_;
  mpz_class den;
  for (const Bucket& b : buckets_) {
    b.odd.toMpz(den.get_mpz_t());
    mpz_pow_ui(den.get_mpz_t(), den.get_mpz_t(), 3);
    mpz_mul_2exp(den.get_mpz_t(), den.get_mpz_t(), static_cast<mp_bitcnt_t>(b.shift));
    Rational q(b.acc, den);
    q.canonicalize();
    sum += q;
  }
  return sum;
}

int filteredVolumeSign(const ParamStore& params, core::TetId t) {
  constexpr double u = 0x1p-53;  // unit roundoff
  // Each value to within 5.01u of itself (relative):
  // - packed: x~ = fl(fl(n) · 2^-s / fl(q)), three roundings (no underflow: |n| >= 1,
  //   s <= 127, q < 2^64; no overflow: |n| < 2^127);
  // - pool: n and q as d · 2^e with d truncated to 53 bits (2u each, GMP's mpz_get_d_2exp),
  //   one rounded division, the power of two applied exactly (declined beyond ±900).
  std::array<double, ParamStore::kValuesPerTet> x{};
  for (std::size_t i = 0; i < x.size(); ++i) {
    ParamStore::PackedValue v;
    if (params.packed(t, i, v)) {
      __extension__ using Int128 = __int128;
      const auto n = static_cast<Int128>(static_cast<core::WideU128>(v.hi) << 64 | v.lo);
      x[i] = std::ldexp(static_cast<double>(n), -v.shift) / static_cast<double>(v.odd);
      continue;
    }
    const ParamStore::WideValue w = params.fallbackValue(t, i);
    static_assert(sizeof(mp_limb_t) == sizeof(std::uint64_t));
    mpz_t n, q;
    mpz_roinit_n(n, reinterpret_cast<const mp_limb_t*>(w.num.data()),
                 static_cast<mp_size_t>(w.negative ? -static_cast<mp_size_t>(w.num.size())
                                                   : static_cast<mp_size_t>(w.num.size())));
    mpz_roinit_n(q, reinterpret_cast<const mp_limb_t*>(w.odd.data()),
                 static_cast<mp_size_t>(w.odd.size()));
    long en = 0, eq = 0;
    const double dn = mpz_get_d_2exp(&en, n), dq = mpz_get_d_2exp(&eq, q);
    if (w.shift > 900) return kSignUnknown;
    const long e = en - eq - static_cast<long>(w.shift);
    if (e < -900 || e > 900) return kSignUnknown;
    x[i] = std::ldexp(dn / dq, static_cast<int>(e));
  }
  // Edges e = x_c − x_0 with magnitude bounds m = |x~_c| + |x~_0|: |e~ − e| <= 6.1u · m.
  std::array<double, 9> e{}, m{};
  for (std::size_t c = 0; c < 3; ++c) {
    for (std::size_t k = 0; k < 3; ++k) {
      e[3 * c + k] = x[3 * (c + 1) + k] - x[k];
      m[3 * c + k] = std::abs(x[3 * (c + 1) + k]) + std::abs(x[k]);
    }
  }
  // det(e0, e1, e2) = Σ_i (e_j e'_k − e_k e'_j) e''_i: each of the three terms is within
  // ~21.3u · (m m' + m m') m'' of its exact value (three edges at 6.1u, three roundings),
  // the two additions add 2u, so the error is below ~23.5u · bound (the bound's own roundings
  // included): 48u · bound leaves a margin of 2.
  double det = 0, bound = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    const std::size_t j = (i + 1) % 3, k = (i + 2) % 3;
    det += (e[j] * e[3 + k] - e[k] * e[3 + j]) * e[6 + i];
    bound += (m[j] * m[3 + k] + m[k] * m[3 + j]) * m[6 + i];
  }
  // Products below 2^-900 could have lost bits to underflow: decided exactly instead.
  if (!(bound > 0x1p-900) || !std::isfinite(bound)) return kSignUnknown;
  const double err = 48 * u * bound;
  if (det > err) return 1;
  if (det < -err) return -1;
  return kSignUnknown;
}

int parametricVolumeSign(const ParamStore& params, core::TetId t) {
  if (const int s = filteredVolumeSign(params, t); s != kSignUnknown) return s;
  // The library is single-threaded: one scratch instance, reused.
  static thread_local PackedVolume6 volume;
  if (volume.assign(params, t)) return volume.sign();
  return sgn(parametricVolume6(params, t));
}

}  // namespace flexhex::mesh

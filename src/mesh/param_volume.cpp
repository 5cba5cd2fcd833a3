#include "flexhex/mesh/param_volume.hpp"

#include <algorithm>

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

int parametricVolumeSign(const ParamStore& params, core::TetId t) {
  // The library is single-threaded: one scratch instance, reused.
  static thread_local PackedVolume6 volume;
  if (volume.assign(params, t)) return volume.sign();
  return sgn(parametricVolume6(params, t));
}

}  // namespace flexhex::mesh

#include "flexhex/core/wide_int.hpp"

#include <algorithm>
#include <numeric>

namespace flexhex::core {

static_assert(GMP_NUMB_BITS == 64, "toMpz writes 64-bit limbs");

namespace {

/// (hi · 2^64 + lo) / d and the remainder, for hi < d (so the quotient fits a word): one
/// hardware division on x86-64 instead of the 128-bit library routines.
inline std::uint64_t divWord(std::uint64_t hi, std::uint64_t lo, std::uint64_t d,
                             std::uint64_t& rem) {
#if defined(__x86_64__)
  std::uint64_t q = 0;
  __asm__("divq %[d]" : "=a"(q), "=d"(rem) : "a"(lo), "d"(hi), [d] "rm"(d));
  return q;
#else
  const WideU128 cur = static_cast<WideU128>(hi) << 64 | lo;
  rem = static_cast<std::uint64_t>(cur % d);
  return static_cast<std::uint64_t>(cur / d);
#endif
}

}  // namespace

bool WideInt::setMpz(mpz_srcptr z) {
  const auto n = static_cast<int>(mpz_size(z));
  if (n > kCapacity) return false;
  for (int i = 0; i < n; ++i) words_[static_cast<std::size_t>(i)] = mpz_getlimbn(z, i);
  size_ = n;
  negative_ = mpz_sgn(z) < 0;
  return true;
}

bool WideInt::setWords(std::span<const std::uint64_t> mag, bool negative) {
  std::size_t n = mag.size();
  while (n > 0 && mag[n - 1] == 0) --n;
  if (n > static_cast<std::size_t>(kCapacity)) return false;
  std::copy_n(mag.begin(), n, words_.begin());
  size_ = static_cast<int>(n);
  negative_ = negative && size_ != 0;
  return true;
}

bool WideInt::setDecimal(std::string_view digits) {
  size_ = 0;
  negative_ = false;
  // 19 digits at a time: value = value · 10^k + chunk, on words.
  for (std::size_t pos = 0; pos < digits.size();) {
    const std::size_t k = std::min<std::size_t>(19, digits.size() - pos);
    std::uint64_t chunk = 0, scale = 1;
    for (std::size_t i = 0; i < k; ++i, ++pos) {
      const char c = digits[pos];
      if (c < '0' || c > '9') return false;
      chunk = chunk * 10 + static_cast<std::uint64_t>(c - '0');
      scale *= 10;
    }
    std::uint64_t carry = chunk;
    for (int i = 0; i < size_; ++i) {
      const auto j = static_cast<std::size_t>(i);
      const WideU128 t = WideU128(words_[j]) * scale + carry;
      words_[j] = static_cast<std::uint64_t>(t);
      carry = static_cast<std::uint64_t>(t >> 64);
    }
    if (carry != 0) {
      if (size_ == kCapacity) return false;
      words_[static_cast<std::size_t>(size_++)] = carry;
    }
  }
  return !digits.empty();
}

int WideInt::trailingZeros() const {
  int bits = 0;
  for (int i = 0; i < size_; ++i, bits += 64) {
    const std::uint64_t w = words_[static_cast<std::size_t>(i)];
    if (w != 0) return bits + __builtin_ctzll(w);
  }
  return bits;
}

std::uint64_t WideInt::modU64(std::uint64_t m) const {
  std::uint64_t r = 0;
  for (int i = size_ - 1; i >= 0; --i) divWord(r, words_[static_cast<std::size_t>(i)], m, r);
  return r;
}

int WideInt::compareMagnitudes(const WideInt& a, const WideInt& b) {
  if (a.size_ != b.size_) return a.size_ < b.size_ ? -1 : 1;
  for (int i = a.size_ - 1; i >= 0; --i) {
    const auto k = static_cast<std::size_t>(i);
    if (a.words_[k] != b.words_[k]) return a.words_[k] < b.words_[k] ? -1 : 1;
  }
  return 0;
}

bool WideInt::addMagnitudes(const WideInt& a, const WideInt& b, WideInt& out) {
  const int n = std::max(a.size_, b.size_);
  std::uint64_t carry = 0;
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const WideU128 s =
        WideU128(i < a.size_ ? a.words_[k] : 0) + (i < b.size_ ? b.words_[k] : 0) + carry;
    out.words_[k] = static_cast<std::uint64_t>(s);
    carry = static_cast<std::uint64_t>(s >> 64);
  }
  out.size_ = n;
  if (carry != 0) {
    if (n == kCapacity) return false;
    out.words_[static_cast<std::size_t>(n)] = carry;
    out.size_ = n + 1;
  }
  return true;
}

void WideInt::subMagnitudes(const WideInt& a, const WideInt& b, WideInt& out) {
  std::uint64_t borrow = 0;
  for (int i = 0; i < a.size_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const std::uint64_t bw = i < b.size_ ? b.words_[k] : 0;
    const std::uint64_t d = a.words_[k] - bw - borrow;
    borrow = (a.words_[k] < bw || (a.words_[k] == bw && borrow != 0)) ? 1 : 0;
    out.words_[k] = d;
  }
  out.size_ = a.size_;
}

bool WideInt::addSigned(const WideInt& a, const WideInt& b, bool bNegative, WideInt& out) {
  if (b.size_ == 0) {
    if (&out != &a) out = a;
    return true;
  }
  if (a.size_ == 0) {
    if (&out != &b) out = b;
    out.negative_ = bNegative;
    return true;
  }
  if (a.negative_ == bNegative) {
    const bool negative = a.negative_;
    if (!addMagnitudes(a, b, out)) return false;
    out.negative_ = negative;
    return true;
  }
  const int c = compareMagnitudes(a, b);
  if (c == 0) {
    out.size_ = 0;
    out.negative_ = false;
    return true;
  }
  const bool negative = c > 0 ? a.negative_ : bNegative;
  if (c > 0)
    subMagnitudes(a, b, out);
  else
    subMagnitudes(b, a, out);
  out.negative_ = negative;
  out.trim();
  return true;
}

bool add(const WideInt& a, const WideInt& b, WideInt& out) {
  return WideInt::addSigned(a, b, b.negative_, out);
}

bool sub(const WideInt& a, const WideInt& b, WideInt& out) {
  return WideInt::addSigned(a, b, !b.negative_ && b.size_ != 0, out);
}

bool mul(const WideInt& a, const WideInt& b, WideInt& out) {
  if (a.size_ == 0 || b.size_ == 0) {
    out.size_ = 0;
    out.negative_ = false;
    return true;
  }
  const int n = a.size_ + b.size_;
  // The product has n or n − 1 words: n − 1 > kCapacity cannot fit, n = kCapacity + 1 only if
  // the top word is zero (checked after the schoolbook product, done here in a local buffer).
  if (n > WideInt::kCapacity + 1) return false;
  std::array<std::uint64_t, WideInt::kCapacity + 1> local;
  std::uint64_t* r = n <= WideInt::kCapacity ? out.words_.data() : local.data();
  std::fill_n(r, n, 0);
  for (int i = 0; i < a.size_; ++i) {
    std::uint64_t carry = 0;
    const WideU128 ai = a.words_[static_cast<std::size_t>(i)];
    for (int j = 0; j < b.size_; ++j) {
      const WideU128 t = ai * b.words_[static_cast<std::size_t>(j)] + r[i + j] + carry;
      r[i + j] = static_cast<std::uint64_t>(t);
      carry = static_cast<std::uint64_t>(t >> 64);
    }
    r[i + b.size_] = carry;
  }
  int size = n;
  while (size > 0 && r[size - 1] == 0) --size;
  if (size > WideInt::kCapacity) return false;
  if (r != out.words_.data()) std::copy_n(r, size, out.words_.begin());
  out.size_ = size;
  out.negative_ = a.negative_ != b.negative_;
  return true;
}

bool mulU64(const WideInt& a, std::uint64_t m, WideInt& out) {
  std::uint64_t carry = 0;
  for (int i = 0; i < a.size_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const WideU128 t = WideU128(a.words_[k]) * m + carry;
    out.words_[k] = static_cast<std::uint64_t>(t);
    carry = static_cast<std::uint64_t>(t >> 64);
  }
  out.size_ = a.size_;
  out.negative_ = a.negative_;
  if (carry != 0) {
    if (out.size_ == WideInt::kCapacity) return false;
    out.words_[static_cast<std::size_t>(out.size_++)] = carry;
  }
  return true;
}

bool shiftLeft(const WideInt& a, int bits, WideInt& out) {
  if (a.size_ == 0) {
    out.size_ = 0;
    out.negative_ = false;
    return true;
  }
  const int words = bits / 64;
  const int r = bits % 64;
  const std::uint64_t top = a.words_[static_cast<std::size_t>(a.size_ - 1)];
  const int size = a.size_ + words + (r != 0 && (top >> (64 - r)) != 0 ? 1 : 0);
  if (size > WideInt::kCapacity) return false;
  // From the top down: each step reads words at or below the one it writes, so out may
  // alias a.
  const auto at = [&](int i) { return a.words_[static_cast<std::size_t>(i)]; };
  if (r == 0) {
    for (int i = a.size_ - 1; i >= 0; --i) out.words_[static_cast<std::size_t>(i + words)] = at(i);
  } else {
    if (size > a.size_ + words) out.words_[static_cast<std::size_t>(size - 1)] = top >> (64 - r);
    for (int i = a.size_ - 1; i > 0; --i)
      out.words_[static_cast<std::size_t>(i + words)] = at(i) << r | at(i - 1) >> (64 - r);
    out.words_[static_cast<std::size_t>(words)] = at(0) << r;
  }
  for (int i = 0; i < words; ++i) out.words_[static_cast<std::size_t>(i)] = 0;
  out.size_ = size;
  out.negative_ = a.negative_;
  return true;
}

void shiftRight(const WideInt& a, int bits, WideInt& out) {
  const int words = bits / 64;
  const int r = bits % 64;
  if (words >= a.size_) {
    out.size_ = 0;
    out.negative_ = false;
    return;
  }
  // From the bottom up: each step reads words at or above the one it writes (out may alias a).
  const int n = a.size_ - words;
  const auto at = [&](int i) { return a.words_[static_cast<std::size_t>(i)]; };
  for (int i = 0; i < n; ++i) {
    std::uint64_t w = at(i + words) >> r;
    if (r != 0 && i + words + 1 < a.size_) w |= at(i + words + 1) << (64 - r);
    out.words_[static_cast<std::size_t>(i)] = w;
  }
  out.size_ = n;
  out.negative_ = a.negative_;
  out.trim();
}

void divExactU64(const WideInt& a, std::uint64_t d, WideInt& out) {
  std::uint64_t r = 0;
  for (int i = a.size_ - 1; i >= 0; --i) {
    const auto k = static_cast<std::size_t>(i);
    out.words_[k] = divWord(r, a.words_[k], d, r);
  }
  out.size_ = a.size_;
  out.negative_ = a.negative_;
  out.trim();
}

void WideInt::toMpz(mpz_ptr z) const {
  if (size_ == 0) {
    mpz_set_ui(z, 0);
    return;
  }
  mp_limb_t* limbs = mpz_limbs_write(z, size_);
  std::copy_n(words_.begin(), size_, limbs);
  mpz_limbs_finish(z, negative_ ? -size_ : size_);
}

Rational toRational(const WideInt& num, int shift, const WideInt& odd, int oddPower,
                    std::span<const std::uint64_t> oddFactors, bool factorsComplete) {
  Rational q;
  if (num.isZero()) return q;
  mpz_ptr n = q.get_num_mpz_t();
  mpz_ptr d = q.get_den_mpz_t();
  num.toMpz(n);
  odd.toMpz(d);
  if (oddPower != 1) mpz_pow_ui(d, d, static_cast<unsigned long>(oddPower));
  // An odd prime common to num and odd^k divides some factor f, hence gcd(num mod f, f).
  bool reduce = !factorsComplete;
  for (std::size_t i = 0; i < oddFactors.size() && !reduce; ++i)
    reduce = std::gcd(num.modU64(oddFactors[i]), oddFactors[i]) != 1;
  if (reduce) {
    mpz_mul_2exp(d, d, static_cast<mp_bitcnt_t>(shift));
    q.canonicalize();
    return q;
  }
  // Only powers of two left to cancel.
  const int k = std::min(num.trailingZeros(), shift);
  mpz_tdiv_q_2exp(n, n, static_cast<mp_bitcnt_t>(k));
  mpz_mul_2exp(d, d, static_cast<mp_bitcnt_t>(shift - k));
  return q;
}

bool operator==(const WideInt& a, const WideInt& b) {
  return a.negative_ == b.negative_ && WideInt::compareMagnitudes(a, b) == 0;
}

}  // namespace flexhex::core

#pragma once
/// Fixed-capacity signed integers on 64-bit words (sign and magnitude), for exact predicates
/// whose operands are a few words wide (issue #12: packed parameters are 128-bit numerators
/// over 2^s times small odd factors). No allocation and no gcd; every operation checks the
/// capacity and reports an overflow, so that callers fall back to GMP and stay exact.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "flexhex/core/rational.hpp"

namespace flexhex::core {

__extension__ using WideU128 = unsigned __int128;

class WideInt {
 public:
  static constexpr int kCapacity = 32;  ///< words (2048 bits)

  WideInt() = default;
  /// Copies the words in use only.
  WideInt(const WideInt& other) { *this = other; }
  WideInt& operator=(const WideInt& other) {
    if (this != &other) {
      for (int i = 0; i < other.size_; ++i)
        words_[static_cast<std::size_t>(i)] = other.words_[static_cast<std::size_t>(i)];
      size_ = other.size_;
      negative_ = other.negative_;
    }
    return *this;
  }
  /// ±mag.
  static WideInt fromU128(WideU128 mag, bool negative) {
    WideInt w;
    w.setU128(mag, negative);
    return w;
  }
  /// The value of a two's-complement 128-bit word pair (lo, hi).
  static WideInt fromTwosComplement(std::uint64_t lo, std::uint64_t hi) {
    WideInt w;
    w.setTwosComplement(lo, hi);
    return w;
  }
  void setU128(WideU128 mag, bool negative) {
    words_[0] = static_cast<std::uint64_t>(mag);
    words_[1] = static_cast<std::uint64_t>(mag >> 64);
    size_ = words_[1] != 0 ? 2 : words_[0] != 0 ? 1 : 0;
    negative_ = negative && size_ != 0;
  }
  void setTwosComplement(std::uint64_t lo, std::uint64_t hi) {
    const WideU128 value = static_cast<WideU128>(hi) << 64 | lo;
    const bool negative = (hi >> 63) != 0;
    setU128(negative ? WideU128(0) - value : value, negative);
  }
  /// The value of z; false if it needs more than kCapacity words.
  bool setMpz(mpz_srcptr z);
  /// ±mag (least significant word first, high zero words allowed); false beyond kCapacity.
  bool setWords(std::span<const std::uint64_t> mag, bool negative);
  /// The decimal digits (all '0'–'9', at least one) as a non-negative value; false beyond
  /// kCapacity.
  bool setDecimal(std::string_view digits);

  [[nodiscard]] int size() const { return size_; }
  [[nodiscard]] bool isZero() const { return size_ == 0; }
  [[nodiscard]] int sign() const { return size_ == 0 ? 0 : negative_ ? -1 : 1; }
  [[nodiscard]] std::uint64_t word(int i) const { return words_[static_cast<std::size_t>(i)]; }
  /// The magnitude's words in use, least significant first.
  [[nodiscard]] std::span<const std::uint64_t> words() const {
    return {words_.data(), static_cast<std::size_t>(size_)};
  }
  /// Number of trailing zero bits (the value must be non-zero).
  [[nodiscard]] int trailingZeros() const;
  /// |value| mod m (m > 0).
  [[nodiscard]] std::uint64_t modU64(std::uint64_t m) const;

  /// All return false, leaving `out` unspecified, if the result exceeds kCapacity words.
  /// `out` may alias an operand only where said.
  friend bool add(const WideInt& a, const WideInt& b, WideInt& out);  ///< out may alias a or b
  friend bool sub(const WideInt& a, const WideInt& b, WideInt& out);  ///< out may alias a or b
  friend bool mul(const WideInt& a, const WideInt& b, WideInt& out);  ///< out must not alias
  /// out = a · m (m > 0); out may alias a.
  friend bool mulU64(const WideInt& a, std::uint64_t m, WideInt& out);
  /// out = a · 2^bits; out may alias a.
  friend bool shiftLeft(const WideInt& a, int bits, WideInt& out);
  /// out = a / 2^bits, rounded toward zero (bits >= 0); out may alias a.
  friend void shiftRight(const WideInt& a, int bits, WideInt& out);
  /// out = a / d for a multiple a of d (d > 0); out may alias a.
  friend void divExactU64(const WideInt& a, std::uint64_t d, WideInt& out);

  /// Writes the value into z (no allocation once z has grown to the size).
  void toMpz(mpz_ptr z) const;

  /// a · s == b for s = ±1.
  friend bool equalTimesSign(const WideInt& a, int s, const WideInt& b) {
    return compareMagnitudes(a, b) == 0 &&
           (a.size_ == 0 || (a.negative_ == b.negative_) == (s > 0));
  }

  friend bool operator==(const WideInt& a, const WideInt& b);

 private:
  void trim() {
    while (size_ > 0 && words_[static_cast<std::size_t>(size_ - 1)] == 0) --size_;
    if (size_ == 0) negative_ = false;
  }
  /// out = |a| + |b| with out's sign set by the caller.
  static bool addMagnitudes(const WideInt& a, const WideInt& b, WideInt& out);
  /// out = |a| − |b| for |a| >= |b|.
  static void subMagnitudes(const WideInt& a, const WideInt& b, WideInt& out);
  static int compareMagnitudes(const WideInt& a, const WideInt& b);
  static bool addSigned(const WideInt& a, const WideInt& b, bool bNegative, WideInt& out);

  /// Magnitude, least significant first; only the first size_ words are meaningful (and ever
  /// read), so a WideInt need not be zeroed.
  std::array<std::uint64_t, kCapacity> words_;
  int size_ = 0;  ///< words in use; words_[size_ - 1] != 0
  bool negative_ = false;
};

/// num / (2^shift · odd^oddPower) in lowest terms (odd > 0 odd). If every prime factor of odd
/// divides one of `oddFactors` (each below 2^64; say so with factorsComplete), the odd part of
/// the gcd is decided by one word-sized gcd per factor, and only a common factor costs a GMP
/// gcd; otherwise the result is canonicalized by GMP.
Rational toRational(const WideInt& num, int shift, const WideInt& odd, int oddPower,
                    std::span<const std::uint64_t> oddFactors, bool factorsComplete);

}  // namespace flexhex::core

#pragma once
/// Packed exact corner parameters (issue #12 items 1-2). A seamless map's values are
/// n / (2^s · q): dyadic, or over one of few odd factors q (femur-shell0: ~90-bit numerators
/// over 2^43 · one of ~200 odd 44-bit factors, one per chart, several per tet). So a value is
/// a 128-bit numerator and a 32-bit code (the power of two and the index of q in a table of
/// the store's distinct odd factors below 2^64): 20 bytes, where a GMP rational takes 32 bytes
/// of struct and 16–32 of limbs. Values that do not fit (a numerator of 127 bits or more, an
/// odd factor of 64 bits or more, ...: midpoint subdivision makes them) are kept as words in a
/// side pool instead: the numerator's and the odd part's words and the power of two, with no
/// GMP object and no allocation of their own. Values are in lowest terms, so reading one back
/// is a copy (no gcd).

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include "flexhex/core/id.hpp"
#include "flexhex/core/rational.hpp"
#include "flexhex/core/wide_int.hpp"

namespace flexhex::mesh {

/// Corner parameters of one tet, in that tet's chart, in the tet's corner order.
using TetParams = std::array<core::Vec3Q, 4>;

class ParamStore {
 public:
  static constexpr std::size_t kValuesPerTet = 12;

  [[nodiscard]] std::size_t size() const { return tets_.size(); }
  [[nodiscard]] bool empty() const { return tets_.empty(); }
  [[nodiscard]] core::IdRange<core::TetId> ids() const {
    return core::IdRange<core::TetId>(size());
  }
  void reserve(std::size_t tets) { tets_.reserve(tets); }
  /// Shrinks, or grows with zero parameters.
  void resize(std::size_t tets);
  void clear();

  /// Appends one tet's parameters and returns its id.
  core::TetId push_back(const TetParams& p);

  /// A copy of t's parameters (the materialized rationals). Const, so that writing into the
  /// copy (`params[t][c][k] = x`, which would change nothing) does not compile: use set().
  [[nodiscard]] const TetParams operator[](core::TetId t) const {
    TetParams p;
    load(t, p);
    return p;
  }
  /// Writes t's parameters into `out`, reusing its integers' storage (no allocation once they
  /// have grown to the values' size): for loops over many tets.
  void load(core::TetId t, TetParams& out) const;
  [[nodiscard]] const core::Vec3Q corner(core::TetId t, int c) const;
  [[nodiscard]] const core::Rational value(core::TetId t, int c, int axis) const;

  void set(core::TetId t, const TetParams& p);
  void set(core::TetId t, int c, const core::Vec3Q& q);
  void set(core::TetId t, int c, int axis, const core::Rational& q);
  /// Loads t's parameters, lets f change them, stores them back.
  template <class F>
  void update(core::TetId t, F&& f) {
    TetParams p;
    load(t, p);
    f(p);
    set(t, p);
  }

  /// If every parameter of t is n / 2^s with |n| < 2^62 and s <= 62, writes the numerators at
  /// the largest s (all below 2^62, in corner-major order) and returns true: the int64 fast
  /// paths of core/dyadic.hpp without reading GMP values.
  bool smallDyadics(core::TetId t, std::span<std::int64_t, kValuesPerTet> out, int& shift) const;

  /// One value as stored: n / (2^shift · odd) in lowest terms, n the two's-complement word pair
  /// (lo, hi), odd an odd factor below 2^64 (1 for a dyadic value). For the machine-word exact
  /// paths (mesh/param_volume.hpp), which read the store without building rationals.
  struct PackedValue {
    std::uint64_t lo = 0, hi = 0;
    int shift = 0;
    std::uint64_t odd = 1;
  };
  /// Value i (corner i / 3, axis i % 3) of t; false if it is a GMP fallback value.
  bool packed(core::TetId t, std::size_t i, PackedValue& out) const {
    const PackedTet& tet = tets_[t.index()];
    const std::uint32_t code = tet.den[i];
    if (code == kFallback) return false;
    out.lo = tet.num[2 * i];
    out.hi = tet.num[2 * i + 1];
    out.shift = static_cast<int>(code & 0x7f);
    out.odd = oddOf(code);
    return true;
  }
  /// Whether corner ca of a and corner cb of b have the same parameters (exactly; packed
  /// values are compared by their words, with no rational built).
  [[nodiscard]] bool sameCorner(core::TetId a, int ca, core::TetId b, int cb) const;

  /// A value that does not fit the packed form: ±num / (2^shift · odd), in lowest terms, odd
  /// odd; the words least significant first, the top word non-zero.
  struct WideValue {
    std::span<const std::uint64_t> num, odd;
    bool negative = false;
    std::uint64_t shift = 0;
  };
  /// Value i of t where packed() declined, viewed in the pool (valid until the store changes).
  [[nodiscard]] WideValue fallbackValue(core::TetId t, std::size_t i) const {
    return wideAt(tets_[t.index()].num[2 * i]);
  }
  /// Sets value i of t to ±mag / (2^shift · odd), which must be in lowest terms (0 as 0 / 1)
  /// with mag < 2^127, shift <= 127 and odd odd: the parser's path, without a GMP rational.
  void setPacked(core::TetId t, std::size_t i, bool negative, core::WideU128 mag, int shift,
                 std::uint64_t odd);
  /// Sets value i of t to ±num / (2^shift · odd), which must be in lowest terms with num > 0
  /// and odd odd (word arrays least significant first; high zero words allowed): the parser's
  /// path for wide tokens. Packed if it fits, else kept in the pool.
  void setWide(core::TetId t, std::size_t i, bool negative, std::span<const std::uint64_t> num,
               std::uint64_t shift, std::span<const std::uint64_t> odd);

  /// The distinct odd factors of the packed values (and 1), in the order first stored.
  [[nodiscard]] std::span<const std::uint64_t> oddFactors() const { return odds_; }

  /// Values kept off the packed form (in the pool).
  [[nodiscard]] std::size_t fallbackCount() const { return wideCount_; }

  friend bool operator==(const ParamStore& a, const ParamStore& b);

 private:
  /// den[i]: bits 0–6 the power of two, bits 7–31 the index into odds_ (0: no odd factor);
  /// kFallback: the value is the pool entry at num[2i].
  static constexpr std::uint32_t kFallback = 0xffffffff;
  static constexpr std::uint32_t kMaxOdds = (std::uint32_t{1} << 25) - 1;
  struct PackedTet {
    std::array<std::uint64_t, 2 * kValuesPerTet> num{};  ///< (low, high) words, two's complement
    std::array<std::uint32_t, kValuesPerTet> den{};
  };

  void store(PackedTet& tet, std::size_t i, const core::Rational& q);
  /// Writes value i as a pool entry (reusing its old entry if that is large enough).
  void storeWide(PackedTet& tet, std::size_t i, bool negative, std::span<const std::uint64_t> num,
                 std::uint64_t shift, std::span<const std::uint64_t> odd);
  /// Value i becomes packed: its pool entry, if any, is no longer counted.
  void dropWide(PackedTet& tet, std::size_t i);
  [[nodiscard]] WideValue wideAt(std::uint64_t offset) const;
  /// The index of odd factor o in odds_ (added if new); false if the table is full.
  bool oddCode(std::uint64_t o, std::uint32_t& index);
  void read(const PackedTet& tet, std::size_t i, core::Rational& q) const;
  [[nodiscard]] std::uint64_t oddOf(std::uint32_t code) const { return odds_[code >> 7]; }

  std::vector<PackedTet> tets_;
  /// Pool entries: a word (num words | odd words << 32), a word (shift | negative << 63), the
  /// numerator's words, the odd part's words; in blocks of kBlockWords (or one larger entry),
  /// addressed as block << 32 | position.
  static constexpr std::size_t kBlockWords = std::size_t{1} << 16;
  static constexpr std::uint64_t kNoEntry = ~std::uint64_t{0};
  [[nodiscard]] std::uint64_t* entry(std::uint64_t at) {
    return wide_[at >> 32].data() + (at & 0xffffffff);
  }
  [[nodiscard]] const std::uint64_t* entry(std::uint64_t at) const {
    return wide_[at >> 32].data() + (at & 0xffffffff);
  }
  std::vector<std::vector<std::uint64_t>> wide_;
  std::size_t wideCount_ = 0;           ///< values currently in the pool
  std::vector<std::uint64_t> odds_{1};  ///< distinct odd factors; odds_[0] = 1
  std::unordered_map<std::uint64_t, std::uint32_t> oddIndex_;  ///< odds_ → index
};

}  // namespace flexhex::mesh

// .hexex text → raw records, line by line. One record per line; blank lines are ignored.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <istream>
#include <limits>
#include <numeric>
#include <string>

#include "flexhex/core/coprime_test.hpp"
#include "hexex_raw.hpp"

namespace flexhex::io::detail {
namespace {

using core::Error;
using core::ErrorCode;

bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

// Ids are 32-bit (core::Id, kInvalidValue reserved) and the tet mesh's adjacency offsets are
// 32-bit with up to 12 entries per tet, so larger counts cannot be represented.
constexpr std::uint64_t kMaxVertices = std::uint64_t{1} << 31;
constexpr std::uint64_t kMaxTets = std::uint64_t{1} << 28;

/// Counts non-blank lines (those holding a record) over text fed in pieces.
class RecordLineCounter {
 public:
  void feed(std::string_view piece) {
    for (std::size_t i = 0; i < piece.size();) {
      if (blank_) {
        // Skip to the first non-space character (usually the line's first): the line holds a
        // record, and only its end matters from here on.
        while (i < piece.size() && piece[i] != '\n' && isSpace(piece[i])) ++i;
        if (i == piece.size()) break;
        if (piece[i] == '\n') {
          ++i;
          continue;
        }
        blank_ = false;
        ++lines_;
      }
      const void* nl = std::memchr(piece.data() + i, '\n', piece.size() - i);
      if (nl == nullptr) break;
      i = static_cast<std::size_t>(static_cast<const char*>(nl) - piece.data()) + 1;
      blank_ = true;
    }
  }
  [[nodiscard]] std::size_t lines() const { return lines_; }

 private:
  bool blank_ = true;
  std::size_t lines_ = 0;
};

/// Walks the text line by line, splitting each line into whitespace-separated tokens. The text
/// is either all in memory or read from a stream in chunks (a line at a time needs to be held,
/// never the file): tokens stay valid until the next call to next().
class LineReader {
 public:
  LineReader(std::string_view text, std::string source)
      : view_(text), source_(std::move(source)), totalBytes_(text.size()) {
    // Only non-blank lines can hold records: counting them up front lets every count be checked
    // before anything is allocated for it (a file of newlines must not justify a huge count).
    RecordLineCounter counter;
    counter.feed(text);
    recordLines_ = counter.lines();
  }

  /// A stream of `bytes` bytes with `recordLines` non-blank lines (counted by a first pass).
  LineReader(std::istream& in, std::size_t bytes, std::size_t recordLines, std::string source)
      : source_(std::move(source)),
        in_(&in),
        buffer_(kChunk, '\0'),
        totalBytes_(bytes),
        recordLines_(recordLines),
        eof_(false) {}

  /// Next non-blank line's tokens; false at end of text.
  bool next(std::vector<std::string_view>& tokens) {
    tokens.clear();
    std::string_view line;
    while (nextLine(line)) {
      ++line_;
      if (line.find('\0') != std::string_view::npos)
        fail("contains a NUL byte: not a text .hexex file (binary data?)");
      split(line, tokens);
      if (!tokens.empty()) {
        ++recordLinesRead_;
        return true;
      }
    }
    return false;
  }

  /// Current line; at the end of the text the last line (line 1 for an empty text), so that
  /// "file ends ..." messages still carry a line number.
  [[nodiscard]] std::size_t line() const { return std::max<std::size_t>(line_, 1); }
  /// Non-blank lines not read yet: an upper bound for the number of records still to come.
  /// (Saturating: a file that grew after it was counted must not wrap around.)
  [[nodiscard]] std::size_t remainingLines() const {
    return recordLinesRead_ < recordLines_ ? recordLines_ - recordLinesRead_ : 0;
  }
  [[nodiscard]] std::size_t remainingBytes() const {
    const std::size_t done = consumedBefore_ + pos_;
    return done < totalBytes_ ? totalBytes_ - done : 0;
  }
  [[noreturn]] void fail(const std::string& message) const {
    throw Error(ErrorCode::kParse, message, {source_, line()});
  }

 private:
  static constexpr std::size_t kChunk = std::size_t{1} << 20;

  /// The next line without its '\n' (the last one may lack it); false at the end.
  bool nextLine(std::string_view& line) {
    for (;;) {
      if (pos_ < view_.size()) {
        const std::size_t end = view_.find('\n', pos_);
        if (end != std::string_view::npos) {
          line = view_.substr(pos_, end - pos_);
          pos_ = end + 1;
          return true;
        }
        if (eof_) {
          line = view_.substr(pos_);
          pos_ = view_.size();
          return true;
        }
      } else if (eof_) {
        return false;
      }
      refill();
    }
  }

  /// Keeps the unfinished line at the front of the buffer and reads the next chunk after it;
  /// a line longer than the buffer doubles the buffer.
  void refill() {
    const std::size_t kept = view_.size() - pos_;
    if (kept > 0 && pos_ > 0) std::memmove(buffer_.data(), view_.data() + pos_, kept);
    consumedBefore_ += pos_;
    if (kept == buffer_.size()) buffer_.resize(2 * buffer_.size());
    in_->read(buffer_.data() + kept, static_cast<std::streamsize>(buffer_.size() - kept));
    if (in_->bad()) throw Error(ErrorCode::kIo, "read failed", {source_, 0});
    const auto got = static_cast<std::size_t>(in_->gcount());
    eof_ = in_->eof() || got == 0;
    view_ = std::string_view(buffer_.data(), kept + got);
    pos_ = 0;
  }

  static void split(std::string_view line, std::vector<std::string_view>& tokens) {
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && isSpace(line[i])) ++i;
      std::size_t j = i;
      while (j < line.size() && !isSpace(line[j])) ++j;
      if (j > i) tokens.push_back(line.substr(i, j - i));
      i = j;
    }
  }

  std::string_view view_;  ///< the text in memory, or the filled part of buffer_
  std::string source_;
  std::istream* in_ = nullptr;
  std::string buffer_;
  std::size_t pos_ = 0;             ///< in view_
  std::size_t consumedBefore_ = 0;  ///< bytes of the text before view_
  std::size_t totalBytes_ = 0;
  std::size_t line_ = 0;
  std::size_t recordLines_ = 0;
  std::size_t recordLinesRead_ = 0;
  bool eof_ = true;  ///< nothing left to read after view_
};

/// Whether q can be mirrored as a finite double (SeamlessMap::paramsD, vertex positions).
bool fitsDouble(const core::Rational& q) {
  // A numerator below 2^960 (15 limbs) over a denominator >= 1 is far below DBL_MAX ~ 2^1024:
  // decided without building |q| (an allocation per parameter).
  if (mpz_size(q.get_num_mpz_t()) * GMP_NUMB_BITS <= 960) return true;
  static const core::Rational kMax(std::numeric_limits<double>::max());
  return abs(q) <= kMax;
}

/// Whether the token is a plain decimal `[-]digits[.digits]` of at most 40 digits: valid under the
/// exact grammar and always finite, so std::from_chars alone gives its correctly rounded double.
bool isShortPlainDecimal(std::string_view token) {
  std::size_t i = token.empty() || token.front() != '-' ? 0 : 1;
  std::size_t digits = 0;
  bool point = false;
  for (; i < token.size(); ++i) {
    const char c = token[i];
    if (c >= '0' && c <= '9') {
      ++digits;
    } else if (c == '.' && !point) {
      point = true;
    } else {
      return false;
    }
  }
  return digits > 0 && digits <= 40;
}

/// A parameter token ±n/d (or ±n) read on machine words, in lowest terms:
/// ±mag / (2^shift · odd) as mesh::ParamStore packs it.
struct PackedToken {
  bool negative = false;
  core::WideU128 mag = 0;
  int shift = 0;
  std::uint64_t odd = 1;
};

/// Up to 38 digits (10^38 < 2^127) as an integer; false for no digits or more than 38.
bool digits128(std::string_view s, std::size_t& pos, core::WideU128& out) {
  const std::size_t start = pos;
  std::uint64_t head = 0;  // the first 19 digits in one word: cheaper than 128-bit steps
  while (pos < s.size() && pos - start < 19 && s[pos] >= '0' && s[pos] <= '9')
    head = head * 10 + static_cast<std::uint64_t>(s[pos++] - '0');
  core::WideU128 v = head;
  while (pos < s.size() && s[pos] >= '0' && s[pos] <= '9') {
    if (pos - start == 38) return false;
    v = v * 10 + static_cast<unsigned>(s[pos++] - '0');
  }
  out = v;
  return pos > start;
}

int trailingZeros128(core::WideU128 x) {  // x != 0
  const auto lo = static_cast<std::uint64_t>(x);
  return lo != 0 ? __builtin_ctzll(lo) : 64 + __builtin_ctzll(static_cast<std::uint64_t>(x >> 64));
}

/// The exact `[+-]digits[/digits]` syntax with at most 38 digits per integer, a non-zero
/// denominator and an odd part of the reduced denominator below 2^64: the parameters of
/// every sample. False for anything else (decimals, errors, larger numbers), which
/// core::parseRational then reads or refuses with its message; equal results either way.
bool parsePackedToken(std::string_view s, PackedToken& out) {
  std::size_t pos = 0;
  bool negative = false;
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) {
    negative = s[0] == '-';
    pos = 1;
  }
  core::WideU128 num = 0, den = 1;
  if (!digits128(s, pos, num)) return false;
  if (pos < s.size()) {
    if (s[pos] != '/') return false;
    ++pos;
    if (!digits128(s, pos, den) || pos != s.size() || den == 0) return false;
  }
  if (num == 0) {
    out = PackedToken{};
    return true;
  }
  const int twos = std::min(trailingZeros128(num), trailingZeros128(den));
  num >>= twos;
  den >>= twos;
  const int shift = trailingZeros128(den);
  const core::WideU128 oddPart = den >> shift;
  if ((oddPart >> 64) != 0) return false;
  auto odd = static_cast<std::uint64_t>(oddPart);
  // gcd(n, 2^s · o) = gcd(n, o) now that n is odd or s = 0; gcd(n, o) = gcd(n mod o, o).
  if (odd != 1) {
    const std::uint64_t g = std::gcd(static_cast<std::uint64_t>(num % odd), odd);
    if (g != 1) {
      num /= g;
      odd /= g;
    }
  }
  out.negative = negative;
  out.mag = num;
  out.shift = shift;
  out.odd = odd;
  return true;
}

/// A `[+-]digits[/digits]` token past the packed form, read on words in lowest terms:
/// ±num / (2^shift · odd), as mesh::ParamStore keeps it in its pool.
struct WideToken {
  bool negative = false;
  core::WideInt num, odd;
  std::uint64_t shift = 0;
};

/// At most this many digits per integer: 10^288 < 2^957, so the value is inside the double
/// range (the map's double mirror) and 15 words.
constexpr std::size_t kMaxWideDigits = 288;

/// The exact syntax with up to kMaxWideDigits digits per integer and a non-zero numerator and
/// denominator; lowest terms are checked by core::CoprimeTest (word gcds over the factors of
/// the odd part among `candidates`, else GMP). False for anything else (also a token not in
/// lowest terms), which core::parseRational then reads: equal results either way.
bool parseWideToken(std::string_view s, WideToken& out, core::CoprimeTest& coprime,
                    std::span<const std::uint64_t> candidates) {
  std::size_t pos = 0;
  out.negative = false;
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) {
    out.negative = s[0] == '-';
    pos = 1;
  }
  const std::size_t slash = s.find('/', pos);
  const std::string_view numDigits =
      s.substr(pos, slash == std::string_view::npos ? s.npos : slash - pos);
  const std::string_view denDigits = slash == std::string_view::npos ? "1" : s.substr(slash + 1);
  if (numDigits.size() > kMaxWideDigits || denDigits.size() > kMaxWideDigits) return false;
  core::WideInt& num = out.num;
  core::WideInt& den = out.odd;
  if (!num.setDecimal(numDigits) || !den.setDecimal(denDigits) || num.isZero() || den.isZero())
    return false;
  const int twos = std::min(num.trailingZeros(), den.trailingZeros());
  shiftRight(num, twos, num);
  shiftRight(den, twos, den);
  const int shift = den.trailingZeros();
  shiftRight(den, shift, den);  // now the odd part
  out.shift = static_cast<std::uint64_t>(shift);
  return coprime.coprime(num, den, candidates);
}

std::string quoted(std::string_view token) {
  constexpr std::size_t kMax = 40;
  std::string s(token.substr(0, kMax));
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?';
  if (token.size() > kMax) s += "...";
  return "'" + s + "'";
}

class Parser {
 public:
  Parser(std::string_view text, std::string_view source) : in_(text, std::string(source)) {
    raw_.source = std::string(source);
  }
  Parser(std::istream& in, std::size_t bytes, std::size_t recordLines, std::string_view source)
      : in_(in, bytes, recordLines, std::string(source)) {
    raw_.source = std::string(source);
  }

  RawHexex run() {
    const std::size_t nVertices = readCount("vertex count", kMaxVertices);
    reserveRecords(raw_.vertices, nVertices, 3);
    for (std::size_t i = 0; i < nVertices; ++i) readVertex(i, nVertices);

    const std::size_t nTets = readCount("tet count", kMaxTets);
    raw_.tetCountLine = in_.line();
    reserveRecords(raw_.tets, nTets, 16);
    reserveRecords(raw_.params, nTets, 16);
    for (std::size_t i = 0; i < nTets; ++i) readTet(i, nTets);

    // Sections after the tets are optional, but a started section must be complete.
    if (!in_.next(tokens_)) return std::move(raw_);
    raw_.hasWallSection = true;
    const std::size_t nWalls = countFromTokens("wall facet count", kNoLimit);
    reserveRecords(raw_.walls, nWalls, 3);
    for (std::size_t i = 0; i < nWalls; ++i) readWall(i, nWalls);

    if (!in_.next(tokens_)) return std::move(raw_);
    raw_.hasFeatureSection = true;
    if (tokens_.size() != 3) {
      in_.fail("expected 3 feature counts (vertices edges faces), found " +
               std::to_string(tokens_.size()) + " values");
    }
    std::array<std::size_t, 3> counts{};
    for (std::size_t k = 0; k < 3; ++k) counts[k] = parseCount(tokens_[k], "feature count");
    // Compared one by one: the plain sum of three 64-bit counts can wrap around.
    const std::size_t left = in_.remainingLines();
    if (counts[0] > left || counts[1] > left - counts[0] ||
        counts[2] > left - counts[0] - counts[1]) {
      in_.fail("feature counts " + std::to_string(counts[0]) + " " + std::to_string(counts[1]) +
               " " + std::to_string(counts[2]) + " exceed the " + std::to_string(left) +
               " non-blank lines left in the file (truncated?)");
    }
    readFeatures(raw_.featureVertices, counts[0], "feature vertex");
    readFeatures(raw_.featureEdges, counts[1], "feature edge");
    readFeatures(raw_.featureFaces, counts[2], "feature face");

    if (in_.next(tokens_)) {
      in_.fail("unexpected content after the feature section: " + quoted(tokens_[0]));
    }
    return std::move(raw_);
  }

 private:
  static constexpr std::uint64_t kNoLimit = std::numeric_limits<std::uint64_t>::max();

  std::size_t readCount(const char* what, std::uint64_t maxCount) {
    if (!in_.next(tokens_)) in_.fail(std::string("file ends before the ") + what);
    return countFromTokens(what, maxCount);
  }

  std::size_t countFromTokens(const char* what, std::uint64_t maxCount) {
    if (tokens_.size() != 1) {
      in_.fail(std::string("expected a single ") + what + ", found " +
               std::to_string(tokens_.size()) + " values");
    }
    const std::size_t n = parseCount(tokens_[0], what);
    if (n > maxCount) {
      in_.fail(std::string(what) + " " + std::to_string(n) + " exceeds the supported maximum " +
               std::to_string(maxCount));
    }
    // Checked here, at the count, so that a truncated file is caught before any allocation.
    if (n > in_.remainingLines()) {
      in_.fail(std::string(what) + " " + std::to_string(n) + " exceeds the " +
               std::to_string(in_.remainingLines()) +
               " non-blank lines left in the file (truncated?)");
    }
    return n;
  }

  /// Reserves for n records of `tokens` tokens each, but never more than the rest of the text
  /// can hold (a record needs at least 2·tokens bytes, separators and newline included): a count
  /// that lines of junk make plausible must not cost more memory than the junk itself.
  template <class Container>
  void reserveRecords(Container& v, std::size_t n, std::size_t tokens) {
    v.reserve(std::min(n, (in_.remainingBytes() + 1) / (2 * tokens)));
  }

  /// `what` names the number in messages (a string is built only for one: "tet vertex index"
  /// is too long for the short-string buffer, an allocation per index read).
  std::uint64_t parseUnsigned(std::string_view token, std::string_view what) {
    std::uint64_t n = 0;
    const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), n);
    if (ec == std::errc() && ptr == token.data() + token.size()) return n;
    if (ec == std::errc::result_out_of_range)
      in_.fail(std::string(what) + " is too large: " + quoted(token));
    in_.fail(std::string(what) + " is not a non-negative integer: " + quoted(token));
  }

  std::size_t parseCount(std::string_view token, const char* what) {
    return static_cast<std::size_t>(parseUnsigned(token, what));
  }

  std::uint64_t parseIndex(std::string_view token, const char* what) {
    return parseUnsigned(token, what);
  }

  double parseDouble(std::string_view token, const char* what) {
    if (isShortPlainDecimal(token)) {
      double d = 0;
      const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), d);
      if (ec == std::errc() && ptr == token.data() + token.size()) return d;
    }
    // Validate with the exact grammar first (from_chars accepts "inf", "nan", hex floats).
    core::RationalParseError err{};
    const std::optional<core::Rational> q = core::parseRational(token, &err);
    if (!q) {
      in_.fail(std::string(what) + ": " + std::string(core::describe(err)) + ": " + quoted(token));
    }
    // Checked on the exact value: a fraction such as 10^400/1 converts to infinity.
    if (!fitsDouble(*q))
      in_.fail(std::string(what) + " is out of the double range: " + quoted(token));
    if (token.find('/') == std::string_view::npos) {
      // from_chars rounds a decimal correctly (get_d truncates) but rejects a leading '+'.
      const std::string_view number = token.front() == '+' ? token.substr(1) : token;
      double d = 0;
      const auto [ptr, ec] = std::from_chars(number.data(), number.data() + number.size(), d);
      if (ec == std::errc() && ptr == number.data() + number.size()) return d;
    }
    // Fractions, and decimals so close to zero that from_chars reports an underflow.
    return q->get_d();
  }

  void expectTokens(std::size_t expected, const std::string& what, std::size_t i, std::size_t n) {
    if (tokens_.size() != expected) {
      in_.fail(what + " " + std::to_string(i) + " of " + std::to_string(n) + ": expected " +
               std::to_string(expected) + " values, found " + std::to_string(tokens_.size()));
    }
  }

  void nextRecord(const std::string& what, std::size_t i, std::size_t n) {
    if (!in_.next(tokens_)) {
      in_.fail("file ends after " + std::to_string(i) + " of " + std::to_string(n) + " " + what +
               " records (truncated?)");
    }
  }

  void readVertex(std::size_t i, std::size_t n) {
    nextRecord("vertex", i, n);
    expectTokens(3, "vertex", i, n);
    RawVertex v{{}, in_.line()};
    for (int k = 0; k < 3; ++k) v.position[k] = parseDouble(tokens_[k], "vertex coordinate");
    raw_.vertices.push_back(v);
  }

  void readTet(std::size_t i, std::size_t n) {
    nextRecord("tet", i, n);
    expectTokens(16, "tet", i, n);
    RawTet t{};
    t.line = in_.line();
    for (int k = 0; k < 4; ++k) t.vertices[k] = parseIndex(tokens_[k], "tet vertex index");
    // Packed as read: fractions and integers of up to 38 digits straight into the store's
    // words, wider ones (midpoints over two or more charts) into its pool on words; anything
    // else through an exact rational (mesh::ParamStore).
    const core::TetId id = core::TetId::fromIndex(raw_.params.size());
    raw_.params.resize(raw_.params.size() + 1);
    for (std::size_t v = 0; v < mesh::ParamStore::kValuesPerTet; ++v) {
      const std::string_view token = tokens_[4 + v];
      PackedToken p;
      if (parsePackedToken(token, p)) {
        raw_.params.setPacked(id, v, p.negative, p.mag, p.shift, p.odd);
        continue;
      }
      if (parseWideToken(token, wide_, coprime_, raw_.params.oddFactors())) {
        raw_.params.setWide(id, v, wide_.negative, wide_.num.words(), wide_.shift,
                            wide_.odd.words());
        continue;
      }
      core::RationalParseError err{};
      std::optional<core::Rational> q = core::parseRational(token, &err);
      if (!q) {
        in_.fail("tet " + std::to_string(i) + " parameter: " + std::string(core::describe(err)) +
                 ": " + quoted(token));
      }
      // The map keeps a double mirror of every parameter (SeamlessMap::paramsD).
      if (!fitsDouble(*q)) {
        in_.fail("tet " + std::to_string(i) +
                 " parameter is out of the double range: " + quoted(token));
      }
      if (!core::isIntegerOrFractionSyntax(token)) raw_.exactSyntax = false;
      raw_.params.set(id, static_cast<int>(v / 3), static_cast<int>(v % 3), *q);
    }
    raw_.tets.push_back(t);
  }

  void readWall(std::size_t i, std::size_t n) {
    nextRecord("wall facet", i, n);
    if (tokens_.size() != 3 && tokens_.size() != 4) {
      in_.fail("wall facet " + std::to_string(i) + " of " + std::to_string(n) +
               ": expected 3 vertex indices and an optional distance, found " +
               std::to_string(tokens_.size()) + " values");
    }
    RawWall w{{}, in_.line()};
    for (int k = 0; k < 3; ++k) w.vertices[k] = parseIndex(tokens_[k], "wall vertex index");
    if (tokens_.size() == 4) parseDouble(tokens_[3], "wall distance");
    raw_.walls.push_back(w);
  }

  template <std::size_t N>
  void readFeatures(std::vector<RawFeature<N>>& out, std::size_t n, const char* what) {
    reserveRecords(out, n, N);
    // "feature vertex index", "feature edge vertex index", "feature face vertex index".
    const std::string indexName = std::string(what) + (N == 1 ? " index" : " vertex index");
    for (std::size_t i = 0; i < n; ++i) {
      nextRecord(what, i, n);
      expectTokens(N, what, i, n);
      RawFeature<N> f{{}, in_.line()};
      for (std::size_t k = 0; k < N; ++k) f.vertices[k] = parseIndex(tokens_[k], indexName.c_str());
      out.push_back(f);
    }
  }

  LineReader in_;
  RawHexex raw_;
  std::vector<std::string_view> tokens_;
  WideToken wide_;  ///< scratch for parseWideToken (two 2 KiB integers)
  core::CoprimeTest coprime_;
};

}  // namespace

RawHexex parseRaw(std::string_view text, std::string_view sourceName) {
  return Parser(text, sourceName).run();
}

RawHexex parseRaw(std::istream& in, std::string_view sourceName) {
  const std::string name(sourceName);
  // First pass: the size and the non-blank lines, which bound every count before it is
  // allocated for (as for text in memory); then the parse from the start.
  RecordLineCounter counter;
  std::size_t bytes = 0;
  std::string chunk(std::size_t{1} << 20, '\0');
  while (in) {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    const auto got = static_cast<std::size_t>(in.gcount());
    counter.feed(std::string_view(chunk.data(), got));
    bytes += got;
  }
  if (in.bad()) throw Error(ErrorCode::kIo, "read failed", {name, 0});
  std::string().swap(chunk);
  in.clear();
  in.seekg(0, std::ios::beg);
  if (!in) throw Error(ErrorCode::kIo, "cannot rewind the file", {name, 0});
  return Parser(in, bytes, counter.lines(), sourceName).run();
}

void ProblemList::add(std::size_t line, std::string message) {
  if (count_ == 0) {
    firstLine_ = line;
    firstMessage_ = message;
  }
  ++count_;
  if (listed_.size() < maxListed_) {
    listed_.push_back(line > 0 ? "line " + std::to_string(line) + ": " + message : message);
  }
}

void ProblemList::throwIfAny() const {
  if (count_ == 0) return;
  if (count_ == 1) throw core::Error(code_, firstMessage_, {source_, firstLine_});
  std::string message =
      std::to_string(count_) + " problems, first at line " + std::to_string(firstLine_) + ":";
  for (const std::string& s : listed_) message += "\n  " + s;
  if (count_ > listed_.size()) {
    message += "\n  ... and " + std::to_string(count_ - listed_.size()) + " more";
  }
  throw core::Error(code_, message, {source_, firstLine_});
}

}  // namespace flexhex::io::detail

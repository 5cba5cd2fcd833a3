// The .hexex parser reads `n/d` and integer parameter tokens of up to 38 digits straight into
// the packed store (#12); every other spelling goes through core::parseRational. Both must give
// the same exact values in the same packed form: checked here on spellings at the limits of the
// fast path (38 / 39 digits, non-lowest terms, odd parts of the denominator just below and
// above 2^64, signs, zero), against a store filled from the rationals themselves.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "flexhex/core/error.hpp"
#include "flexhex/core/rational.hpp"
#include "flexhex/io/hexex_reader.hpp"
#include "flexhex/mesh/param_store.hpp"
#include "flexhex/mesh/seamless_map.hpp"

#include "exact_test_support.hpp"

namespace {

using flexhex::core::Rational;
using flexhex::core::TetId;
using flexhex::mesh::ParamStore;
using flexhex::mesh::TetParams;

using exact_test::q;

/// `num/den` times k/k (not in lowest terms unless k = 1).
std::string spelled(const Rational& v, const mpz_class& k) {
  const mpz_class n = v.get_num() * k, d = v.get_den() * k;
  return d == 1 && k == 1 ? n.get_str() : n.get_str() + "/" + d.get_str();
}

TEST(HexexPackedTokens, SameValuesAsTheRationalParser) {
  const mpz_class one(1);
  // Translations of a unit tet along x: each becomes every corner's x offset.
  const std::vector<Rational> offsets{
      0,
      q(-3, 1),
      q(mpz_class("12345678901234567890123456789012345678"), 1),  // 38 digits
      q(mpz_class("99999999999999999999999999999999999999"), (one << 40) * 3),
      q(-1, (one << 64) - 1),  // odd part 2^64 − 1: the largest packed
      q(1, (one << 64) + 1),   // odd part above 2^64: a fallback value either way
      q(mpz_class("7647360116092199392779216619"), mpz_class("585281433398807073422049280")),
      q(5, one << 120),
  };
  const std::vector<mpz_class> factors{1, 2, 3, mpz_class(96), mpz_class(1000003) * (one << 30)};
  int cases = 0;
  for (const Rational& t : offsets) {
    for (const mpz_class& k : factors) {
      TetParams p;
      p[0] = {t, 0, 0};
      p[1] = {t + 1, 0, 0};
      p[2] = {t, 1, 0};
      p[3] = {t, 0, 1};
      std::string text = "4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n1\n0 1 2 3";
      for (const auto& corner : p) {
        for (int a = 0; a < 3; ++a) {
          std::string token = spelled(corner[a], k);
          if (a == 1 && k == 2) token = "+" + token;  // a plus sign (both parsers accept it)
          if (corner[a] == 0 && k == 3) token = "-0";
          text += " " + token;
        }
      }
      text += "\n";
      const flexhex::mesh::SeamlessMap map = flexhex::io::parseHexex(text, "tokens.hexex");
      ParamStore expected;
      expected.push_back(p);
      EXPECT_TRUE(map.params == expected) << text;
      EXPECT_EQ(map.params[TetId(0)], p) << text;
      EXPECT_EQ(map.params.fallbackCount(), expected.fallbackCount()) << text;
      EXPECT_TRUE(map.exactSyntax);
      ++cases;
    }
  }
  EXPECT_EQ(cases, 40);
}

TEST(HexexPackedTokens, RefusedTokensKeepTheirMessages) {
  const std::string head = "4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n1\n0 1 2 3 0 0 0 1 0 0 0 1 0 0 0 ";
  for (const auto& [token, message] :
       std::vector<std::pair<std::string, std::string>>{{"1/0", "zero denominator"},
                                                        {"1/", "not a number"},
                                                        {"/3", "not a number"},
                                                        {"--1", "not a number"},
                                                        {"1/2/3", "not a number"}}) {
    try {
      flexhex::io::parseHexex(head + token + "\n", "bad.hexex");
      ADD_FAILURE() << token << " was accepted";
    } catch (const flexhex::core::Error& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
}

}  // namespace

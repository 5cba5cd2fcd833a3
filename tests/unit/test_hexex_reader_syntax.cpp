// The .hexex reader against malformed text: truncation, bad counts, bad numbers, non-text.
#include "hexex_reader_test_support.hpp"

namespace {

using namespace hexex_test;

// ---- truncation ---------------------------------------------------------------------------

TEST(HexexReader, EmptyFile) {
  EXPECT_TRUE(parseFails("", 1, "file ends before the vertex count"));
  EXPECT_TRUE(parseFails("\n \r\n\t\n", 3, "file ends before the vertex count"));
}

// A count is checked against the non-blank lines left as soon as it is read, so truncation is
// reported at the count of the section that was cut.
TEST(HexexReader, TruncatedInVertices) {
  EXPECT_TRUE(parseFails(firstLines(cube(), 5), 1,
                         "vertex count 8 exceeds the 4 non-blank lines left in the file "
                         "(truncated?)"));
}

TEST(HexexReader, TruncatedBeforeTetCount) {
  EXPECT_TRUE(parseFails(firstLines(cube(), 9), 9, "file ends before the tet count"));
}

TEST(HexexReader, TruncatedInTets) {
  const HexexText h = cube();
  EXPECT_TRUE(parseFails(firstLines(h, h.tetLine(1)), h.tetCountLine(),
                         "tet count 5 exceeds the 2 non-blank lines left"));
}

TEST(HexexReader, TruncatedNumber) {
  std::string text = cube(Syntax::kFraction).str();
  text.resize(text.size() - 2);  // "... 0/3\n" loses "3\n": the file ends in "0/"
  EXPECT_TRUE(parseFails(text, 15, "tet 4 parameter: not a number: '0/'"));
}

TEST(HexexReader, TruncatedInsideALine) {
  const HexexText h = cube();
  std::string text = firstLines(h, h.tetLine(4) + 1);
  text.resize(text.size() - 12);  // cut the last tet line in the middle of its parameters
  EXPECT_TRUE(parseFails(text, h.tetLine(4), "tet 4 of 5: expected 16 values"));
}

TEST(HexexReader, TruncatedInWalls) {
  const HexexText h = cubeWithWallsAndFeatures();
  EXPECT_TRUE(parseFails(firstLines(h, h.wallLine(1)), h.wallCountLine(),
                         "wall facet count 4 exceeds the 2 non-blank lines left"));
}

TEST(HexexReader, TruncatedInFeatures) {
  const HexexText h = cubeWithWallsAndFeatures();
  // 7 feature records announced, 4 lines left: caught at the count line.
  EXPECT_TRUE(parseFails(firstLines(h, h.featureLine(3)), h.featureCountLine(),
                         "feature counts 2 3 2 exceed the 4 non-blank lines left"));
}

// ---- bad counts -----------------------------------------------------------------------------

TEST(HexexReader, CountNotANumber) {
  HexexText h = cube();
  std::vector<std::string> l = h.lines();
  l[0] = "eight";
  EXPECT_TRUE(parseFails(HexexText::join(l), 1, "vertex count is not a non-negative integer"));
  l[0] = "-8";
  EXPECT_TRUE(parseFails(HexexText::join(l), 1, "vertex count is not a non-negative integer"));
  l[0] = "8.0";
  EXPECT_TRUE(parseFails(HexexText::join(l), 1, "'8.0'"));
  l[0] = "+8";
  EXPECT_TRUE(parseFails(HexexText::join(l), 1, "not a non-negative integer"));
  l[0] = "8 5";
  EXPECT_TRUE(parseFails(HexexText::join(l), 1, "expected a single vertex count, found 2 values"));
  l = h.lines();
  l[h.tetCountLine() - 1] = "5x";
  EXPECT_TRUE(parseFails(HexexText::join(l), h.tetCountLine(), "tet count is not"));
}

TEST(HexexReader, HugeCountsRejectedBeforeAllocating) {
  // A count that does not fit in 64 bits, and one that does but exceeds the lines left: both
  // fail at the count line, before any reservation (10^18 records would need exabytes).
  std::vector<std::string> l = cube().lines();
  l[0] = "99999999999999999999999999";
  EXPECT_TRUE(parseFails(HexexText::join(l), 1, "vertex count is too large"));
  l[0] = "1000000000000000000";
  EXPECT_TRUE(parseFails(HexexText::join(l), 1,
                         "vertex count 1000000000000000000 exceeds the supported maximum"));
  l[0] = "20";
  EXPECT_TRUE(parseFails(HexexText::join(l), 1, "vertex count 20 exceeds the 14 non-blank lines"));
  l = cube().lines();
  l[9] = "18446744073709551615";
  EXPECT_TRUE(parseFails(HexexText::join(l), 10, "tet count 18446744073709551615 exceeds"));
  EXPECT_TRUE(parseFails(cube().str() + "1000000000000000000\n", 16,
                         "wall facet count 1000000000000000000 exceeds the 0 non-blank lines"));
  EXPECT_TRUE(parseFails(cube().str() + "0\n1000000000000000000 0 0\n", 17,
                         "feature counts 1000000000000000000 0 0 exceed the 0"));
}

TEST(HexexReader, CountsAboveIdRangeRejected) {
  // Ids and the tet mesh's adjacency offsets are 32-bit: larger meshes cannot be represented.
  EXPECT_TRUE(parseFails("0\n268435457\n", 2,
                         "tet count 268435457 exceeds the supported maximum 268435456"));
  EXPECT_TRUE(parseFails("2147483649\n", 1,
                         "vertex count 2147483649 exceeds the supported maximum 2147483648"));
}

TEST(HexexReader, FeatureCountsThatWrapAround) {
  // 1 + (2^64 − 1) + 1 wraps to 1 in 64 bits; this used to pass the check and then reserve
  // 2^64 − 1 entries (std::length_error, not core::Error).
  HexexText h = cubeWithWallsAndFeatures();
  std::vector<std::string> l = h.lines();
  l[h.featureCountLine() - 1] = "1 18446744073709551615 1";
  EXPECT_TRUE(parseFails(HexexText::join(l), h.featureCountLine(), "feature counts 1 "));
  l[h.featureCountLine() - 1] = "9223372036854775808 9223372036854775808 2";
  EXPECT_TRUE(parseFails(HexexText::join(l), h.featureCountLine(), "exceed"));
  l[h.featureCountLine() - 1] = "2 3";
  EXPECT_TRUE(parseFails(HexexText::join(l), h.featureCountLine(), "expected 3 feature counts"));
  l[h.featureCountLine() - 1] = "2 3 -2";
  EXPECT_TRUE(parseFails(HexexText::join(l), h.featureCountLine(), "feature count is not"));
}

TEST(HexexReader, CountSmallerThanRecords) {
  std::vector<std::string> l = cube().lines();
  l[0] = "7";  // the 8th vertex is then read as the tet count
  EXPECT_TRUE(parseFails(HexexText::join(l), 9, "expected a single tet count, found 3 values"));
  l = cube().lines();
  l[9] = "4";  // the 5th tet is then read as the wall count
  EXPECT_TRUE(parseFails(HexexText::join(l), 15, "expected a single wall facet count"));
}

TEST(HexexReader, CountLargerThanRecords) {
  std::vector<std::string> l = cube().lines();
  l[0] = "9";  // the tet count line is then read as the 9th vertex
  EXPECT_TRUE(parseFails(HexexText::join(l), 10, "vertex 8 of 9: expected 3 values, found 1"));
}

// ---- bad numbers --------------------------------------------------------------------------

TEST(HexexReader, NonNumbers) {
  HexexText h = cube();
  h.vertices[1] = "0.0 abc 1.0";
  EXPECT_TRUE(parseFails(h.str(), 3, "vertex coordinate: not a number: 'abc'"));
  for (const char* bad : {"inf", "nan", "-inf", "0x1p3", "1,5", "1..2", "1e", "--1", "1/2/3",
                          "1.5/2", "/2", "1/", "e3", "."}) {
    HexexText t = cube();
    t.tets[3] = "1 4 7 5 0 0 1 1 0 0 1 1 1 " + std::string(bad) + " 0 1";
    EXPECT_TRUE(parseFails(t.str(), t.tetLine(3), "tet 3 parameter: not a number")) << bad;
    t = cube();
    t.vertices[2] = std::string("0 ") + bad + " 0";
    EXPECT_TRUE(parseFails(t.str(), t.vertexLine(2), "vertex coordinate")) << bad;
  }
}

TEST(HexexReader, ZeroDenominator) {
  HexexText h = cube();
  h.tets[1] = "4 7 2 1 1 0 0 1 1 1 0 1 0 0 0 1/0";
  EXPECT_TRUE(parseFails(h.str(), h.tetLine(1), "tet 1 parameter: zero denominator: '1/0'"));
  h = cube();
  h.tets[1] = "4 7 2 1 1 0 0 1 1 1 0 0/0 0 0 0 1";
  EXPECT_TRUE(parseFails(h.str(), h.tetLine(1), "zero denominator"));
  h = cube();
  h.vertices[3] = "0 1 -1/000";
  EXPECT_TRUE(parseFails(h.str(), h.vertexLine(3), "vertex coordinate: zero denominator"));
  HexexText w = cubeWithWallsAndFeatures();
  w.wallLines[0] = "0 4 2 3/0";
  EXPECT_TRUE(parseFails(w.str(), w.wallLine(0), "wall distance: zero denominator"));
}

TEST(HexexReader, HugeExponents) {
  HexexText h = cube();
  h.tets[4] = "4 2 7 6 1 0 0 0 1 0 1 1 1 1 1 1e5000";
  EXPECT_TRUE(parseFails(h.str(), h.tetLine(4), "decimal exponent too large"));
  h.tets[4] = "4 2 7 6 1 0 0 0 1 0 1 1 1 1 1 1e-99999999999999999999";
  EXPECT_TRUE(parseFails(h.str(), h.tetLine(4), "decimal exponent too large"));
  h = cube();
  h.vertices[0] = "0 0 1e400";  // exact-grammar OK, but no double can hold it
  EXPECT_TRUE(parseFails(h.str(), 2, "vertex coordinate is out of the double range: '1e400'"));
}

TEST(HexexReader, HugeNumbers) {
  // A fraction coordinate with a 400-digit numerator used to become +inf silently.
  HexexText h = cube();
  h.vertices[0] = "0 0 1" + std::string(400, '0') + "/1";
  EXPECT_TRUE(parseFails(h.str(), 2, "vertex coordinate is out of the double range"));
  // Parameters too: the map mirrors them as doubles.
  h = cube();
  h.tets[0] = "0 4 2 1 0 0 0 1e309 0 0 0 1 0 0 0 1";
  EXPECT_TRUE(parseFails(h.str(), h.tetLine(0), "tet 0 parameter is out of the double range"));
  h.tets[0] = "0 4 2 1 0 0 0 -" + std::string(310, '7') + " 0 0 0 1 0 0 0 1";
  EXPECT_TRUE(parseFails(h.str(), h.tetLine(0), "out of the double range"));
  h.tets[0] = "0 4 2 1 0 0 0 " + std::string(310, '7') + "/" + std::string(300, '3') +
              " 0 0 0 1 0 0 0 1";  // huge digits, moderate value: fine
  EXPECT_NO_THROW(io::parseHexex(h.str(), kName));
  // Indices beyond 64 bits.
  h = cube();
  h.tets[0] = "0 4 2 99999999999999999999 0 0 0 1 0 0 0 1 0 0 0 1";
  EXPECT_TRUE(parseFails(h.str(), h.tetLine(0), "tet vertex index is too large"));
}

TEST(HexexReader, VeryLongTokens) {
  HexexText h = cube();
  h.tets[2] = "1 7 2 3 0 0 1 1 1 1 0 1 0 0 1 " + std::string(5000, '1');
  EXPECT_TRUE(parseFails(h.str(), h.tetLine(2), "number has too many digits"));
  h.tets[2] = "1 7 2 3 0 0 1 1 1 1 0 1 0 0 1 1/" + std::string(5000, '1');
  EXPECT_TRUE(parseFails(h.str(), h.tetLine(2), "number has too many digits"));
  h.tets[2] = "1 7 2 3 0 0 1 1 1 1 0 1 0 0 1 0." + std::string(5000, '1');
  EXPECT_TRUE(parseFails(h.str(), h.tetLine(2), "number has too many digits"));
  // A megabyte of junk in one token: the message quotes a short prefix only.
  h.tets[2] = "1 7 2 3 0 0 1 1 1 1 0 1 0 0 1 " + std::string(1 << 20, 'z');
  EXPECT_TRUE(parseFails(h.str(), h.tetLine(2), "'zzzzzzzzzz"));
  h = cube();
  h.vertices[0] = std::string(1 << 20, '5') + " 0 0";
  EXPECT_TRUE(parseFails(h.str(), 2, "too many digits"));
}

TEST(HexexReader, BadIndices) {
  HexexText h = cube();
  h.tets[0] = "0 4 2 1.0 0 0 0 1 0 0 0 1 0 0 0 1";
  EXPECT_TRUE(parseFails(h.str(), h.tetLine(0), "tet vertex index is not a non-negative integer"));
  h.tets[0] = "0 4 -2 1 0 0 0 1 0 0 0 1 0 0 0 1";
  EXPECT_TRUE(parseFails(h.str(), h.tetLine(0), "'-2'"));
  HexexText w = cubeWithWallsAndFeatures();
  w.wallLines[1] = "0 2 one 0";
  EXPECT_TRUE(parseFails(w.str(), w.wallLine(1), "wall vertex index is not"));
  w = cubeWithWallsAndFeatures();
  w.featureEdges[0] = "0 4x";
  EXPECT_TRUE(parseFails(w.str(), w.featureLine(2), "feature edge vertex index is not"));
}

TEST(HexexReader, WrongNumberOfValues) {
  HexexText h = cube();
  h.vertices[4] = "1 0 0 0";
  EXPECT_TRUE(parseFails(h.str(), 6, "vertex 4 of 8: expected 3 values, found 4"));
  h = cube();
  h.tets[1] += " 0";
  EXPECT_TRUE(parseFails(h.str(), h.tetLine(1), "tet 1 of 5: expected 16 values, found 17"));
  HexexText w = cubeWithWallsAndFeatures();
  w.wallLines[2] = "0 4 1 0 7";
  EXPECT_TRUE(parseFails(w.str(), w.wallLine(2), "expected 3 vertex indices and an optional"));
  w.wallLines[2] = "0 4";
  EXPECT_TRUE(parseFails(w.str(), w.wallLine(2), "found 2 values"));
  w = cubeWithWallsAndFeatures();
  w.featureFaces[1] = "0 2 1 3";
  EXPECT_TRUE(parseFails(w.str(), w.featureLine(6), "feature face 1 of 2: expected 3 values"));
}

// ---- bytes that are not text --------------------------------------------------------------

TEST(HexexReader, NulBytes) {
  std::string text = cube().str();
  text[text.find("1.0")] = '\0';
  EXPECT_TRUE(parseFails(text, 3, "NUL byte"));
  EXPECT_TRUE(parseFails(std::string("8\0\n", 3), 1, "NUL byte"));
  std::string tail = cube().str() + std::string(1, '\0');
  EXPECT_TRUE(parseFails(tail, 16, "NUL byte"));
}

TEST(HexexReader, BinaryGarbage) {
  // Deterministic pseudo-random bytes (no '\n' in the first 64): one long line of junk.
  std::string junk;
  std::uint32_t x = 12345;
  for (int i = 0; i < 4096; ++i) {
    x = x * 1103515245u + 12345u;
    char c = static_cast<char>(x >> 24);
    if (i < 64 && c == '\n') c = 'x';
    junk += c;
  }
  try {
    io::parseHexex(junk, kName);
    ADD_FAILURE() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kParse);
    EXPECT_EQ(std::string(e.what()).rfind(std::string(kName) + ":1: ", 0), 0u) << e.what();
  }
  // Garbage right after a valid cube (NULs replaced: they have their own message), and
  // non-ASCII bytes in a token.
  std::replace(junk.begin(), junk.end(), '\0', '\x01');
  EXPECT_TRUE(parseFails(cube().str() + junk, 16, "wall facet count"));
  HexexText h = cube();
  h.vertices[0] = "0 \xc3\xa9\xff 0";
  EXPECT_TRUE(parseFails(h.str(), 2, "not a number: '\?\?\?'"));  // non-ASCII shown as '?'
}

TEST(HexexReader, ContentAfterTheLastSection) {
  const HexexText h = cubeWithWallsAndFeatures();
  const std::size_t end = h.featureLine(7);
  EXPECT_TRUE(parseFails(h.str() + "0\n", end, "unexpected content after the feature section"));
  EXPECT_TRUE(parseFails(h.str() + "\n\n0 4 2\n", end + 2, "unexpected content"));
  // After the tets of a plain file, anything must be a wall section.
  EXPECT_TRUE(parseFails(cube().str() + "hello world\n", 16, "expected a single wall facet count"));
  EXPECT_TRUE(parseFails(cube().str() + "walls\n", 16, "wall facet count is not"));
  // After the walls, anything must be the feature counts.
  HexexText w = h;
  w.features = false;
  EXPECT_TRUE(parseFails(w.str() + "3 4\n", w.featureCountLine(), "expected 3 feature counts"));
}

}  // namespace

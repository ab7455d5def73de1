// Unit tests of the `.npy` reader (npy_reader.h): versions 1.0/2.0/3.0, float64 and float32 in
// both byte orders, C and Fortran order, and an error naming what is wrong for a bad magic or
// version, a header that is not a dict, a missing, repeated or unknown key, a wrong dtype, a
// 1-D or 3-D shape, a wrong width, data cut short or left over, a huge shape (refused before
// allocating) and NaN/infinite values (by row and column).
#include "npy_reader.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "test_util.h"

namespace tltl {
namespace {

using ::tltl::testing::Compile;
using ::tltl::testing::Compiled;

// A model with the layout q[0], q[1], grip.
const Model& Layout() {
  static const Compiled c = Compile("state q[2], grip\nformula f = grip > 0");
  EXPECT_TRUE(c.ok) << c.Render();
  return c.model;
}

// A .npy file: the magic, version major.0, the header length and the dict padded with spaces
// and a newline to a multiple of 64 bytes (as numpy writes it), then `data`.
std::string Npy(const std::string& dict, const std::string& data, int major = 1) {
  std::string out = "\x93NUMPY";
  out += static_cast<char>(major);
  out += '\0';
  const std::size_t length_bytes = major == 1 ? 2 : 4;
  std::string header = dict;
  while ((out.size() + length_bytes + header.size() + 1) % 64 != 0) header += ' ';
  header += '\n';
  for (std::size_t i = 0; i < length_bytes; ++i) {
    out += static_cast<char>((header.size() >> (8 * i)) & 0xff);
  }
  return out + header + data;
}

std::string Dict(const std::string& descr, const std::string& shape, bool fortran = false) {
  return "{'descr': '" + descr + "', 'fortran_order': " + (fortran ? "True" : "False") +
         ", 'shape': " + shape + ", }";
}

template <typename T>
std::string Bytes(const std::vector<T>& values, bool big_endian = false) {
  std::string out;
  for (T v : values) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    if (big_endian) {
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    }
    out.append(b, sizeof(T));
  }
  return out;
}

struct Result {
  bool ok;
  Trajectory trajectory;
  std::string error;
};

Result Parse(const std::string& bytes) {
  Result r;
  r.ok = ParseNpy("t.npy", bytes, Layout(), r.trajectory, r.error);
  return r;
}

// Success when parsing fails with `t.npy: error: ` and an error that contains `phrase`.
::testing::AssertionResult FailsWith(const std::string& bytes, const std::string& phrase) {
  Result r = Parse(bytes);
  if (r.ok) return ::testing::AssertionFailure() << "parsed " << r.trajectory.rows << " rows";
  if (r.error.rfind("t.npy: error: ", 0) != 0 || r.error.find(phrase) == std::string::npos) {
    return ::testing::AssertionFailure() << "error `" << r.error << "` lacks `" << phrase << "`";
  }
  return ::testing::AssertionSuccess();
}

const std::vector<double> kSix = {1, 2, 3, 4, 5, 6.5};

TEST(NpyReaderTest, Float64LittleEndianAllVersions) {
  for (int major : {1, 2, 3}) {
    Result r = Parse(Npy(Dict("<f8", "(2, 3)"), Bytes(kSix), major));
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.trajectory.rows, 2u);
    EXPECT_EQ(r.trajectory.states, kSix);
    EXPECT_TRUE(r.trajectory.episodes.empty());
  }
}

TEST(NpyReaderTest, BooleanColumnsAreZeroOrOne) {
  static const Compiled c = Compile("state x, closed : bool\nformula f = closed");
  ASSERT_TRUE(c.ok) << c.Render();
  Trajectory t;
  std::string error;
  const std::vector<double> ok = {0.5, 1, -2, 0};
  ASSERT_TRUE(ParseNpy("t.npy", Npy(Dict("<f8", "(2, 2)"), Bytes(ok)), c.model, t, error)) << error;
  EXPECT_EQ(t.states, ok);
  const std::vector<double> bad = {0.5, 1, -2, 0.25};
  EXPECT_FALSE(ParseNpy("t.npy", Npy(Dict("<f8", "(2, 2)"), Bytes(bad)), c.model, t, error));
  EXPECT_EQ(error,
            "t.npy: error: row 2, column 2 (closed) is 0.25 (element [1, 1]); a Boolean field "
            "is 0 or 1");
}

TEST(NpyReaderTest, Float32AndBigEndian) {
  const std::vector<float> f = {1, 2, 3, 4, 5, 6.5f};
  Result r = Parse(Npy(Dict("<f4", "(2, 3)"), Bytes(f)));
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.trajectory.states, kSix);
  r = Parse(Npy(Dict(">f4", "(2, 3)"), Bytes(f, true)));
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.trajectory.states, kSix);
  r = Parse(Npy(Dict(">f8", "(2, 3)"), Bytes(kSix, true)));
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.trajectory.states, kSix);
}

TEST(NpyReaderTest, FortranOrderIsTransposed) {
  // Column-major storage of [[1, 2, 3], [4, 5, 6.5]].
  Result r = Parse(Npy(Dict("<f8", "(2, 3)", true), Bytes<double>({1, 4, 2, 5, 3, 6.5})));
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.trajectory.states, kSix);
}

TEST(NpyReaderTest, KeysInAnyOrderAndDoubleQuotes) {
  Result r = Parse(Npy("{\"shape\": (1,3), \"fortran_order\": False, \"descr\": \"<f8\"}",
                       Bytes<double>({7, 8, 9})));
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.trajectory.states, (std::vector<double>{7, 8, 9}));
}

TEST(NpyReaderTest, BadMagic) {
  EXPECT_TRUE(FailsWith("q[0],q[1],grip\n1,2,3\n", "magic bytes"));
  EXPECT_TRUE(FailsWith("", "magic bytes"));
  EXPECT_TRUE(FailsWith("\x93NUMP", "magic bytes"));
}

TEST(NpyReaderTest, BadVersion) {
  EXPECT_TRUE(FailsWith(Npy(Dict("<f8", "(2, 3)"), Bytes(kSix), 4), "version 4.0"));
  std::string v11 = Npy(Dict("<f8", "(2, 3)"), Bytes(kSix));
  v11[7] = 1;
  EXPECT_TRUE(FailsWith(v11, "version 1.1 is not supported"));
  EXPECT_TRUE(FailsWith(std::string("\x93NUMPY\x01", 7), "preamble"));
  EXPECT_TRUE(FailsWith(std::string("\x93NUMPY\x01\x00\x10", 9), "header's length"));
}

TEST(NpyReaderTest, HeaderLongerThanTheFile) {
  std::string bytes = Npy(Dict("<f8", "(2, 3)"), "");
  bytes[8] = '\xff';
  bytes[9] = '\x7f';
  EXPECT_TRUE(FailsWith(bytes, "the header's length is 32767 bytes, but only"));
}

TEST(NpyReaderTest, HeaderNotADict) {
  EXPECT_TRUE(FailsWith(Npy("['descr', '<f8']", Bytes(kSix)), "not a Python dict"));
  EXPECT_TRUE(FailsWith(Npy("{'descr' '<f8'}", Bytes(kSix)), "expected `:`"));
  EXPECT_TRUE(FailsWith(Npy("{'descr': '<f8'", Bytes(kSix)), "malformed header"));
  EXPECT_TRUE(FailsWith(Npy("{'descr': '<f8}", Bytes(kSix)), "not closed"));
  EXPECT_TRUE(FailsWith(Npy(Dict("<f8", "(2, x)"), Bytes(kSix)), "whole number"));
  EXPECT_TRUE(FailsWith(Npy(Dict("<f8", "(2, 3)") + " x", Bytes(kSix)), "after the dict"));
  EXPECT_TRUE(FailsWith(Npy("{'descr': 8}", Bytes(kSix)), "quoted"));
}

TEST(NpyReaderTest, MissingRepeatedUnknownKeys) {
  EXPECT_TRUE(FailsWith(Npy("{'descr': '<f8', 'shape': (2, 3)}", Bytes(kSix)),
                        "the header has no 'fortran_order'"));
  EXPECT_TRUE(FailsWith(
      Npy("{'descr': '<f8', 'descr': '<f8', 'fortran_order': False, 'shape': (2, 3)}", Bytes(kSix)),
      "'descr' appears twice"));
  EXPECT_TRUE(FailsWith(
      Npy("{'descr': '<f8', 'fortran_order': False, 'shape': (2, 3), 'x': 'y'}", Bytes(kSix)),
      "unexpected key 'x'"));
  EXPECT_TRUE(
      FailsWith(Npy("{'descr': '<f8', 'fortran_order': 'no', 'shape': (2, 3)}", Bytes(kSix)),
                "'fortran_order' is not True/False"));
  EXPECT_TRUE(
      FailsWith(Npy("{'descr': '<f8', 'fortran_order': False, 'shape': '2x3'}", Bytes(kSix)),
                "'shape' is not a tuple"));
}

TEST(NpyReaderTest, WrongDtype) {
  for (const char* descr : {"<i8", "<f2", "|u1", "<c16", "f8", "<f16", "=f8"}) {
    EXPECT_TRUE(FailsWith(Npy(Dict(descr, "(2, 3)"), Bytes(kSix)),
                          std::string("dtype '") + descr + "' is not supported"))
        << descr;
  }
}

TEST(NpyReaderTest, ShapeNot2D) {
  EXPECT_TRUE(FailsWith(Npy(Dict("<f8", "(6,)"), Bytes(kSix)), "shape (6,) is 1-D"));
  EXPECT_TRUE(FailsWith(Npy(Dict("<f8", "(1, 2, 3)"), Bytes(kSix)), "shape (1, 2, 3) is 3-D"));
  EXPECT_TRUE(FailsWith(Npy(Dict("<f8", "()"), Bytes<double>({1})), "shape () is 0-D"));
}

TEST(NpyReaderTest, WrongWidthAndNoRows) {
  EXPECT_TRUE(FailsWith(Npy(Dict("<f8", "(3, 2)"), Bytes(kSix)),
                        "shape (3, 2) has 2 columns, but the state has 3 components (q[0] .. "
                        "grip)"));
  EXPECT_TRUE(FailsWith(Npy(Dict("<f8", "(0, 3)"), ""), "has no rows"));
}

TEST(NpyReaderTest, TruncatedAndLeftOverData) {
  std::string six = Bytes(kSix);
  EXPECT_TRUE(FailsWith(Npy(Dict("<f8", "(2, 3)"), six.substr(0, 47)),
                        "cut short: the shape (2, 3) of float64 needs 48 bytes after the header, "
                        "the file has 47"));
  EXPECT_TRUE(FailsWith(Npy(Dict("<f8", "(2, 3)"), six + "x"), "1 bytes follow the data"));
}

TEST(NpyReaderTest, HugeShapeIsRefusedBeforeAllocating) {
  EXPECT_TRUE(FailsWith(Npy(Dict("<f8", "(1000000000000000, 3)"), Bytes(kSix)), "cut short"));
  EXPECT_TRUE(FailsWith(Npy(Dict("<f8", "(18446744073709551615, 3)"), Bytes(kSix)),
                        "needs more than 2^64 bytes"));
  EXPECT_TRUE(FailsWith(Npy(Dict("<f8", "(99999999999999999999, 3)"), Bytes(kSix)), "too large"));
}

TEST(NpyReaderTest, NaNAndInfinityNameRowAndColumn) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(FailsWith(Npy(Dict("<f8", "(2, 3)"), Bytes<double>({1, 2, 3, 4, nan, 6})),
                        "row 2, column 2 (q[1]) is nan (element [1, 1]); states must be finite"));
  EXPECT_TRUE(FailsWith(Npy(Dict("<f4", "(2, 3)"),
                            Bytes<float>({1, 2, -std::numeric_limits<float>::infinity(), 4, 5, 6})),
                        "row 1, column 3 (grip) is -inf (element [0, 2])"));
  EXPECT_TRUE(FailsWith(Npy(Dict("<f8", "(2, 3)", true), Bytes<double>({1, 4, 2, 5, inf, 6})),
                        "row 1, column 3 (grip) is inf"));
}

}  // namespace
}  // namespace tltl

// Unit tests of the trajectory CSV reader (trajectory_csv.h): rows in declaration order or
// picked by the header's names (other columns ignored), episodes, tolerated padding and blank
// lines, and errors that name the file, the line and the column (wrong column count, bad or
// missing header names, non-numeric, NaN or infinite, empty, an episode that comes back).
#include "trajectory_csv.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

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

struct Result {
  bool ok;
  Trajectory trajectory;
  std::string error;
};

Result Parse(const std::string& text, const Model& model = Layout()) {
  Result r;
  r.ok = ParseTrajectoryCsv("data.csv", text, model, r.trajectory, r.error);
  return r;
}

// Success when parsing `text` fails with an error that starts with `prefix` (the location)
// and contains `phrase`.
::testing::AssertionResult FailsWith(const std::string& text, const std::string& prefix,
                                     const std::string& phrase) {
  Result r = Parse(text);
  if (r.ok) return ::testing::AssertionFailure() << "parsed " << r.trajectory.rows << " rows";
  if (r.error.rfind(prefix, 0) != 0 || r.error.find(phrase) == std::string::npos) {
    return ::testing::AssertionFailure()
           << "error `" << r.error << "` lacks `" << prefix << "` ... `" << phrase << "`";
  }
  return ::testing::AssertionSuccess();
}

TEST(TrajectoryCsvTest, BooleanColumnsAreZeroOrOne) {
  static const Compiled c = Compile("state x, closed : bool\nformula f = closed");
  ASSERT_TRUE(c.ok) << c.Render();
  Result r = Parse("0.5, 1\n-2, 0\n3, 1.0\n4, 0e0\n", c.model);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.trajectory.states, (std::vector<double>{0.5, 1, -2, 0, 3, 1, 4, 0}));
  Result bad = Parse("x,closed\n0, 1\n0.5, 0.5\n", c.model);
  EXPECT_FALSE(bad.ok);
  EXPECT_EQ(bad.error,
            "data.csv:3: error: column 2 (closed) is \"0.5\"; a Boolean field is 0 or 1");
  Result two = Parse("1, 2\n", c.model);
  EXPECT_EQ(two.error, "data.csv:1: error: column 2 (closed) is \"2\"; a Boolean field is 0 or 1");
  // A number field beside it takes any value.
  EXPECT_TRUE(Parse("0.25, 0\n", c.model).ok);
}

TEST(TrajectoryCsvTest, RowsWithoutHeader) {
  Result r = Parse("1,2,3\n4,5,6\n");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.trajectory.rows, 2u);
  EXPECT_EQ(r.trajectory.states, (std::vector<double>{1, 2, 3, 4, 5, 6}));
}

TEST(TrajectoryCsvTest, HeaderNamesTheComponents) {
  Result r = Parse("q[0],q[1],grip\n1,2,3\n");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.trajectory.rows, 1u);
  EXPECT_EQ(r.trajectory.states, (std::vector<double>{1, 2, 3}));
  Result padded = Parse(" q[0] , q[1],\tgrip \n1,2,3");
  EXPECT_TRUE(padded.ok) << padded.error;
}

TEST(TrajectoryCsvTest, PaddingBlankLinesAndNumberForms) {
  Result r = Parse("\n 1 ,\t2.5e1 , -3\r\n\r\n  \n+4,.5,-0\n1E-3,0,7.");
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.trajectory.rows, 3u);
  EXPECT_EQ(r.trajectory.states, (std::vector<double>{1, 25, -3, 4, 0.5, 0, 0.001, 0, 7}));
}

TEST(TrajectoryCsvTest, OutputIsReset) {
  Trajectory t;
  t.rows = 5;
  t.states = {9, 9, 9};
  std::string error;
  ASSERT_TRUE(ParseTrajectoryCsv("data.csv", "1,2,3\n", Layout(), t, error)) << error;
  EXPECT_EQ(t.rows, 1u);
  EXPECT_EQ(t.states, (std::vector<double>{1, 2, 3}));
}

TEST(TrajectoryCsvTest, DrivesTheInterpreter) {
  Result r = Parse("q[0],q[1],grip\n0,0,-1\n0,0,4\n");
  ASSERT_TRUE(r.ok) << r.error;
  const Model& m = Layout();
  Interpreter interp(m, r.trajectory.states.data(), r.trajectory.rows);
  EXPECT_EQ(interp.Robustness(m.outputs[0].root), -1);  // grip > 0 at s_0
}

TEST(TrajectoryCsvTest, WrongColumnCount) {
  EXPECT_TRUE(FailsWith("1,2,3\n4,5\n", "data.csv:2: error: ", "the row has 2 columns"));
  EXPECT_TRUE(FailsWith("1,2,3,4\n", "data.csv:1: error: ", "4 columns"));
  EXPECT_TRUE(FailsWith("1,2,3\n1,2,3,\n", "data.csv:2: error: ", "4 columns"));
  EXPECT_TRUE(FailsWith("1\n", "data.csv:1: error: ", "1 column, but the state has 3"));
  // A header without a component: the component is named.
  EXPECT_TRUE(FailsWith("q[0],q[1]\n1,2\n", "data.csv:1: error: ",
                        "the header has no column \"grip\" (state component 3 of 3)"));
}

TEST(TrajectoryCsvTest, LineNumbersCountBlankLines) {
  EXPECT_TRUE(FailsWith("\n\n1,2,3\n\n1,x,3\n", "data.csv:5: error: ", "column 2 (q[1])"));
}

TEST(TrajectoryCsvTest, BadHeader) {
  EXPECT_TRUE(FailsWith("q[0],q1,grip\n1,2,3\n", "data.csv:1: error: ",
                        "header column 2 (q[1]) is \"q1\", expected \"q[1]\""));
}

// The header picks the components by name: in any order, with other columns ignored and
// named in one note (issue 15).
TEST(TrajectoryCsvTest, HeaderPicksComponentsByName) {
  Result r = Parse("grip,q[0],q[1]\n3,1,2\n6,4,5\n");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.trajectory.states, (std::vector<double>{1, 2, 3, 4, 5, 6}));
  std::string note, error;
  Trajectory t;
  ASSERT_TRUE(ParseTrajectoryCsv("data.csv",
                                 "t, q[1], reward, grip, q[0], label\n0, 2, x, 3, 1, a\n", Layout(),
                                 t, error, &note))
      << error;
  EXPECT_EQ(t.states, (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(note,
            "data.csv:1: note: ignoring 3 columns that are not state components: \"t\" (column "
            "1), \"reward\" (column 3), \"label\" (column 6)");
  ASSERT_TRUE(ParseTrajectoryCsv("data.csv", "q[0],q[1],grip\n1,2,3\n", Layout(), t, error, &note));
  EXPECT_EQ(note, "");
  // Errors in picked columns carry their header name; rows must match the header's width.
  EXPECT_TRUE(FailsWith("t,grip,q[0],q[1]\n0,1,x,3\n",
                        "data.csv:2: error: ", "column 3 (q[0]) is not a number: \"x\""));
  EXPECT_TRUE(FailsWith("t,grip,q[0],q[1]\n0,1,2\n",
                        "data.csv:2: error: ", "the row has 3 columns, but the header has 4"));
  EXPECT_TRUE(FailsWith("t,grip,q[0],q[1],q[0]\n",
                        "data.csv:1: error: ", "header columns 3 and 5 are both \"q[0]\""));
  EXPECT_TRUE(FailsWith("t,grip,q[0]\n", "data.csv:1: error: ",
                        "the header has no column \"q[1]\" (state component 2 of 3)"));
}

// An `episode` column splits the rows into episodes of consecutive equal labels; a label may
// not come back (issue 15).
TEST(TrajectoryCsvTest, Episodes) {
  Result r = Parse("episode,q[0],q[1],grip\n0,1,1,1\n0,2,2,2\n\n7,3,3,3\nx,4,4,4\nx,5,5,5\n");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.trajectory.rows, 5u);
  ASSERT_EQ(r.trajectory.episodes.size(), 3u);
  const std::vector<Episode>& e = r.trajectory.episodes;
  EXPECT_EQ(e[0].label, "0");
  EXPECT_EQ(e[0].first_row, 0u);
  EXPECT_EQ(e[0].rows, 2u);
  EXPECT_EQ(e[1].label, "7");
  EXPECT_EQ(e[1].first_row, 2u);
  EXPECT_EQ(e[1].rows, 1u);
  EXPECT_EQ(e[1].first_line, 5u);
  EXPECT_EQ(e[2].label, "x");
  EXPECT_EQ(e[2].first_row, 3u);
  EXPECT_EQ(e[2].rows, 2u);
  EXPECT_EQ(r.trajectory.states[9], 4);  // row 3 (x's first), grip
  // No episode column: no episodes.
  EXPECT_TRUE(Parse("q[0],q[1],grip\n1,2,3\n").trajectory.episodes.empty());
  EXPECT_TRUE(FailsWith("episode,q[0],q[1],grip\n0,1,1,1\n1,2,2,2\n0,3,3,3\n",
                        "data.csv:4: error: ",
                        "episode \"0\" appears again; its rows (from line 2) must be contiguous"));
  EXPECT_TRUE(FailsWith("q[0],q[1],grip,episode\n1,1,1, \n",
                        "data.csv:2: error: ", "column 4 (episode) is empty"));
  EXPECT_TRUE(FailsWith("episode,q[0],q[1],grip,episode\n",
                        "data.csv:1: error: ", "header columns 1 and 5 are both \"episode\""));
  EXPECT_TRUE(FailsWith("episode,q[0],q[1],grip\n", "data.csv: error: ", "no data rows"));
}

TEST(TrajectoryCsvTest, NonNumericCells) {
  EXPECT_TRUE(FailsWith("1,2,3\n4,abc,6\n",
                        "data.csv:2: error: ", "column 2 (q[1]) is not a number: \"abc\""));
  EXPECT_TRUE(FailsWith("1,2,3x\n", "data.csv:1: error: ", "column 3 (grip) is not a number"));
  EXPECT_TRUE(FailsWith("1,0x10,3\n", "data.csv:1: error: ", "column 2 (q[1]) is not a number"));
  EXPECT_TRUE(FailsWith("1,2 3,3\n", "data.csv:1: error: ", "column 2 (q[1]) is not a number"));
  EXPECT_TRUE(FailsWith("1,1e999,3\n", "data.csv:1: error: ", "column 2 (q[1])"));
  // Only the first row may be a header; a later one is a row with a bad first cell.
  EXPECT_TRUE(FailsWith("1,2,3\nq[0],q[1],grip\n",
                        "data.csv:2: error: ", "column 1 (q[0]) is not a number"));
  EXPECT_TRUE(FailsWith("q[0],q[1],grip\nq[0],q[1],grip\n",
                        "data.csv:2: error: ", "column 1 (q[0]) is not a number"));
}

TEST(TrajectoryCsvTest, EmptyCell) {
  EXPECT_TRUE(FailsWith("1,,3\n", "data.csv:1: error: ", "column 2 (q[1]) is empty"));
  EXPECT_TRUE(FailsWith("1,2, \n", "data.csv:1: error: ", "column 3 (grip) is empty"));
}

TEST(TrajectoryCsvTest, NaNAndInfinityAreRejected) {
  for (const char* cell : {"nan", "NaN", "inf", "-inf", "Infinity", "+inf"}) {
    std::string text = std::string("1,") + cell + ",3\n";
    EXPECT_TRUE(FailsWith(text, "data.csv:1: error: ", "column 2 (q[1])")) << cell;
    EXPECT_TRUE(FailsWith(text, "data.csv:1: error: ", "finite")) << cell;
  }
  // Also in the first column of the first row, where a header could be.
  EXPECT_TRUE(FailsWith("nan,2,3\n", "data.csv:1: error: ", "column 1 (q[0])"));
  EXPECT_TRUE(FailsWith("0,0,0\n1,2,-inf\n", "data.csv:2: error: ", "column 3 (grip)"));
}

TEST(TrajectoryCsvTest, EmptyFile) {
  EXPECT_TRUE(FailsWith("", "data.csv: error: ", "empty"));
  EXPECT_TRUE(FailsWith("\n \n\t\r\n", "data.csv: error: ", "empty"));
  EXPECT_TRUE(FailsWith("q[0],q[1],grip\n", "data.csv: error: ", "no data rows"));
}

// Regression (fixed): a cell "+-1" is accepted as -1. ParseNumber strips a leading '+' and hands
// the rest to std::from_chars, which accepts a leading '-', so "+-1" (not a number) parses.
TEST(TrajectoryCsvTest, PlusMinusIsNotANumber) {
  EXPECT_TRUE(FailsWith("1,+-1,3\n", "data.csv:1: error: ", "column 2 (q[1]) is not a number"));
}

// Regression (fixed): a header is recognized only when its first cell does not parse as a number,
// and "inf" and "nan" do. With a scalar first field named `inf` (or `nan`, `infinity`, any case),
// the correct header `inf,y` is read as a data row and rejected as non-finite.
TEST(TrajectoryCsvTest, HeaderOfAFieldNamedInf) {
  Compiled c = Compile("state inf, y\nformula f = inf > y");
  ASSERT_TRUE(c.ok) << c.Render();
  Result r = Parse("inf,y\n1,2\n", c.model);
  EXPECT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.trajectory.rows, 1u);
}

// Regression (issue 17, 18): a bad number in the first row was reported as a wrong header
// ("header column 1 (q[0]) is \"1e999\""); it is a bad number like in any later row.
TEST(TrajectoryCsvTest, BadNumberInTheFirstRow) {
  EXPECT_TRUE(FailsWith("1e999,2,3\n",
                        "data.csv:1: error: ", "column 1 (q[0]) is out of range: \"1e999\""));
  EXPECT_TRUE(FailsWith("-1e999,2,3\n", "data.csv:1: error: ", "column 1 (q[0]) is out of range"));
  EXPECT_TRUE(FailsWith("0x1p3,2,3\n",
                        "data.csv:1: error: ", "column 1 (q[0]) is not a number: \"0x1p3\""));
  EXPECT_TRUE(FailsWith("1e,2,3\n", "data.csv:1: error: ", "column 1 (q[0]) is not a number"));
  EXPECT_TRUE(FailsWith(".,2,3\n", "data.csv:1: error: ", "column 1 (q[0]) is not a number"));
  EXPECT_TRUE(FailsWith("1,2,3\n4,1e400,6\n",
                        "data.csv:2: error: ", "column 2 (q[1]) is out of range: \"1e400\""));
  // A first cell that reads as a name is still a header.
  EXPECT_TRUE(FailsWith("x,2,3\n", "data.csv:1: error: ", "header column 1 (q[0]) is \"x\""));
}

// Regression (issue 17, 17): a UTF-8 byte-order mark made the header a mismatch.
TEST(TrajectoryCsvTest, ByteOrderMarkIsSkipped) {
  Result r = Parse("\xEF\xBB\xBFq[0],q[1],grip\n1,2,3\n");
  EXPECT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.trajectory.rows, 1u);
  r = Parse(
      "\xEF\xBB\xBF"
      "1,2,3\n");
  EXPECT_TRUE(r.ok) << r.error;
  // Only at the very start: elsewhere it is a bad cell, shown escaped.
  EXPECT_TRUE(
      FailsWith("1,2,3\n\xEF\xBB\xBF"
                "1,2,3\n",
                "data.csv:2: error: ", "\"\\xef\\xbb\\xbf1\""));
}

// NUL and control bytes in a cell are shown escaped, never raw (issue 17, 15 and 16).
TEST(TrajectoryCsvTest, ControlBytesAreEscaped) {
  EXPECT_TRUE(FailsWith(std::string("1,2\0,3\n", 7),
                        "data.csv:1: error: ", "column 2 (q[1]) is not a number: \"2\\x00\""));
  EXPECT_TRUE(FailsWith("1,\x1b[2J,3\n", "data.csv:1: error: ", "\"\\x1b[2J\""));
}

}  // namespace
}  // namespace tltl

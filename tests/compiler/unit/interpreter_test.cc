// Unit tests of the reference interpreter (interpreter.h): hand-computed robustness values for
// every operator, bound and window rule of the semantics, and a second oracle: random formulas
// are printed as spec text, compiled with CompileSpec, and the interpreter is compared on every
// window of random trajectories against an independent, deliberately naive evaluator that works
// on its own formula tree (plus a Boolean evaluator that the sign of the robustness must agree
// with).
#include "interpreter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "frontend.h"
#include "test_util.h"

namespace tltl {
namespace {

using ::tltl::testing::Compile;
using ::tltl::testing::Compiled;
using ::tltl::testing::Rho;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Two unbounded state fields, so every atom has scale 1 and its value is its margin.
std::string XY(const std::string& formula, const std::string& extra = "") {
  return "state x, y\nformula f = " + formula + "\n" + extra;
}

// ---- hand-computed values -----------------------------------------------------------------

TEST(InterpreterTest, AtomIsReadAtTheStartOfTheWindow) {
  Compiled c = Compile(XY("x > 1"));
  ASSERT_TRUE(c.ok) << c.Render();
  std::vector<double> s = {3, 0, -4, 0, 8, 0};
  Interpreter interp(c.model, s.data(), 3);
  NodeId f = c.model.outputs[0].root;
  EXPECT_EQ(interp.Robustness(f), 2);
  EXPECT_EQ(interp.Robustness(f, 0, 2), 2);
  EXPECT_EQ(interp.Robustness(f, 1, 2), -5);
  EXPECT_EQ(interp.Robustness(f, 2, 2), 7);
  EXPECT_EQ(interp.AtomValue(0, 0), 2);
  EXPECT_EQ(interp.AtomValue(0, 1), -5);
  EXPECT_EQ(interp.AtomValue(0, 2), 7);
}

TEST(InterpreterTest, EmptyTrajectoryIsNaN) {
  Compiled c = Compile(XY("x > 1"));
  ASSERT_TRUE(c.ok) << c.Render();
  Interpreter interp(c.model, nullptr, 0);
  EXPECT_TRUE(std::isnan(interp.Robustness(c.model.outputs[0].root)));
}

TEST(InterpreterTest, TrueAndFalseAreRhoMax) {
  EXPECT_EQ(Rho(XY("true"), {{0, 0}}), kInf);
  EXPECT_EQ(Rho(XY("false"), {{0, 0}}), -kInf);
  EXPECT_EQ(Rho(XY("true", "option rho_max = 7"), {{0, 0}}), 7);
  EXPECT_EQ(Rho(XY("false", "option rho_max = 7"), {{0, 0}}), -7);
  EXPECT_EQ(Rho(XY("!true", "option rho_max = 7"), {{0, 0}}), -7);
}

TEST(InterpreterTest, RhoMaxDoesNotClipOtherValues) {
  // rho_max is the value of `true` and of empty windows only; a max or min over values beyond
  // it is still the true max or min.
  const char* opt = "option rho_max = 1";
  std::vector<std::vector<double>> s = {{-5, 6}, {-7, 9}};
  EXPECT_EQ(Rho(XY("F x > 0", opt), s), -5);
  EXPECT_EQ(Rho(XY("G y > 0", opt), s), 6);
  EXPECT_EQ(Rho(XY("F[0,1] x > 0", opt), s), -5);
  EXPECT_EQ(Rho(XY("G[1,1] y > 0", opt), s), 9);
  EXPECT_EQ(Rho(XY("x > 0 && y > 0", opt), s), -5);
  EXPECT_EQ(Rho(XY("x > 0 || x > 1", opt), s), -5);
  // t' = 0: min(6, +1) = 1; t' = 1: min(9, rho(y > 0 at 0) = 6) = 6. The max is 6.
  EXPECT_EQ(Rho(XY("y > 0 U y > 0", opt), s), 6);
  // q = x > 0 is -5, -7: t' = 0 gives min(-5, +1) = -5, t' = 1 gives min(-7, 6) = -7.
  EXPECT_EQ(Rho(XY("y > 0 U x > 0", opt), s), -5);
  // t' = 0: min(6, -1) = -1; t' = 1: min(9, max(6)) = 6.
  EXPECT_EQ(Rho(XY("y > 0 T y > 0", opt), s), 6);
  EXPECT_EQ(Rho(XY("X x > 0", opt), s), -7);
}

TEST(InterpreterTest, NaNStatesPropagate) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(Rho(XY("x > 0"), {{nan, 0}})));
  EXPECT_TRUE(std::isnan(Rho(XY("x > 0 || true"), {{nan, 0}})));
  EXPECT_TRUE(std::isnan(Rho(XY("y > 0 && x > 0"), {{nan, -1}})));
  EXPECT_TRUE(std::isnan(Rho(XY("G x > 0"), {{1, 0}, {nan, 0}, {2, 0}})));
  EXPECT_TRUE(std::isnan(Rho(XY("F x > 0"), {{1, 0}, {nan, 0}, {2, 0}})));
  EXPECT_TRUE(std::isnan(Rho(XY("x > 0 U y > 0"), {{nan, -1}, {1, 5}})));
  EXPECT_TRUE(std::isnan(Rho(XY("x > 0 T y > 0"), {{nan, -1}, {1, 5}})));
}

TEST(InterpreterTest, BooleanConnectives) {
  std::vector<std::vector<double>> s = {{1, -3}};
  EXPECT_EQ(Rho(XY("!(x > 0)"), s), -1);
  EXPECT_EQ(Rho(XY("not x > 0"), s), -1);
  EXPECT_EQ(Rho(XY("x > 0 && y > 0"), s), -3);
  EXPECT_EQ(Rho(XY("x > 0 and y > 0"), s), -3);
  EXPECT_EQ(Rho(XY("x > 0 || y > 0"), s), 1);
  EXPECT_EQ(Rho(XY("x > 0 or y > 0"), s), 1);
  // p -> q is max(-p, q).
  EXPECT_EQ(Rho(XY("x > 0 -> y > 0"), s), -1);
  EXPECT_EQ(Rho(XY("y > 0 -> x > 0"), s), 3);
  EXPECT_EQ(Rho(XY("y > 0 implies y > -5"), s), 3);
  EXPECT_EQ(Rho(XY("false -> y > 0"), s), kInf);
}

TEST(InterpreterTest, StrongNext) {
  std::vector<std::vector<double>> s = {{1, 0}, {4, 0}, {9, 0}};
  EXPECT_EQ(Rho(XY("X x > 0"), s), 4);
  EXPECT_EQ(Rho(XY("next next x > 0"), s), 9);
  EXPECT_EQ(Rho(XY("X X X x > 0"), s), -kInf);  // past the end of the window
  EXPECT_EQ(Rho(XY("X X X x > 0", "option rho_max = 5"), s), -5);
  EXPECT_EQ(Rho(XY("X true"), {{0, 0}}), -kInf);  // N = 1
  EXPECT_EQ(Rho(XY("!X true", "option rho_max = 2"), {{0, 0}}), 2);

  Compiled c = Compile(XY("X x > 0"));
  ASSERT_TRUE(c.ok) << c.Render();
  std::vector<double> flat = {1, 0, 4, 0, 9, 0};
  Interpreter interp(c.model, flat.data(), 3);
  NodeId f = c.model.outputs[0].root;
  EXPECT_EQ(interp.Robustness(f, 0, 1), 4);
  EXPECT_EQ(interp.Robustness(f, 1, 2), 9);
  EXPECT_EQ(interp.Robustness(f, 1, 1), -kInf);  // the window ends at its start
}

TEST(InterpreterTest, WeakNext) {
  std::vector<std::vector<double>> s = {{1, 0}, {4, 0}, {9, 0}};
  EXPECT_EQ(Rho(XY("WX x > 0"), s), 4);
  EXPECT_EQ(Rho(XY("wnext wnext x > 0"), s), 9);
  EXPECT_EQ(Rho(XY("WX WX WX x > 0"), s), kInf);  // past the end of the window: +rho_max
  EXPECT_EQ(Rho(XY("WX WX WX x > 0", "option rho_max = 5"), s), 5);
  EXPECT_EQ(Rho(XY("WX false"), {{0, 0}}), kInf);  // N = 1
  EXPECT_EQ(Rho(XY("WX false", "option rho_max = 2"), {{0, 0}}), 2);
  EXPECT_EQ(Rho(XY("WX false", "option rho_max = 2"), {{0, 0}, {0, 0}}), -2);
  // The dual of X: WX p is !X !p, and G WX p does not fail at the last step as G X p does.
  EXPECT_EQ(Rho(XY("G WX x > 0"), s), 4);
  EXPECT_EQ(Rho(XY("G X x > 0"), s), -kInf);
  EXPECT_EQ(Rho(XY("WX x > 0 U x > 5"), s), 4);  // t' = 2: min(4, WX p at 0 and 1)
}

TEST(InterpreterTest, IffAndXor) {
  // p = x > 0, q = y > 0 on one step: p <-> q is min(max(-p, q), max(-q, p)).
  auto iff = [](double p, double q) { return std::min(std::max(-p, q), std::max(-q, p)); };
  for (double x : {-2.0, -0.5, 0.0, 1.0, 3.0}) {
    for (double y : {-3.0, 0.0, 0.5, 3.0}) {
      std::vector<std::vector<double>> s = {{x, y}};
      EXPECT_EQ(Rho(XY("x > 0 <-> y > 0"), s), iff(x, y)) << x << " " << y;
      EXPECT_EQ(Rho(XY("x > 0 iff y > 0"), s), iff(x, y)) << x << " " << y;
      EXPECT_EQ(Rho(XY("x > 0 xor y > 0"), s), -iff(x, y)) << x << " " << y;
    }
  }
  // Sound: both true by 1 and 3 gives +1, both false by 1 and 3 gives +1 too.
  EXPECT_EQ(Rho(XY("x > 0 <-> y > 0"), {{1, 3}}), 1);
  EXPECT_EQ(Rho(XY("x > 0 <-> y > 0"), {{-1, -3}}), 1);
  EXPECT_EQ(Rho(XY("x > 0 xor y > 0"), {{1, -3}}), 1);
  EXPECT_EQ(Rho(XY("true <-> true"), {{0, 0}}), kInf);
  EXPECT_EQ(Rho(XY("true xor false", "option rho_max = 4"), {{0, 0}}), 4);
  // The lowest precedence, left-associative: a -> b <-> c is (a -> b) <-> c.
  EXPECT_EQ(Rho(XY("x > 0 -> y > 0 <-> y > 1"), {{1, -3}}), 1);  // not 3
  EXPECT_EQ(Rho(XY("x > 0 <-> y > 0 <-> y > 1"), {{1, 3}}), 1);
  // RTAMT's reading of iff, -|a - b|, spelled as one atom over the two margins (scale 1).
  EXPECT_EQ(Rho(XY("abs((x - 0) - (y - 0)) < 0"), {{1, 3}}), -2);
  EXPECT_EQ(Rho(XY("abs((x - 0) - (y - 0)) > 0"), {{1, 3}}), 2);
}

TEST(InterpreterTest, BooleanFields) {
  const std::string spec = "state x, b : bool\n";
  EXPECT_EQ(Rho(spec + "formula f = b", {{3, 1}}), kInf);
  EXPECT_EQ(Rho(spec + "formula f = b", {{3, 0}}), -kInf);
  EXPECT_EQ(Rho(spec + "formula f = !b", {{3, 0}}), kInf);
  EXPECT_EQ(Rho(spec + "formula f = b\noption rho_max = 4", {{3, 1}}), 4);
  EXPECT_EQ(Rho(spec + "formula f = not b\noption rho_max = 4", {{3, 1}}), -4);
  // No scale: with a normalized neighbour too.
  EXPECT_EQ(
      Rho("state x in [0, 4], b : bool\noption rho_max = 9\nformula f = b || x > 3", {{1, 1}}), 9);
  // The flag decides a min or max outright, or leaves the margin.
  EXPECT_EQ(Rho(spec + "formula f = b && x > 1", {{3, 1}}), 2);
  EXPECT_EQ(Rho(spec + "formula f = b && x > 1", {{3, 0}}), -kInf);
  EXPECT_EQ(Rho(spec + "formula f = G (b -> x > 1)", {{3, 1}, {0, 0}, {2, 1}}), 1);
  EXPECT_EQ(Rho(spec + "formula f = F (b && x > 1)\noption rho_max = 5", {{3, 0}, {0, 1}}), -1);
  EXPECT_EQ(Rho(spec + "formula f = b U x > 1\noption rho_max = 5", {{0, 1}, {0, 1}, {2, 0}}), 1);
  EXPECT_EQ(Rho(spec + "formula f = (b <-> x > 1)\noption rho_max = 5", {{3, 0}}), -2);
  // The kernels' reading of a value that is not 0 or 1 (a CSV rejects it): above 0.5 is true.
  EXPECT_EQ(Rho(spec + "formula f = b", {{0, 0.75}}), kInf);
  EXPECT_EQ(Rho(spec + "formula f = b", {{0, 0.5}}), -kInf);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(Rho(spec + "formula f = b", {{0, nan}})));
  EXPECT_TRUE(std::isnan(Rho(spec + "formula f = F !b", {{0, 0}, {0, nan}})));
}

TEST(InterpreterTest, PaperExample) {
  // F (s < 10) over [11, 5] is max(10 - 11, 10 - 5) = 5; G is the min, -1.
  EXPECT_EQ(Rho("state s\nformula f = F (s < 10)", {{11}, {5}}), 5);
  EXPECT_EQ(Rho("state s\nformula f = eventually s < 10", {{11}, {5}}), 5);
  EXPECT_EQ(Rho("state s\nformula f = G (s < 10)", {{11}, {5}}), -1);
  EXPECT_EQ(Rho("state s\nformula f = always s < 10", {{11}, {5}}), -1);
}

TEST(InterpreterTest, BoundedEventuallyAndAlways) {
  // p = x > 0 has the values 0, 1, 2, 3, 4 at t = 0..4.
  std::vector<std::vector<double>> s = {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}};
  EXPECT_EQ(Rho(XY("F[1,2] x > 0"), s), 2);
  EXPECT_EQ(Rho(XY("G[1,2] x > 0"), s), 1);
  EXPECT_EQ(Rho(XY("F[0,0] x > 0"), s), 0);
  EXPECT_EQ(Rho(XY("G[2,2] x > 0"), s), 2);
  EXPECT_EQ(Rho(XY("F[3,10] x > 0"), s), 4);  // [3, min(10, 4)]
  EXPECT_EQ(Rho(XY("G[3,10] x > 0"), s), 3);
  EXPECT_EQ(Rho(XY("F[5,7] x > 0"), s), -kInf);  // empty: -rho_max
  EXPECT_EQ(Rho(XY("G[5,7] x > 0"), s), kInf);   // empty: +rho_max
  EXPECT_EQ(Rho(XY("F[5,7] x > 0", "option rho_max = 10"), s), -10);
  EXPECT_EQ(Rho(XY("G[5,7] x > 0", "option rho_max = 10"), s), 10);
  EXPECT_EQ(Rho(XY("F[0,4] x > 0"), s), Rho(XY("F x > 0"), s));

  Compiled c = Compile(XY("F[1,2] x > 0") + "formula g = G[1,2] x > 0\n");
  ASSERT_TRUE(c.ok) << c.Render();
  std::vector<double> flat = {0, 0, 1, 0, 2, 0, 3, 0, 4, 0};
  Interpreter interp(c.model, flat.data(), 5);
  NodeId f = c.model.FindFormula("f")->root, g = c.model.FindFormula("g")->root;
  EXPECT_EQ(interp.Robustness(f, 2, 3), 3);      // t in [3, min(4, 3)]
  EXPECT_EQ(interp.Robustness(f, 2, 4), 4);      // t in [3, 4]
  EXPECT_EQ(interp.Robustness(f, 3, 3), -kInf);  // t in [4, 3]: empty
  EXPECT_EQ(interp.Robustness(g, 3, 3), kInf);
  EXPECT_EQ(interp.Robustness(g, 1, 4), 2);  // t in [2, 3]
}

TEST(InterpreterTest, Until) {
  // p = x > 0: 1, 2, -1, 3; q = y > 0: -1, -2, 5, 7.
  std::vector<std::vector<double>> s = {{1, -1}, {2, -2}, {-1, 5}, {3, 7}};
  // t' = 0: min(-1, +inf) = -1; t' = 1: min(-2, 1) = -2; t' = 2: min(5, min(1, 2)) = 1;
  // t' = 3: min(7, min(1, 2, -1)) = -1. The max is 1.
  EXPECT_EQ(Rho(XY("x > 0 U y > 0"), s), 1);
  EXPECT_EQ(Rho(XY("x > 0 until y > 0"), s), 1);
  EXPECT_EQ(Rho(XY("x > 0 U[1,2] y > 0"), s), 1);      // max(-2, 1)
  EXPECT_EQ(Rho(XY("x > 0 U[0,1] y > 0"), s), -1);     // max(-1, -2)
  EXPECT_EQ(Rho(XY("x > 0 U[3,5] y > 0"), s), -1);     // t' = 3 only
  EXPECT_EQ(Rho(XY("x > 0 U[0,0] y > 0"), s), -1);     // q at 0
  EXPECT_EQ(Rho(XY("x > 0 U[4,6] y > 0"), s), -kInf);  // empty
  EXPECT_EQ(Rho(XY("x > 0 U[4,6] y > 0", "option rho_max = 3"), s), -3);
  // q holding at once makes p irrelevant: true U q = F q.
  EXPECT_EQ(Rho(XY("true U y > 0"), s), 7);
  EXPECT_EQ(Rho(XY("false U y > 0"), s), -1);  // only t' = 0 avoids the empty min

  Compiled c = Compile(XY("x > 0 U y > 0"));
  ASSERT_TRUE(c.ok) << c.Render();
  std::vector<double> flat = {1, -1, 2, -2, -1, 5, 3, 7};
  Interpreter interp(c.model, flat.data(), 4);
  NodeId f = c.model.outputs[0].root;
  // From a = 2: t' = 2: min(5, +inf) = 5; t' = 3: min(7, -1) = -1.
  EXPECT_EQ(interp.Robustness(f, 2, 3), 5);
  // Window [0, 1]: max(-1, min(-2, 1)) = -1.
  EXPECT_EQ(interp.Robustness(f, 0, 1), -1);
}

TEST(InterpreterTest, Then) {
  // p T q: q at t' after p held at some t'' < t' (strictly before).
  // p = 1, -1, -1; q = -1, -1, 3: t' = 2 gives min(3, max(1, -1)) = 1.
  EXPECT_EQ(Rho(XY("x > 0 T y > 0"), {{1, -1}, {-1, -1}, {-1, 3}}), 1);
  EXPECT_EQ(Rho(XY("x > 0 then y > 0"), {{1, -1}, {-1, -1}, {-1, 3}}), 1);
  // p only at the same step as q does not count: t' = 2 gives min(3, max(-1, -1)) = -1,
  // t' = 1 gives min(-1, -1), t' = 0 gives min(-1, -inf).
  EXPECT_EQ(Rho(XY("x > 0 T y > 0"), {{-1, -1}, {-1, -1}, {1, 3}}), -1);
  // N = 1: the max over t'' < t' = 0 is empty.
  EXPECT_EQ(Rho(XY("x > 0 T y > 0"), {{5, 5}}), -kInf);
  EXPECT_EQ(Rho(XY("x > 0 T y > 0", "option rho_max = 4"), {{5, 5}}), -4);
  EXPECT_EQ(Rho(XY("true T true", "option rho_max = 4"), {{5, 5}, {5, 5}}), 4);
}

TEST(InterpreterTest, LeftOperandOfUntilReadsTruncatedWindows) {
  // (F p) U q with p = x > 0: -1, -1, 5 and q = y > 0: -3, 2, -3.
  // t' = 1: min(q = 2, rho(F p, 0, 1) = max(-1, -1) = -1) = -1; t' = 0: -3; t' = 2: -3.
  // Reading F p on the suffix s_0..s_2 instead would give min(2, 5) = 2 at t' = 1.
  std::vector<std::vector<double>> s = {{-1, -3}, {-1, 2}, {5, -3}};
  EXPECT_EQ(Rho(XY("(F x > 0) U y > 0"), s), -1);
  EXPECT_EQ(Rho(XY("F x > 0 U y > 0"), s), -1);  // the same by precedence
  EXPECT_EQ(Rho(XY("F x > 0"), s), 5);           // on the whole trajectory

  // (G p) U q with p: 1, 2, -4 and q: -5, 3, -5: t' = 1 gives min(3, min(1, 2)) = 1;
  // on suffixes G p from 0 would be -4.
  EXPECT_EQ(Rho(XY("(G x > 0) U y > 0"), {{1, -5}, {2, 3}, {-4, -5}}), 1);

  // (X X p) U q with p: 0, 0, 7 and q: -1, 4, -1: at t' = 1 the left operand is read on the
  // window [0, 1], where X X p runs past the end: -inf. So the result is max(-1, -inf, -1).
  // On suffixes it would be min(4, 7) = 4.
  EXPECT_EQ(Rho(XY("(X X x > 0) U y > 0"), {{0, -1}, {0, 4}, {7, -1}}), -1);
}

TEST(InterpreterTest, LeftOperandOfThenReadsTruncatedWindows) {
  // (F p) T q with p: -2, -2, 6 and q: -1, -1, 3. At t' = 2 the left operand is read on the
  // windows [0, 2] and [1, 2], where F p = 6: min(3, 6) = 3.
  EXPECT_EQ(Rho(XY("(F x > 0) T y > 0"), {{-2, -1}, {-2, -1}, {6, 3}}), 3);
  // With q at t' = 1 only: the left operand on [0, 1] is max(-2, -2) = -2, so the result is
  // max(min(-1, -inf), min(4, -2), min(-5, 6)) = -2; on suffixes it would be min(4, 6) = 4.
  EXPECT_EQ(Rho(XY("(F x > 0) T y > 0"), {{-2, -1}, {-2, 4}, {6, -5}}), -2);
}

TEST(InterpreterTest, NestedTemporalOperators) {
  // x: 3, -1, 2, 5. G F (x > 0): F on suffixes is 5, 5, 5, 5, so 5.
  std::vector<std::vector<double>> s = {{3, 0}, {-1, 0}, {2, 0}, {5, 0}};
  EXPECT_EQ(Rho(XY("G F x > 0"), s), 5);
  // F G (x > 0): G on suffixes is -1, -1, 2, 5, so 5.
  EXPECT_EQ(Rho(XY("F G x > 0"), s), 5);
  // G[0,1] F[1,1] (x > 0) = min over t = 0, 1 of x_{t+1} = min(-1, 2) = -1.
  EXPECT_EQ(Rho(XY("G[0,1] F[1,1] x > 0"), s), -1);
  // G X (x > 0): X at the last step is -inf.
  EXPECT_EQ(Rho(XY("G X x > 0"), s), -kInf);
  EXPECT_EQ(Rho(XY("F X x > 0"), s), 5);
}

TEST(InterpreterTest, EvalScalars) {
  Compiled c = Compile("state x, y\nformula f = x * y + 1 > 0");
  ASSERT_TRUE(c.ok) << c.Render();
  double row[] = {3, -2};
  std::vector<double> v = EvalScalars(c.model, row);
  ASSERT_EQ(v.size(), c.model.arith.nodes().size());
  // The atom's margin node holds (x * y + 1) - 0 = -5.
  EXPECT_EQ(v[c.model.atoms[0].margin], -5);
}

// ---- second oracle --------------------------------------------------------------------------

// One side of a comparison: a state variable (0 = x, 1 = y) or a constant.
struct Side {
  int var = -1;
  double value = 0;
};

enum class Op {
  kTrue,
  kFalse,
  kAtom,
  kNot,
  kAnd,
  kOr,
  kImplies,
  kIff,
  kXor,
  kNext,
  kWeakNext,
  kF,
  kG,
  kU,
  kT,
  kY,  // previous
  kZ,  // weak previous
  kO,  // once
  kH,  // historically
  kS,  // since
  kRise,
  kFall
};

bool IsPastOp(Op op) {
  return op == Op::kY || op == Op::kZ || op == Op::kO || op == Op::kH || op == Op::kS ||
         op == Op::kRise || op == Op::kFall;
}

// The oracle's own formula tree. An atom is a chain `s[0] c[0] s[1] ... c[k-1] s[k]`, k = 1
// or 2, each comparison one of "<", "<=", ">", ">=", with an optional explicit scale.
struct Node {
  Op op = Op::kTrue;
  std::vector<Side> sides;
  std::vector<std::string> cmps;
  double scale = 0;  // explicit scale, 0 for none
  bool bounded = false;
  int lo = 0, hi = 0;
  std::unique_ptr<Node> a, b;
  std::string alias;  // non-empty: printed as this name, defined by a `pred` or `formula`
};

// How atoms are scaled in one case.
enum class Mode { kUnbounded, kNormalized, kNormalizeOff };

// The naive evaluator: the semantics written out once more, on the tree above.
class Oracle {
 public:
  Oracle(const std::vector<std::vector<double>>& rows, double rho_max, Mode mode)
      : rows_(rows), rho_max_(rho_max), mode_(mode) {}

  double Margin(const Node& n, std::size_t i, int t) const {
    auto value = [&](const Side& s) {
      return s.var < 0 ? s.value
                       : rows_[static_cast<std::size_t>(t)][static_cast<std::size_t>(s.var)];
    };
    const Side& l = n.sides[i];
    const Side& r = n.sides[i + 1];
    bool less = n.cmps[i][0] == '<';
    double margin = less ? value(r) - value(l) : value(l) - value(r);
    double w = 1;
    if (n.scale > 0) {
      w = n.scale;
    } else if (mode_ == Mode::kNormalized) {
      // Both fields are in [-2, 2]: c - x ranges over an interval of width 4, y - x over 8.
      w = (l.var >= 0 && r.var >= 0) ? 8 : 4;
    }
    return margin / w;
  }

  // rho(n, a, e) = rho(n, a, a, e): the window's first position.
  double Rho(const Node& n, int a, int e) { return Rho(n, a, a, e); }
  bool Sat(const Node& n, int a, int e) { return Sat(n, a, a, e); }

  // rho(n, t, a, e): position t of the window [a, e] (docs/language.md).
  double Rho(const Node& n, int t, int a, int e) {
    auto key = std::make_tuple(&n, t, a, e);
    auto it = rho_memo_.find(key);
    if (it != rho_memo_.end()) return it->second;
    double v = ComputeRho(n, t, a, e);
    rho_memo_[key] = v;
    return v;
  }

  bool Sat(const Node& n, int t, int a, int e) {
    auto key = std::make_tuple(&n, t, a, e);
    auto it = sat_memo_.find(key);
    if (it != sat_memo_.end()) return it->second;
    bool v = ComputeSat(n, t, a, e);
    sat_memo_[key] = v;
    return v;
  }

 private:
  // The times t' an operator ranges over at position t of the window [a, e]: future ones
  // [t + lo, min(t + hi, e)] (unbounded [t, e]), past ones [max(t - hi, a), t - lo] (unbounded
  // [a, t]).
  std::vector<int> Times(const Node& n, int t, int a, int e) const {
    std::vector<int> times;
    int from = n.bounded ? t + n.lo : t;
    int to = n.bounded ? std::min(t + n.hi, e) : e;
    if (IsPastOp(n.op)) {
      from = n.bounded ? std::max(t - n.hi, a) : a;
      to = n.bounded ? t - n.lo : t;
    }
    for (int x = from; x <= to; ++x) times.push_back(x);
    return times;
  }

  // The min and max of a set of values; only the empty set gives +rho_max and -rho_max.
  double MinOf(const std::vector<double>& v) const {
    return v.empty() ? rho_max_ : *std::min_element(v.begin(), v.end());
  }
  double MaxOf(const std::vector<double>& v) const {
    return v.empty() ? -rho_max_ : *std::max_element(v.begin(), v.end());
  }

  double ComputeRho(const Node& n, int t, int a, int e) {
    std::vector<double> vals;
    auto rho = [&](const std::unique_ptr<Node>& c, int x) { return Rho(*c, x, a, e); };
    switch (n.op) {
      case Op::kTrue:
        return rho_max_;
      case Op::kFalse:
        return -rho_max_;
      case Op::kAtom:
        for (std::size_t i = 0; i + 1 < n.sides.size(); ++i) vals.push_back(Margin(n, i, t));
        return MinOf(vals);
      case Op::kNot:
        return -rho(n.a, t);
      case Op::kAnd:
        return MinOf({rho(n.a, t), rho(n.b, t)});
      case Op::kOr:
        return MaxOf({rho(n.a, t), rho(n.b, t)});
      case Op::kImplies:
        return MaxOf({-rho(n.a, t), rho(n.b, t)});
      case Op::kIff: {  // both implications
        double p = rho(n.a, t), q = rho(n.b, t);
        return MinOf({MaxOf({-p, q}), MaxOf({-q, p})});
      }
      case Op::kXor: {  // one but not the other
        double p = rho(n.a, t), q = rho(n.b, t);
        return MaxOf({MinOf({p, -q}), MinOf({q, -p})});
      }
      case Op::kNext:
        return t < e ? rho(n.a, t + 1) : -rho_max_;
      case Op::kWeakNext:
        return t < e ? rho(n.a, t + 1) : rho_max_;
      case Op::kY:
        return t > a ? rho(n.a, t - 1) : -rho_max_;
      case Op::kZ:
        return t > a ? rho(n.a, t - 1) : rho_max_;
      case Op::kRise:  // RTAMT's min(p_t, -p_{t-1}); at the window's start p_t, clipped to rho_max
        return MinOf({rho(n.a, t), t > a ? -rho(n.a, t - 1) : rho_max_});
      case Op::kFall:
        return MinOf({-rho(n.a, t), t > a ? rho(n.a, t - 1) : rho_max_});
      case Op::kF:
      case Op::kO:
        for (int x : Times(n, t, a, e)) vals.push_back(rho(n.a, x));
        return MaxOf(vals);
      case Op::kG:
      case Op::kH:
        for (int x : Times(n, t, a, e)) vals.push_back(rho(n.a, x));
        return MinOf(vals);
      case Op::kU:
      case Op::kT: {
        std::vector<int> times = n.op == Op::kU ? Times(n, t, a, e) : Times(Node{}, t, a, e);
        for (int t1 : times) {
          std::vector<double> before;
          for (int t2 = t; t2 < t1; ++t2) before.push_back(Rho(*n.a, t2, a, t1));
          double left = n.op == Op::kU ? MinOf(before) : MaxOf(before);
          vals.push_back(MinOf({Rho(*n.b, t1, a, e), left}));
        }
        return MaxOf(vals);
      }
      case Op::kS:
        // The left operand on the window that starts at t'.
        for (int t1 : Times(n, t, a, e)) {
          std::vector<double> after;
          for (int t2 = t1 + 1; t2 <= t; ++t2) after.push_back(Rho(*n.a, t2, t1, e));
          vals.push_back(MinOf({Rho(*n.b, t1, a, e), MinOf(after)}));
        }
        return MaxOf(vals);
    }
    return std::nan("");
  }

  bool ComputeSat(const Node& n, int t, int a, int e) {
    auto sat = [&](const std::unique_ptr<Node>& c, int x) { return Sat(*c, x, a, e); };
    switch (n.op) {
      case Op::kTrue:
        return true;
      case Op::kFalse:
        return false;
      case Op::kAtom:
        for (std::size_t i = 0; i + 1 < n.sides.size(); ++i) {
          if (!(Margin(n, i, t) > 0)) return false;
        }
        return true;
      case Op::kNot:
        return !sat(n.a, t);
      case Op::kAnd:
        return sat(n.a, t) && sat(n.b, t);
      case Op::kOr:
        return sat(n.a, t) || sat(n.b, t);
      case Op::kImplies:
        return !sat(n.a, t) || sat(n.b, t);
      case Op::kIff:
        return sat(n.a, t) == sat(n.b, t);
      case Op::kXor:
        return sat(n.a, t) != sat(n.b, t);
      case Op::kNext:
        return t < e && sat(n.a, t + 1);
      case Op::kWeakNext:
        return t >= e || sat(n.a, t + 1);
      case Op::kY:
        return t > a && sat(n.a, t - 1);
      case Op::kZ:
        return t <= a || sat(n.a, t - 1);
      case Op::kRise:
        return sat(n.a, t) && (t == a || !sat(n.a, t - 1));
      case Op::kFall:
        return !sat(n.a, t) && (t == a || sat(n.a, t - 1));
      case Op::kF:
      case Op::kO:
        for (int x : Times(n, t, a, e)) {
          if (sat(n.a, x)) return true;
        }
        return false;
      case Op::kG:
      case Op::kH:
        for (int x : Times(n, t, a, e)) {
          if (!sat(n.a, x)) return false;
        }
        return true;
      case Op::kU:
      case Op::kT: {
        std::vector<int> times = n.op == Op::kU ? Times(n, t, a, e) : Times(Node{}, t, a, e);
        for (int t1 : times) {
          if (!Sat(*n.b, t1, a, e)) continue;
          bool all = true, any = false;
          for (int t2 = t; t2 < t1; ++t2) {
            bool s = Sat(*n.a, t2, a, t1);
            all = all && s;
            any = any || s;
          }
          if (n.op == Op::kU ? all : any) return true;
        }
        return false;
      }
      case Op::kS:
        for (int t1 : Times(n, t, a, e)) {
          if (!Sat(*n.b, t1, a, e)) continue;
          bool all = true;
          for (int t2 = t1 + 1; t2 <= t; ++t2) all = all && Sat(*n.a, t2, t1, e);
          if (all) return true;
        }
        return false;
    }
    return false;
  }

  const std::vector<std::vector<double>>& rows_;
  double rho_max_;
  Mode mode_;
  std::map<std::tuple<const Node*, int, int, int>, double> rho_memo_;
  std::map<std::tuple<const Node*, int, int, int>, bool> sat_memo_;
};

// Random formulas and their spec text. Every construct generated is counted in `coverage`.
class Generator {
 public:
  Generator(std::uint32_t seed, std::map<std::string, int>& coverage)
      : rng_(seed), coverage_(coverage) {}

  bool Coin(double p) { return std::uniform_real_distribution<double>(0, 1)(rng_) < p; }
  int Int(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }

  double GridValue() { return 0.5 * Int(-2, 2); }  // -1, -0.5, 0, 0.5, 1: many ties

  Side RandomSide(bool var) {
    Side s;
    if (var) {
      s.var = Int(0, 1);
    } else {
      s.value = GridValue();
    }
    return s;
  }

  std::unique_ptr<Node> Atom() {
    auto n = std::make_unique<Node>();
    n->op = Op::kAtom;
    static const char* kCmps[] = {"<", "<=", ">", ">="};
    if (Coin(0.2)) {
      // A chain `c < v < c` or `c < x < y`.
      n->sides = {RandomSide(false), RandomSide(true), RandomSide(Coin(0.3))};
      if (n->sides[2].var >= 0) n->sides[2].var = 1 - n->sides[1].var;
      n->cmps = {kCmps[Int(0, 3)], kCmps[Int(0, 3)]};
      coverage_["chain"]++;
    } else {
      int shape = Int(0, 2);  // var-const, const-var, var-var (two different fields)
      n->sides = {RandomSide(shape != 1), RandomSide(shape != 0)};
      if (shape == 2) n->sides[1].var = 1 - n->sides[0].var;
      n->cmps = {kCmps[Int(0, 3)]};
    }
    for (const std::string& c : n->cmps) coverage_["atom " + c]++;
    if (Coin(0.15)) {
      n->scale = 2;
      coverage_["scale"]++;
    }
    if (Coin(0.2)) {
      n->alias = "p" + std::to_string(names_++);
      coverage_["pred"]++;
    }
    return n;
  }

  std::unique_ptr<Node> Leaf() {
    int k = Int(0, 9);
    if (k == 0) {
      auto n = std::make_unique<Node>();
      n->op = Op::kTrue;
      coverage_["true"]++;
      return n;
    }
    if (k == 1) {
      auto n = std::make_unique<Node>();
      n->op = Op::kFalse;
      coverage_["false"]++;
      return n;
    }
    return Atom();
  }

  void MaybeBound(Node& n) {
    if (!Coin(0.5)) return;
    n.bounded = true;
    n.lo = Int(0, 3);
    n.hi = n.lo + Int(0, 3);
  }

  // A formula of depth at most `depth`; `temporal` forces a temporal operator at the top.
  std::unique_ptr<Node> Formula(int depth, bool temporal = false) {
    if (depth <= 0 && !temporal) return Leaf();
    if (!temporal && Coin(0.15)) return Leaf();
    static const Op kAll[] = {Op::kNot, Op::kAnd,  Op::kOr,       Op::kImplies, Op::kIff,
                              Op::kXor, Op::kNext, Op::kWeakNext, Op::kF,       Op::kG,
                              Op::kU,   Op::kT,    Op::kY,        Op::kZ,       Op::kO,
                              Op::kH,   Op::kS,    Op::kRise,     Op::kFall};
    static const Op kTemporal[] = {Op::kNext, Op::kWeakNext, Op::kF, Op::kG, Op::kU, Op::kT,
                                   Op::kY,    Op::kZ,        Op::kO, Op::kH, Op::kS};
    auto n = std::make_unique<Node>();
    do {
      n->op = temporal ? kTemporal[Int(0, 10)] : kAll[Int(0, 18)];
    } while (n->op == Op::kT && !then_);
    int sub = std::max(depth - 1, 0);
    switch (n->op) {
      case Op::kNot:
      case Op::kNext:
      case Op::kWeakNext:
      case Op::kY:
      case Op::kZ:
      case Op::kRise:
      case Op::kFall:
        n->a = Formula(sub);
        break;
      case Op::kF:
      case Op::kG:
      case Op::kO:
      case Op::kH:
        MaybeBound(*n);
        n->a = Formula(sub);
        break;
      case Op::kAnd:
      case Op::kOr:
      case Op::kImplies:
      case Op::kIff:
      case Op::kXor:
        n->a = Formula(sub);
        n->b = Formula(sub);
        break;
      case Op::kU:
      case Op::kT:
      case Op::kS: {
        if (n->op != Op::kT) MaybeBound(*n);
        // Often a temporal operator in the left operand, which reads truncated windows.
        bool temporal_left = Coin(0.5);
        n->a = Formula(sub, temporal_left);
        n->b = Formula(sub);
        if (temporal_left) coverage_[OpName(*n).substr(0, 1) + " with temporal left"]++;
        break;
      }
      default:
        break;
    }
    coverage_[OpName(*n)]++;
    if (Coin(0.08)) {
      n->alias = "g" + std::to_string(names_++);
      coverage_["named formula"]++;
    }
    return n;
  }

  static std::string OpName(const Node& n) {
    switch (n.op) {
      case Op::kNot:
        return "!";
      case Op::kAnd:
        return "&&";
      case Op::kOr:
        return "||";
      case Op::kImplies:
        return "->";
      case Op::kIff:
        return "<->";
      case Op::kXor:
        return "xor";
      case Op::kNext:
        return "X";
      case Op::kWeakNext:
        return "WX";
      case Op::kF:
        return n.bounded ? "F[]" : "F";
      case Op::kG:
        return n.bounded ? "G[]" : "G";
      case Op::kU:
        return n.bounded ? "U[]" : "U";
      case Op::kT:
        return "T";
      case Op::kY:
        return "Y";
      case Op::kZ:
        return "Z";
      case Op::kO:
        return n.bounded ? "O[]" : "O";
      case Op::kH:
        return n.bounded ? "H[]" : "H";
      case Op::kS:
        return n.bounded ? "S[]" : "S";
      case Op::kRise:
        return "rise";
      case Op::kFall:
        return "fall";
      default:
        return "leaf";
    }
  }

  // Binding strength per the language definition: 0 `<->` `xor`, 1 `->`, 2 `||`, 3 `&&`,
  // 4 `U` `T`, 5 prefix operators, 6 comparisons and primaries.
  static int Prec(const Node& n) {
    if (!n.alias.empty()) return 6;
    switch (n.op) {
      case Op::kIff:
      case Op::kXor:
        return 0;
      case Op::kImplies:
        return 1;
      case Op::kOr:
        return 2;
      case Op::kAnd:
        return 3;
      case Op::kU:
      case Op::kT:
      case Op::kS:
        return 4;
      case Op::kNot:
      case Op::kNext:
      case Op::kWeakNext:
      case Op::kF:
      case Op::kG:
      case Op::kY:
      case Op::kZ:
      case Op::kO:
      case Op::kH:
      case Op::kRise:
      case Op::kFall:
        return 5;
      default:
        return 6;
    }
  }

  static std::string Number(double v) {
    std::ostringstream out;
    out << v;
    return out.str();
  }

  std::string SideText(const Side& s) {
    return s.var >= 0 ? (s.var == 0 ? "x" : "y") : Number(s.value);
  }

  std::string Bounds(const Node& n) {
    return n.bounded ? "[" + std::to_string(n.lo) + "," + std::to_string(n.hi) + "]" : "";
  }

  // Prints `n` with the fewest parentheses the precedence rules allow (plus a few redundant
  // ones), so that the parser's precedence is exercised too.
  std::string Print(const Node& n, int min_prec) {
    std::string text;
    if (!n.alias.empty()) {
      definitions_ += (n.op == Op::kAtom ? "pred " : "formula ") + n.alias + " = " + Body(n) + "\n";
      text = n.alias;
    } else {
      text = Body(n);
    }
    if (Prec(n) < min_prec || Coin(0.05)) return "(" + text + ")";
    return text;
  }

  std::string Body(const Node& n) {
    bool words = Coin(0.3);
    if (words) coverage_["word form"]++;
    switch (n.op) {
      case Op::kTrue:
        return "true";
      case Op::kFalse:
        return "false";
      case Op::kAtom: {
        std::string text = SideText(n.sides[0]);
        for (std::size_t i = 0; i < n.cmps.size(); ++i) {
          text += " " + n.cmps[i] + " " + SideText(n.sides[i + 1]);
        }
        if (n.scale > 0) text += " scale " + Number(n.scale);
        return text;
      }
      case Op::kNot:
        return (words ? "not " : "!") + Print(*n.a, 5);
      case Op::kNext:
        return (words ? "next " : "X ") + Print(*n.a, 5);
      case Op::kWeakNext:
        return (words ? "wnext " : "WX ") + Print(*n.a, 5);
      case Op::kF:
        return (words ? "eventually" : "F") + Bounds(n) + " " + Print(*n.a, 5);
      case Op::kG:
        return (words ? "always" : "G") + Bounds(n) + " " + Print(*n.a, 5);
      case Op::kAnd:
        return Print(*n.a, 3) + (words ? " and " : " && ") + Print(*n.b, 4);
      case Op::kOr:
        return Print(*n.a, 2) + (words ? " or " : " || ") + Print(*n.b, 3);
      case Op::kImplies:
        return Print(*n.a, 2) + (words ? " implies " : " -> ") + Print(*n.b, 1);
      case Op::kIff:  // left-associative
        return Print(*n.a, 0) + (words ? " iff " : " <-> ") + Print(*n.b, 1);
      case Op::kXor:
        return Print(*n.a, 0) + " xor " + Print(*n.b, 1);
      case Op::kU:
        return Print(*n.a, 5) + (words ? " until" : " U") + Bounds(n) + " " + Print(*n.b, 4);
      case Op::kT:
        return Print(*n.a, 5) + (words ? " then " : " T ") + Print(*n.b, 4);
      case Op::kY:
        return (words ? "previous " : "Y ") + Print(*n.a, 5);
      case Op::kZ:
        return (words ? "wprevious " : "Z ") + Print(*n.a, 5);
      case Op::kO:
        return (words ? "once" : "O") + Bounds(n) + " " + Print(*n.a, 5);
      case Op::kH:
        return (words ? "historically" : "H") + Bounds(n) + " " + Print(*n.a, 5);
      case Op::kS:
        return Print(*n.a, 5) + (words ? " since" : " S") + Bounds(n) + " " + Print(*n.b, 4);
      case Op::kRise:
        return "rise " + Print(*n.a, 5);
      case Op::kFall:
        return "fall " + Print(*n.a, 5);
    }
    return "";
  }

  // Whether formulas may have T (which has no past mirror).
  void AllowThen(bool allow) { then_ = allow; }

  // The whole spec for formula `root`, named `phi` (and `also`, named `psi`).
  std::string Spec(const Node& root, Mode mode, double rho_max, const Node* also = nullptr) {
    definitions_.clear();
    std::string phi = Print(root, 0);
    std::string psi = also != nullptr ? Print(*also, 0) : "";
    std::string spec =
        mode == Mode::kUnbounded ? "state x, y\n" : "state x in [-2, 2], y in [-2, 2]\n";
    spec += definitions_;
    spec += "formula phi = " + phi + "\n";
    if (also != nullptr) spec += "formula psi = " + psi + "\n";
    if (mode == Mode::kNormalizeOff) spec += "option normalize = off\n";
    if (!std::isinf(rho_max)) spec += "option rho_max = " + Number(rho_max) + "\n";
    return spec;
  }

 private:
  std::mt19937 rng_;
  std::map<std::string, int>& coverage_;
  int names_ = 0;
  std::string definitions_;
  bool then_ = true;
};

std::string TrajectoryText(const std::vector<std::vector<double>>& rows) {
  std::string out;
  for (const auto& r : rows)
    out += "(" + Generator::Number(r[0]) + ", " + Generator::Number(r[1]) + ") ";
  return out;
}

TEST(InterpreterOracleTest, RandomFormulasAgreeWithANaiveEvaluator) {
  std::map<std::string, int> coverage;
  int failures = 0;
  constexpr int kCases = 600;
  for (int seed = 0; seed < kCases && failures < 5; ++seed) {
    Generator gen(static_cast<std::uint32_t>(seed) * 7919u + 1u, coverage);
    Mode mode = static_cast<Mode>(seed % 3);
    // Finite values of rho_max below some atoms' values check that it only stands for
    // `true` and empty windows and does not clip anything.
    double rho_max = std::array<double, 3>{kInf, 3, 0.25}[static_cast<std::size_t>(seed / 3 % 3)];
    std::unique_ptr<Node> root = gen.Formula(gen.Int(1, 4));
    std::string spec = gen.Spec(*root, mode, rho_max);

    int n = 1 + seed % 8;
    coverage["N=" + std::to_string(n)]++;
    std::vector<std::vector<double>> rows(static_cast<std::size_t>(n));
    for (auto& r : rows) r = {gen.GridValue(), gen.GridValue()};

    Compiled c = Compile(spec);
    if (!c.ok || c.model.FindFormula("phi") == nullptr) {
      ADD_FAILURE() << "spec does not compile:\n" << spec << c.Render();
      ++failures;
      continue;
    }
    std::vector<double> flat;
    for (const auto& r : rows) flat.insert(flat.end(), r.begin(), r.end());
    Interpreter interp(c.model, flat.data(), rows.size());
    NodeId phi = c.model.FindFormula("phi")->root;
    Oracle oracle(rows, rho_max, mode);

    bool ok = true;
    for (int a = 0; a < n && ok; ++a) {
      for (int e = a; e < n && ok; ++e) {
        for (int t = a; t <= e && ok; ++t) {  // every position of the window
          double got =
              interp.RobustnessAt(phi, static_cast<std::size_t>(t), static_cast<std::size_t>(a),
                                  static_cast<std::size_t>(e));
          double want = oracle.Rho(*root, t, a, e);
          bool sat = oracle.Sat(*root, t, a, e);
          if (got != want || (got > 0 && !sat) || (got < 0 && sat)) {
            ADD_FAILURE() << "seed " << seed << ", position " << t << " of [" << a << ", " << e
                          << "]: interpreter " << got << ", oracle " << want << ", Boolean " << sat
                          << "\nspec:\n"
                          << spec << "trajectory (x, y): " << TrajectoryText(rows);
            ok = false;
            ++failures;
          }
        }
      }
    }
  }
  // The generator reached every construct (a check of the test itself).
  for (const char* what : {"true",
                           "false",
                           "atom <",
                           "atom <=",
                           "atom >",
                           "atom >=",
                           "chain",
                           "scale",
                           "pred",
                           "!",
                           "&&",
                           "||",
                           "->",
                           "<->",
                           "xor",
                           "X",
                           "WX",
                           "F",
                           "F[]",
                           "G",
                           "G[]",
                           "U",
                           "U[]",
                           "T",
                           "U with temporal left",
                           "T with temporal left",
                           "S with temporal left",
                           "Y",
                           "Z",
                           "O",
                           "O[]",
                           "H",
                           "H[]",
                           "S",
                           "S[]",
                           "rise",
                           "fall",
                           "named formula",
                           "word form",
                           "N=1",
                           "N=2",
                           "N=3",
                           "N=4",
                           "N=5",
                           "N=6",
                           "N=7",
                           "N=8"}) {
    EXPECT_GT(coverage[what], 0) << what;
  }
}

// The time mirror (docs/language.md, "Time reversal"): X and Y, WX and Z, F and O, G and H,
// U and S swapped (bounds kept); rise p, which is p && !Y p, becomes p && !X p, and fall p
// (!p && Z p) becomes !p && WX p. Names are dropped (the mirror defines none).
std::unique_ptr<Node> Mirror(const Node& n) {
  auto m = std::make_unique<Node>();
  m->op = n.op;
  m->sides = n.sides;
  m->cmps = n.cmps;
  m->scale = n.scale;
  m->bounded = n.bounded;
  m->lo = n.lo;
  m->hi = n.hi;
  if (n.a) m->a = Mirror(*n.a);
  if (n.b) m->b = Mirror(*n.b);
  auto unary = [](Op op, std::unique_ptr<Node> a) {
    auto u = std::make_unique<Node>();
    u->op = op;
    u->a = std::move(a);
    return u;
  };
  switch (n.op) {
    case Op::kNext:
      m->op = Op::kY;
      break;
    case Op::kY:
      m->op = Op::kNext;
      break;
    case Op::kWeakNext:
      m->op = Op::kZ;
      break;
    case Op::kZ:
      m->op = Op::kWeakNext;
      break;
    case Op::kF:
      m->op = Op::kO;
      break;
    case Op::kO:
      m->op = Op::kF;
      break;
    case Op::kG:
      m->op = Op::kH;
      break;
    case Op::kH:
      m->op = Op::kG;
      break;
    case Op::kU:
      m->op = Op::kS;
      break;
    case Op::kS:
      m->op = Op::kU;
      break;
    case Op::kRise:
    case Op::kFall: {
      const bool rise = n.op == Op::kRise;
      std::unique_ptr<Node> p = std::move(m->a);
      std::unique_ptr<Node> q = Mirror(*n.a);
      m->op = Op::kAnd;
      m->a = rise ? std::move(p) : unary(Op::kNot, std::move(p));
      m->b = rise ? unary(Op::kNot, unary(Op::kNext, std::move(q)))
                  : unary(Op::kWeakNext, std::move(q));
      break;
    }
    default:
      break;
  }
  return m;
}

// Compares rho(phi, t, a, e) on `rows` with rho(psi, N-1-t, N-1-e, N-1-a) on the reversed
// rows (on `mirror_model`'s graph) at every position of every window; reports the first
// difference with `seed` and `spec`. Returns whether they all agree.
bool AgreesWithItsMirror(const Model& model, NodeId phi, const Model& mirror_model, NodeId psi,
                         const std::vector<std::vector<double>>& rows, int seed,
                         const std::string& spec) {
  std::vector<double> flat, reversed;
  for (const auto& r : rows) flat.insert(flat.end(), r.begin(), r.end());
  for (auto it = rows.rbegin(); it != rows.rend(); ++it) {
    reversed.insert(reversed.end(), it->begin(), it->end());
  }
  Interpreter forward(model, flat.data(), rows.size());
  Interpreter backward(mirror_model, reversed.data(), rows.size());
  const std::size_t last = rows.size() - 1;
  for (std::size_t a = 0; a <= last; ++a) {
    for (std::size_t e = a; e <= last; ++e) {
      for (std::size_t t = a; t <= e; ++t) {
        const double x = forward.RobustnessAt(phi, t, a, e);
        const double y = backward.RobustnessAt(psi, last - t, last - e, last - a);
        if (x == y || (std::isnan(x) && std::isnan(y))) continue;
        ADD_FAILURE() << "seed " << seed << ", position " << t << " of [" << a << ", " << e
                      << "]: " << x << ", mirrored " << y << "\nspec:\n"
                      << spec << "trajectory (x, y): " << TrajectoryText(rows);
        return false;  // one report per case
      }
    }
  }
  return true;
}

TEST(InterpreterOracleTest, PastFormulasAreTheTimeMirrorsOfFutureOnes) {
  // rho(phi, t, a, e; s) = rho(mirror(phi), N-1-t, N-1-e, N-1-a; s') with s'_x = s_{N-1-x},
  // for every position and window, temporal operands (and truncated windows) included.
  std::map<std::string, int> coverage;
  int failures = 0;
  int past_at_end = 0;  // cases with a past operator at the root, read at the last step
  for (int seed = 0; seed < 400 && failures < 5; ++seed) {
    Generator gen(static_cast<std::uint32_t>(seed) * 104729u + 7u, coverage);
    gen.AllowThen(false);
    const Mode mode = static_cast<Mode>(seed % 3);
    const double rho_max =
        std::array<double, 3>{kInf, 3, 0.25}[static_cast<std::size_t>(seed / 3 % 3)];
    std::unique_ptr<Node> root = gen.Formula(gen.Int(1, 4), seed % 2 == 0);
    std::unique_ptr<Node> mirror = Mirror(*root);
    std::string spec = gen.Spec(*root, mode, rho_max, mirror.get());
    const int n = 1 + seed % 7;
    std::vector<std::vector<double>> rows(static_cast<std::size_t>(n));
    for (auto& r : rows) r = {gen.GridValue(), gen.GridValue()};
    Compiled c = Compile(spec);
    ASSERT_TRUE(c.ok) << spec << c.Render();
    const NodeId phi = c.model.FindFormula("phi")->root, psi = c.model.FindFormula("psi")->root;
    past_at_end += IsPastOp(root->op);
    if (!AgreesWithItsMirror(c.model, phi, c.model, psi, rows, seed, spec)) ++failures;
  }
  EXPECT_GT(past_at_end, 20);
  for (const char* what :
       {"Y", "Z", "O", "O[]", "H", "H[]", "S", "S[]", "rise", "fall", "X", "WX", "F[]", "G[]", "U",
        "U[]", "S with temporal left", "U with temporal left"}) {
    EXPECT_GT(coverage[what], 0) << what;
  }
}

// The kernels' time mirror (FormulaGraph::TimeMirror, lower.cc) swaps the operators in the graph,
// T with its past mirror (which the language cannot spell) included: the same identity holds
// for random formulas with T, evaluated on the mirrored graph.
TEST(InterpreterOracleTest, TheGraphsTimeMirrorHasTheMirroredValuesWithT) {
  std::map<std::string, int> coverage;
  int failures = 0, with_then = 0;
  for (int seed = 0; seed < 300 && failures < 5; ++seed) {
    Generator gen(static_cast<std::uint32_t>(seed) * 7919u + 3u, coverage);
    gen.AllowThen(true);
    const Mode mode = static_cast<Mode>(seed % 3);
    const double rho_max =
        std::array<double, 3>{kInf, 3, 0.25}[static_cast<std::size_t>(seed / 3 % 3)];
    std::unique_ptr<Node> root = gen.Formula(gen.Int(1, 4), seed % 2 == 0);
    const std::string spec = gen.Spec(*root, mode, rho_max);
    const int n = 1 + seed % 6;
    std::vector<std::vector<double>> rows(static_cast<std::size_t>(n));
    for (auto& r : rows) r = {gen.GridValue(), gen.GridValue()};
    Compiled c = Compile(spec);
    ASSERT_TRUE(c.ok) << spec << c.Render();
    Model mirrored = c.model;
    mirrored.formulas = c.model.formulas.TimeMirror();
    for (const FormulaNode& node : c.model.formulas.nodes()) {
      with_then += node.op == FormulaOp::kThen ? 1 : 0;
    }
    const NodeId phi = c.model.FindFormula("phi")->root;
    if (!AgreesWithItsMirror(c.model, phi, mirrored, phi, rows, seed, spec)) ++failures;
  }
  EXPECT_GT(with_then, 50);
}

// The infinite-robustness warning (infinity_check.h, issue 17: 21) is sound: a random formula
// without it is finite on long trajectories with rho_max = inf. (Bounds here are at most 6,
// depth at most 4, so 80 steps are beyond every window the analysis distinguishes.) It is
// also not vacuous: some warned formulas are seen to be infinite.
TEST(InterpreterOracleTest, NoInfinityWarningMeansFiniteOnLongTrajectories) {
  std::map<std::string, int> coverage;
  int warned = 0, seen_infinite = 0;
  for (int seed = 0; seed < 150; ++seed) {
    Generator gen(static_cast<std::uint32_t>(seed) * 104729u + 3u, coverage);
    std::unique_ptr<Node> root = gen.Formula(gen.Int(1, 4));
    std::string spec = gen.Spec(*root, Mode::kUnbounded, kInf);
    Compiled c = Compile(spec);
    ASSERT_TRUE(c.ok) << spec << c.Render();
    bool warns = false;
    for (const Diagnostic& d : c.diags->all()) {
      warns |= d.message.find("formula `phi` can evaluate to") != std::string::npos;
    }
    NodeId phi = c.model.FindFormula("phi")->root;
    for (int trial = 0; trial < 3; ++trial) {
      std::vector<double> flat;
      for (int t = 0; t < 80; ++t) flat.insert(flat.end(), {gen.GridValue(), gen.GridValue()});
      double rho = Interpreter(c.model, flat.data(), 80).Robustness(phi);
      if (!warns) {
        EXPECT_FALSE(std::isinf(rho)) << "seed " << seed << ": " << rho << "\n" << spec;
      }
      if (warns && std::isinf(rho)) ++seen_infinite;
    }
    warned += warns ? 1 : 0;
  }
  EXPECT_GT(warned, 0);
  EXPECT_GT(seen_infinite, 0);
}

}  // namespace
}  // namespace tltl

// The square roots after the sweep (argument_sweep.h; docs/codegen.md, "Square roots after the
// sweep"): which formulas' value kernels sweep distance atoms on their square roots'
// arguments, in which direction, and which must not (a shared atom or root, a bounded window,
// a negation above, a root that is not of a sum of squares). The values themselves are the
// differential test's (tests/codegen, the edge-case spec's top-layer formulas).
#include <gtest/gtest.h>

#include <string>

#include "lower.h"
#include "test_util.h"

namespace tltl {
namespace {

constexpr const char* kHeader =
    "state x, y\n"
    "pred d = dist([x, y], [0.5, 0]) < 1\n"
    "pred e = dist([x, y], [0, 0.5]) > 0.25\n"
    "pred c = dist([x, y], [1, 1]) < 0.5\n";

using testing::Planned;

// The plan of the spec's only formula `f`.
Planned Plan(const std::string& formula) { return testing::Plan(kHeader, formula); }

std::size_t ArgumentsOnly(const FormulaPlan& plan) {
  std::size_t count = 0;
  for (NodeId j : plan.kernel.atoms) count += plan.args.arg_only[j] ? 1 : 0;
  return count;
}

TEST(ArgumentSweep, TaskOneTakesEveryRootAfterTheLoop) {
  const Planned p = Plan("F G d && G (e && c)");
  ASSERT_TRUE(p.plan.args.used);
  EXPECT_EQ(ArgumentsOnly(p.plan), 3u);
  EXPECT_TRUE(p.plan.args.roots.empty());  // so one step at a time, no blocks
  EXPECT_TRUE(p.plan.args.atoms.empty());
  EXPECT_EQ(p.plan.args.hoisted.size(), 2u);
  EXPECT_EQ(p.plan.args.after.size(), 1u);  // the root's &&
  // G (e && c) distributes: one channel per atom; F G d is one more.
  EXPECT_EQ(p.plan.args.channels.size(), 3u);
  EXPECT_TRUE(p.plan.args.kept.empty());
}

TEST(ArgumentSweep, TheDirectionFollowsTheAtom) {
  // d = (1 - sqrt(E)) is decreasing in E: G d is h(max E). e = (sqrt(E) - 0.25) increases.
  const Planned less = Plan("G d");
  ASSERT_TRUE(less.plan.args.used);
  ASSERT_EQ(less.plan.args.channels.size(), 1u);
  EXPECT_TRUE(less.plan.args.channels[0].max);
  const Planned greater = Plan("G e");
  ASSERT_TRUE(greater.plan.args.used);
  ASSERT_EQ(greater.plan.args.channels.size(), 1u);
  EXPECT_FALSE(greater.plan.args.channels[0].max);
  // F G d: G's running value is a max of arguments, F's a min.
  const Planned fg = Plan("F G d");
  ASSERT_TRUE(fg.plan.args.used);
  ASSERT_EQ(fg.plan.args.channels.size(), 1u);
  EXPECT_FALSE(fg.plan.args.channels[0].max);
  ASSERT_EQ(fg.plan.args.arg_nodes.size(), 2u);  // the atom and G
  EXPECT_TRUE(fg.plan.args.arg_max[fg.plan.args.arg_nodes[1]]);
}

TEST(ArgumentSweep, BothOperandsOfALeafRunOnArguments) {
  // && is not F's lattice operator: d && F d is one leaf, and d, F d and the && all run on
  // arguments (F d on its own running value).
  const Planned p = Plan("F (d && F d)");
  ASSERT_TRUE(p.plan.args.used);
  EXPECT_EQ(p.plan.args.arg_nodes.size(), 3u);
  ASSERT_EQ(p.plan.args.channels.size(), 1u);
  EXPECT_EQ(p.plan.args.channels[0].leaves.size(), 1u);
}

TEST(ArgumentSweep, OtherOperandsOfTheTopLayerAreKeptUnlessAStateHoldsTheirValue) {
  // The unbounded U and F (rho_max infinite) hold their values at step 0 in their states.
  const Planned p = Plan("G d && ((x > 0) U (y > 0)) || F (y < 0.5)");
  ASSERT_TRUE(p.plan.args.used);
  EXPECT_EQ(ArgumentsOnly(p.plan), 1u);
  EXPECT_TRUE(p.plan.args.kept.empty());
  EXPECT_EQ(p.plan.args.atoms.size(), 3u);  // x > 0, y > 0, y < 0.5
  // An atom and an X are values of the latest step only.
  const Planned q = Plan("G d && (x > 0) && X (y > 0)");
  ASSERT_TRUE(q.plan.args.used);
  EXPECT_EQ(q.plan.args.kept.size(), 2u);
}

TEST(ArgumentSweep, AnAtomTheRestOfTheFormulaReadsIsNotSweptOnItsArgument) {
  EXPECT_FALSE(Plan("G d && (d U (x > 0))").plan.args.used);
  EXPECT_FALSE(Plan("G d && X d").plan.args.used);
  // Only the other hoisted F reads it: both sweep it on its argument.
  const Planned both = Plan("G d && F d");
  ASSERT_TRUE(both.plan.args.used);
  EXPECT_EQ(both.plan.args.hoisted.size(), 2u);
}

TEST(ArgumentSweep, ARootTheRestOfTheFormulaTakesIsNotHoisted) {
  // dist([x, y], [0.5, 0]) > 2 under U takes the same root as d.
  EXPECT_FALSE(Plan("G d && ((x > 0) U (dist([x, y], [0.5, 0]) > 2))").plan.args.used);
}

TEST(ArgumentSweep, OnlyUnboundedFAndGBelowAnAndOrTopLayer) {
  EXPECT_FALSE(Plan("!(G d)").plan.args.used);
  EXPECT_FALSE(Plan("G d -> G e").plan.args.used);
  EXPECT_FALSE(Plan("G[0, 5] d").plan.args.used);
  EXPECT_FALSE(Plan("G (F[0, 3] d)").plan.args.used);
  EXPECT_FALSE(Plan("F (d && F (e && F c))").plan.args.used);  // the goal sequence
  EXPECT_FALSE(Plan("G (d || e)").plan.args.used);             // G over || does not distribute
  EXPECT_TRUE(Plan("F (d || e)").plan.args.used);
  EXPECT_TRUE(Plan("G (d && F d)").plan.args.used);  // one atom's && below G
}

TEST(ArgumentSweep, OnlyRootsOfSumsOfSquaresThroughMonotoneSteps) {
  EXPECT_FALSE(Plan("G (sqrt(abs(x)) < 1)").plan.args.used);  // not a sum of squares
  EXPECT_TRUE(Plan("G (sqrt(x * x + 1) < 1.5)").plan.args.used);
  EXPECT_TRUE(Plan("G (-norm([x, y]) > -2)").plan.args.used);  // a negation
  // A product below a sum may be one FMA in the loop: not spelled again after it.
  EXPECT_FALSE(Plan("G (2 * norm([x, y]) - 1 < 0.5)").plan.args.used);
}

}  // namespace
}  // namespace tltl

// The value kernels' top layer after the loop (top_layer.h; docs/codegen.md, "The top layer
// after the loop"): which nodes wait until after the loop, which operands are kept in a state
// of their own (and which are read from the sweep's states), the value kernel's step cost, and
// where it is not used (a root that is not && or ||, past-time loops, square roots after the
// sweep). The values are the differential tests' (tests/codegen), whose value kernels run it.
#include <gtest/gtest.h>

#include <string>

#include "lower.h"
#include "test_util.h"

namespace tltl {
namespace {

constexpr const char* kHeader = "state x, y\noption normalize = off\n";

using testing::Planned;

Planned Plan(const std::string& formula, const std::string& options = "") {
  return testing::Plan(kHeader + options, formula);
}

// The ops of the kept operands, in plan order.
std::vector<FormulaOp> KeptOps(const FormulaPlan& plan) {
  std::vector<FormulaOp> ops;
  for (NodeId id : plan.top.kept) ops.push_back(plan.graph[id].op);
  return ops;
}

TEST(TopLayer, ConjunctionsOfStatesKeepNothing) {
  // Task 2's shape: T, U and G under a chain of &&, rho_max infinite.
  const Planned p = Plan("((x < 0) T (y > 0)) && ((y < 0) U (x > 0)) && G (x < 0.5) && F (y > 1)");
  ASSERT_TRUE(p.plan.top.used());
  EXPECT_EQ(p.plan.top.after.size(), 3u);
  EXPECT_TRUE(p.plan.top.skipped[p.plan.kernel.root]);
  EXPECT_EQ(p.plan.top.after.back(), p.plan.kernel.root);  // children first
  // A T that is not NaN-covered computes its value from its state: then it is kept.
  const NodeId t = p.plan.graph[p.plan.graph[p.plan.graph[p.plan.kernel.root].a].a].a;
  ASSERT_EQ(p.plan.graph[t].op, FormulaOp::kThen);
  EXPECT_EQ(p.plan.top.kept.size(), p.plan.node(t).covered ? 0u : 1u);
  EXPECT_EQ(p.plan.top.step.minmax, p.plan.step.minmax - 3);
  EXPECT_EQ(p.plan.top.step.state_doubles,
            p.plan.step.state_doubles + static_cast<int>(p.plan.top.kept.size()));
}

TEST(TopLayer, AtomsAndNextAreKept) {
  const Planned p = Plan("(x < 0) && X (y > 0) || G (x > 1)");
  ASSERT_TRUE(p.plan.top.used());
  EXPECT_EQ(p.plan.top.after.size(), 2u);  // the && and the ||
  EXPECT_EQ(KeptOps(p.plan), (std::vector<FormulaOp>{FormulaOp::kAtom, FormulaOp::kNext}));
  EXPECT_EQ(p.plan.top.step.state_doubles, p.plan.step.state_doubles + 2);
}

TEST(TopLayer, AnUntilIsKeptWhenRhoMaxIsFinite) {
  const std::string f = "(x < 0) U (y > 0) && G (x < 1)";
  EXPECT_TRUE(Plan(f).plan.top.kept.empty());
  const Planned finite = Plan(f, "option rho_max = 0.75\n");
  EXPECT_EQ(KeptOps(finite.plan), (std::vector<FormulaOp>{FormulaOp::kUntil}));
  // Bounded windows compute their value at each step: kept.
  EXPECT_EQ(KeptOps(Plan("G[0, 3] (x < 0) && F[0, 20] (y > 0)").plan),
            (std::vector<FormulaOp>{FormulaOp::kAlways, FormulaOp::kEventually}));
}

TEST(TopLayer, ANodeTheRestAlsoReadsIsSteppedAndReadFromItsState) {
  // The inner && is under F, so it is stepped; G (x < 0) is the root's operand too.
  const Planned p = Plan("G (x < 0) && F (G (x < 0) && (y > 0))");
  ASSERT_TRUE(p.plan.top.used());
  ASSERT_EQ(p.plan.top.after.size(), 1u);
  const NodeId f = p.plan.graph[p.plan.kernel.root].b;
  ASSERT_EQ(p.plan.graph[f].op, FormulaOp::kEventually);
  EXPECT_FALSE(p.plan.top.skipped[p.plan.graph[f].a]);
  EXPECT_TRUE(p.plan.top.kept.empty());
}

TEST(TopLayer, NotUsedWithoutATopLatticeNode) {
  EXPECT_FALSE(Plan("G (x < 0)").plan.top.used());
  EXPECT_FALSE(Plan("!(G (x < 0) && F (y > 0))").plan.top.used());
  EXPECT_FALSE(Plan("G (x < 0) -> F (y > 0)").plan.top.used());
}

TEST(TopLayer, NotUsedWithSeveralLoopsOrSquareRootsAfterTheSweep) {
  const Planned past = Plan("G (x < 0) && ((y > 0) S (x > 0))");
  ASSERT_TRUE(past.plan.has_forward());
  EXPECT_FALSE(past.plan.top.used());
  const Planned roots = Plan("F G (dist([x, y], [0.5, 0]) < 1) && G (x < 0)");
  ASSERT_TRUE(roots.plan.args.used);
  EXPECT_FALSE(roots.plan.top.used());
  EXPECT_EQ(roots.plan.args.after.size(), 1u);  // its own top layer
}

}  // namespace
}  // namespace tltl

// Unit tests of the interpreter's cost model (interpreter_cost.h): nested U is ~n^4, the work
// of a run is summed over its formulas (shared subformulas once), and memory is estimated.
#include "interpreter_cost.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "test_util.h"

namespace tltl {
namespace {

using ::tltl::testing::Compile;
using ::tltl::testing::Compiled;

std::vector<NodeId> Roots(const Model& model) {
  std::vector<NodeId> roots;
  for (const FormulaDef& f : model.outputs) roots.push_back(f.root);
  return roots;
}

double Operations(const std::string& source, std::size_t n) {
  Compiled c = Compile(source);
  EXPECT_TRUE(c.ok) << c.Render();
  return EstimateInterpreterCost(c.model, Roots(c.model), n).operations;
}

// Regression (issue 17, 12): `(p U q) U r` was estimated n^3 per U; its inner U is read on
// every window [a, e] and costs ~n^4/24 (700 steps took 89 s with no error).
TEST(InterpreterCostTest, LeftNestedUntilIsQuartic) {
  const std::string spec = "state s\nformula u = ((s > 0) U (s > 1)) U (s < 0)\n";
  double at700 = Operations(spec, 700);
  EXPECT_GT(at700, 700.0 * 700 * 700 * 700 / 24);
  EXPECT_GT(at700, kMaxInterpreterOperations);
  EXPECT_NEAR(Operations(spec, 1400) / at700, 16, 0.5);
  // Right-nested, the inner U reads suffixes only: ~n^3/6 each.
  double right = Operations("state s\nformula u = (s > 0) U ((s > 1) U (s < 0))\n", 700);
  EXPECT_LT(right, kMaxInterpreterOperations);
  EXPECT_NEAR(Operations("state s\nformula u = (s > 0) U ((s > 1) U (s < 0))\n", 1400) / right, 8,
              0.3);
}

// Regression (issue 17, 12): the limit was checked per formula, so 200 formulas `G F` on
// 20000 steps, each under it, ran for 5 minutes. The run's work is their sum.
TEST(InterpreterCostTest, WorkIsSummedOverTheFormulas) {
  std::string one = "state s\nformula g0 = G F (s > 0)\n";
  std::string many = "state s\n";
  for (int i = 0; i < 200; ++i) {
    many += "formula g" + std::to_string(i) + " = G F (s > " + std::to_string(i) + ")\n";
  }
  double single = Operations(one, 20000);
  EXPECT_LT(single, kMaxInterpreterOperations);
  double all = Operations(many, 20000);
  EXPECT_GT(all, kMaxInterpreterOperations);
  EXPECT_NEAR(all / single, 200, 1);
  // A subformula shared by two formulas is evaluated once (one memo for the run).
  double shared = Operations("state s\nformula a = G F (s > 0)\nformula b = !G F (s > 0)\n", 20000);
  EXPECT_LT(shared, 1.01 * single);
}

TEST(InterpreterCostTest, BoundedWindowsCostTheirWidth) {
  double wide = Operations("state s\nformula f = G F (s > 0)\n", 100000);
  double narrow = Operations("state s\nformula f = G F[0, 9] (s > 0)\n", 100000);
  EXPECT_LT(narrow, wide / 1000);
  EXPECT_LT(narrow, 100000.0 * 30);
}

// An unbounded U reads its left operand on n^2/2 windows: on 20000 steps that is few
// operations at the root but gigabytes of memo.
TEST(InterpreterCostTest, MemoryOfTheLeftOperandOfUntil) {
  Compiled c = Compile("state s\nformula u = (s > 0 && s < 5) U (s > 1)\n");
  ASSERT_TRUE(c.ok) << c.Render();
  InterpreterCost cost = EstimateInterpreterCost(c.model, Roots(c.model), 20000);
  EXPECT_LT(cost.operations, kMaxInterpreterOperations);
  EXPECT_GT(cost.memo_bytes, kMaxInterpreterMemoBytes);
  cost = EstimateInterpreterCost(c.model, Roots(c.model), 2000);
  EXPECT_LT(cost.memo_bytes, kMaxInterpreterMemoBytes);
}

}  // namespace
}  // namespace tltl

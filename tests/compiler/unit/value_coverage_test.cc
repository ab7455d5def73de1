// The value kernels' own NaN coverage (lower.h, LowerFormula with value_kernels; docs/codegen.md,
// "The NaN flag"): for a formula of finite horizon H, NAME and NAME_batch read the rows
// 0..min(n-1, H) only, so an atom their value consumes at every one of those rows is NaN-checked
// there too, while the kernels over time (the signal reads every suffix of all n rows) keep the
// formula's plan. Which atoms, and where not. The values are the differential tests'
// (tests/codegen: a NaN at every position of short trajectories, every kernel kind).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "lower.h"
#include "test_util.h"

namespace tltl {
namespace {

constexpr const char* kHeader = "state x, y\noption normalize = off\n";

struct Plans {
  testing::Compiled spec;
  FormulaPlan all, value;
};

Plans PlanBoth(const std::string& formula) {
  Plans p{testing::Compile(std::string(kHeader) + "formula f = " + formula + "\n"), {}, {}};
  EXPECT_TRUE(p.spec.ok) << p.spec.Render();
  if (p.spec.ok) {
    p.all = LowerFormula(p.spec.model, p.spec.model.outputs[0]);
    p.value = LowerFormula(p.spec.model, p.spec.model.outputs[0], /*value_kernels=*/true);
  }
  return p;
}

TEST(ValueCoverage, AWindowFromZeroAtTheRootCoversItsAtom) {
  const Plans p = PlanBoth("G[0, 100] (x < 0.5)");
  EXPECT_TRUE(p.all.flagged_atoms.empty());
  EXPECT_EQ(p.value.flagged_atoms.size(), 1u);
  EXPECT_TRUE(p.value.node(p.value.kernel.root).covered);
  EXPECT_FALSE(p.all.node(p.all.kernel.root).covered);
}

TEST(ValueCoverage, NestedWindowsAddTheirBounds) {
  // F[0,10] at steps 0..0 consumes G[0,10] at 0..10, which consumes the atom at 0..20 = H.
  EXPECT_EQ(PlanBoth("F[0, 10] G[0, 10] (x < 0.5)").value.flagged_atoms.size(), 1u);
  EXPECT_EQ(PlanBoth("!(F[0, 10] (x < 0.5)) || G[0, 10] (x < 0.5)").value.flagged_atoms.size(), 1u);
}

TEST(ValueCoverage, OnlyTheAtomsReadToTheHorizon) {
  // H = 20: x < 0.5 is consumed at rows 0..10 only (a NaN at row 15 does not reach the value).
  const Plans p = PlanBoth("G[0, 10] (x < 0.5) && F[0, 20] (y > 0)");
  ASSERT_EQ(p.value.flagged_atoms.size(), 1u);
  const FormulaNode& root = p.value.graph[p.value.kernel.root];
  EXPECT_EQ(p.value.flagged_atoms[0], p.value.graph[p.value.graph[root.b].a].a);  // y > 0
  EXPECT_FALSE(p.value.node(root.a).covered);
  EXPECT_TRUE(p.value.node(root.b).covered);
}

TEST(ValueCoverage, NotWhereTheRowsFromZeroAreNotAllConsumed) {
  EXPECT_TRUE(PlanBoth("G[1, 10] (x < 0.5)").value.flagged_atoms.empty());    // row 0 unread
  EXPECT_TRUE(PlanBoth("X G[0, 10] (x < 0.5)").value.flagged_atoms.empty());  // nor under X
  EXPECT_TRUE(PlanBoth("(x < 0) U[0, 10] (y > 0)").value.flagged_atoms.empty());
  // An infinite horizon: the plans are the formula's, flag for flag.
  const Plans u = PlanBoth("G (x < 0.5) && F[0, 5] (y > 0)");
  EXPECT_EQ(u.value.flagged_atoms, u.all.flagged_atoms);
}

}  // namespace
}  // namespace tltl

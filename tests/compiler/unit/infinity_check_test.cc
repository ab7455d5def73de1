// Unit tests of the infinite-robustness warning (infinity_check.h): the warning is given
// exactly when the interpreter finds +inf or -inf on long trajectories, for operators and
// windows that can and cannot produce infinities, and never with a finite rho_max.
#include "infinity_check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "interpreter.h"
#include "test_util.h"

namespace tltl {
namespace {

using ::tltl::testing::Compile;
using ::tltl::testing::Compiled;

struct Case {
  const char* formula;
  bool warns;
};

// Regression (issue 17, 21): `G X p` and an empty bounded window gave -inf with no warning,
// and Train stopped at iteration 0.
TEST(InfinityCheckTest, WarnsExactlyWhenLongTrajectoriesAreInfinite) {
  const Case cases[] = {
      {"G X (x > 0)", true},
      {"G F[5, 9] (x > 0)", true},
      {"G G[1, 2] (x > 0)", false},  // its empty window near the end is +inf, which G hides
      {"F true", true},
      {"!G X (x > 0)", true},
      {"G (x > 0 U X (x < 1))", true},
      {"G (x > 0 U[2, 4] (x < 1))", true},
      {"G (x > 0 T x < 1)", true},
      {"F[5, 9] (x > 0)", false},
      {"X (x > 0)", false},
      {"G F[0, 3] (x > 0)", false},
      {"x > 0 T x < 1", false},
      {"G (x > 0 -> X (x < 1))", false},
      {"(X (x > 0)) U (x < 1)", false},
      {"G !X (x > 0)", false},
      {"G[0, 1] X (x > 0)", false},
      {"x > 0 U X (x < 1)", false},
      {"F G (x > 0) && G (x < 3)", false},
  };
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> value(-2, 2);
  for (const Case& c : cases) {
    Compiled compiled = Compile(std::string("state x\nformula f = ") + c.formula + "\n");
    ASSERT_TRUE(compiled.ok) << compiled.Render();
    bool warned = compiled.Count(Severity::kWarning) > 0;
    // The interpreter on random 40-step trajectories: infinite at least once?
    bool infinite = false;
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<double> states(40);
      for (double& s : states) s = value(rng);
      Interpreter interp(compiled.model, states.data(), states.size());
      infinite |= std::isinf(interp.Robustness(compiled.model.outputs[0].root));
    }
    EXPECT_EQ(warned, infinite) << c.formula << "\n" << compiled.Render();
    EXPECT_EQ(warned, c.warns) << c.formula << "\n" << compiled.Render();
  }
}

TEST(InfinityCheckTest, NamesTheFormulaAndTheOption) {
  Compiled c = Compile("state x\nformula ok = F (x > 0)\nformula bad = G X (x > 0)\n");
  ASSERT_TRUE(c.ok) << c.Render();
  EXPECT_EQ(c.Count(Severity::kWarning), 1);
  EXPECT_TRUE(::tltl::testing::HasDiag(c, Severity::kWarning,
                                       "formula `bad` can evaluate to -inf however long", 3, 9));
  EXPECT_TRUE(
      ::tltl::testing::HasDiag(c, Severity::kWarning, "set a finite `option rho_max`", 3, 9));
}

TEST(InfinityCheckTest, NoWarningWithAFiniteRhoMax) {
  Compiled c = Compile("state x\noption rho_max = 10\nformula bad = G X (x > 0)\n");
  ASSERT_TRUE(c.ok) << c.Render();
  EXPECT_EQ(c.Count(Severity::kWarning), 0) << c.Render();
}

// Huge bounds do not make the analysis slow or overflow.
TEST(InfinityCheckTest, HugeBounds) {
  Compiled c = Compile("state x\nformula f = G F[999999000, 1000000000] (x > 0)\n");
  ASSERT_TRUE(c.ok) << c.Render();
  EXPECT_EQ(c.Count(Severity::kWarning), 1) << c.Render();
}

}  // namespace
}  // namespace tltl

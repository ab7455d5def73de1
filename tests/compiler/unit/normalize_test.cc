// Unit tests of normalization (normalize.h): each atom's scale is the width of its margin's
// interval over the declared state bounds, 1 without bounds or with `normalize = off`, and an
// explicit `scale` wins; bad widths are errors, and mixing scaled and unscaled atoms in one
// formula is a warning. Expected widths are worked out by hand in the comments.
#include "normalize.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "test_util.h"

namespace tltl {
namespace {

using ::tltl::testing::Compile;
using ::tltl::testing::Compiled;
using ::tltl::testing::HasDiag;
using ::tltl::testing::HasError;
using ::tltl::testing::Rho;

// The single atom of a spec that must compile.
Atom OnlyAtom(const std::string& spec) {
  Compiled c = Compile(spec);
  EXPECT_TRUE(c.ok) << c.Render();
  EXPECT_EQ(c.model.atoms.size(), 1u);
  if (c.model.atoms.size() != 1) return {};
  return c.model.atoms[0];
}

TEST(NormalizeTest, SingleBoundedField) {
  // x in [0, 10]: the margin 5 - x ranges over [-5, 5], so w = 10.
  const char* spec = "state x in [0, 10]\nformula f = x < 5";
  Atom a = OnlyAtom(spec);
  EXPECT_EQ(a.scale_kind, ScaleKind::kNormalized);
  EXPECT_DOUBLE_EQ(a.scale, 10);
  EXPECT_DOUBLE_EQ(a.margin_range.lo, -5);
  EXPECT_DOUBLE_EQ(a.margin_range.hi, 5);
  EXPECT_TRUE(a.reads_state);
  EXPECT_DOUBLE_EQ(Rho(spec, {{2}}), 0.3);  // (5 - 2) / 10
}

TEST(NormalizeTest, GreaterThan) {
  // x in [0, 10]: x - 4 ranges over [-4, 6], w = 10.
  Atom a = OnlyAtom("state x in [0, 10]\nformula f = x > 4");
  EXPECT_DOUBLE_EQ(a.margin_range.lo, -4);
  EXPECT_DOUBLE_EQ(a.margin_range.hi, 6);
  EXPECT_DOUBLE_EQ(a.scale, 10);
}

TEST(NormalizeTest, PaperExample) {
  // F (s < 10) over s = [11, 5]: without normalization max(-1, 5) = 5.
  EXPECT_DOUBLE_EQ(Rho("state s\nformula f = F (s < 10)", {{11}, {5}}), 5);
  EXPECT_DOUBLE_EQ(
      Rho("state s in [0, 20]\nformula f = F (s < 10)\noption normalize = off", {{11}, {5}}), 5);
  // With s in [0, 20] the margin 10 - s ranges over [-10, 10], w = 20: max(-1, 5) / 20.
  EXPECT_DOUBLE_EQ(Rho("state s in [0, 20]\nformula f = F (s < 10)", {{11}, {5}}), 0.25);
}

TEST(NormalizeTest, BoundsApplyToEveryComponentOfAVector) {
  // ee[1] in [-1.5, 1.5]: ee[1] - 0 ranges over [-1.5, 1.5], w = 3.
  Atom a = OnlyAtom("state ee[2] in [-1.5, 1.5]\nformula f = ee[1] > 0");
  EXPECT_DOUBLE_EQ(a.scale, 3);
}

TEST(NormalizeTest, DistanceToAGoal) {
  // dist(ee, [0.6, 0.3]) with ee in [-1.5, 1.5]^2: ee[0] - 0.6 in [-2.1, 0.9], squared in
  // [0, 4.41]; ee[1] - 0.3 in [-1.8, 1.2], squared in [0, 3.24]; the sum is in [0, 7.65] and
  // the distance in [0, sqrt(7.65)]. The margin 0.2 - dist is in [0.2 - sqrt(7.65), 0.2].
  const char* spec = R"(
state ee[2] in [-1.5, 1.5]
const goal = [0.6, 0.3]
formula f = dist(ee, goal) < 0.2
)";
  Atom a = OnlyAtom(spec);
  EXPECT_EQ(a.scale_kind, ScaleKind::kNormalized);
  EXPECT_NEAR(a.margin_range.hi, 0.2, 1e-12);
  EXPECT_NEAR(a.margin_range.lo, 0.2 - std::sqrt(7.65), 1e-12);
  EXPECT_NEAR(a.scale, std::sqrt(7.65), 1e-12);
  // At the goal the robustness is 0.2 / sqrt(7.65).
  EXPECT_NEAR(Rho(spec, {{0.6, 0.3}}), 0.2 / std::sqrt(7.65), 1e-12);
}

TEST(NormalizeTest, TwoFields) {
  // y - x with x in [0, 1], y in [-2, 2]: [-2 - 1, 2 - 0] = [-3, 2], w = 5.
  Atom a = OnlyAtom("state x in [0, 1], y in [-2, 2]\nformula f = x < y");
  EXPECT_DOUBLE_EQ(a.margin_range.lo, -3);
  EXPECT_DOUBLE_EQ(a.margin_range.hi, 2);
  EXPECT_DOUBLE_EQ(a.scale, 5);
}

TEST(NormalizeTest, Product) {
  // x in [-1, 2], y in [3, 4]: x * y in [-4, 8]; 1 - x * y in [-7, 5], w = 12.
  Atom a = OnlyAtom("state x in [-1, 2], y in [3, 4]\nformula f = x * y < 1");
  EXPECT_DOUBLE_EQ(a.margin_range.lo, -7);
  EXPECT_DOUBLE_EQ(a.margin_range.hi, 5);
  EXPECT_DOUBLE_EQ(a.scale, 12);
}

TEST(NormalizeTest, ConstantExpressionBounds) {
  // x in [1, e^2]: log(x) in [0, 2], so the margin of `log(x) < 1`, 1 - log(x), is in
  // [-1, 1] and w = 2.
  Atom a = OnlyAtom("const top = exp(2)\nstate x in [1, top]\nformula f = log(x) < 1");
  EXPECT_NEAR(a.margin_range.lo, -1, 1e-12);
  EXPECT_NEAR(a.margin_range.hi, 1, 1e-12);
  EXPECT_NEAR(a.scale, 2, 1e-12);
}

TEST(NormalizeTest, ChainedComparisonNormalizesEachAtom) {
  // x in [0, 2]: x - 0.1 in [-0.1, 1.9] and 0.3 - x in [-1.7, 0.3], both w = 2.
  const char* spec = "state x in [0, 2]\nformula f = 0.1 < x < 0.3";
  Compiled c = Compile(spec);
  ASSERT_TRUE(c.ok) << c.Render();
  ASSERT_EQ(c.model.atoms.size(), 2u);
  EXPECT_DOUBLE_EQ(c.model.atoms[0].scale, 2);
  EXPECT_DOUBLE_EQ(c.model.atoms[1].scale, 2);
  EXPECT_NEAR(Rho(spec, {{0.25}}), 0.025, 1e-12);  // min(0.15, 0.05) / 2
}

TEST(NormalizeTest, ExplicitScaleWins) {
  const char* spec = "state x in [0, 10]\nformula f = x < 5 scale 100";
  Atom a = OnlyAtom(spec);
  EXPECT_EQ(a.scale_kind, ScaleKind::kExplicit);
  EXPECT_EQ(a.scale, 100);
  EXPECT_DOUBLE_EQ(Rho(spec, {{2}}), 0.03);
  // Also over `normalize = off` and over missing bounds.
  Atom off = OnlyAtom("state x in [0, 10]\nformula f = x < 5 scale 4\noption normalize = off");
  EXPECT_EQ(off.scale_kind, ScaleKind::kExplicit);
  EXPECT_EQ(off.scale, 4);
  Atom unbounded = OnlyAtom("state x\nformula f = x < 5 scale 4");
  EXPECT_EQ(unbounded.scale, 4);
  // And an explicit scale rescues an atom whose width cannot be used.
  Atom pole = OnlyAtom("state x in [-1, 1]\nformula f = 1 / x < 2 scale 3");
  EXPECT_EQ(pole.scale, 3);
}

TEST(NormalizeTest, NormalizeOff) {
  const char* spec = "state x in [0, 10]\nformula f = x < 5\noption normalize = off";
  Atom a = OnlyAtom(spec);
  EXPECT_EQ(a.scale_kind, ScaleKind::kUnit);
  EXPECT_EQ(a.scale, 1);
  EXPECT_NE(a.unit_reason.find("off"), std::string::npos) << a.unit_reason;
  EXPECT_DOUBLE_EQ(Rho(spec, {{2}}), 3);
}

TEST(NormalizeTest, FieldWithoutBounds) {
  // x is bounded but y is not: the margin reads y, so w = 1.
  Atom a = OnlyAtom("state x in [0, 1], y\nformula f = x + y < 1");
  EXPECT_EQ(a.scale_kind, ScaleKind::kUnit);
  EXPECT_EQ(a.scale, 1);
  EXPECT_NE(a.unit_reason.find("`y`"), std::string::npos) << a.unit_reason;
  // An atom that reads only bounded fields is still normalized next to an unbounded field.
  Atom b = OnlyAtom("state x in [0, 4], y\nformula f = x < 1");
  EXPECT_EQ(b.scale_kind, ScaleKind::kNormalized);
  EXPECT_EQ(b.scale, 4);
}

TEST(NormalizeTest, ComparisonOfConstants) {
  Compiled c = Compile("state x in [0, 1]\nformula f = 1 < 2");
  ASSERT_TRUE(c.ok) << c.Render();
  ASSERT_EQ(c.model.atoms.size(), 1u);
  EXPECT_EQ(c.model.atoms[0].scale, 1);
  EXPECT_FALSE(c.model.atoms[0].reads_state);
  EXPECT_TRUE(HasDiag(c, Severity::kWarning, "does not depend on the state", 2, 13));
}

TEST(NormalizeTest, ZeroWidthIsAnError) {
  // x in [1, 1]: 2 - x is the point [1, 1], width 0.
  Compiled c = Compile("state x in [1, 1]\nformula f = x < 2");
  EXPECT_FALSE(c.ok);
  EXPECT_TRUE(HasError(c, "cannot normalize this comparison", 2, 13));
  // A margin that does not really depend on the state: 0 * x has width 0.
  Compiled d = Compile("state x in [0, 1]\nformula f = 0 * x < 1");
  EXPECT_FALSE(d.ok);
  EXPECT_TRUE(HasError(d, "cannot normalize", 2, 13));
}

TEST(NormalizeTest, InfiniteWidthIsAnError) {
  // 1 / x over x in [-1, 1] has a pole: the enclosure is the whole line.
  Compiled c = Compile("state x in [-1, 1]\nformula f = G 1 / x < 2");
  EXPECT_FALSE(c.ok);
  EXPECT_TRUE(HasError(c, "cannot normalize this comparison", 2, 15));
  // log(x) over x in [0, 1] is unbounded below.
  Compiled d = Compile("state x in [0, 1]\nformula f = log(x) > -1");
  EXPECT_FALSE(d.ok);
  EXPECT_TRUE(HasError(d, "cannot normalize", 2, 13));
}

TEST(NormalizeTest, MixedFormulaWarns) {
  Compiled c = Compile("state x in [0, 1], y\nformula f = x < 0.5 && y < 1");
  ASSERT_TRUE(c.ok) << c.Render();
  EXPECT_TRUE(HasDiag(c, Severity::kWarning, "mixes normalized and unnormalized", 2, 9));
  EXPECT_TRUE(HasDiag(c, Severity::kNote, "`y` has no bounds", 2, 24));
}

TEST(NormalizeTest, ExplicitScaleNextToUnnormalizedWarns) {
  Compiled c = Compile("state x, y\nformula f = x < 0.5 scale 2 || y < 1");
  ASSERT_TRUE(c.ok) << c.Render();
  EXPECT_TRUE(HasDiag(c, Severity::kWarning, "mixes normalized and unnormalized", 2, 9));
}

TEST(NormalizeTest, MixingThroughNamedPredicatesWarns) {
  Compiled c = Compile("state x in [0, 1], y\npred p = y < 1\nformula f = G (x < 0.5 || p)");
  ASSERT_TRUE(c.ok) << c.Render();
  EXPECT_TRUE(HasDiag(c, Severity::kWarning, "mixes normalized and unnormalized", 3, 9));
}

TEST(NormalizeTest, NoMixedWarningOtherwise) {
  for (const char* spec : {
           "state x in [0, 1], y in [0, 2]\nformula f = x < 0.5 && y < 1",  // all normalized
           "state x, y\nformula f = x < 0.5 && y < 1",                      // none
           "state x in [0, 1], y\nformula f = x < 0.5 && y < 1\noption normalize = off",
           // Each formula on its own is consistent.
           "state x in [0, 1], y\nformula f = x < 0.5\nformula g = y < 1",
       }) {
    Compiled c = Compile(spec);
    ASSERT_TRUE(c.ok) << spec << "\n" << c.Render();
    EXPECT_EQ(c.Count(Severity::kWarning), 0) << spec << "\n" << c.Render();
  }
}

TEST(NormalizeTest, ScalarIntervalsOverTheBoundsBox) {
  Compiled c = Compile("state x in [2, 3], y\nformula f = x * x + y > 0");
  ASSERT_TRUE(c.ok) << c.Render();
  std::vector<Interval> iv = ScalarIntervals(c.model);
  const auto& nodes = c.model.arith.nodes();
  ASSERT_EQ(iv.size(), nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (nodes[i].op == ScalarOp::kState && nodes[i].index == 0) {
      EXPECT_EQ(iv[i].lo, 2);
      EXPECT_EQ(iv[i].hi, 3);
    }
    if (nodes[i].op == ScalarOp::kState && nodes[i].index == 1) {
      EXPECT_FALSE(iv[i].IsFinite());  // unbounded field: the whole line
    }
    if (nodes[i].op == ScalarOp::kMul) {
      EXPECT_EQ(iv[i].lo, 4);
      EXPECT_EQ(iv[i].hi, 9);
    }
  }
}

}  // namespace
}  // namespace tltl

// The loops of wide vector sums (issue 17: 13, compiler/reduction.h): which chains of `+`
// become loops, how their terms are cut into runs, and what the header then holds. The values
// are checked against the interpreter by the differential test (edges.tltl) and by
// codegen.wide_vector.
#include <gtest/gtest.h>

#include <string>

#include "codegen.h"
#include "kernel_plan.h"
#include "reduction.h"
#include "test_util.h"

namespace tltl {
namespace {

using testing::Compile;

// The loops of formula `f`'s scalars in `spec`.
VectorLoops Loops(const testing::Compiled& c) {
  const FormulaDef* def = c.model.FindFormula("f");
  EXPECT_NE(def, nullptr);
  const KernelPlan kernel = PlanKernel(c.model, def->root);
  std::vector<NodeId> margins;
  for (NodeId j : kernel.atoms) margins.push_back(c.model.atoms[j].margin);
  return PlanVectorLoops(c.model.arith, kernel.scalars, margins);
}

std::string Header(const testing::Compiled& c, const std::string& spec) {
  EmitOptions options;
  options.source_name = "test.tltl";
  options.source_text = spec;
  return EmitHeader(c.model, options);
}

TEST(VectorLoops, SixteenComponentsStayStraightLineSeventeenLoop) {
  for (int size : {16, 17}) {
    const std::string spec = "state x[" + std::to_string(size) + "]\nformula f = G (norm(x) < 1)\n";
    testing::Compiled c = Compile(spec);
    ASSERT_TRUE(c.ok) << c.Render();
    const VectorLoops loops = Loops(c);
    EXPECT_EQ(loops.by_root.size(), size == 17 ? 1u : 0u) << size;
    const std::string header = Header(c, spec);
    EXPECT_EQ(header.find("of them in loops") != std::string::npos, size == 17) << size;
    if (size == 17) {
      const Reduction& r = loops.by_root.begin()->second;
      ASSERT_EQ(r.runs.size(), 1u);
      EXPECT_EQ(r.terms.size(), 17u);
      EXPECT_EQ(r.runs[0].first, 1u);
      EXPECT_EQ(r.runs[0].count, 16u);
      EXPECT_NE(header.find("const double e1 = s[1 + k] * s[1 + k];"), std::string::npos);
      EXPECT_NE(header.find("g[1 + k] += 2.0 * s[1 + k] * de1;"), std::string::npos);  // vjp
      EXPECT_NE(header.find("//   s[1..16]"), std::string::npos);                      // the key
    }
  }
}

TEST(VectorLoops, ConstantsPerTermGoToOneTableEqualOnesStayLiterals) {
  std::string c1 = "[", c2 = "[";
  for (int k = 0; k < 30; ++k) {
    c1 += (k ? ", " : "") + std::to_string(k % 3);  // 0, 1, 2, ...: zeros included
    c2 += k ? ", 0.5" : "0.5";
  }
  const std::string spec = "state x[30], y\nconst c = " + c1 + "]\nconst d = " + c2 +
                           "]\nformula f = dist(x, c) < 2 && dot(x, d) > y\n";
  testing::Compiled c = Compile(spec);
  ASSERT_TRUE(c.ok) << c.Render();
  EXPECT_EQ(Loops(c).by_root.size(), 2u);
  const std::string header = Header(c, spec);
  EXPECT_NE(header.find("inline constexpr double vec"), std::string::npos);
  EXPECT_NE(header.find("* 0.5;"), std::string::npos);      // dot with d: a literal, no table
  EXPECT_EQ(header.find("s[2] - 2.0"), std::string::npos);  // x[2] - c[2]: in the loop
}

// A link of the chain that something else reads ends the chain there: it is computed, then
// the rest of the sum starts from it.
TEST(VectorLoops, ASharedPartialSumSplitsTheChain) {
  std::string part, rest;
  for (int k = 0; k < 20; ++k) part += (k ? " + " : "") + ("x[" + std::to_string(k) + "] * 2");
  for (int k = 20; k < 40; ++k) rest += " + x[" + std::to_string(k) + "] * 2";
  const std::string spec =
      "state x[40]\nlet part = " + part + "\nformula f = part" + rest + " < 1 && part > 0.5\n";
  testing::Compiled c = Compile(spec);
  ASSERT_TRUE(c.ok) << c.Render();
  const VectorLoops loops = Loops(c);
  ASSERT_EQ(loops.by_root.size(), 2u);
  std::size_t looped = 0, terms = 0;
  for (const auto& [root, r] : loops.by_root) {
    terms += r.terms.size();
    for (const LoopRun& run : r.runs) looped += run.count;
  }
  EXPECT_EQ(terms, 20u + 21u);  // part; and part, then 20 more
  EXPECT_EQ(looped, 19u + 20u);
}

TEST(VectorLoops, TermsOfOtherShapesStayStraightLine) {
  std::string sum;
  for (int k = 0; k < 40; ++k) {
    sum += (k ? " + " : "") +
           std::string(k == 20 ? "sin(x[20])"
                               : "x[" + std::to_string(k) + "] * x[" + std::to_string(k) + "]");
  }
  const std::string spec = "state x[40]\nformula f = " + sum + " < 1\n";
  testing::Compiled c = Compile(spec);
  ASSERT_TRUE(c.ok) << c.Render();
  const VectorLoops loops = Loops(c);
  ASSERT_EQ(loops.by_root.size(), 1u);
  const Reduction& r = loops.by_root.begin()->second;
  ASSERT_EQ(r.runs.size(), 2u);  // terms 1..19 and 21..39, sin(x[20]) between them
  EXPECT_EQ(r.runs[0].first, 1u);
  EXPECT_EQ(r.runs[0].count, 19u);
  EXPECT_EQ(r.runs[1].first, 21u);
  EXPECT_EQ(r.runs[1].count, 19u);
  EXPECT_LT(EmittedStatements(c.model.arith, loops), 20u);
}

}  // namespace
}  // namespace tltl

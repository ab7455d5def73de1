// Unit tests of semantic analysis (sema.h) through CompileSpec: the model built for a spec
// (state layout, names, options, default spec name), the arithmetic and built-in functions
// (checked by evaluating atoms), and every class of semantic error with its location.
#include "sema.h"
#include "cpp_identifiers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "frontend.h"
#include "lexer.h"
#include "test_util.h"

namespace tltl {
namespace {

using ::tltl::testing::Compile;
using ::tltl::testing::Compiled;
using ::tltl::testing::HasDiag;
using ::tltl::testing::HasError;
using ::tltl::testing::Rho;

constexpr char kExample[] = R"(spec task2
state q[3], dq[3]
state ee[2] in [-1.5, 1.5]
state grip in [0, 100]
const goal_r = [0.6, 0.3]
const r = 0.2
let d_r = dist(ee, goal_r)
pred at_r = d_r < r
pred in_slot = 0.1 < ee[0] < 0.3
pred clear = d_r > 0.5 && grip > 10
pred closed = grip < 5 scale 100
formula phi = F G at_r && G !in_slot
option rho_max = 1e6
option normalize = off
)";

// ---- the model ----------------------------------------------------------------------------

TEST(SemaModelTest, TheExampleSpec) {
  Compiled c = Compile(kExample);
  ASSERT_TRUE(c.ok) << c.Render();
  EXPECT_EQ(c.Count(Severity::kError), 0);
  const Model& m = c.model;
  EXPECT_EQ(m.name, "task2");
  ASSERT_EQ(m.fields.size(), 4u);
  EXPECT_EQ(m.fields[0].name, "q");
  EXPECT_EQ(m.fields[0].offset, 0u);
  EXPECT_EQ(m.fields[0].size, 3u);
  EXPECT_TRUE(m.fields[0].is_vector);
  EXPECT_FALSE(m.fields[0].has_bounds);
  EXPECT_EQ(m.fields[1].offset, 3u);
  EXPECT_EQ(m.fields[2].name, "ee");
  EXPECT_EQ(m.fields[2].offset, 6u);
  EXPECT_EQ(m.fields[2].size, 2u);
  EXPECT_TRUE(m.fields[2].has_bounds);
  EXPECT_EQ(m.fields[2].lo, -1.5);
  EXPECT_EQ(m.fields[2].hi, 1.5);
  EXPECT_EQ(m.fields[3].name, "grip");
  EXPECT_EQ(m.fields[3].offset, 8u);
  EXPECT_EQ(m.fields[3].size, 1u);
  EXPECT_FALSE(m.fields[3].is_vector);
  EXPECT_EQ(m.fields[3].lo, 0);
  EXPECT_EQ(m.fields[3].hi, 100);
  EXPECT_EQ(m.state_dim, 9u);
  EXPECT_EQ(m.ComponentName(0), "q[0]");
  EXPECT_EQ(m.ComponentName(5), "dq[2]");
  EXPECT_EQ(m.ComponentName(7), "ee[1]");
  EXPECT_EQ(m.ComponentName(8), "grip");
  EXPECT_EQ(m.rho_max, 1e6);
  EXPECT_FALSE(m.normalize);
  ASSERT_EQ(m.outputs.size(), 1u);
  EXPECT_EQ(m.outputs[0].name, "phi");
  EXPECT_NE(m.FindFormula("phi"), nullptr);
  EXPECT_EQ(m.FindFormula("at_r"), nullptr);  // predicates are not kernels

  // phi on a one-step trajectory at ee = goal_r: at_r has margin r - 0 = 0.2, in_slot has
  // min(0.6 - 0.1, 0.3 - 0.6) = -0.3, so phi = min(0.2, 0.3) = 0.2 (normalize is off).
  std::vector<double> s = {0, 0, 0, 0, 0, 0, 0.6, 0.3, 50};
  Interpreter interp(m, s.data(), 1);
  EXPECT_NEAR(interp.Robustness(m.outputs[0].root), 0.2, 1e-12);
}

TEST(SemaModelTest, Defaults) {
  Compiled c = Compile("state x\nformula f = x > 0", "some/dir/my-task.tltl");
  ASSERT_TRUE(c.ok) << c.Render();
  EXPECT_EQ(c.model.name, "my_task");
  EXPECT_TRUE(std::isinf(c.model.rho_max));
  EXPECT_GT(c.model.rho_max, 0);
  EXPECT_TRUE(c.model.normalize);
}

TEST(SemaModelTest, DefaultSpecName) {
  EXPECT_EQ(DefaultSpecName("tests/task-1.tltl"), "task_1");
  EXPECT_EQ(DefaultSpecName("arm2d.tltl"), "arm2d");
  EXPECT_EQ(DefaultSpecName("C:\\specs\\reach.tltl"), "reach");
  EXPECT_EQ(DefaultSpecName("1st.tltl"), "spec_1st");
  EXPECT_EQ(DefaultSpecName("class.tltl"), "class_spec");
  // The result is always a usable name.
  for (const char* path : {"x/1st.tltl", "a--b.tltl", "-.tltl", "_x.tltl", "std.tltl", ".tltl",
                           "new.tltl", "a b.tltl"}) {
    std::string name = DefaultSpecName(path);
    EXPECT_FALSE(name.empty()) << path;
    EXPECT_TRUE(std::isalpha(static_cast<unsigned char>(name[0]))) << path << " -> " << name;
    EXPECT_EQ(name.find("__"), std::string::npos) << path << " -> " << name;
    EXPECT_FALSE(IsCppKeyword(name)) << path << " -> " << name;
    // It also compiles as the spec's name.
    Compiled c = Compile("state x\nformula f = x > 0", path);
    EXPECT_TRUE(c.ok) << path << "\n" << c.Render();
    EXPECT_EQ(c.model.name, name);
  }
}

// Regression (fixed): the language definition says the default spec name is "the file's stem". The
// stem of `my.spec.tltl` (as std::filesystem and Python's pathlib define it) is `my.spec`, but
// DefaultSpecName cuts at the first dot and gives `my`.
TEST(SemaModelTest, DefaultSpecNameUsesTheWholeStem) {
  EXPECT_EQ(DefaultSpecName("dir/my.spec.tltl"), "my_spec");
}

TEST(SemaModelTest, DeclarationsMayComeInAnyOrder) {
  const char* spec = R"(
formula f = G near
pred near = d < lim
let d = abs(x - goal)
const lim = 2 * half
const half = 0.5
const goal = 3
state x
)";
  // G (|x - 3| < 1) on x = [3.5, 2.75]: min(1 - 0.5, 1 - 0.25) = 0.5.
  EXPECT_DOUBLE_EQ(Rho(spec, {{3.5}, {2.75}}), 0.5);
}

TEST(SemaModelTest, FormulasMayNameFormulas) {
  const char* spec = R"(
state x
formula a = F x > 1
formula b = !a && G x > -10
)";
  Compiled c = Compile(spec);
  ASSERT_TRUE(c.ok) << c.Render();
  EXPECT_EQ(c.model.outputs.size(), 2u);
  // x = [0, 3]: a = max(-1, 2) = 2; b = min(-2, min(10, 13)) = -2.
  EXPECT_DOUBLE_EQ(Rho(spec, {{0}, {3}}, "a"), 2);
  EXPECT_DOUBLE_EQ(Rho(spec, {{0}, {3}}, "b"), -2);
}

TEST(SemaModelTest, OptionsAcceptConstantExpressions) {
  Compiled c = Compile("const big = 10\nstate x\nformula f = true\noption rho_max = big * 2");
  ASSERT_TRUE(c.ok) << c.Render();
  EXPECT_EQ(c.model.rho_max, 20);
  Compiled on = Compile("state x\nformula f = x > 0\noption normalize = on");
  ASSERT_TRUE(on.ok) << on.Render();
  EXPECT_TRUE(on.model.normalize);
}

// ---- arithmetic ---------------------------------------------------------------------------

// The value of scalar expression `expr` on the state x = -2, y = 3, q = [3, 4, 12]: the
// robustness of `expr > 0` without bounds is expr - 0, read at the first step.
double Value(const std::string& expr) {
  std::string spec = "state x, y, q[3]\nformula f = " + expr + " > 0";
  return Rho(spec, {{-2, 3, 3, 4, 12}});
}

TEST(SemaArithmeticTest, OperatorsAndPrecedence) {
  EXPECT_DOUBLE_EQ(Value("x + y"), 1);
  EXPECT_DOUBLE_EQ(Value("x - y"), -5);
  EXPECT_DOUBLE_EQ(Value("x * y"), -6);
  EXPECT_DOUBLE_EQ(Value("x / y"), -2.0 / 3.0);
  EXPECT_DOUBLE_EQ(Value("-x"), 2);
  EXPECT_DOUBLE_EQ(Value("2 + 3 * x"), -4);
  EXPECT_DOUBLE_EQ(Value("(2 + 3) * x"), -10);
  EXPECT_DOUBLE_EQ(Value("-x * 2"), 4);
  EXPECT_DOUBLE_EQ(Value("x - y - 1"), -6);
  EXPECT_DOUBLE_EQ(Value("12 / y / 2"), 2);
  EXPECT_DOUBLE_EQ(Value("1.5e1 + x"), 13);
}

TEST(SemaArithmeticTest, BuiltinFunctions) {
  EXPECT_DOUBLE_EQ(Value("abs(x)"), 2);
  EXPECT_DOUBLE_EQ(Value("sqrt(y * 3)"), 3);
  EXPECT_DOUBLE_EQ(Value("exp(y)"), std::exp(3.0));
  EXPECT_DOUBLE_EQ(Value("log(y)"), std::log(3.0));
  EXPECT_DOUBLE_EQ(Value("sin(y)"), std::sin(3.0));
  EXPECT_DOUBLE_EQ(Value("cos(y)"), std::cos(3.0));
  EXPECT_DOUBLE_EQ(Value("tan(y)"), std::tan(3.0));
  EXPECT_DOUBLE_EQ(Value("atan2(y, x)"), std::atan2(3.0, -2.0));
  EXPECT_DOUBLE_EQ(Value("min(x, y)"), -2);
  EXPECT_DOUBLE_EQ(Value("max(x, y)"), 3);
  EXPECT_DOUBLE_EQ(Value("max(x, y, 7)"), 7);
  EXPECT_DOUBLE_EQ(Value("min(y, 1, x)"), -2);
  EXPECT_DOUBLE_EQ(Value("pow(y, 2)"), 9);
  EXPECT_DOUBLE_EQ(Value("pow(x, 3)"), -8);
}

TEST(SemaArithmeticTest, VectorFunctions) {
  EXPECT_DOUBLE_EQ(Value("norm(q)"), 13);             // sqrt(9 + 16 + 144)
  EXPECT_DOUBLE_EQ(Value("dist(q, [0, 0, 12])"), 5);  // norm([3, 4, 0])
  EXPECT_DOUBLE_EQ(Value("dist([0, 0, 12], q)"), 5);
  EXPECT_DOUBLE_EQ(Value("dot(q, [1, 2, 3])"), 47);  // 3 + 8 + 36
  EXPECT_DOUBLE_EQ(Value("min(q)"), 3);
  EXPECT_DOUBLE_EQ(Value("max(q)"), 12);
  EXPECT_DOUBLE_EQ(Value("norm(x)"), 2);     // of a scalar: abs
  EXPECT_DOUBLE_EQ(Value("dist(x, y)"), 5);  // of scalars: abs of the difference
  EXPECT_DOUBLE_EQ(Value("norm([x, y])"), std::sqrt(13.0));
}

TEST(SemaArithmeticTest, ElementwiseVectorsAndBroadcasting) {
  EXPECT_DOUBLE_EQ(Value("(q + 1)[2]"), 13);
  EXPECT_DOUBLE_EQ(Value("(2 * q)[1]"), 8);
  EXPECT_DOUBLE_EQ(Value("(q * [1, 0, 2])[2]"), 24);
  EXPECT_DOUBLE_EQ(Value("(q - [1, 1, 1])[0]"), 2);
  EXPECT_DOUBLE_EQ(Value("(q / 2)[0]"), 1.5);
  EXPECT_DOUBLE_EQ(Value("(24 / q)[2]"), 2);
  EXPECT_DOUBLE_EQ(Value("(-q)[1]"), -4);
  EXPECT_DOUBLE_EQ(Value("min(q, 5)[2]"), 5);
  EXPECT_DOUBLE_EQ(Value("max(q, [10, 0, 0])[0]"), 10);
  EXPECT_DOUBLE_EQ(Value("abs(q - 4)[0]"), 1);
  EXPECT_DOUBLE_EQ(Value("pow(q, 2)[1]"), 16);
  EXPECT_DOUBLE_EQ(Value("[x, y, 1][1]"), 3);
  EXPECT_DOUBLE_EQ(Value("q[0] + q[1] * q[2]"), 51);
}

TEST(SemaArithmeticTest, ConstantsAndIndexing) {
  const char* spec = R"(
state x
const v = [1, 2, 3] * 2
const i = 1
const s = v[i + 1] - v[0]
formula f = x + s > 0
)";
  // s = 6 - 2 = 4; at x = 1 the margin is 5.
  EXPECT_DOUBLE_EQ(Rho(spec, {{1}}), 5);
}

TEST(SemaArithmeticTest, ComparisonsGiveMargins) {
  // `l < r` and `l <= r` give r - l; `l > r` and `l >= r` give l - r (read at s_0).
  EXPECT_DOUBLE_EQ(Rho("state x\nformula f = x < 1", {{0.25}, {9}}), 0.75);
  EXPECT_DOUBLE_EQ(Rho("state x\nformula f = x <= 1", {{0.25}}), 0.75);
  EXPECT_DOUBLE_EQ(Rho("state x\nformula f = x > 1", {{0.25}}), -0.75);
  EXPECT_DOUBLE_EQ(Rho("state x\nformula f = x >= 1", {{0.25}}), -0.75);
  EXPECT_DOUBLE_EQ(Rho("state x\nformula f = 1 > x", {{0.25}}), 0.75);
}

TEST(SemaArithmeticTest, ChainedComparisonIsAConjunction) {
  const char* spec = "state x\nformula f = 0.1 < x < 0.3";
  EXPECT_NEAR(Rho(spec, {{0.25}}), 0.05, 1e-12);   // min(0.15, 0.05)
  EXPECT_NEAR(Rho(spec, {{0.05}}), -0.05, 1e-12);  // min(-0.05, 0.25)
  EXPECT_NEAR(Rho(spec, {{0.5}}), -0.2, 1e-12);    // min(0.4, -0.2)
  const char* three = "state x, y\nformula f = 0 < x <= y < 10";
  EXPECT_DOUBLE_EQ(Rho(three, {{1, 4}}), 1);  // min(1, 3, 6)
  EXPECT_DOUBLE_EQ(Rho(three, {{5, 4}}), -1);
}

TEST(SemaArithmeticTest, ExplicitScaleDividesTheMargin) {
  EXPECT_DOUBLE_EQ(Rho("state x\nformula f = x < 5 scale 100", {{2}}), 0.03);
  EXPECT_DOUBLE_EQ(Rho("state x\nformula f = 0 < x < 5 scale 2", {{1}}), 0.5);  // min(1,4)/2
}

// ---- errors -------------------------------------------------------------------------------

TEST(SemaErrorTest, UnknownName) {
  Compiled c = Compile("formula f = G y > 0\nstate x");
  EXPECT_FALSE(c.ok);
  EXPECT_TRUE(HasError(c, "unknown name `y`", 1, 15));
  Compiled d = Compile("state x\nlet a = x + bb * 2\nformula f = a > 0");
  EXPECT_TRUE(HasError(d, "unknown name `bb`", 2, 13));
  // An error in a definition is reported once, not again at each use.
  EXPECT_EQ(d.diags->error_count(), 1) << d.Render();
}

TEST(SemaErrorTest, UnknownFunctionAndCallingANonFunction) {
  Compiled c = Compile("state x\nformula f = foo(x) > 0");
  EXPECT_TRUE(HasError(c, "unknown function `foo`", 2, 13));
  Compiled d = Compile("state x\nformula f = x(1) > 0");
  EXPECT_TRUE(HasError(d, "`x` is a state field, not a function", 2, 13));
  Compiled e = Compile("state x\nformula f = abs > 0");
  EXPECT_TRUE(HasError(e, "unknown name `abs`", 2, 13));
}

TEST(SemaErrorTest, WrongNumberOfArguments) {
  Compiled a = Compile("state x\nformula f = sqrt(x, 1) > 0");
  EXPECT_TRUE(HasError(a, "`sqrt` takes 1 argument, not 2", 2, 13));
  Compiled b = Compile("state x\nformula f = atan2(x) > 0");
  EXPECT_TRUE(HasError(b, "`atan2` takes 2 arguments, not 1", 2, 13));
  Compiled c = Compile("state x\nformula f = min() > 0");
  EXPECT_TRUE(HasError(c, "needs at least one argument", 2, 13));
  Compiled d = Compile("state x\nformula f = max(x) > 0");
  EXPECT_TRUE(HasError(d, "takes a vector", 2, 13));
}

TEST(SemaErrorTest, NumberWhereAFormulaIsExpected) {
  Compiled a = Compile("state x\nformula f = x + 1");
  EXPECT_TRUE(HasError(a, "formula `f` must be a formula, but this is a number", 2, 13));
  Compiled b = Compile("state x\nformula f = F x");
  EXPECT_TRUE(HasError(b, "the operand of `F` must be a formula, but this is a number", 2, 15));
  Compiled c = Compile("state x\nformula f = x > 0 &&\n  1");
  EXPECT_TRUE(HasError(c, "the right operand of `&&` must be a formula", 3, 3));
  Compiled d = Compile("state x\nformula f = x U x > 0");
  EXPECT_TRUE(HasError(d, "the left operand of `U` must be a formula", 2, 13));
  Compiled e = Compile("state x\npred p = x");
  EXPECT_TRUE(HasError(e, "predicate `p` must be a formula, but this is a number", 2, 10));
  Compiled g = Compile("state q[2]\nformula f = !q");
  EXPECT_TRUE(
      HasError(g, "the operand of `!` must be a formula, but this is a vector of 2", 2, 14));
}

TEST(SemaErrorTest, FormulaWhereANumberIsExpected) {
  Compiled a = Compile("state x\nlet l = x < 1");
  EXPECT_TRUE(HasError(a, "`let l` must be arithmetic", 2, 9));
  Compiled b = Compile("state x\npred p = x > 0\nformula f = p + 1 > 0");
  EXPECT_TRUE(
      HasError(b, "the left operand of `+` must be a number, but this is a formula", 3, 13));
  Compiled c = Compile("state x\nformula f = (x > 0) < 1");
  EXPECT_TRUE(
      HasError(c, "a comparison needs numbers on both sides, but this is a formula", 2, 13));
  Compiled d = Compile("state x\nconst c = true");
  EXPECT_TRUE(HasError(d, "constant `c` must be a number or a vector, not a formula", 2, 11));
  Compiled e = Compile("state x\nformula f = -(x > 0)");
  EXPECT_TRUE(HasError(e, "the operand of unary `-` must be a number", 2, 14));
  Compiled g = Compile("state x\nformula f = sqrt(x > 0) > 1");
  EXPECT_TRUE(HasError(g, "argument 1 of `sqrt` must be a number", 2, 18));
  Compiled h = Compile("state x\nformula f = [x, true][0] > 1");
  EXPECT_TRUE(HasError(h, "vector elements must be numbers, but this is a formula", 2, 17));
}

TEST(SemaErrorTest, SizeMismatch) {
  Compiled a = Compile("state q[3], e[2]\nlet d = q + e\nformula f = d[0] > 0");
  EXPECT_TRUE(HasError(a, "size mismatch in `+`: a vector of 3 and a vector of 2", 2, 9));
  Compiled b = Compile("state q[3], e[2]\nformula f = dist(q, e) > 0");
  EXPECT_TRUE(HasError(b, "size mismatch in `dist`", 2, 13));
  Compiled c = Compile("state q[3]\nformula f = dot(q, [1, 2]) > 0");
  EXPECT_TRUE(HasError(c, "size mismatch in `dot`", 2, 13));
  Compiled d = Compile("state q[3], e[2]\nformula f = max(q, e)[0] > 0");
  EXPECT_TRUE(HasError(d, "size mismatch in `max`", 2, 13));
}

TEST(SemaErrorTest, VectorInAComparison) {
  Compiled a = Compile("state q[3]\npred p = q < 1");
  EXPECT_TRUE(
      HasError(a, "a comparison needs numbers on both sides, but this is a vector of 3", 2, 10));
  Compiled b = Compile("state q[3]\npred p = 0 < 2 * q");
  EXPECT_TRUE(HasError(b, "but this is a vector of 3", 2, 14));
}

TEST(SemaErrorTest, BadIndices) {
  const char* head = "state x, q[3]\nformula f = ";
  Compiled a = Compile(std::string(head) + "q[3] > 0");
  EXPECT_TRUE(HasError(a, "index 3 is out of range for a vector of 3 (valid: 0 to 2)", 2, 15));
  Compiled b = Compile(std::string(head) + "q[-1] > 0");
  EXPECT_TRUE(HasError(b, "index -1 is out of range", 2, 15));
  Compiled c = Compile(std::string(head) + "q[1.5] > 0");
  EXPECT_TRUE(HasError(c, "an index must be a whole number, not 1.5", 2, 15));
  Compiled d = Compile(std::string(head) + "q[x] > 0");
  EXPECT_TRUE(HasError(d, "an index must be a constant whole number", 2, 15));
  Compiled e = Compile(std::string(head) + "x[0] > 0");
  EXPECT_TRUE(HasError(e, "only vectors can be indexed, but this is a number", 2, 13));
  Compiled g = Compile(std::string(head) + "q[x > 0] > 0");
  EXPECT_TRUE(HasError(g, "an index must be a constant whole number", 2, 15));
  Compiled h = Compile("const v = [1, 2]\nconst k = v[2]");
  EXPECT_TRUE(HasError(h, "index 2 is out of range", 2, 13));
}

TEST(SemaErrorTest, RecursiveDefinitions) {
  Compiled a = Compile("state x\nlet a = a + 1\nformula f = a > 0");
  EXPECT_FALSE(a.ok);
  EXPECT_TRUE(HasError(a, "recursive definition: `a` is defined in terms of itself", 2, 9));
  EXPECT_EQ(a.diags->error_count(), 1) << a.Render();

  Compiled f = Compile("state x\nformula f = x > 0 U f");
  EXPECT_TRUE(HasError(f, "recursive definition", 2, 21));

  // A cycle of two: reported at one of the references that closes it.
  Compiled b = Compile("state x\nlet a = b + 1\nlet b = a * 2\nformula f = a > 0");
  EXPECT_FALSE(b.ok);
  EXPECT_TRUE(HasError(b, "recursive definition", 3, 9) ||
              HasError(b, "recursive definition", 2, 9))
      << b.Render();

  // A cycle through a field's bounds.
  Compiled c = Compile("state x in [0, c]\nconst c = x");
  EXPECT_FALSE(c.ok);
  bool recursive = false;
  for (const Diagnostic& d : c.diags->all()) {
    recursive = recursive || d.message.find("recursive definition") != std::string::npos;
  }
  EXPECT_TRUE(recursive) << c.Render();
}

TEST(SemaErrorTest, DuplicateNames) {
  Compiled a = Compile("state x\nconst x = 1\nformula f = x > 0");
  EXPECT_TRUE(HasError(a, "duplicate name `x`", 2, 7));
  EXPECT_TRUE(HasDiag(a, Severity::kNote, "first defined here as a state field", 1, 7));
  Compiled b = Compile("state x\npred p = x > 0\nformula p = F x > 0");
  EXPECT_TRUE(HasError(b, "duplicate name `p`", 3, 9));
  Compiled c = Compile("state x, y, x");
  EXPECT_TRUE(HasError(c, "duplicate name `x`", 1, 13));
  Compiled d = Compile("state x\noption rho_max = 1\noption rho_max = 2");
  EXPECT_TRUE(HasError(d, "option `rho_max` is set twice", 3, 8));
  Compiled e = Compile("spec a\nspec b\nstate x");
  EXPECT_TRUE(HasError(e, "only one `spec` declaration", 2, 1));
}

TEST(SemaErrorTest, BadFieldBounds) {
  Compiled a = Compile("state x in [2, 1]");
  EXPECT_TRUE(HasError(a, "bad bounds for `x`: the lower bound 2 is greater than the upper bound 1",
                       1, 12));
  Compiled b = Compile("state x, y in [0, x]");
  EXPECT_TRUE(HasError(b, "a bound of a state field must be a constant number", 1, 19));
  Compiled c = Compile("const v = [1, 2]\nstate x in [v, 3]");
  EXPECT_TRUE(HasError(c, "must be a constant number, not a vector of 2", 2, 13));
  Compiled d = Compile("state q[0]");
  EXPECT_TRUE(HasError(d, "a state field has 1 to 65536 components, not 0", 1, 9));
  // Equal bounds are allowed (a fixed component); they only matter to normalization.
  Compiled e = Compile("state x in [1, 1]\nformula f = true");
  EXPECT_TRUE(e.ok) << e.Render();
  EXPECT_TRUE(e.model.fields[0].has_bounds);
}

TEST(SemaErrorTest, BadTimeBoundsAreReportedOnce) {
  Compiled a = Compile("state x\nformula f = F[3,1] x > 0");
  EXPECT_FALSE(a.ok);
  EXPECT_EQ(a.diags->error_count(), 1) << a.Render();
  EXPECT_TRUE(HasError(a, "the lower bound 3 is greater than the upper bound 1", 2, 14));
  Compiled b = Compile("state x\nformula f = x > 0 U[5,2] x < 1");
  EXPECT_EQ(b.diags->error_count(), 1) << b.Render();
  EXPECT_TRUE(HasError(b, "the lower bound 5 is greater than the upper bound 2", 2, 20));
  Compiled c = Compile("state x\nformula f = G[0,0] x > 0 && F[2,2] x > 0");
  EXPECT_TRUE(c.ok) << c.Render();
}

TEST(SemaErrorTest, TltlKeywordsAsNames) {
  struct Case {
    const char* text;
    const char* keyword;
    int line, column;
  };
  for (const Case& k :
       {Case{"let F = 1", "`F`", 1, 5}, Case{"state G", "`G`", 1, 7},
        Case{"const X = 1", "`X`", 1, 7}, Case{"pred U = true", "`U`", 1, 6},
        Case{"formula T = true", "`T`", 1, 9}, Case{"state x, always", "`always`", 1, 10},
        Case{"spec next", "`next`", 1, 6}, Case{"let then = 1", "`then`", 1, 5},
        Case{"let in = 1", "`in`", 1, 5}, Case{"let scale = 1", "`scale`", 1, 5},
        Case{"let option = 1", "`option`", 1, 5}, Case{"let implies = 1", "`implies`", 1, 5}}) {
    Compiled c = Compile(k.text);
    EXPECT_FALSE(c.ok) << k.text;
    EXPECT_TRUE(HasError(c, std::string(k.keyword) + " is a keyword", k.line, k.column)) << k.text;
  }
}

TEST(SemaErrorTest, CppKeywordsAsNames) {
  Compiled a = Compile("const class = 1");
  EXPECT_TRUE(HasError(a, "`class` is a C++ keyword and cannot be used as a name", 1, 7));
  Compiled b = Compile("state int, x");
  EXPECT_TRUE(HasError(b, "`int` is a C++ keyword", 1, 7));
  Compiled c = Compile("state x\nformula return = x > 0");
  EXPECT_TRUE(HasError(c, "`return` is a C++ keyword", 2, 9));
  Compiled d = Compile("spec namespace\nstate x");
  EXPECT_TRUE(HasError(d, "`namespace` is a C++ keyword", 1, 6));
  Compiled e = Compile("state x\npred delete = x > 0");
  EXPECT_TRUE(HasError(e, "`delete` is a C++ keyword", 2, 6));
}

TEST(SemaErrorTest, EveryCppKeywordIsRejectedAsAName) {
  // The keywords and alternative tokens of C++20 ([lex.key], [lex.digraph]), plus the
  // identifiers with special meaning.
  const char* kKeywords[] = {"alignas",       "alignof",     "and",
                             "and_eq",        "asm",         "auto",
                             "bitand",        "bitor",       "bool",
                             "break",         "case",        "catch",
                             "char",          "char8_t",     "char16_t",
                             "char32_t",      "class",       "compl",
                             "concept",       "const",       "consteval",
                             "constexpr",     "constinit",   "const_cast",
                             "continue",      "co_await",    "co_return",
                             "co_yield",      "decltype",    "default",
                             "delete",        "do",          "double",
                             "dynamic_cast",  "else",        "enum",
                             "explicit",      "export",      "extern",
                             "false",         "float",       "for",
                             "friend",        "goto",        "if",
                             "inline",        "int",         "long",
                             "mutable",       "namespace",   "new",
                             "noexcept",      "not",         "not_eq",
                             "nullptr",       "operator",    "or",
                             "or_eq",         "private",     "protected",
                             "public",        "register",    "reinterpret_cast",
                             "requires",      "return",      "short",
                             "signed",        "sizeof",      "static",
                             "static_assert", "static_cast", "struct",
                             "switch",        "template",    "this",
                             "thread_local",  "throw",       "true",
                             "try",           "typedef",     "typeid",
                             "typename",      "union",       "unsigned",
                             "using",         "virtual",     "void",
                             "volatile",      "wchar_t",     "while",
                             "xor",           "xor_eq",      "final",
                             "override",      "import",      "module"};
  for (const char* kw : kKeywords) {
    Compiled c = Compile(std::string("state x\nlet ") + kw + " = x");
    EXPECT_FALSE(c.ok) << kw;
    // TLTL keywords (`and`, `const`, `true`, ...) are caught by the parser, the rest by sema;
    // either way the error is at the name.
    bool at_name = HasError(c, "keyword", 2, 5);
    EXPECT_TRUE(at_name) << kw << "\n" << c.Render();
    if (!IsKeyword(kw)) {
      EXPECT_TRUE(IsCppKeyword(kw)) << kw;
    }
  }
}

// Regression (fixed): a name rejected by sema (a C++ keyword, reserved or built-in name) is
// dropped from the symbol table, so each use of it is reported again as "unknown name":
// `state class\nformula f = class > 0` gives two errors for one mistake. (A declaration with a
// syntax error keeps its name for exactly this reason.)
TEST(SemaErrorTest, RejectedNameIsNotReportedAgainAtItsUses) {
  for (const char* spec :
       {"state class\nformula f = class > 0", "state x\nlet abs = 2 * x\nformula f = abs > 0",
        "state _x\nformula f = _x > 0"}) {
    Compiled c = Compile(spec);
    EXPECT_EQ(c.diags->error_count(), 1) << spec << "\n" << c.Render();
  }
}

TEST(SemaErrorTest, OneMistakeGivesOneMessage) {
  // A declaration with a syntax error is not checked further and its uses are not reported.
  for (const char* spec : {
           "state x\nformula f = x > 0 &&\nformula g = f || x < 1",
           "state x\nformula f = (x > 0\nformula g = !f",
           "state x\nlet a = x +\nformula f = a > 0",
           "state x\nconst c = [1, 2\nformula f = x > c[0]",
           "state x\nformula f = x > 12abc",
           "state x\nformula f = x > 0 & x < 1",
           "state x\nformula f = x > 1e999",
           "state x\nformula f = x < 1 scale 0 || x > 2",
           "state q[2]\nformula f = q[5] > 0\nformula g = f",
           "state x\nformula f = foo > 0\nformula g = f && f",
           "state x in [2, 1]\nformula f = x > 0",
       }) {
    Compiled c = Compile(spec);
    EXPECT_EQ(c.diags->error_count(), 1) << spec << "\n" << c.Render();
  }
}

TEST(SemaErrorTest, ReservedAndBuiltinNames) {
  Compiled a = Compile("state x\nlet abs = x");
  EXPECT_TRUE(HasError(a, "`abs` is a built-in function", 2, 5));
  Compiled b = Compile("state _x");
  EXPECT_TRUE(HasError(b, "reserved", 1, 7));
  Compiled c = Compile("state a__b");
  EXPECT_TRUE(HasError(c, "reserved", 1, 7));
  Compiled d = Compile("state std");
  EXPECT_TRUE(HasError(d, "reserved", 1, 7));
}

TEST(SemaErrorTest, ZeroScale) {
  Compiled a = Compile("state x\nformula f = x < 1 scale 0");
  EXPECT_FALSE(a.ok);
  EXPECT_EQ(a.diags->error_count(), 1) << a.Render();
  EXPECT_TRUE(HasError(a, "scale must be greater than zero", 2, 25));
  Compiled b = Compile("state x\nformula f = x < 1 scale 0.0");
  EXPECT_TRUE(HasError(b, "scale must be greater than zero", 2, 25));
}

TEST(SemaErrorTest, PredWithTemporalOperators) {
  Compiled a = Compile("state x\npred p = F x > 0");
  EXPECT_TRUE(HasError(a, "predicate `p` uses temporal operators", 2, 10));
  Compiled b = Compile("state x\npred p = x > 0 U x > 1");
  EXPECT_TRUE(HasError(b, "uses temporal operators", 2, 10));
  Compiled c = Compile("state x\npred p = !(X x > 0)");
  EXPECT_TRUE(HasError(c, "uses temporal operators", 2, 10));
  // Through a named formula.
  Compiled d = Compile("state x\nformula g = G[0,2] x > 0\npred p = x < 1 || g");
  EXPECT_TRUE(HasError(d, "uses temporal operators", 3, 10));
  // Boolean combinations are fine, also of non-temporal formulas.
  Compiled e = Compile("state x\nformula g = x > 0\npred p = !(x < 1 || g) -> true");
  EXPECT_TRUE(e.ok) << e.Render();
}

TEST(SemaErrorTest, NonConstantConst) {
  Compiled a = Compile("state x\nconst c = x + 1");
  EXPECT_TRUE(HasError(a, "constant `c` depends on the state", 2, 11));
  Compiled b = Compile("state q[2]\nconst c = [1, q[1]]");
  EXPECT_TRUE(HasError(b, "constant `c` depends on the state", 2, 11));
  Compiled c = Compile("state x\nlet l = 2 * x\nconst c = l");
  EXPECT_TRUE(HasError(c, "constant `c` depends on the state", 3, 11));
}

TEST(SemaErrorTest, NonFiniteConstant) {
  Compiled a = Compile("const c = 1 / 0");
  EXPECT_TRUE(HasError(a, "this constant expression is infinite (inf)", 1, 11));
  Compiled b = Compile("const c = sqrt(-1)");
  EXPECT_TRUE(HasError(b, "this constant expression is not a number", 1, 11));
  Compiled c = Compile("const c = log(0)");
  EXPECT_TRUE(HasError(c, "this constant expression is infinite (-inf)", 1, 11));
  Compiled d = Compile("state x\nformula f = x < exp(1000)");
  EXPECT_TRUE(HasError(d, "infinite", 2, 17));
}

TEST(SemaErrorTest, BadOptions) {
  Compiled a = Compile("state x\noption colour = 1");
  EXPECT_TRUE(HasError(a, "unknown option `colour`", 2, 8));
  Compiled b = Compile("state x\noption rho_max = 0");
  EXPECT_TRUE(HasError(b, "`rho_max` must be greater than zero", 2, 18));
  Compiled c = Compile("state x\noption rho_max = -5");
  EXPECT_TRUE(HasError(c, "`rho_max` must be greater than zero", 2, 18));
  Compiled d = Compile("state x\noption normalize = maybe");
  EXPECT_TRUE(HasError(d, "`normalize` is `on` or `off`", 2, 20));
  Compiled e = Compile("state x\noption rho_max = x");
  EXPECT_TRUE(HasError(e, "`rho_max` must be a constant number", 2, 18));
}

// The bounds of the formula `f` of a compiled spec, as the model holds them (in steps).
std::pair<std::int64_t, std::int64_t> BoundsOf(const Compiled& c) {
  const FormulaNode& n = c.model.formulas.node(c.model.FindFormula("f")->root);
  EXPECT_TRUE(n.bounded);
  return {n.lo, n.hi};
}

TEST(SemaTimeUnitsTest, BoundsInSecondsAreSteps) {
  auto bounds = [](const std::string& spec) {
    Compiled c = Compile("state x\n" + spec);
    EXPECT_TRUE(c.ok) << spec << "\n" << c.Render();
    return c.ok ? BoundsOf(c) : std::make_pair(std::int64_t{-1}, std::int64_t{-1});
  };
  using B = std::pair<std::int64_t, std::int64_t>;
  EXPECT_EQ(bounds("option dt = 0.05\nformula f = F[0s, 2.5s] x > 0"), B(0, 50));
  EXPECT_EQ(bounds("option dt = 0.05\nformula f = G[2, 0.5s] x > 0"), B(2, 10));
  // 0.15 / 0.05 is 2.9999999999999996: within the tolerance of 3 steps.
  EXPECT_EQ(bounds("option dt = 0.05\nformula f = x > 0 U[0.15s, 0.3s] x < 1"), B(3, 6));
  EXPECT_EQ(bounds("option dt = 1 / 20\nformula f = F[1e-1s, 1s] x > 0"), B(2, 20));
  // The options may come after the formulas that use them.
  EXPECT_EQ(bounds("formula f = F[0s, 1s] x > 0\noption dt = 0.25"), B(0, 4));
  EXPECT_EQ(bounds("option dt = 0.05\noption round_bounds = nearest\n"
                   "formula f = F[0.07s, 0.125s] x > 0"),
            B(1, 3));
  EXPECT_EQ(bounds("option dt = 0.05\noption round_bounds = exact\n"
                   "formula f = F[0s, 0.1s] x > 0"),
            B(0, 2));
  // Plain numbers stay steps, with or without dt.
  EXPECT_EQ(bounds("option dt = 0.05\nformula f = F[1, 3] x > 0"), B(1, 3));
  // The same formula written in steps and in seconds is the same node.
  Compiled c = Compile(
      "state x\noption dt = 0.5\nformula f = F[0s, 1s] x > 0\n"
      "formula g = F[0, 2] x > 0");
  ASSERT_TRUE(c.ok) << c.Render();
  EXPECT_EQ(c.model.FindFormula("f")->root, c.model.FindFormula("g")->root);
}

TEST(SemaTimeUnitsTest, Errors) {
  Compiled a = Compile("state x\nformula f = F[0s, 2.5s] x > 0");
  EXPECT_TRUE(
      HasError(a, "time bound `2.5s` is in seconds, but the spec sets no `option dt`", 2, 19));
  EXPECT_TRUE(HasError(a, "time bound `0s` is in seconds", 2, 15));
  Compiled b = Compile("state x\noption dt = 0.05\nformula f = F[0s, 0.07s] x > 0");
  EXPECT_TRUE(HasError(b,
                       "time bound `0.07s` is 1.4000000000000001 steps at `dt = 0.05`, not a "
                       "whole number of steps",
                       3, 19));
  EXPECT_FALSE(b.ok);
  Compiled c = Compile("state x\noption dt = 0.5\nformula f = G[1s, 1] x > 0");
  EXPECT_TRUE(
      HasError(c, "the lower bound `1s` (2 steps) is greater than the upper bound `1`", 3, 14));
  Compiled d = Compile("state x\noption dt = 1e-9\nformula f = F[0s, 2s] x > 0");
  EXPECT_TRUE(HasError(d, "too large (at most 1000000000 steps)", 3, 19));
  Compiled e = Compile("state x\noption dt = 0\nformula f = F[0, 1] x > 0");
  EXPECT_TRUE(HasError(e, "`dt` must be greater than zero, not 0", 2, 13));
  Compiled f = Compile("state x\nconst step = 0.1\noption dt = step\nformula f = x > 0");
  EXPECT_TRUE(
      HasError(f, "`dt` must be a number (seconds per step), written without names", 3, 13));
  Compiled g = Compile("state x\noption round_bounds = up\nformula f = x > 0");
  EXPECT_TRUE(HasError(g, "`round_bounds` is `exact` (the default) or `nearest`", 2, 23));
  Compiled h = Compile("state x\noption dt = 0.1\nformula f = F x > 2s");
  EXPECT_TRUE(
      HasError(h, "`2s` is a time in seconds; times are allowed only as time bounds", 3, 19));
  Compiled i = Compile("state x[2s]\nformula f = x[0] > 0");
  EXPECT_FALSE(i.ok);
}

TEST(SemaBooleanTest, ABooleanFieldIsAnAtom) {
  Compiled c = Compile(
      "state x, closed : bool\nformula f = G (closed -> x > 0)\n"
      "pred open = !closed\nformula g = F open");
  ASSERT_TRUE(c.ok) << c.Render();
  EXPECT_TRUE(c.model.fields[1].boolean);
  EXPECT_FALSE(c.model.fields[0].boolean);
  EXPECT_TRUE(c.model.IsBoolean(1));
  EXPECT_FALSE(c.model.IsBoolean(0));
  ASSERT_EQ(c.model.atoms.size(), 2u);
  const Atom& closed = c.model.atoms[0];
  EXPECT_TRUE(closed.boolean);
  EXPECT_EQ(closed.text, "closed");
  EXPECT_EQ(closed.scale, 1);
  EXPECT_EQ(closed.scale_kind, ScaleKind::kBoolean);
  EXPECT_EQ(c.model.arith.node(closed.margin).op, ScalarOp::kTruth);
  // Normalization leaves it alone, and a bounded neighbour is normalized without a warning.
  Compiled n = Compile("state x in [0, 2], closed : bool\nformula f = closed && x > 1");
  ASSERT_TRUE(n.ok) << n.Render();
  EXPECT_EQ(n.Count(Severity::kWarning), 1) << n.Render();  // the infinity warning only
  EXPECT_TRUE(HasDiag(n, Severity::kWarning, "can evaluate to -inf however", 2, 9));
  Compiled f = Compile("state x, closed : bool\noption rho_max = 2\nformula f = closed");
  ASSERT_TRUE(f.ok) << f.Render();
  EXPECT_EQ(f.Count(Severity::kWarning), 0) << f.Render();
}

TEST(SemaBooleanTest, Errors) {
  Compiled a = Compile("state x, closed : bool\nformula f = closed > 0.5");
  EXPECT_TRUE(HasError(a,
                       "`closed` is a Boolean field, so it cannot be compared with a number; "
                       "use it as a condition: `closed` or `!closed`",
                       2, 13));
  Compiled b = Compile("state x, closed : bool\nformula f = x < 1 < closed");
  EXPECT_TRUE(HasError(b, "`closed` is a Boolean field, so it cannot be compared", 2, 21));
  Compiled c = Compile("state x, closed : bool\nformula f = x + closed > 0");
  EXPECT_TRUE(HasError(c,
                       "`closed` is a Boolean field, so it cannot be the right operand of "
                       "`+` (a number)",
                       2, 17));
  Compiled d = Compile("state x, closed : bool\nformula f = abs(closed) > 0");
  EXPECT_TRUE(
      HasError(d, "`closed` is a Boolean field, so it cannot be argument 1 of `abs`", 2, 17));
  Compiled e = Compile("state flags[2] : bool\nformula f = flags[0]");
  EXPECT_TRUE(HasError(e, "a Boolean field is one flag", 1, 13));
  Compiled g = Compile("state closed : bool in [0, 1]\nformula f = closed");
  EXPECT_TRUE(HasError(g, "Boolean field `closed` takes no bounds", 1, 24));
  Compiled h = Compile("state closed : int\nformula f = closed");
  EXPECT_FALSE(h.ok);
  EXPECT_NE(h.Render().find("expected the field's type `bool` after `:`"), std::string::npos)
      << h.Render();
  Compiled i = Compile("state x, closed : bool\nlet l = closed\nformula f = x > 0");
  EXPECT_TRUE(HasError(i, "must be arithmetic", 2, 9));
}

TEST(SemaErrorTest, SeveralErrorsAreAllReported) {
  Compiled c = Compile("state x\nformula f = y > 0\nformula g = F z\nconst k = x");
  EXPECT_TRUE(HasError(c, "unknown name `y`", 2, 13));
  EXPECT_TRUE(HasError(c, "unknown name `z`", 3, 15));
  EXPECT_TRUE(HasError(c, "depends on the state", 4, 11));
  EXPECT_EQ(c.diags->error_count(), 3) << c.Render();
}

TEST(SemaErrorTest, TooManyErrorsStops) {
  std::string spec = "state x\n";
  for (int i = 0; i < 40; ++i) spec += "formula f" + std::to_string(i) + " = nope > 0\n";
  Compiled c = Compile(spec);
  EXPECT_FALSE(c.ok);
  EXPECT_EQ(c.diags->error_count(), Diagnostics::kMaxErrors);
  EXPECT_NE(c.Render().find("too many errors"), std::string::npos);
}

TEST(SemaErrorTest, DeepFormulaThroughNamesIsAnError) {
  // Each named formula adds one level; the interpreter recurses, so depth is bounded.
  std::string spec = "state x\nformula f0 = x > 0\n";
  for (int i = 1; i <= FormulaGraph::kMaxDepth + 5; ++i) {
    spec += "formula f" + std::to_string(i) + " = X f" + std::to_string(i - 1) + "\n";
  }
  Compiled c = Compile(spec);
  EXPECT_FALSE(c.ok);
  bool deep = false;
  for (const Diagnostic& d : c.diags->all()) {
    deep = deep || d.message.find("nested too deeply") != std::string::npos;
  }
  EXPECT_TRUE(deep) << c.Render();
}

}  // namespace
}  // namespace tltl

// Unit tests of the parser (parser.h, ast.h): precedence and associativity of every operator
// (checked through ToSExpr against the normative precedence table), declarations, time
// bounds, `scale`, and syntax errors with their locations and recovery.
#include "parser.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "ast.h"
#include "diagnostics.h"
#include "lexer.h"
#include "test_util.h"

namespace tltl {
namespace {

struct Parsed {
  std::unique_ptr<SourceFile> file;
  std::unique_ptr<Diagnostics> diags;
  SpecAst ast;

  std::string Render() const { return diags->Render(); }
};

Parsed ParseText(std::string text) {
  Parsed p;
  p.file = std::make_unique<SourceFile>("parse.tltl", std::move(text));
  p.diags = std::make_unique<Diagnostics>(*p.file);
  std::vector<Token> tokens = Tokenize(*p.file, *p.diags);
  p.ast = Parse(tokens, *p.diags);
  return p;
}

// The S-expression of `expr` parsed as the right-hand side of a formula; "" on errors.
std::string S(const std::string& expr) {
  Parsed p = ParseText("formula f = " + expr);
  if (p.diags->has_errors() || p.ast.decls.size() != 1 || !p.ast.decls[0].value) {
    ADD_FAILURE() << "`" << expr << "` does not parse:\n" << p.Render();
    return "";
  }
  return ToSExpr(*p.ast.decls[0].value);
}

// Success when `p` has an error containing `phrase` at line:column.
::testing::AssertionResult HasError(const Parsed& p, std::string_view phrase, int line,
                                    int column) {
  for (const Diagnostic& d : p.diags->all()) {
    if (d.severity != Severity::kError || d.message.find(phrase) == std::string::npos) continue;
    if (p.file->LineColumn(d.range.begin) == std::make_pair(line, column)) {
      return ::testing::AssertionSuccess();
    }
  }
  return ::testing::AssertionFailure()
         << "no error containing \"" << phrase << "\" at " << line << ":" << column << "; got:\n"
         << p.Render();
}

// ---- precedence and associativity ---------------------------------------------------------

TEST(ParserPrecedenceTest, ExamplesFromTheLanguageDefinition) {
  EXPECT_EQ(S("F x < 0.2"), "(F (cmp x < 0.2))");
  EXPECT_EQ(S("!a U b"), "(U (! a) b)");
  EXPECT_EQ(S("a T b T c"), "(T a (T b c))");
  EXPECT_EQ(S("F G at_r && G !in_slot"), "(&& (F (G at_r)) (G (! in_slot)))");
}

TEST(ParserPrecedenceTest, ImpliesIsLoosestAndRightAssociative) {
  EXPECT_EQ(S("a -> b -> c"), "(-> a (-> b c))");
  EXPECT_EQ(S("a -> b || c"), "(-> a (|| b c))");
  EXPECT_EQ(S("a || b -> c"), "(-> (|| a b) c)");
  EXPECT_EQ(S("a && b -> c && d"), "(-> (&& a b) (&& c d))");
  EXPECT_EQ(S("a U b -> c"), "(-> (U a b) c)");
}

TEST(ParserPrecedenceTest, IffAndXorAreLoosestAndLeftAssociative) {
  EXPECT_EQ(S("a <-> b"), "(<-> a b)");
  EXPECT_EQ(S("a iff b xor c"), "(xor (<-> a b) c)");
  EXPECT_EQ(S("a <-> b <-> c"), "(<-> (<-> a b) c)");
  EXPECT_EQ(S("a -> b <-> c -> d"), "(<-> (-> a b) (-> c d))");
  EXPECT_EQ(S("a || b xor c && d"), "(xor (|| a b) (&& c d))");
  EXPECT_EQ(S("a <-> (b <-> c)"), "(<-> a (<-> b c))");
  EXPECT_EQ(S("F a <-> G !b"), "(<-> (F a) (G (! b)))");
  // `<-` not followed by `>` is still `<` and unary minus.
  EXPECT_EQ(S("x <-1"), "(cmp x < (neg 1))");
  EXPECT_EQ(S("x<->y<1"), "(<-> x (cmp y < 1))");
}

TEST(ParserPrecedenceTest, WeakNextIsAPrefixOperator) {
  EXPECT_EQ(S("WX a"), "(WX a)");
  EXPECT_EQ(S("wnext X WX a U b"), "(U (WX (X (WX a))) b)");
  EXPECT_EQ(S("WX x < 1 && b"), "(&& (WX (cmp x < 1)) b)");
}

TEST(ParserPrecedenceTest, OrAndAndAreLeftAssociative) {
  EXPECT_EQ(S("a || b || c"), "(|| (|| a b) c)");
  EXPECT_EQ(S("a && b && c"), "(&& (&& a b) c)");
  EXPECT_EQ(S("a || b && c"), "(|| a (&& b c))");
  EXPECT_EQ(S("a && b || c"), "(|| (&& a b) c)");
}

TEST(ParserPrecedenceTest, UntilAndThenBindTighterThanAndAndAreRightAssociative) {
  EXPECT_EQ(S("a && b U c"), "(&& a (U b c))");
  EXPECT_EQ(S("a U b && c"), "(&& (U a b) c)");
  EXPECT_EQ(S("a U b U c"), "(U a (U b c))");
  EXPECT_EQ(S("a U b T c"), "(U a (T b c))");
  EXPECT_EQ(S("a T b U c"), "(T a (U b c))");
  EXPECT_EQ(S("a || b T c"), "(|| a (T b c))");
}

TEST(ParserPrecedenceTest, PrefixOperatorsBindTighterThanUntil) {
  EXPECT_EQ(S("F a U b"), "(U (F a) b)");
  EXPECT_EQ(S("a U G b"), "(U a (G b))");
  EXPECT_EQ(S("X a T !b"), "(T (X a) (! b))");
  EXPECT_EQ(S("! F a"), "(! (F a))");
  EXPECT_EQ(S("X X a"), "(X (X a))");
  EXPECT_EQ(S("G !a -> b"), "(-> (G (! a)) b)");
  EXPECT_EQ(S("!a && b"), "(&& (! a) b)");
}

TEST(ParserPrecedenceTest, ComparisonsBindTighterThanPrefixOperators) {
  EXPECT_EQ(S("!x < 1"), "(! (cmp x < 1))");
  EXPECT_EQ(S("F x < 0.2 && y > 1"), "(&& (F (cmp x < 0.2)) (cmp y > 1))");
  EXPECT_EQ(S("x >= 1 || y <= 2"), "(|| (cmp x >= 1) (cmp y <= 2))");
  EXPECT_EQ(S("G x + 1 < y - 2"), "(G (cmp (+ x 1) < (- y 2)))");
}

TEST(ParserPrecedenceTest, Arithmetic) {
  EXPECT_EQ(S("1 + 2 * 3 < 4"), "(cmp (+ 1 (* 2 3)) < 4)");
  EXPECT_EQ(S("1 * 2 + 3 < 4"), "(cmp (+ (* 1 2) 3) < 4)");
  EXPECT_EQ(S("a - b - c < 0"), "(cmp (- (- a b) c) < 0)");
  EXPECT_EQ(S("a / b / c > 0"), "(cmp (/ (/ a b) c) > 0)");
  EXPECT_EQ(S("a - b + c > 0"), "(cmp (+ (- a b) c) > 0)");
  EXPECT_EQ(S("a / b * c > 0"), "(cmp (* (/ a b) c) > 0)");
  EXPECT_EQ(S("(a + b) * c < 1"), "(cmp (* (+ a b) c) < 1)");
  EXPECT_EQ(S("-a * b > 0"), "(cmp (* (neg a) b) > 0)");
  EXPECT_EQ(S("- -a > 0"), "(cmp (neg (neg a)) > 0)");
  EXPECT_EQ(S("a - -b > 0"), "(cmp (- a (neg b)) > 0)");
  EXPECT_EQ(S("-v[0] < 1"), "(cmp (neg (index v 0)) < 1)");
  EXPECT_EQ(S("-abs(x) < 1"), "(cmp (neg (abs x)) < 1)");
}

TEST(ParserPrecedenceTest, IndexingCallsAndVectors) {
  EXPECT_EQ(S("v[0][1] < 1"), "(cmp (index (index v 0) 1) < 1)");
  EXPECT_EQ(S("v[1 + 1] < 1"), "(cmp (index v (+ 1 1)) < 1)");
  EXPECT_EQ(S("dist(ee, [0.6, 0.3]) < r"), "(cmp (dist ee (vec 0.6 0.3)) < r)");
  EXPECT_EQ(S("max(a, b, c) > 0"), "(cmp (max a b c) > 0)");
  EXPECT_EQ(S("[1, 2][0] > x"), "(cmp (index (vec 1 2) 0) > x)");
  EXPECT_EQ(S("norm(q - g) * 2 < 1"), "(cmp (* (norm (- q g)) 2) < 1)");
}

TEST(ParserPrecedenceTest, ChainedComparisonAndScale) {
  EXPECT_EQ(S("0.1 < x < 0.3"), "(cmp 0.1 < x < 0.3)");
  EXPECT_EQ(S("0 <= x <= y < 1"), "(cmp 0 <= x <= y < 1)");
  EXPECT_EQ(S("x < 5 scale 100"), "(cmp x < 5 scale 100)");
  EXPECT_EQ(S("a < 1 scale 2 && b > 3"), "(&& (cmp a < 1 scale 2) (cmp b > 3))");
  EXPECT_EQ(S("F x > 1 scale 0.5"), "(F (cmp x > 1 scale 0.5))");
}

TEST(ParserPrecedenceTest, WordForms) {
  EXPECT_EQ(S("not a until b and c or d implies e"), "(-> (|| (&& (U (! a) b) c) d) e)");
  EXPECT_EQ(S("eventually always next p"), "(F (G (X p)))");
  EXPECT_EQ(S("p then q then r"), "(T p (T q r))");
  EXPECT_EQ(S("eventually[1,2] p until[0,3] q"), "(U[0,3] (F[1,2] p) q)");
}

TEST(ParserPrecedenceTest, ParenthesesOverride) {
  EXPECT_EQ(S("(a U b) U c"), "(U (U a b) c)");
  EXPECT_EQ(S("(a T b) T c"), "(T (T a b) c)");
  EXPECT_EQ(S("!(a && b)"), "(! (&& a b))");
  EXPECT_EQ(S("(a -> b) -> c"), "(-> (-> a b) c)");
  EXPECT_EQ(S("a && (b || c)"), "(&& a (|| b c))");
  EXPECT_EQ(S("F (a U b)"), "(F (U a b))");
  EXPECT_EQ(S("((((x)))) < 1"), "(cmp x < 1)");
}

TEST(ParserPrecedenceTest, TrueAndFalse) {
  EXPECT_EQ(S("true && !false"), "(&& true (! false))");
  EXPECT_EQ(S("G true U false"), "(U (G true) false)");
}

// ---- time bounds --------------------------------------------------------------------------

TEST(ParserBoundsTest, BoundedOperators) {
  EXPECT_EQ(S("F[1,5] G[0,2] p"), "(F[1,5] (G[0,2] p))");
  EXPECT_EQ(S("p U[2,4] q"), "(U[2,4] p q)");
  EXPECT_EQ(S("F[3,3] p"), "(F[3,3] p)");
  EXPECT_EQ(S("G [ 0 , 10 ] p"), "(G[0,10] p)");
  EXPECT_EQ(S("p U[0,1] q U r"), "(U[0,1] p (U q r))");
}

TEST(ParserBoundsTest, BoundsAreStoredInTheAst) {
  Parsed p = ParseText("formula f = p U[2, 7] q");
  ASSERT_FALSE(p.diags->has_errors()) << p.Render();
  const Expr& e = *p.ast.decls[0].value;
  ASSERT_EQ(e.kind, ExprKind::kUntil);
  ASSERT_TRUE(e.bounds.has_value());
  EXPECT_EQ(e.bounds->lo, 2);
  EXPECT_EQ(e.bounds->hi, 7);
  EXPECT_FALSE(e.args[0]->bounds.has_value());
}

TEST(ParserBoundsTest, LowerBoundGreaterThanUpper) {
  Parsed p = ParseText("formula f = F[2,1] x < 1");
  EXPECT_EQ(p.diags->error_count(), 1) << p.Render();
  EXPECT_TRUE(HasError(p, "lower bound 2 is greater than the upper bound 1", 1, 14));
  Parsed u = ParseText("formula f =\n  p U[5,2] q");
  EXPECT_TRUE(HasError(u, "lower bound 5 is greater than the upper bound 2", 2, 6));
}

TEST(ParserBoundsTest, BoundsMustBeNonNegativeIntegers) {
  Parsed a = ParseText("formula f = F[1.5,2] p");
  EXPECT_TRUE(HasError(a, "whole numbers of steps >= 0", 1, 15));
  Parsed b = ParseText("formula f = G[-1,2] p");
  EXPECT_TRUE(HasError(b, "whole numbers of steps >= 0", 1, 15));
  Parsed c = ParseText("formula f = G[0,1e3] p");
  EXPECT_TRUE(HasError(c, "whole numbers of steps >= 0", 1, 17));
  Parsed d = ParseText("formula f = p U[0,n] q");
  EXPECT_TRUE(HasError(d, "whole numbers of steps >= 0", 1, 19));
  Parsed e = ParseText("formula f = F[0 2] p");
  EXPECT_TRUE(HasError(e, "expected `,`", 1, 17));
}

TEST(ParserBoundsTest, ThenAndNextTakeNoBounds) {
  Parsed t = ParseText("formula f = p T[0,1] q");
  EXPECT_TRUE(HasError(t, "`T` (then) takes no time bounds", 1, 16));
  // The error points into the bounds `[0,1]` (columns 14 to 18).
  Parsed x = ParseText("formula f = X[0,1] p");
  bool found = false;
  for (const Diagnostic& d : x.diags->all()) {
    auto [line, column] = x.file->LineColumn(d.range.begin);
    found = found || (d.message.find("`X` (next) takes no time bounds") != std::string::npos &&
                      line == 1 && column >= 14 && column <= 18);
  }
  EXPECT_TRUE(found) << x.Render();
  Parsed w = ParseText("formula f = WX[0,1] p");
  EXPECT_TRUE(HasError(w, "`WX` (weak next) takes no time bounds", 1, 19)) << w.Render();
}

// ---- declarations -------------------------------------------------------------------------

TEST(ParserDeclTest, TheExampleSpec) {
  Parsed p = ParseText(R"(spec task2                          # optional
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
)");
  ASSERT_FALSE(p.diags->has_errors()) << p.Render();
  const auto& d = p.ast.decls;
  ASSERT_EQ(d.size(), 14u);
  EXPECT_EQ(d[0].kind, DeclKind::kSpec);
  EXPECT_EQ(d[0].name, "task2");

  ASSERT_EQ(d[1].kind, DeclKind::kState);
  ASSERT_EQ(d[1].fields.size(), 2u);
  EXPECT_EQ(d[1].fields[0].name, "q");
  EXPECT_EQ(d[1].fields[0].size, 3);
  EXPECT_EQ(d[1].fields[1].name, "dq");
  EXPECT_EQ(d[1].fields[1].size, 3);
  EXPECT_EQ(d[1].fields[0].lo, nullptr);

  ASSERT_EQ(d[2].fields.size(), 1u);
  EXPECT_EQ(d[2].fields[0].size, 2);
  ASSERT_NE(d[2].fields[0].lo, nullptr);
  EXPECT_EQ(ToSExpr(*d[2].fields[0].lo), "(neg 1.5)");
  EXPECT_EQ(ToSExpr(*d[2].fields[0].hi), "1.5");

  EXPECT_FALSE(d[3].fields[0].size.has_value());
  EXPECT_EQ(ToSExpr(*d[3].fields[0].hi), "100");

  EXPECT_EQ(d[4].kind, DeclKind::kConst);
  EXPECT_EQ(d[4].name, "goal_r");
  EXPECT_EQ(ToSExpr(*d[4].value), "(vec 0.6 0.3)");
  EXPECT_EQ(d[6].kind, DeclKind::kLet);
  EXPECT_EQ(ToSExpr(*d[6].value), "(dist ee goal_r)");
  EXPECT_EQ(d[7].kind, DeclKind::kPred);
  EXPECT_EQ(ToSExpr(*d[8].value), "(cmp 0.1 < (index ee 0) < 0.3)");
  EXPECT_EQ(ToSExpr(*d[9].value), "(&& (cmp d_r > 0.5) (cmp grip > 10))");
  EXPECT_EQ(ToSExpr(*d[10].value), "(cmp grip < 5 scale 100)");
  EXPECT_EQ(d[11].kind, DeclKind::kFormula);
  EXPECT_EQ(d[11].name, "phi");
  EXPECT_EQ(ToSExpr(*d[11].value), "(&& (F (G at_r)) (G (! in_slot)))");
  EXPECT_EQ(d[12].kind, DeclKind::kOption);
  EXPECT_EQ(d[12].name, "rho_max");
  EXPECT_EQ(ToSExpr(*d[12].value), "1000000");
  EXPECT_EQ(ToSExpr(*d[13].value), "off");
}

TEST(ParserDeclTest, SemicolonsAreOptional) {
  Parsed p = ParseText("const a = 1; const b = 2;\nconst c = 3 const d = 4;;");
  // `;;` is not allowed: only one optional `;` ends a declaration.
  EXPECT_TRUE(HasError(p, "unexpected `;`", 2, 25));
  Parsed q = ParseText("const a = 1; const b = 2;\nconst c = 3 const d = 4;");
  ASSERT_FALSE(q.diags->has_errors()) << q.Render();
  ASSERT_EQ(q.ast.decls.size(), 4u);
  EXPECT_EQ(q.ast.decls[3].name, "d");
  EXPECT_EQ(ToSExpr(*q.ast.decls[3].value), "4");
}

TEST(ParserDeclTest, DeclarationsSpanLines) {
  Parsed p = ParseText("formula f =\n  F x < 1   # comment\n  && G y > 0\nstate x,\n  y");
  ASSERT_FALSE(p.diags->has_errors()) << p.Render();
  ASSERT_EQ(p.ast.decls.size(), 2u);
  EXPECT_EQ(ToSExpr(*p.ast.decls[0].value), "(&& (F (cmp x < 1)) (G (cmp y > 0)))");
  ASSERT_EQ(p.ast.decls[1].fields.size(), 2u);
  EXPECT_EQ(p.ast.decls[1].fields[1].name, "y");
}

TEST(ParserDeclTest, BoundsMayBeExpressions) {
  Parsed p = ParseText("state x in [-c, 2 * c], v[4] in [0, 1]");
  ASSERT_FALSE(p.diags->has_errors()) << p.Render();
  ASSERT_EQ(p.ast.decls[0].fields.size(), 2u);
  EXPECT_EQ(ToSExpr(*p.ast.decls[0].fields[0].lo), "(neg c)");
  EXPECT_EQ(ToSExpr(*p.ast.decls[0].fields[0].hi), "(* 2 c)");
  EXPECT_EQ(p.ast.decls[0].fields[1].size, 4);
}

// Regression (fixed): `X` takes no bounds, and the grammar reads `X [1, 2][0] > x` as X applied to
// the comparison `[1, 2][0] > x`, but the parser takes `[1, 2]` for attempted bounds and
// reports two errors ("`X` (next) takes no time bounds" and "a comparison needs numbers on
// both sides, but this is a vector of 1").
TEST(ParserBoundsTest, VectorLiteralAfterNext) {
  EXPECT_EQ(S("X [1, 2][0] > x"), "(X (cmp (index (vec 1 2) 0) > x))");
}

// ---- syntax errors ------------------------------------------------------------------------

TEST(ParserErrorTest, MissingOperandAtEndOfFile) {
  Parsed p = ParseText("formula f = x <");
  EXPECT_TRUE(HasError(p, "expected an expression, found end of file", 1, 16));
}

TEST(ParserErrorTest, UnbalancedParenthesis) {
  // The missing `)` is reported just after the last token of its line, with a note at `(`.
  Parsed p = ParseText("formula f = (x < 1\nconst c = 2");
  EXPECT_TRUE(HasError(p, "expected `)`", 1, 19));
  bool note = false;
  for (const Diagnostic& d : p.diags->all()) {
    note = note || (d.severity == Severity::kNote &&
                    d.message.find("to match this `(`") != std::string::npos &&
                    p.file->LineColumn(d.range.begin) == std::make_pair(1, 13));
  }
  EXPECT_TRUE(note) << p.Render();
  // On the same line it is reported at the token found instead.
  Parsed q = ParseText("formula f = [1, 2 ; const c = 2");
  EXPECT_TRUE(HasError(q, "expected `]`", 1, 19));
  Parsed r = ParseText("formula f = max(1, 2 > 0");
  EXPECT_TRUE(HasError(r, "expected `)` to close the call of `max`", 1, 25));
}

TEST(ParserErrorTest, MissingName) {
  Parsed p = ParseText("const = 1");
  EXPECT_TRUE(HasError(p, "expected a name after `const`", 1, 7));
  Parsed q = ParseText("state 3");
  EXPECT_TRUE(HasError(q, "expected a name after `state`", 1, 7));
}

TEST(ParserErrorTest, KeywordsCannotBeNames) {
  Parsed a = ParseText("let F = 1");
  EXPECT_TRUE(HasError(a, "`F` is a keyword and cannot be used as a name", 1, 5));
  Parsed b = ParseText("state x, eventually");
  EXPECT_TRUE(HasError(b, "`eventually` is a keyword", 1, 10));
  Parsed c = ParseText("pred until = x < 1");
  EXPECT_TRUE(HasError(c, "`until` is a keyword", 1, 6));
  Parsed d = ParseText("spec scale");
  EXPECT_TRUE(HasError(d, "`scale` is a keyword", 1, 6));
}

TEST(ParserErrorTest, MissingAssign) {
  Parsed p = ParseText("formula f F x < 1");
  EXPECT_TRUE(HasError(p, "expected `=` after `formula f`", 1, 11));
}

TEST(ParserErrorTest, Scale) {
  Parsed zero = ParseText("formula f = x < 1 scale 0");
  EXPECT_EQ(zero.diags->error_count(), 1) << zero.Render();
  EXPECT_TRUE(HasError(zero, "scale must be greater than zero", 1, 25));
  Parsed neg = ParseText("formula f = x < 1 scale -2");
  EXPECT_EQ(neg.diags->error_count(), 1) << neg.Render();
  EXPECT_TRUE(HasError(neg, "scale must be greater than zero", 1, 25));
  Parsed word = ParseText("formula f = x < 1 scale w");
  EXPECT_TRUE(HasError(word, "expected a number after `scale`", 1, 25));
  Parsed lone = ParseText("formula f = x scale 2");
  EXPECT_TRUE(HasError(lone, "`scale` must follow a comparison", 1, 15));
}

TEST(ParserErrorTest, TrailingTokens) {
  Parsed p = ParseText("formula f = x < 1 )");
  EXPECT_TRUE(HasError(p, "unexpected `)` after the declaration", 1, 19));
}

TEST(ParserErrorTest, NotADeclaration) {
  Parsed p = ParseText("\n  x = 1");
  EXPECT_TRUE(HasError(p, "expected a declaration", 2, 3));
}

TEST(ParserErrorTest, FieldSizeAndBounds) {
  Parsed a = ParseText("state q[2.5]");
  EXPECT_TRUE(HasError(a, "expected the field's size (a whole number)", 1, 9));
  Parsed b = ParseText("state x in 0, 1");
  EXPECT_TRUE(HasError(b, "expected `[` to open the bounds", 1, 12));
  Parsed c = ParseText("state x in [0 1]");
  EXPECT_TRUE(HasError(c, "expected `,` between the bounds", 1, 15));
}

TEST(ParserErrorTest, DeclarationKeywordInExpression) {
  Parsed p = ParseText("formula f = x < const");
  EXPECT_TRUE(HasError(p, "expected an expression", 1, 17));
}

TEST(ParserErrorTest, RecoversAtTheNextDeclaration) {
  Parsed p = ParseText("formula f = (\nformula g = x <\nconst c = 1\nconst d = )");
  EXPECT_EQ(p.diags->error_count(), 3) << p.Render();
  // A missing operand at the end of a line is reported just after the line's last token.
  EXPECT_TRUE(HasError(p, "expected an expression, found keyword `formula`", 1, 14));
  EXPECT_TRUE(HasError(p, "expected an expression, found keyword `const`", 2, 16));
  EXPECT_TRUE(HasError(p, "expected an expression, found `)`", 4, 11));
  bool found_c = false;
  for (const Decl& d : p.ast.decls) {
    if (d.name == "c" && d.value) found_c = ToSExpr(*d.value) == "1";
  }
  EXPECT_TRUE(found_c);
}

TEST(ParserErrorTest, OneErrorPerDeclaration) {
  // After the first syntax error in a declaration the rest of it is skipped silently.
  Parsed p = ParseText("formula f = ( ( ) ) ) ] [");
  EXPECT_EQ(p.diags->error_count(), 1) << p.Render();
}

TEST(ParserErrorTest, DeepNestingIsAnErrorNotACrash) {
  std::string deep(5000, '(');
  Parsed p = ParseText("formula f = " + deep + "x");
  EXPECT_TRUE(p.diags->has_errors());
  bool nested = false;
  for (const Diagnostic& d : p.diags->all()) {
    nested = nested || d.message.find("nested too deeply") != std::string::npos;
  }
  EXPECT_TRUE(nested) << p.Render();

  std::string nots;
  for (int i = 0; i < 5000; ++i) nots += "! ";
  Parsed q = ParseText("formula f = " + nots + "x < 1");
  EXPECT_TRUE(q.diags->has_errors());
}

TEST(ParserErrorTest, ModerateNestingParses) {
  // Well below kMaxExprDepth (128) levels.
  std::string nots;
  for (int i = 0; i < 50; ++i) nots += "!";
  Parsed p = ParseText("formula f = " + nots + "x < 1");
  EXPECT_FALSE(p.diags->has_errors()) << p.Render();
}

// Regression (fixed): docs/language.md ("Expressions nest at most 128 levels deep") and
// kMaxExprDepth promise 128 levels, but each pair of parentheses costs four depth units (ParseExpr,
// ParseUntil, ParsePrefix, ParseUnary), so at most 31 nested pairs are accepted: `formula f =
// ((...(x)...)) < 1` with 32 or more pairs is rejected with "expression is nested too deeply
// (more than 128 levels)".
TEST(ParserErrorTest, FortyParenthesesAreWithinTheDepthLimit) {
  std::string open(40, '('), close(40, ')');
  Parsed p = ParseText("formula f = " + open + "x" + close + " < 1");
  EXPECT_FALSE(p.diags->has_errors()) << p.Render();
}

// Regression (issue 17, 13): no limit on the number of formulas, so 1e6 of them took 1.8 GB
// in `check` and made `emit` abort. The one beyond kMaxFormulas is a located error and
// nothing after it is parsed or checked.
TEST(ParserErrorTest, TooManyFormulas) {
  std::string text = "state x\n";
  for (int i = 0; i < kMaxFormulas; ++i) text += "formula f" + std::to_string(i) + " = x < 1\n";
  using ::tltl::testing::Compile;
  using ::tltl::testing::Compiled;
  Compiled at_limit = Compile(text);
  EXPECT_TRUE(at_limit.ok) << at_limit.Render();
  EXPECT_EQ(at_limit.model.outputs.size(), static_cast<std::size_t>(kMaxFormulas));
  text += "formula over = x < 1\nformula more = y < 1\n";
  Compiled over = Compile(text);
  EXPECT_FALSE(over.ok);
  EXPECT_TRUE(::tltl::testing::HasError(over, "too many formulas: a spec may declare at most 4096",
                                        kMaxFormulas + 2, 1));
  EXPECT_EQ(over.diags->error_count(), 1) << "the rest is not checked";
}

}  // namespace
}  // namespace tltl

// Unit tests of the tokenizer (lexer.h): token kinds, keywords in both spellings, numbers,
// comments and whitespace, source ranges, and the errors for bad characters and numbers.
#include "lexer.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "diagnostics.h"

namespace tltl {
namespace {

struct Lexed {
  std::unique_ptr<SourceFile> file;
  std::unique_ptr<Diagnostics> diags;
  std::vector<Token> tokens;
};

Lexed Lex(std::string text) {
  Lexed l;
  l.file = std::make_unique<SourceFile>("lex.tltl", std::move(text));
  l.diags = std::make_unique<Diagnostics>(*l.file);
  l.tokens = Tokenize(*l.file, *l.diags);
  return l;
}

std::vector<Tok> Kinds(const Lexed& l) {
  std::vector<Tok> kinds;
  for (const Token& t : l.tokens) kinds.push_back(t.kind);
  return kinds;
}

std::pair<int, int> Where(const Lexed& l, const Diagnostic& d) {
  return l.file->LineColumn(d.range.begin);
}

TEST(LexerTest, EmptyInputIsJustEof) {
  Lexed l = Lex("");
  ASSERT_EQ(l.tokens.size(), 1u);
  EXPECT_EQ(l.tokens[0].kind, Tok::kEof);
  EXPECT_EQ(l.tokens[0].range.begin, 0u);
  EXPECT_FALSE(l.diags->has_errors());
}

TEST(LexerTest, OnlyWhitespaceAndCommentsIsJustEof) {
  Lexed l = Lex("  \t\r\n\f\v # a comment with F G && tokens\n# another, at the end");
  EXPECT_EQ(Kinds(l), std::vector<Tok>{Tok::kEof});
  EXPECT_EQ(l.tokens[0].range.begin, l.file->text().size());
  EXPECT_FALSE(l.diags->has_errors());
}

TEST(LexerTest, Punctuation) {
  Lexed l = Lex("( ) [ ] , ; = + - * / < <= > >= && || ! ->");
  std::vector<Tok> expected = {Tok::kLParen, Tok::kRParen,    Tok::kLBracket,  Tok::kRBracket,
                               Tok::kComma,  Tok::kSemicolon, Tok::kAssign,    Tok::kPlus,
                               Tok::kMinus,  Tok::kStar,      Tok::kSlash,     Tok::kLess,
                               Tok::kLessEq, Tok::kGreater,   Tok::kGreaterEq, Tok::kAnd,
                               Tok::kOr,     Tok::kNot,       Tok::kImplies,   Tok::kEof};
  EXPECT_EQ(Kinds(l), expected);
  EXPECT_FALSE(l.diags->has_errors());
}

TEST(LexerTest, OperatorsWithoutSpaces) {
  // Longest match: `->`, `<=`, `>=` are one token; `- >` and `!=` are two.
  Lexed l = Lex("a->b<=-1>=c- >d!=e");
  std::vector<Tok> expected = {Tok::kIdent,  Tok::kImplies, Tok::kIdent,     Tok::kLessEq,
                               Tok::kMinus,  Tok::kNumber,  Tok::kGreaterEq, Tok::kIdent,
                               Tok::kMinus,  Tok::kGreater, Tok::kIdent,     Tok::kNot,
                               Tok::kAssign, Tok::kIdent,   Tok::kEof};
  EXPECT_EQ(Kinds(l), expected);
  EXPECT_FALSE(l.diags->has_errors());
}

TEST(LexerTest, KeywordsInSymbolAndWordForms) {
  Lexed l =
      Lex("! not && and || or -> implies F eventually G always X next U until T then true false");
  std::vector<Tok> expected = {
      Tok::kNot,     Tok::kNot,     Tok::kAnd,        Tok::kAnd,        Tok::kOr,     Tok::kOr,
      Tok::kImplies, Tok::kImplies, Tok::kEventually, Tok::kEventually, Tok::kAlways, Tok::kAlways,
      Tok::kNext,    Tok::kNext,    Tok::kUntil,      Tok::kUntil,      Tok::kThen,   Tok::kThen,
      Tok::kTrue,    Tok::kFalse,   Tok::kEof};
  EXPECT_EQ(Kinds(l), expected);
}

TEST(LexerTest, Issue13Tokens) {
  // `<->` is one token; `<-1` stays `<` and `-`; `iff`/`xor`/`WX`/`wnext` are keywords.
  Lexed l = Lex("a<->b <-1 iff xor WX wnext : WXy");
  std::vector<Tok> expected = {Tok::kIdent,    Tok::kIff,      Tok::kIdent, Tok::kLess,
                               Tok::kMinus,    Tok::kNumber,   Tok::kIff,   Tok::kXor,
                               Tok::kWeakNext, Tok::kWeakNext, Tok::kColon, Tok::kIdent,
                               Tok::kEof};
  EXPECT_EQ(Kinds(l), expected);
  EXPECT_FALSE(l.diags->has_errors());
}

TEST(LexerTest, SecondsAreNumbersWithTheUnitS) {
  Lexed l = Lex("2.5s 0s 1e-3s 3 4sec");
  ASSERT_EQ(l.tokens.size(), 6u);
  EXPECT_TRUE(l.tokens[0].seconds);
  EXPECT_EQ(l.tokens[0].number, 2.5);
  EXPECT_FALSE(l.tokens[0].is_integer);
  EXPECT_EQ(l.tokens[0].text, "2.5s");
  EXPECT_TRUE(l.tokens[1].seconds);
  EXPECT_EQ(l.tokens[1].number, 0);
  EXPECT_TRUE(l.tokens[2].seconds);
  EXPECT_EQ(l.tokens[2].number, 1e-3);
  EXPECT_FALSE(l.tokens[3].seconds);
  EXPECT_TRUE(l.tokens[3].is_integer);
  // Any other suffix is still a malformed number.
  EXPECT_TRUE(l.diags->has_errors());
}

TEST(LexerTest, DeclarationKeywords) {
  Lexed l = Lex("spec state const let pred formula option in scale");
  std::vector<Tok> expected = {Tok::kSpec,    Tok::kState,  Tok::kConst, Tok::kLet,   Tok::kPred,
                               Tok::kFormula, Tok::kOption, Tok::kIn,    Tok::kScale, Tok::kEof};
  EXPECT_EQ(Kinds(l), expected);
}

TEST(LexerTest, IdentifiersThatContainKeywordsAreNames) {
  // Keywords are whole words and case-sensitive: `f`, `Fx`, `Until` are ordinary names.
  Lexed l = Lex("f g x u t Fx F1 GF Until spec_ _a x_1 eventually2 notx");
  ASSERT_EQ(l.tokens.size(), 15u);
  for (std::size_t i = 0; i + 1 < l.tokens.size(); ++i) {
    EXPECT_EQ(l.tokens[i].kind, Tok::kIdent) << l.tokens[i].text;
  }
  EXPECT_EQ(l.tokens[5].text, "Fx");
  EXPECT_EQ(l.tokens[11].text, "x_1");
  EXPECT_FALSE(l.diags->has_errors());
}

TEST(LexerTest, IsKeyword) {
  for (const char* word :
       {"spec",   "state", "const", "let", "pred",  "formula", "option", "in",         "scale",
        "true",   "false", "not",   "and", "or",    "implies", "F",      "eventually", "G",
        "always", "X",     "next",  "U",   "until", "T",       "then"}) {
    EXPECT_TRUE(IsKeyword(word)) << word;
  }
  for (const char* word : {"x", "f", "Eventually", "FF", "class", "norm", "on", "off", ""}) {
    EXPECT_FALSE(IsKeyword(word)) << word;
  }
}

TEST(LexerTest, Numbers) {
  Lexed l = Lex("0 12 3.5 .5 1. 1e3 2.5E-2 7e+1 007");
  struct Expected {
    double value;
    bool integer;
    const char* text;
  };
  std::vector<Expected> expected = {
      {0, true, "0"},           {12, true, "12"},    {3.5, false, "3.5"},
      {0.5, false, ".5"},       {1, false, "1."},    {1000, false, "1e3"},
      {0.025, false, "2.5E-2"}, {70, false, "7e+1"}, {7, true, "007"}};
  ASSERT_EQ(l.tokens.size(), expected.size() + 1);
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(l.tokens[i].kind, Tok::kNumber) << i;
    EXPECT_DOUBLE_EQ(l.tokens[i].number, expected[i].value) << expected[i].text;
    EXPECT_EQ(l.tokens[i].is_integer, expected[i].integer) << expected[i].text;
    EXPECT_EQ(l.tokens[i].text, expected[i].text);
  }
  EXPECT_FALSE(l.diags->has_errors());
}

TEST(LexerTest, MinusIsNotPartOfANumber) {
  Lexed l = Lex("-1");
  EXPECT_EQ(Kinds(l), (std::vector<Tok>{Tok::kMinus, Tok::kNumber, Tok::kEof}));
  EXPECT_EQ(l.tokens[1].number, 1);
}

TEST(LexerTest, RangesAndText) {
  // Offsets:   0123456789012345678901
  Lexed l = Lex("state  x\n  # note\n pred>=");
  ASSERT_EQ(l.tokens.size(), 5u);
  EXPECT_EQ(l.tokens[0].range.begin, 0u);
  EXPECT_EQ(l.tokens[0].range.end, 5u);
  EXPECT_EQ(l.tokens[1].text, "x");
  EXPECT_EQ(l.tokens[1].range.begin, 7u);
  EXPECT_EQ(l.tokens[1].range.end, 8u);
  EXPECT_EQ(l.tokens[2].kind, Tok::kPred);
  EXPECT_EQ(l.file->LineColumn(l.tokens[2].range.begin), std::make_pair(3, 2));
  EXPECT_EQ(l.tokens[3].kind, Tok::kGreaterEq);
  EXPECT_EQ(l.tokens[3].range.end - l.tokens[3].range.begin, 2u);
  EXPECT_EQ(l.tokens[3].text, ">=");
  EXPECT_EQ(l.tokens[4].range.begin, l.file->text().size());
}

TEST(LexerTest, CommentRunsToEndOfLineOnly) {
  Lexed l = Lex("x # y z\r\nw#");
  EXPECT_EQ(Kinds(l), (std::vector<Tok>{Tok::kIdent, Tok::kIdent, Tok::kEof}));
  EXPECT_EQ(l.tokens[1].text, "w");
}

TEST(LexerTest, NewlinesAreWhitespace) {
  Lexed l = Lex("formula\nf\n=\nF\nx\n<\n1");
  EXPECT_EQ(l.tokens.size(), 8u);
  EXPECT_FALSE(l.diags->has_errors());
}

TEST(LexerTest, SingleAmpersandAndBarAreErrors) {
  // Reported, then read as `&&` and `||` so that the parser does not report them again.
  Lexed l = Lex("a & b | c");
  ASSERT_EQ(l.diags->error_count(), 2);
  const auto& all = l.diags->all();
  EXPECT_NE(all[0].message.find("`&&`"), std::string::npos) << all[0].message;
  EXPECT_EQ(Where(l, all[0]), std::make_pair(1, 3));
  EXPECT_NE(all[1].message.find("`||`"), std::string::npos) << all[1].message;
  EXPECT_EQ(Where(l, all[1]), std::make_pair(1, 7));
  EXPECT_EQ(Kinds(l), (std::vector<Tok>{Tok::kIdent, Tok::kAnd, Tok::kIdent, Tok::kOr, Tok::kIdent,
                                        Tok::kEof}));
}

TEST(LexerTest, UnexpectedCharacter) {
  Lexed l = Lex("x\n  @ y $");
  ASSERT_EQ(l.diags->error_count(), 2);
  EXPECT_NE(l.diags->all()[0].message.find("unexpected character `@`"), std::string::npos);
  EXPECT_EQ(Where(l, l.diags->all()[0]), std::make_pair(2, 3));
  EXPECT_NE(l.diags->all()[1].message.find("`$`"), std::string::npos);
  EXPECT_EQ(Where(l, l.diags->all()[1]), std::make_pair(2, 7));
  EXPECT_EQ(Kinds(l), (std::vector<Tok>{Tok::kIdent, Tok::kIdent, Tok::kEof}));
}

TEST(LexerTest, NonAsciiBytes) {
  Lexed l = Lex("x \xC3\xA9");
  ASSERT_EQ(l.diags->error_count(), 2);
  EXPECT_NE(l.diags->all()[0].message.find("0xC3"), std::string::npos);
  EXPECT_EQ(Where(l, l.diags->all()[0]), std::make_pair(1, 3));
  EXPECT_NE(l.diags->all()[1].message.find("0xA9"), std::string::npos);
}

TEST(LexerTest, MalformedNumbers) {
  for (const char* text : {"12abc", "1e", "1.5x", "3e+", "2_0"}) {
    Lexed l = Lex(std::string("  ") + text);
    ASSERT_EQ(l.diags->error_count(), 1) << text;
    EXPECT_NE(l.diags->all()[0].message.find("malformed number"), std::string::npos) << text;
    EXPECT_EQ(Where(l, l.diags->all()[0]), std::make_pair(1, 3)) << text;
  }
}

TEST(LexerTest, NumberOutOfRange) {
  Lexed l = Lex("x < 1e999");
  ASSERT_EQ(l.diags->error_count(), 1);
  EXPECT_NE(l.diags->all()[0].message.find("out of range"), std::string::npos);
  EXPECT_EQ(Where(l, l.diags->all()[0]), std::make_pair(1, 5));
}

TEST(LexerTest, LargeFiniteNumberIsFine) {
  Lexed l = Lex("1.7e308");
  EXPECT_FALSE(l.diags->has_errors());
  EXPECT_DOUBLE_EQ(l.tokens[0].number, 1.7e308);
}

}  // namespace
}  // namespace tltl

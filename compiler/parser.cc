// The recursive-descent parser. Every loop consumes a token before it goes round again, and
// nesting is bounded by kMaxExprDepth, so no input makes it hang or overflow the stack.
#include "parser.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <fmt/format.h>

namespace tltl {

namespace {

bool IsDeclKeyword(Tok kind) {
  switch (kind) {
    case Tok::kSpec:
    case Tok::kState:
    case Tok::kConst:
    case Tok::kLet:
    case Tok::kPred:
    case Tok::kFormula:
    case Tok::kOption:
      return true;
    default:
      return false;
  }
}

SourceRange Span(SourceRange a, SourceRange b) { return {a.begin, b.end > a.end ? b.end : a.end}; }

class Parser {
 public:
  Parser(const std::vector<Token>& tokens, Diagnostics& diags) : toks_(tokens), diags_(diags) {}

  // spec = { decl [ ";" ] } EOF
  SpecAst ParseSpec() {
    SpecAst spec;
    while (Peek().kind != Tok::kEof && !diags_.at_limit()) {
      panic_ = false;
      if (!IsDeclKeyword(Peek().kind)) {
        Report(Peek().range, fmt::format("expected a declaration (`spec`, `state`, `const`, "
                                         "`let`, `pred`, `formula` or `option`), found {}",
                                         Describe(Peek())));
        SkipToDecl();
        continue;
      }
      if (Peek().kind == Tok::kFormula && ++formulas_ > kMaxFormulas) {
        Report(Peek().range,
               fmt::format("too many formulas: a spec may declare at most {}", kMaxFormulas));
        spec.truncated = true;
        break;
      }
      spec.decls.push_back(ParseDecl());
      if (panic_) {
        // Keep the name (so uses of it are not reported again) but not the broken value.
        Decl& broken = spec.decls.back();
        if (broken.kind != DeclKind::kState) broken.value = Make(ExprKind::kError, broken.range);
        SkipToDecl();
        continue;
      }
      Accept(Tok::kSemicolon);
      if (!IsDeclKeyword(Peek().kind) && Peek().kind != Tok::kEof) {
        Report(Peek().range, fmt::format("unexpected {} after the declaration", Describe(Peek())));
        SkipToDecl();
      }
    }
    return spec;
  }

 private:
  // ---- token helpers -------------------------------------------------------------------
  const Token& Peek(std::size_t ahead = 0) const {
    std::size_t i = pos_ + ahead;
    return i < toks_.size() ? toks_[i] : toks_.back();
  }
  const Token& Next() {
    const Token& t = Peek();
    if (pos_ + 1 < toks_.size()) ++pos_;
    return t;
  }
  bool Accept(Tok kind) {
    if (Peek().kind != kind) return false;
    Next();
    return true;
  }
  SourceRange PrevRange() const { return pos_ > 0 ? toks_[pos_ - 1].range : toks_[0].range; }

  std::string Describe(const Token& t) const {
    if (t.kind == Tok::kEof) return "end of file";
    if (t.kind == Tok::kIdent) return fmt::format("name `{}`", t.text);
    if (t.kind == Tok::kNumber) return fmt::format("number `{}`", t.text);
    return fmt::format("`{}`", t.text);
  }

  // Reports a syntax error unless one was already reported for this declaration.
  void Report(SourceRange range, std::string message) {
    if (panic_) return;
    panic_ = true;
    diags_.Error(range, std::move(message));
  }

  // Where to report a missing token: at the token found, or just after the previous token
  // when the one found is on a later line (the usual place of the mistake).
  SourceRange MissingAt() const {
    if (pos_ == 0) return Peek().range;
    SourceRange prev = toks_[pos_ - 1].range;
    std::string_view between(diags_.file().text());
    between = between.substr(prev.end, Peek().range.begin - prev.end);
    if (between.find('\n') == std::string_view::npos) return Peek().range;
    return {prev.end, prev.end};
  }

  bool Expect(Tok kind, std::string_view what) {
    if (Accept(kind)) return true;
    Report(MissingAt(),
           fmt::format("expected {}{}, found {}", TokName(kind), what, Describe(Peek())));
    return false;
  }

  // Expects the token that closes `open` (a parenthesis or bracket), with a note at `open`.
  void ExpectClosing(Tok kind, std::string_view what, SourceRange open, std::string_view text) {
    if (Accept(kind)) return;
    bool was_panic = panic_;
    Expect(kind, what);
    if (!was_panic) diags_.Note(open, fmt::format("to match this `{}`", text));
  }

  void SkipToDecl() {
    while (Peek().kind != Tok::kEof && !IsDeclKeyword(Peek().kind)) Next();
  }

  ExprPtr Make(ExprKind kind, SourceRange range) {
    auto e = std::make_unique<Expr>();
    e->kind = kind;
    e->range = range;
    return e;
  }

  ExprPtr ErrorExpr() { return Make(ExprKind::kError, Peek().range); }

  // Bounds the recursion depth; `ok()` is false once the limit is passed.
  class DepthGuard {
   public:
    explicit DepthGuard(Parser& p) : p_(p) { ++p_.depth_; }
    ~DepthGuard() { --p_.depth_; }
    bool ok() {
      if (p_.depth_ <= kMaxExprDepth) return true;
      p_.Report(
          p_.Peek().range,
          fmt::format("expression is nested too deeply (more than {} levels)", kMaxExprDepth));
      return false;
    }

   private:
    Parser& p_;
  };

  // ---- declarations ----------------------------------------------------------------------

  // decl = "spec" NAME
  //      | "state" field { "," field }
  //      | ("const" | "let" | "pred" | "formula" | "option") NAME "=" expr
  Decl ParseDecl() {
    Decl decl;
    const Token& keyword = Next();
    decl.range = keyword.range;
    switch (keyword.kind) {
      case Tok::kSpec:
        decl.kind = DeclKind::kSpec;
        break;
      case Tok::kState:
        decl.kind = DeclKind::kState;
        break;
      case Tok::kConst:
        decl.kind = DeclKind::kConst;
        break;
      case Tok::kLet:
        decl.kind = DeclKind::kLet;
        break;
      case Tok::kPred:
        decl.kind = DeclKind::kPred;
        break;
      case Tok::kFormula:
        decl.kind = DeclKind::kFormula;
        break;
      default:
        decl.kind = DeclKind::kOption;
        break;
    }
    if (decl.kind == DeclKind::kState) {
      do {
        decl.fields.push_back(ParseField());
      } while (!panic_ && Accept(Tok::kComma));
      decl.range = Span(decl.range, PrevRange());
      return decl;
    }
    if (!ExpectName(decl.name, decl.name_range, keyword.text)) return decl;
    if (decl.kind == DeclKind::kSpec) {
      decl.range = Span(decl.range, PrevRange());
      return decl;
    }
    if (!Expect(Tok::kAssign, fmt::format(" after `{} {}`", keyword.text, decl.name))) {
      return decl;
    }
    decl.value = ParseExpr();
    decl.range = Span(decl.range, PrevRange());
    return decl;
  }

  bool ExpectName(std::string& name, SourceRange& range, std::string_view after) {
    const Token& t = Peek();
    if (t.kind == Tok::kIdent) {
      name = std::string(t.text);
      range = t.range;
      Next();
      return true;
    }
    if (t.kind != Tok::kEof && t.kind != Tok::kNumber && !t.text.empty() && IsKeyword(t.text)) {
      Report(t.range, fmt::format("`{}` is a keyword and cannot be used as a name", t.text));
    } else {
      Report(t.range, fmt::format("expected a name after `{}`, found {}", after, Describe(t)));
    }
    return false;
  }

  // field = NAME [ "[" INTEGER "]" ] [ ":" "bool" ] [ "in" "[" expr "," expr "]" ]
  FieldDecl ParseField() {
    FieldDecl field;
    if (!ExpectName(field.name, field.name_range, "state")) return field;
    if (Accept(Tok::kLBracket)) {
      const Token& size = Peek();
      if (size.kind != Tok::kNumber || !size.is_integer) {
        Report(size.range,
               fmt::format("expected the field's size (a whole number), found {}", Describe(size)));
        return field;
      }
      Next();
      field.size_range = size.range;
      field.size =
          size.number > 1e9 ? std::int64_t{1000000000} : static_cast<std::int64_t>(size.number);
      if (!Expect(Tok::kRBracket, " after the field's size")) return field;
    }
    if (Accept(Tok::kColon)) {
      const Token& type = Peek();
      if (type.kind != Tok::kIdent || type.text != "bool") {
        Report(MissingAt(),
               fmt::format("expected the field's type `bool` after `:`, found {}", Describe(type)));
        return field;
      }
      Next();
      field.boolean = true;
      field.type_range = type.range;
    }
    if (Accept(Tok::kIn)) {
      SourceRange begin = Peek().range;
      if (!Expect(Tok::kLBracket, " to open the bounds `[lo, hi]`")) return field;
      field.lo = ParseExpr();
      if (!Expect(Tok::kComma, " between the bounds")) return field;
      field.hi = ParseExpr();
      if (!Expect(Tok::kRBracket, " to close the bounds")) return field;
      field.bounds_range = Span(begin, PrevRange());
    }
    return field;
  }

  // ---- formulas ----------------------------------------------------------------------------

  // expr = iff
  // iff = implies { ("<->" | "iff" | "xor") implies }
  ExprPtr ParseExpr() {
    DepthGuard guard(*this);
    if (!guard.ok()) return ErrorExpr();
    ExprPtr lhs = ParseImplies();
    while (Peek().kind == Tok::kIff || Peek().kind == Tok::kXor) {
      ExprKind kind = Next().kind == Tok::kIff ? ExprKind::kIff : ExprKind::kXor;
      lhs = Binary(kind, std::move(lhs), ParseImplies());
    }
    return lhs;
  }

  // implies = or [ ("->" | "implies") implies ]
  ExprPtr ParseImplies() {
    ExprPtr lhs = ParseOr();
    if (Peek().kind != Tok::kImplies) return lhs;
    Next();
    DepthGuard guard(*this);  // the right operand nests one level deeper
    if (!guard.ok()) return ErrorExpr();
    ExprPtr rhs = ParseImplies();
    return Binary(ExprKind::kImplies, std::move(lhs), std::move(rhs));
  }

  ExprPtr Binary(ExprKind kind, ExprPtr lhs, ExprPtr rhs) {
    ExprPtr e = Make(kind, Span(lhs->range, rhs->range));
    e->depth = 1 + std::max(lhs->depth, rhs->depth);
    e->args.push_back(std::move(lhs));
    e->args.push_back(std::move(rhs));
    return CheckHeight(std::move(e));
  }

  // Sets the height of a node from its operands.
  static void SetDepth(Expr& e) {
    e.depth = 1;
    for (const ExprPtr& a : e.args) e.depth = std::max(e.depth, 1 + a->depth);
  }

  // Replaces a tree taller than kMaxTreeDepth by an error node (reported once).
  ExprPtr CheckHeight(ExprPtr e) {
    if (e->depth <= kMaxTreeDepth) return e;
    Report(e->range, fmt::format("expression is too long: its syntax tree is more than {} levels "
                                 "deep; split it with `let` or `pred`",
                                 kMaxTreeDepth));
    return Make(ExprKind::kError, e->range);
  }

  // or = and { ("||" | "or") and }
  ExprPtr ParseOr() {
    ExprPtr lhs = ParseAnd();
    while (Accept(Tok::kOr)) lhs = Binary(ExprKind::kOr, std::move(lhs), ParseAnd());
    return lhs;
  }

  // and = until { ("&&" | "and") until }
  ExprPtr ParseAnd() {
    ExprPtr lhs = ParseUntil();
    while (Accept(Tok::kAnd)) lhs = Binary(ExprKind::kAnd, std::move(lhs), ParseUntil());
    return lhs;
  }

  // until = prefix [ ("U" | "until" | "S" | "since") [ bounds ] until
  //                | ("T" | "then") until ]
  ExprPtr ParseUntil() {
    ExprPtr lhs = ParsePrefix();
    Tok kind = Peek().kind;
    if (kind != Tok::kUntil && kind != Tok::kThen && kind != Tok::kSince) return lhs;
    const Token& op = Next();
    std::optional<TimeBounds> bounds;
    if (Peek().kind == Tok::kLBracket) {
      bounds = ParseBounds(op);
      if (kind == Tok::kThen && bounds) {
        diags_.Error(bounds->range, "`T` (then) takes no time bounds");
        bounds.reset();
      }
    }
    DepthGuard guard(*this);  // the right operand nests one level deeper
    if (!guard.ok()) return ErrorExpr();
    ExprPtr rhs = ParseUntil();
    const ExprKind ek = kind == Tok::kUntil   ? ExprKind::kUntil
                        : kind == Tok::kSince ? ExprKind::kSince
                                              : ExprKind::kThen;
    ExprPtr e = Binary(ek, std::move(lhs), std::move(rhs));
    e->bounds = bounds;
    return e;
  }

  // bounds = "[" bound "," bound "]"
  // bound = INTEGER | SECONDS
  std::optional<TimeBounds> ParseBounds(const Token& op) {
    TimeBounds b;
    SourceRange begin = Next().range;  // "["
    std::int64_t values[2] = {0, 0};
    for (int i = 0; i < 2; ++i) {
      const Token& t = Peek();
      bool negative = t.kind == Tok::kMinus;
      if (negative || t.kind != Tok::kNumber || (!t.is_integer && !t.seconds)) {
        Report(t.range, fmt::format("time bounds of `{}` are whole numbers of steps >= 0 or "
                                    "times in seconds (`2.5s`), found {}",
                                    op.text, Describe(t)));
        return std::nullopt;
      }
      Next();
      b.bound_range[i] = t.range;
      if (t.seconds) {  // converted to steps by sema, with `option dt`
        b.in_seconds[i] = true;
        b.seconds[i] = t.number;
      } else if (t.number > 1e9) {
        diags_.Error(t.range, "time bound is too large (at most 1000000000 steps)");
        values[i] = 1000000000;
      } else {
        values[i] = static_cast<std::int64_t>(t.number);
      }
      if (i == 0 && !Expect(Tok::kComma, " between the time bounds")) return std::nullopt;
    }
    if (!Expect(Tok::kRBracket, " to close the time bounds")) return std::nullopt;
    b.lo = values[0];
    b.hi = values[1];
    b.range = Span(begin, PrevRange());
    if (!b.in_seconds[0] && !b.in_seconds[1] && b.lo > b.hi) {
      diags_.Error(b.range, fmt::format("bad time bounds: the lower bound {} is greater than "
                                        "the upper bound {}",
                                        b.lo, b.hi));
    }
    return b;
  }

  // prefix = ("!" | "not" | "X" | "next" | "WX" | "wnext" | "Y" | "previous"
  //           | "Z" | "wprevious" | "rise" | "fall") prefix
  //        | ("F" | "eventually" | "G" | "always" | "O" | "once" | "H" | "historically")
  //          [ bounds ] prefix
  //        | comparison
  ExprPtr ParsePrefix() {
    Tok kind = Peek().kind;
    ExprKind ek;
    switch (kind) {
      case Tok::kNot:
        ek = ExprKind::kNot;
        break;
      case Tok::kNext:
        ek = ExprKind::kNext;
        break;
      case Tok::kWeakNext:
        ek = ExprKind::kWeakNext;
        break;
      case Tok::kEventually:
        ek = ExprKind::kEventually;
        break;
      case Tok::kAlways:
        ek = ExprKind::kAlways;
        break;
      case Tok::kPrevious:
        ek = ExprKind::kPrevious;
        break;
      case Tok::kWeakPrevious:
        ek = ExprKind::kWeakPrevious;
        break;
      case Tok::kOnce:
        ek = ExprKind::kOnce;
        break;
      case Tok::kHistorically:
        ek = ExprKind::kHistorically;
        break;
      case Tok::kRise:
        ek = ExprKind::kRise;
        break;
      case Tok::kFall:
        ek = ExprKind::kFall;
        break;
      default:
        return ParseComparison();
    }
    DepthGuard guard(*this);  // each prefix operator is one level of nesting
    if (!guard.ok()) return ErrorExpr();
    const Token& op = Next();
    std::optional<TimeBounds> bounds;
    const bool takes_bounds = ek == ExprKind::kEventually || ek == ExprKind::kAlways ||
                              ek == ExprKind::kOnce || ek == ExprKind::kHistorically;
    if (takes_bounds && Peek().kind == Tok::kLBracket) {
      bounds = ParseBounds(op);
    } else if ((ek == ExprKind::kNext || ek == ExprKind::kWeakNext || ek == ExprKind::kPrevious ||
                ek == ExprKind::kWeakPrevious) &&
               Peek().kind == Tok::kLBracket && Peek(1).kind == Tok::kNumber &&
               Peek(2).kind == Tok::kComma && Peek(3).kind == Tok::kNumber &&
               Peek(4).kind == Tok::kRBracket && Peek(5).kind != Tok::kLBracket) {
      // `X[1,2] p` looks like time bounds (a vector literal would be indexed: `X [1,2][0]`).
      ParseBounds(op);
      diags_.Error(PrevRange(), NoBoundsMessage(ek));
    }
    ExprPtr operand = ParsePrefix();
    ExprPtr e = Make(ek, Span(op.range, operand->range));
    e->bounds = bounds;
    e->depth = 1 + operand->depth;
    e->args.push_back(std::move(operand));
    return e;
  }

  // The error for time bounds after `X`, `WX`, `Y` or `Z`.
  static const char* NoBoundsMessage(ExprKind ek) {
    switch (ek) {
      case ExprKind::kNext:
        return "`X` (next) takes no time bounds; write `X X p` or `F[k,k] p`";
      case ExprKind::kWeakNext:
        return "`WX` (weak next) takes no time bounds; write `WX WX p` or `G[k,k] p`";
      case ExprKind::kPrevious:
        return "`Y` (previous) takes no time bounds; write `Y Y p` or `O[k,k] p`";
      default:
        return "`Z` (weak previous) takes no time bounds; write `Z Z p` or `H[k,k] p`";
    }
  }

  static bool IsCompareOp(Tok kind) {
    return kind == Tok::kLess || kind == Tok::kLessEq || kind == Tok::kGreater ||
           kind == Tok::kGreaterEq;
  }

  // comparison = additive { ("<" | "<=" | ">" | ">=") additive } [ "scale" NUMBER ]
  ExprPtr ParseComparison() {
    ExprPtr first = ParseAdditive();
    if (!IsCompareOp(Peek().kind)) {
      if (Peek().kind == Tok::kScale) {
        Report(Peek().range, "`scale` must follow a comparison such as `x < 1`");
      }
      return first;
    }
    ExprPtr e = Make(ExprKind::kCompare, first->range);
    e->args.push_back(std::move(first));
    while (IsCompareOp(Peek().kind)) {
      e->compare_ops.push_back(Next().kind);
      e->args.push_back(ParseAdditive());
    }
    e->range = Span(e->range, e->args.back()->range);
    SetDepth(*e);
    if (Accept(Tok::kScale)) {
      SourceRange begin = Peek().range;
      bool negative = Accept(Tok::kMinus);
      const Token& t = Peek();
      if (t.kind != Tok::kNumber || t.seconds) {
        Report(MissingAt(), fmt::format("expected a number after `scale`, found {}", Describe(t)));
        return e;
      }
      Next();
      e->scale = negative ? -t.number : t.number;
      e->scale_range = Span(begin, t.range);
      if (!(*e->scale > 0)) {
        diags_.Error(e->scale_range,
                     fmt::format("scale must be greater than zero, not {}", *e->scale));
      }
      e->range = Span(e->range, t.range);
    }
    return e;
  }

  // additive = term { ("+" | "-") term }
  ExprPtr ParseAdditive() {
    ExprPtr lhs = ParseTerm();
    while (Peek().kind == Tok::kPlus || Peek().kind == Tok::kMinus) {
      ExprKind kind = Next().kind == Tok::kPlus ? ExprKind::kAdd : ExprKind::kSub;
      lhs = Binary(kind, std::move(lhs), ParseTerm());
    }
    return lhs;
  }

  // term = unary { ("*" | "/") unary }
  ExprPtr ParseTerm() {
    ExprPtr lhs = ParseUnary();
    while (Peek().kind == Tok::kStar || Peek().kind == Tok::kSlash) {
      ExprKind kind = Next().kind == Tok::kStar ? ExprKind::kMul : ExprKind::kDiv;
      lhs = Binary(kind, std::move(lhs), ParseUnary());
    }
    return lhs;
  }

  // unary = "-" unary | postfix
  ExprPtr ParseUnary() {
    if (Peek().kind != Tok::kMinus) return ParsePostfix();
    DepthGuard guard(*this);  // each unary minus is one level of nesting
    if (!guard.ok()) return ErrorExpr();
    SourceRange op = Next().range;
    ExprPtr operand = ParseUnary();
    ExprPtr e = Make(ExprKind::kNeg, Span(op, operand->range));
    e->depth = 1 + operand->depth;
    e->args.push_back(std::move(operand));
    return e;
  }

  // postfix = primary { "[" expr "]" }
  ExprPtr ParsePostfix() {
    ExprPtr e = ParsePrimary();
    while (!panic_ && Peek().kind == Tok::kLBracket) {
      SourceRange open = Next().range;
      ExprPtr index = ParseExpr();
      ExpectClosing(Tok::kRBracket, " to close the index", open, "[");
      ExprPtr ie = Make(ExprKind::kIndex, Span(e->range, PrevRange()));
      ie->depth = 1 + std::max(e->depth, index->depth);
      ie->args.push_back(std::move(e));
      ie->args.push_back(std::move(index));
      e = CheckHeight(std::move(ie));
    }
    return e;
  }

  // primary = NUMBER | "true" | "false" | NAME [ "(" [ expr { "," expr } ] ")" ]
  //         | "(" expr ")" | "[" expr { "," expr } "]"
  ExprPtr ParsePrimary() {
    const Token& t = Peek();
    switch (t.kind) {
      case Tok::kNumber: {
        Next();
        if (t.seconds) {
          Report(t.range, fmt::format("`{}` is a time in seconds; times are allowed only as time "
                                      "bounds (`F[0s, {}]`)",
                                      t.text, t.text));
          return Make(ExprKind::kError, t.range);
        }
        ExprPtr e = Make(ExprKind::kNumber, t.range);
        e->number = t.number;
        return e;
      }
      case Tok::kTrue:
        Next();
        return Make(ExprKind::kTrue, t.range);
      case Tok::kFalse:
        Next();
        return Make(ExprKind::kFalse, t.range);
      case Tok::kIdent: {
        Next();
        if (Peek().kind != Tok::kLParen) {
          ExprPtr e = Make(ExprKind::kName, t.range);
          e->name = std::string(t.text);
          return e;
        }
        SourceRange open = Next().range;
        ExprPtr e = Make(ExprKind::kCall, t.range);
        e->name = std::string(t.text);
        e->name_range = t.range;
        if (Peek().kind != Tok::kRParen) {
          do {
            e->args.push_back(ParseExpr());
          } while (!panic_ && Accept(Tok::kComma));
        }
        ExpectClosing(Tok::kRParen, fmt::format(" to close the call of `{}`", t.text), open, "(");
        e->range = Span(t.range, PrevRange());
        SetDepth(*e);
        return e;
      }
      case Tok::kLParen: {
        Next();
        ExprPtr inner = ParseExpr();
        ExpectClosing(Tok::kRParen, "", t.range, "(");
        inner->range = Span(t.range, PrevRange());
        return inner;
      }
      case Tok::kLBracket: {
        Next();
        ExprPtr e = Make(ExprKind::kVector, t.range);
        do {
          e->args.push_back(ParseExpr());
        } while (!panic_ && Accept(Tok::kComma));
        ExpectClosing(Tok::kRBracket, " to close the vector", t.range, "[");
        e->range = Span(t.range, PrevRange());
        SetDepth(*e);
        return e;
      }
      default:
        break;
    }
    if (t.kind == Tok::kScale || t.kind == Tok::kIn || IsDeclKeyword(t.kind)) {
      Report(MissingAt(), fmt::format("expected an expression, found keyword `{}`", t.text));
    } else {
      Report(MissingAt(), fmt::format("expected an expression, found {}", Describe(t)));
    }
    return ErrorExpr();
  }

  const std::vector<Token>& toks_;
  Diagnostics& diags_;
  std::size_t pos_ = 0;
  int depth_ = 0;
  bool panic_ = false;
  int formulas_ = 0;  // `formula` declarations so far
};

}  // namespace

SpecAst Parse(const std::vector<Token>& tokens, Diagnostics& diags) {
  return Parser(tokens, diags).ParseSpec();
}

}  // namespace tltl

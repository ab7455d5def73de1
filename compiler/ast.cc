// Printing of syntax trees as S-expressions (for tests and debugging).
#include "ast.h"

#include <fmt/format.h>

namespace tltl {

namespace {

std::string BoundsSuffix(const Expr& e) {
  if (!e.bounds) return "";
  return fmt::format("[{},{}]", e.bounds->lo, e.bounds->hi);
}

std::string CompareOp(Tok op) {
  switch (op) {
    case Tok::kLess:
      return "<";
    case Tok::kLessEq:
      return "<=";
    case Tok::kGreater:
      return ">";
    case Tok::kGreaterEq:
      return ">=";
    default:
      return "?";
  }
}

std::string Join(const Expr& e, std::string head) {
  std::string out = "(" + head;
  for (const ExprPtr& a : e.args) out += " " + ToSExpr(*a);
  return out + ")";
}

}  // namespace

std::string ToSExpr(const Expr& e) {
  switch (e.kind) {
    case ExprKind::kNumber:
      return fmt::format("{}", e.number);
    case ExprKind::kName:
      return e.name;
    case ExprKind::kTrue:
      return "true";
    case ExprKind::kFalse:
      return "false";
    case ExprKind::kVector:
      return Join(e, "vec");
    case ExprKind::kIndex:
      return Join(e, "index");
    case ExprKind::kCall:
      return Join(e, e.name);
    case ExprKind::kNeg:
      return Join(e, "neg");
    case ExprKind::kAdd:
      return Join(e, "+");
    case ExprKind::kSub:
      return Join(e, "-");
    case ExprKind::kMul:
      return Join(e, "*");
    case ExprKind::kDiv:
      return Join(e, "/");
    case ExprKind::kCompare: {
      std::string out = "(cmp " + ToSExpr(*e.args[0]);
      for (std::size_t i = 0; i < e.compare_ops.size(); ++i) {
        out += " " + CompareOp(e.compare_ops[i]) + " " + ToSExpr(*e.args[i + 1]);
      }
      if (e.scale) out += fmt::format(" scale {}", *e.scale);
      return out + ")";
    }
    case ExprKind::kNot:
      return Join(e, "!");
    case ExprKind::kAnd:
      return Join(e, "&&");
    case ExprKind::kOr:
      return Join(e, "||");
    case ExprKind::kImplies:
      return Join(e, "->");
    case ExprKind::kIff:
      return Join(e, "<->");
    case ExprKind::kXor:
      return Join(e, "xor");
    case ExprKind::kEventually:
      return Join(e, "F" + BoundsSuffix(e));
    case ExprKind::kAlways:
      return Join(e, "G" + BoundsSuffix(e));
    case ExprKind::kNext:
      return Join(e, "X");
    case ExprKind::kWeakNext:
      return Join(e, "WX");
    case ExprKind::kUntil:
      return Join(e, "U" + BoundsSuffix(e));
    case ExprKind::kThen:
      return Join(e, "T");
    case ExprKind::kPrevious:
      return Join(e, "Y");
    case ExprKind::kWeakPrevious:
      return Join(e, "Z");
    case ExprKind::kOnce:
      return Join(e, "O" + BoundsSuffix(e));
    case ExprKind::kHistorically:
      return Join(e, "H" + BoundsSuffix(e));
    case ExprKind::kSince:
      return Join(e, "S" + BoundsSuffix(e));
    case ExprKind::kRise:
      return Join(e, "rise ");
    case ExprKind::kFall:
      return Join(e, "fall ");
    case ExprKind::kError:
      return "<error>";
  }
  return "<error>";
}

}  // namespace tltl

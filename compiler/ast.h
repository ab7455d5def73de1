// The syntax tree the parser builds: declarations and one expression node type shared by
// arithmetic and formulas (sema sorts out which is which).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "diagnostics.h"
#include "lexer.h"

namespace tltl {

enum class ExprKind {
  kNumber,  // number
  kName,    // name
  kTrue,    // true
  kFalse,   // false
  kVector,  // [a, b, ...]
  kIndex,   // args[0][args[1]]
  kCall,    // name(args...)
  kNeg,     // -args[0]
  kAdd,     // args[0] + args[1]
  kSub,
  kMul,
  kDiv,
  kCompare,  // args[0] op[0] args[1] op[1] args[2] ...  [scale s]
  kNot,      // !args[0]
  kAnd,
  kOr,
  kImplies,
  kIff,           // args[0] <-> args[1]
  kXor,           // args[0] xor args[1]
  kEventually,    // F[lo,hi] args[0]
  kAlways,        // G[lo,hi] args[0]
  kNext,          // X args[0]
  kWeakNext,      // WX args[0]
  kUntil,         // args[0] U[lo,hi] args[1]
  kThen,          // args[0] T args[1]
  kPrevious,      // Y args[0]
  kWeakPrevious,  // Z args[0]
  kOnce,          // O[lo,hi] args[0]
  kHistorically,  // H[lo,hi] args[0]
  kSince,         // args[0] S[lo,hi] args[1]
  kRise,          // rise args[0]
  kFall,          // fall args[0]
  kError,         // placeholder after a syntax error
};

/// Optional STL-style time bounds `[lo, hi]`, in steps; a bound written in seconds (`2.5s`)
/// keeps its value in `seconds[i]` until sema converts it with `option dt`.
struct TimeBounds {
  std::int64_t lo = 0;
  std::int64_t hi = 0;
  SourceRange range;
  bool in_seconds[2] = {false, false};  // lo, hi
  double seconds[2] = {0, 0};
  SourceRange bound_range[2];
};

struct Expr {
  ExprKind kind = ExprKind::kError;
  SourceRange range;
  double number = 0;       // kNumber
  std::string name;        // kName, kCall
  SourceRange name_range;  // kCall: the function name
  std::vector<std::unique_ptr<Expr>> args;
  std::vector<Tok> compare_ops;  // kCompare: args.size() == compare_ops.size() + 1
  std::optional<double> scale;   // kCompare: explicit `scale`
  SourceRange scale_range;
  std::optional<TimeBounds> bounds;  // kEventually, kAlways, kUntil, kOnce, kHistorically, kSince
  int depth = 1;                     // height of this subtree (bounded by the parser)
};

using ExprPtr = std::unique_ptr<Expr>;

enum class DeclKind { kSpec, kState, kConst, kLet, kPred, kFormula, kOption };

/// One field of a `state` declaration: `name [size] [in [lo, hi]]`.
struct FieldDecl {
  std::string name;
  SourceRange name_range;
  std::optional<std::int64_t> size;  // present for `name[n]`
  SourceRange size_range;
  bool boolean = false;  // `name : bool`
  SourceRange type_range;
  ExprPtr lo;  // bounds, both or neither
  ExprPtr hi;
  SourceRange bounds_range;
};

struct Decl {
  DeclKind kind = DeclKind::kSpec;
  SourceRange range;  // the whole declaration
  std::string name;   // spec name, const/let/pred/formula/option name
  SourceRange name_range;
  std::vector<FieldDecl> fields;  // kState
  ExprPtr value;                  // kConst, kLet, kPred, kFormula, kOption
};

struct SpecAst {
  std::vector<Decl> decls;
  bool truncated = false;  // parsing stopped at a limit (kMaxFormulas): check nothing further
};

/// The expression as a fully parenthesized S-expression, e.g. `(U (! a) (< x 0.2))`; used by
/// tests to check precedence and associativity.
std::string ToSExpr(const Expr& expr);

}  // namespace tltl

// The tokenizer: turns spec text into tokens. Keywords are recognized here; `#` comments and
// whitespace (newlines included) are skipped.
#pragma once

#include <string_view>
#include <vector>

#include "diagnostics.h"

namespace tltl {

enum class Tok {
  kEof,
  kIdent,
  kNumber,
  // Declaration keywords.
  kSpec,
  kState,
  kConst,
  kLet,
  kPred,
  kFormula,
  kOption,
  kIn,
  kScale,
  // Formula keywords (symbol and word forms share a kind).
  kTrue,
  kFalse,
  kNot,           // ! not
  kAnd,           // && and
  kOr,            // || or
  kImplies,       // -> implies
  kIff,           // <-> iff
  kXor,           // xor
  kEventually,    // F eventually
  kAlways,        // G always
  kNext,          // X next
  kWeakNext,      // WX wnext
  kUntil,         // U until
  kThen,          // T then
  kPrevious,      // Y previous
  kWeakPrevious,  // Z wprevious
  kOnce,          // O once
  kHistorically,  // H historically
  kSince,         // S since
  kRise,          // rise
  kFall,          // fall
  // Punctuation.
  kLParen,
  kRParen,
  kLBracket,
  kRBracket,
  kComma,
  kColon,  // `:` before a field's type
  kSemicolon,
  kAssign,  // =
  kPlus,
  kMinus,
  kStar,
  kSlash,
  kLess,
  kLessEq,
  kGreater,
  kGreaterEq,
};

struct Token {
  Tok kind = Tok::kEof;
  SourceRange range;
  std::string_view text;
  double number = 0;        // for kNumber
  bool is_integer = false;  // for kNumber: digits only, no '.' or exponent
  bool seconds = false;     // for kNumber: written with the unit `s` (`2.5s`), a time bound
};

/// Tokenizes `file`, reporting bad characters and malformed numbers to `diags`. The result
/// always ends with one kEof token.
std::vector<Token> Tokenize(const SourceFile& file, Diagnostics& diags);

/// A human-readable name of a token kind, for messages (e.g. "`&&`", "a number").
std::string_view TokName(Tok kind);

/// True when `word` is a keyword of the language (it cannot name anything).
bool IsKeyword(std::string_view word);

}  // namespace tltl

// The recursive-descent parser: tokens to a SpecAst. The grammar is in grammar/tltl.ebnf; each
// parse function carries its rule above it.
#pragma once

#include <vector>

#include "ast.h"
#include "diagnostics.h"
#include "lexer.h"

namespace tltl {

/// Deepest expression nesting the parser accepts; deeper input gets an error, not a crash.
inline constexpr int kMaxExprDepth = 128;
/// Tallest syntax tree the parser builds: long left-associative chains (`x + x + ...`) are
/// cut here, so later passes can recurse on the tree without overflowing the stack.
inline constexpr int kMaxTreeDepth = 2000;
/// Most `formula` declarations in one spec (each becomes several kernels). The one beyond it
/// is an error at its keyword, and parsing stops there (SpecAst::truncated).
inline constexpr int kMaxFormulas = 4096;

/// Parses `tokens` (from Tokenize). Syntax errors go to `diags`; the parser resynchronizes at
/// the next declaration keyword and goes on, so several errors can be reported.
SpecAst Parse(const std::vector<Token>& tokens, Diagnostics& diags);

}  // namespace tltl

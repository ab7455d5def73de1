// Semantic analysis: resolves names (in dependency order, so definitions may come in any
// order), checks types and sizes, folds constants, and builds the Model's DAGs.
#pragma once

#include <string>

#include "ast.h"
#include "diagnostics.h"
#include "model.h"

namespace tltl {

/// Largest size of one state field, and of the whole state.
inline constexpr std::int64_t kMaxFieldSize = 65536;
inline constexpr std::int64_t kMaxStateDim = 65536;
/// Largest number of scalar operations a spec may expand to.
inline constexpr std::size_t kMaxScalarNodes = 1 << 18;

/// Checks `ast` and fills `model` (everything but the atoms' scales, see Normalize).
/// `default_name` names the spec when it has no `spec` declaration. Returns false on errors.
bool Analyze(const SourceFile& file, const SpecAst& ast, const std::string& default_name,
             Diagnostics& diags, Model& model);

}  // namespace tltl

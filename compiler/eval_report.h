// What `tltlc eval` prints beyond one value per formula: the robustness over time
// (`--signal`, `--prefix`: one row per step) and the account of why a formula has its value
// (`--explain`: the deciding atom, step and sign, for people as text and for tools as CSV or
// JSON). Everything is computed by the reference interpreter.
#pragma once

#include <string>
#include <vector>

#include "interpreter.h"
#include "model.h"

namespace tltl {

/// `step,NAME1,NAME2...` and one row per step: rho(NAME, t, n-1) (`prefix` false) or
/// rho(NAME, 0, t) (`prefix` true) for t = 0..n-1.
std::string OverTimeCsv(Interpreter& interp, const std::vector<const FormulaDef*>& formulas,
                        bool prefix);

enum class ExplainFormat { kText, kCsv, kJson };

/// The witness of every formula in `formulas`, in `format`.
std::string ExplainReport(const Model& model, Interpreter& interp,
                          const std::vector<const FormulaDef*>& formulas, ExplainFormat format);

/// A formula node as source-like text: atoms as written, operands parenthesized unless they
/// are `true`, `false` or a unary operator (`F (x > 0.5) && !(y < 1)`).
std::string FormulaText(const Model& model, NodeId id);

}  // namespace tltl

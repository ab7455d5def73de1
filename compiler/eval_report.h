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

/// `step,NAME1,NAME2...` (when `header`) and one row per step: rho(NAME, t, n-1) (`prefix`
/// false) or rho(NAME, 0, t) (`prefix` true) for t = 0..n-1. With an `episode` label, a first
/// column `episode` holds it.
std::string OverTimeCsv(Interpreter& interp, const std::vector<const FormulaDef*>& formulas,
                        bool prefix, const std::string& episode = "", bool header = true);

enum class ExplainFormat { kText, kCsv, kJson };

/// The witness of every formula in `formulas`, in `format`: text lines, CSV rows (after a
/// header when `first`), or JSON objects (separated by commas, after one unless `first`; the
/// caller writes the enclosing brackets). With an `episode` label, the text lines start with
/// it, the CSV has an `episode` column and the objects an "episode" key.
std::string ExplainReport(const Model& model, Interpreter& interp,
                          const std::vector<const FormulaDef*>& formulas, ExplainFormat format,
                          const std::string& episode = "", bool first = true);

/// A formula node as source-like text: atoms as written, operands parenthesized unless they
/// are `true`, `false` or a unary operator (`F (x > 0.5) && !(y < 1)`).
std::string FormulaText(const Model& model, NodeId id);

}  // namespace tltl

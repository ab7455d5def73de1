// The robustness-over-time table and the explanation report of `tltlc eval` (eval_report.h).
#include "eval_report.h"

#include <cmath>

#include <fmt/format.h>

#include "diagnostics.h"
#include "summary.h"

namespace tltl {

namespace {

// The text of a JSON string (quotes, backslashes and control bytes escaped).
std::string JsonString(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      out += fmt::format("\\u{:04x}", c);
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

// A CSV cell: quoted when it holds a comma, a quote or a line break.
std::string CsvCell(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// A JSON number: finite values as numbers, the others as strings ("inf", "-inf", "nan").
std::string JsonNumber(double v) {
  return std::isfinite(v) ? FormatNumber(v) : JsonString(FormatNumber(v));
}

std::string Bounds(const FormulaNode& n) {
  return n.bounded ? fmt::format("[{},{}]", n.lo, n.hi) : "";
}

// One formula's witness, in the parts every format prints.
struct Account {
  std::string name, value, atom_text, inside;
  bool found = false, negated = false, nan = false;
  std::size_t step = 0;
  double margin = 0;  // the atom's margin before scaling
};

Account Explain(const Model& model, Interpreter& interp, const FormulaDef& def) {
  Account a;
  a.name = def.name;
  const double value = interp.Robustness(def.root);
  a.value = FormatNumber(value);
  a.nan = std::isnan(value);
  const Witness w = interp.Explain(def.root);
  if (!w.found) return a;
  a.found = true;
  a.step = w.step;
  a.negated = w.negated;
  a.atom_text = model.atoms[w.atom].text;
  a.margin = interp.AtomValue(w.atom, w.step) * model.atoms[w.atom].scale;
  // The innermost temporal operator on the path: where in the formula the atom was read.
  for (std::size_t k = w.path.size(); k-- > 0;) {
    if (IsTemporal(model.formulas.node(w.path[k]).op)) {
      a.inside = FormulaText(model, w.path[k]);
      break;
    }
  }
  return a;
}

std::string Text(const Account& a) {
  if (a.nan) return fmt::format("{} = nan: a state the formula reads is NaN\n", a.name);
  if (!a.found) {
    return fmt::format("{} = {}: decided by a constant (true, false or an empty window)\n", a.name,
                       a.value);
  }
  std::string out = fmt::format("{} = {}: decided at step {} by {}`{}` (margin {} before scaling)",
                                a.name, a.value, a.step, a.negated ? "the negation of " : "",
                                a.atom_text, FormatNumber(a.margin));
  if (!a.inside.empty()) out += fmt::format(" inside `{}`", a.inside);
  return out + "\n";
}

}  // namespace

std::string FormulaText(const Model& model, NodeId id) {
  const FormulaNode& n = model.formulas.node(id);
  auto operand = [&](NodeId child) {
    const FormulaNode& c = model.formulas.node(child);
    const std::string t = FormulaText(model, child);
    const bool bare =
        c.op == FormulaOp::kTrue || c.op == FormulaOp::kFalse || (!IsLeaf(c.op) && !IsBinary(c.op));
    return bare ? t : "(" + t + ")";
  };
  switch (n.op) {
    case FormulaOp::kTrue:
      return "true";
    case FormulaOp::kFalse:
      return "false";
    case FormulaOp::kAtom:
      return model.atoms[n.a].text;
    case FormulaOp::kNot:
      return "!" + operand(n.a);
    case FormulaOp::kAnd:
      return operand(n.a) + " && " + operand(n.b);
    case FormulaOp::kOr:
      return operand(n.a) + " || " + operand(n.b);
    case FormulaOp::kImplies:
      return operand(n.a) + " -> " + operand(n.b);
    case FormulaOp::kNext:
      return "X " + operand(n.a);
    case FormulaOp::kEventually:
      return "F" + Bounds(n) + " " + operand(n.a);
    case FormulaOp::kAlways:
      return "G" + Bounds(n) + " " + operand(n.a);
    case FormulaOp::kUntil:
      return operand(n.a) + " U" + Bounds(n) + " " + operand(n.b);
    case FormulaOp::kThen:
      return operand(n.a) + " T " + operand(n.b);
    case FormulaOp::kPrevious:
      return "Y " + operand(n.a);
    case FormulaOp::kOnce:
      return "O" + Bounds(n) + " " + operand(n.a);
    case FormulaOp::kHistorically:
      return "H" + Bounds(n) + " " + operand(n.a);
    case FormulaOp::kSince:
      return operand(n.a) + " S" + Bounds(n) + " " + operand(n.b);
    case FormulaOp::kSinceThen:  // only a time mirror has it (model.h); the language has no word
      return operand(n.a) + " (T's mirror) " + operand(n.b);
  }
  return "";
}

std::string OverTimeCsv(Interpreter& interp, const std::vector<const FormulaDef*>& formulas,
                        bool prefix, const std::string& episode, bool header) {
  std::vector<std::vector<double>> columns;
  std::string out = episode.empty() ? "step" : "episode,step";
  for (const FormulaDef* f : formulas) {
    out += "," + f->name;
    columns.push_back(prefix ? interp.Prefix(f->root) : interp.Signal(f->root));
  }
  out += "\n";
  if (!header) out.clear();
  const std::string label = episode.empty() ? "" : CsvCell(episode) + ",";
  const std::size_t n = columns.empty() ? 0 : columns[0].size();
  for (std::size_t t = 0; t < n; ++t) {
    out += label + std::to_string(t);
    for (const auto& c : columns) out += "," + FormatNumber(c[t]);
    out += "\n";
  }
  return out;
}

std::string ExplainReport(const Model& model, Interpreter& interp,
                          const std::vector<const FormulaDef*>& formulas, ExplainFormat format,
                          const std::string& episode, bool first) {
  std::vector<Account> accounts;
  for (const FormulaDef* f : formulas) accounts.push_back(Explain(model, interp, *f));
  const bool labelled = !episode.empty();
  std::string out;
  switch (format) {
    case ExplainFormat::kText:
      for (const Account& a : accounts) {
        out += (labelled ? EscapeControlBytes(episode) + " " : "") + Text(a);
      }
      break;
    case ExplainFormat::kCsv: {
      if (first)
        out = std::string(labelled ? "episode," : "") +
              "formula,value,step,atom,sign,margin,inside\n";
      const std::string label = labelled ? CsvCell(episode) + "," : "";
      for (const Account& a : accounts) {
        if (!a.found) {
          out += fmt::format("{}{},{},,,,,\n", label, CsvCell(a.name), a.value);
          continue;
        }
        out += fmt::format("{}{},{},{},{},{},{},{}\n", label, CsvCell(a.name), a.value, a.step,
                           CsvCell(a.atom_text), a.negated ? -1 : 1, FormatNumber(a.margin),
                           CsvCell(a.inside));
      }
      break;
    }
    case ExplainFormat::kJson:
      for (std::size_t k = 0; k < accounts.size(); ++k) {
        const Account& a = accounts[k];
        out += k > 0 || !first ? ",\n " : "";
        out += "{";
        if (labelled) out += fmt::format("\"episode\": {}, ", JsonString(episode));
        out += fmt::format("\"formula\": {}, \"value\": {}", JsonString(a.name),
                           a.nan ? "\"nan\"" : JsonNumber(interp.Robustness(formulas[k]->root)));
        if (a.found) {
          out += fmt::format(
              ", \"step\": {}, \"atom\": {}, \"sign\": {}, \"margin\": {}, \"inside\": {}", a.step,
              JsonString(a.atom_text), a.negated ? -1 : 1, JsonNumber(a.margin),
              a.inside.empty() ? "null" : JsonString(a.inside));
        }
        out += "}";
      }
      break;
  }
  return out;
}

}  // namespace tltl

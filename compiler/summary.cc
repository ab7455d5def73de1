// Formatting of the `tltlc check` summary.
#include "summary.h"

#include <fmt/format.h>

namespace tltl {

std::string FormatNumber(double v) { return fmt::format("{}", v); }

namespace {

const char* ScaleKindName(ScaleKind kind) {
  switch (kind) {
    case ScaleKind::kExplicit:
      return "explicit";
    case ScaleKind::kNormalized:
      return "normalized";
    case ScaleKind::kBoolean:
      return "Boolean field: +-rho_max";
    case ScaleKind::kUnit:
      return "unit";
  }
  return "";
}

}  // namespace

std::string Summarize(const Model& model) {
  std::string out = fmt::format("spec {}: {} state component{}, {} formula{}, {} atom{}\n",
                                model.name, model.state_dim, model.state_dim == 1 ? "" : "s",
                                model.outputs.size(), model.outputs.size() == 1 ? "" : "s",
                                model.atoms.size(), model.atoms.size() == 1 ? "" : "s");
  out += fmt::format("options: rho_max = {}, normalize = {}\n", FormatNumber(model.rho_max),
                     model.normalize ? "on" : "off");
  out += "\nformulas:\n";
  for (const FormulaDef& f : model.outputs) {
    std::string list;
    for (NodeId a : model.AtomsOf(f.root)) list += fmt::format(" a{}", a);
    out += fmt::format("  {} = {}\n    atoms:{}\n", f.name, f.text, list.empty() ? " none" : list);
  }
  out += "\natoms (robustness = margin / scale):\n";
  for (std::size_t i = 0; i < model.atoms.size(); ++i) {
    const Atom& a = model.atoms[i];
    std::string how = ScaleKindName(a.scale_kind);
    if (a.scale_kind == ScaleKind::kUnit) how += ": " + a.unit_reason;
    out += fmt::format("  a{}  {}\n      margin in [{}, {}], scale {} ({})\n", i, a.text,
                       FormatNumber(a.margin_range.lo), FormatNumber(a.margin_range.hi),
                       FormatNumber(a.scale), how);
  }
  out += "\nstate layout:\n";
  for (const Field& f : model.fields) {
    std::string shape = f.is_vector ? fmt::format("{}[{}]", f.name, f.size) : f.name;
    std::string bounds = f.boolean ? "bool (0 or 1)"
                         : f.has_bounds
                             ? fmt::format("in [{}, {}]", FormatNumber(f.lo), FormatNumber(f.hi))
                             : "unbounded";
    out += fmt::format("  {:<6} {:<16} {}\n", fmt::format("{}", f.offset), shape, bounds);
  }
  out += fmt::format("  state_dim = {}\n", model.state_dim);
  return out;
}

}  // namespace tltl

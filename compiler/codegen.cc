// The header printer: the banner (the spec's source, each formula's kernel class and per-step
// cost, read from its plan), the include guard, the namespace with the state layout, the
// exact kernels first (each under its key), then the helpers in one fenced section (only
// those a kernel uses, embedded from compiler/helpers/), the generic kernels and the spec
// types. It decides nothing: the lowering has planned every kernel.
#include "codegen.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <vector>

#include <fmt/format.h>

#include "code_writer.h"
#include "helpers.h"
#include "kernel_plan.h"
#include "lower.h"
#include "names.h"
#include "reduction.h"

namespace tltl {

std::string CppDouble(double v) {
  if (std::isinf(v)) return v > 0 ? "detail::inf" : "(-detail::inf)";
  std::string s = fmt::format("{}", v);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  if (s[0] == '-') s = "(" + s + ")";
  return s;
}

std::string CppStringBody(std::string_view text) {
  std::string out;
  char previous = 0;
  for (char c : text) {
    const auto b = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '?' && previous == '?') {
      out += "\\?";  // no `??x` trigraph, whatever the -std
    } else if (b < 0x20 || b >= 0x7f) {
      out += fmt::format("\\{:03o}", b);
    } else {
      out += c;
    }
    previous = c;
  }
  return out;
}

std::string CppCommentText(std::string_view text) {
  std::string out;
  for (char c : text) {
    const auto b = static_cast<unsigned char>(c);
    if (b < 0x20 || b == 0x7f) {
      out += c == '\t' ? std::string("  ") : fmt::format("\\x{:02x}", b);
    } else if (c == '?' && !out.empty() && out.back() == '?') {
      out += " ?";  // no `??/` trigraph (a line splice under -std=c++14)
    } else {
      out += c;
    }
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  // A trailing backslash would continue the comment onto the next line.
  if (!out.empty() && out.back() == '\\') out += " (backslash)";
  return out;
}

bool CheckEmittable(const Model& model, const EmitOptions& options, Diagnostics& diags) {
  bool ok = CheckNames(model, options.ns.empty() ? model.name : options.ns, diags);
  for (const FormulaDef& def : model.outputs) {
    const KernelPlan kernel = PlanKernel(model, def.root);
    if (const std::string why = UnsupportedPast(model, def.root); !why.empty()) {
      diags.Error(def.range, fmt::format("formula `{}` cannot be emitted: {}; the kernels do not "
                                         "evaluate this yet (`tltlc eval` does)",
                                         def.name, why));
      ok = false;
      continue;
    }
    std::vector<NodeId> margins;
    for (NodeId j : kernel.atoms) margins.push_back(model.atoms[j].margin);
    const std::size_t statements =
        EmittedStatements(model.arith, PlanVectorLoops(model.arith, kernel.scalars, margins));
    if (statements <= kMaxKernelStatements) continue;
    diags.Error(def.range,
                fmt::format("formula `{}` needs {} arithmetic statements per time step; the code "
                            "generator's limit is {} (a header that large takes the C++ compiler "
                            "minutes)",
                            def.name, statements, kMaxKernelStatements));
    ok = false;
  }
  return ok;
}

namespace {

// FNV-1a, 64 bits: the include guard's content hash.
std::uint64_t Fnv1a(std::string_view text) {
  std::uint64_t h = 0xcbf29ce484222325u;
  for (char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3u;
  }
  return h;
}

// The guard: the namespace (its letters and digits) and a hash of the header's text, so two
// different headers never share one (`Task` and `task`, `a::b` and `a_b`, or two specs with
// the same name), and the same header included twice is skipped.
std::string Guard(const std::string& ns, std::string_view body) {
  std::string g = "TLTL_GENERATED_";
  for (char ch : ns) {
    const auto u = static_cast<unsigned char>(ch);
    const char c = std::isalnum(u) ? static_cast<char>(std::toupper(u)) : '_';
    if (c != '_' || g.back() != '_') g += c;  // no `__`: such names are reserved
  }
  if (g.back() != '_') g += '_';
  return fmt::format("{}{:016X}_HPP_", g, Fnv1a(body));
}

bool UsesSqrt(const Model& model, const std::vector<FormulaPlan>& plans) {
  for (const FormulaPlan& p : plans) {
    for (NodeId id : p.kernel.scalars) {
      if (model.arith.node(id).op == ScalarOp::kSqrt) return true;
    }
    for (const auto& [root, r] : p.loops.by_root) {  // and in the loops' terms
      for (const LoopRun& run : r.runs) {
        for (const ScalarNode& n : run.body.nodes()) {
          if (n.op == ScalarOp::kSqrt) return true;
        }
      }
    }
  }
  return false;
}

// The constants of the wide reductions' loops, once each (two formulas share a reduction's
// tables: its scalar node ids are the spec's).
void PrintReductionTables(const std::vector<FormulaPlan>& plans, CodeWriter& code) {
  std::set<NodeId> done;
  std::vector<std::string> lines;
  for (const FormulaPlan& p : plans) {
    for (const auto& [root, r] : p.loops.by_root) {
      if (!done.insert(root).second) continue;
      const std::vector<std::string> t = ReductionTables(r);
      lines.insert(lines.end(), t.begin(), t.end());
    }
  }
  if (lines.empty()) return;
  code.Line("// The constants of the loops over wide vectors (one per term of a reduction).");
  code.Append(lines);
}

void Embed(CodeWriter& code, const char* helper) {
  std::string_view text = helper;
  while (!text.empty()) {
    const std::size_t nl = text.find('\n');
    code.Line(text.substr(0, nl));
    text = nl == std::string_view::npos ? std::string_view() : text.substr(nl + 1);
  }
}

// `plans` are the formulas' plans, `value_plans` their value kernels' (LowerFormula).
void Banner(const Model& model, const EmitOptions& options, const std::vector<FormulaPlan>& plans,
            const std::vector<const FormulaPlan*>& value_plans, CodeWriter& code) {
  code.Linef("// Generated by tltlc from {}. Do not edit: change the spec and regenerate.",
             CppCommentText(options.source_name));
  code.Line("//");
  code.Line("// Spec source:");
  std::string_view text = options.source_text;
  while (!text.empty()) {
    const std::size_t nl = text.find('\n');
    std::string line = CppCommentText(text.substr(0, nl));
    text = nl == std::string_view::npos ? std::string_view() : text.substr(nl + 1);
    if (line.empty()) {
      code.Line("//");
      continue;
    }
    // Lines longer than the header's width continue on the next comment line.
    const std::size_t room = CodeWriter::kColumns - 5;
    for (std::size_t at = 0; at < line.size(); at += room) {
      std::string piece = line.substr(at, room);
      if (piece.back() == '\\') piece += " (backslash)";
      code.Line((at == 0 ? "//   " : "//   ... ") + piece);
    }
  }
  code.Line("//");
  code.Line("// Kernels: for each formula, per time step of the linear sweep:");
  for (std::size_t k = 0; k < plans.size(); ++k) {
    code.Linef("//   {}: {}{}", model.outputs[k].name, DescribeClass(plans[k].kernel.kind),
               DescribePasses(plans[k]));
    code.Linef("//     {}", CostLine(plans[k]));
    const FormulaPlan& value = *value_plans[k];
    if (value.args.used) {
      const int roots = value.args.roots_after;
      code.Linef("//     value kernel: {} square root{} after the loop, and per step", roots,
                 roots == 1 ? "" : "s");
      code.Linef("//     {}", ValueCostLine(value));
    } else if (value.top.used()) {
      const std::size_t after = value.top.after.size();
      code.Linef("//     value kernel: the top layer's {} min/max after the loop, and per step",
                 after);
      code.Linef("//     {}", ValueCostLine(value));
    } else if (value.flagged_atoms != plans[k].flagged_atoms) {
      code.Linef("//     value kernel: {} NaN-checked on the rows to the horizon, and per step",
                 value.flagged_atoms.size() == 1 ? "its atom" : "atoms");
      code.Linef("//     {}", CostLine(value));
    }
    code.Linef("//     {}", OverTimeCostLine(plans[k]));
    code.Linef("//     horizon {}", DescribeHorizon(plans[k].horizon));
  }
}

void Tables(const Model& model, bool generic, CodeWriter& code) {
  code.Line("/// A state field: its components are [offset, offset + size) of a row.");
  code.Line("struct Field {");
  code.Line("  const char* name;");
  code.Line("  std::size_t offset;");
  code.Line("  std::size_t size;");
  code.Line("  bool bounded;  // declared with `in [lo, hi]`");
  code.Line("  double lo;");
  code.Line("  double hi;");
  code.Line("};");
  code.Linef("inline constexpr Field fields[{}] = {{",
             std::max<std::size_t>(model.fields.size(), 1));
  for (const Field& f : model.fields) {
    code.Linef("    {{\"{}\", {}, {}, {}, {}, {}}},", CppStringBody(f.name), f.offset, f.size,
               f.has_bounds ? "true" : "false", CppDouble(f.has_bounds ? f.lo : 0),
               CppDouble(f.has_bounds ? f.hi : 0));
  }
  if (model.fields.empty()) code.Line("    {\"\", 0, 0, false, 0.0, 0.0},  // no fields");
  code.Line("};");
  code.Line("");
  code.Line("/// A comparison: robustness = margin / scale at one time step.");
  code.Line("struct Atom {");
  code.Line("  const char* text;");
  code.Line("  double scale;");
  code.Line("};");
  code.Linef("inline constexpr Atom atoms[{}] = {{", std::max<std::size_t>(model.atoms.size(), 1));
  for (const Atom& a : model.atoms) {
    code.Linef("    {{\"{}\", {}}},", CppStringBody(a.text), CppDouble(a.scale));
  }
  if (model.atoms.empty()) code.Line("    {\"\", 1.0},  // no atoms");
  code.Line("};");
  if (!generic) return;
  code.Line("");
  code.Line(
      "/// Why a formula has its value (NAME_explain): the atom value its min/max recurrences");
  code.Line("/// select, as the gradient follows it.");
  code.Line("struct Explanation {");
  code.Line("  double value;      // the robustness");
  code.Line("  bool found;        // false: a constant decided it (true, false, an empty window),");
  code.Line("                     // or the value is NaN");
  code.Line("  std::size_t step;  // the step the atom is read at");
  code.Line("  std::size_t atom;  // the atom: atoms[atom].text is its source text");
  code.Line("  bool negated;      // the value is minus the atom's");
  code.Line("};");
}

// A constant's value as an exact C++ literal: the shortest decimal that reads back as the same
// double (constants are finite; sema checks it).
std::string ConstantLiteral(double v) {
  std::string s = fmt::format("{}", v);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

// The spec's `const` values in `namespace constants`, under the names the names table gives
// them: a number as a double, a vector as an array of its length.
void Constants(const Model& model, const Names& names, CodeWriter& code) {
  code.Line("/// The spec's `const` values, exact (shortest round-trip decimals): a number is a");
  code.Line("/// double, a vector an array of its length (std::size(constants::NAME)).");
  code.Line("namespace constants {");
  for (const Names::Entry& e : names.entries()) {
    if (e.constant < 0) continue;
    const ConstantDef& c = model.constants[static_cast<std::size_t>(e.constant)];
    if (!c.is_vector) {
      code.Linef("inline constexpr double {} = {};", e.name, ConstantLiteral(c.values[0]));
      continue;
    }
    std::string values;
    for (double v : c.values) values += (values.empty() ? "" : ", ") + ConstantLiteral(v);
    code.Linef("inline constexpr double {}[{}] = {{{}}};", e.name, c.values.size(), values);
  }
  if (model.constants.empty()) code.Line("// (the spec declares no `const`)");
  code.Line("}  // namespace constants");
}

}  // namespace

std::string EmitHeader(const Model& model, const EmitOptions& options) {
  const std::string ns = options.ns.empty() ? model.name : options.ns;
  const Names names(model, ns);
  std::vector<FormulaPlan> plans;
  plans.reserve(model.outputs.size());
  for (const FormulaDef& def : model.outputs) plans.push_back(LowerFormula(model, def));
  // The value kernels' plans: their own where they can differ (NaN checks over the rows to a
  // finite horizon, lower.h), else the formula's.
  std::vector<FormulaPlan> own_value_plans;
  own_value_plans.reserve(plans.size());  // (no reallocation: value_plans points into it)
  std::vector<const FormulaPlan*> value_plans;
  for (std::size_t k = 0; k < plans.size(); ++k) {
    if (!HasOwnValuePlan(plans[k])) {
      value_plans.push_back(&plans[k]);
      continue;
    }
    own_value_plans.push_back(LowerFormula(model, model.outputs[k], /*value_kernels=*/true));
    value_plans.push_back(&own_value_plans.back());
  }
  const bool sqrt = UsesSqrt(model, plans);
  const bool mul_add = std::any_of(plans.begin(), plans.end(),
                                   [](const FormulaPlan& p) { return !p.mul_add.empty(); });
  const bool generic = options.kernels != KernelSet::kExact && !model.outputs.empty();
  auto kernels = [&](std::size_t k) {
    return FormulaKernels{PlannedModel(model, plans[k]), plans[k], names, names.kernel(k)};
  };
  auto value_kernels = [&](std::size_t k) {
    return FormulaKernels{PlannedModel(model, *value_plans[k]), *value_plans[k], names,
                          names.kernel(k)};
  };

  CodeWriter code;  // between the guard lines
  code.Line("");
  code.Line("#include <cmath>");
  code.Line("#include <cstddef>");
  if (sqrt) {
    code.Line("#include <cstdint>");
    code.Line("#include <cstring>");
  }
  code.Line("#include <limits>");
  code.Line("#include <vector>");
  code.Line("");
  // The NaN policy needs IEEE NaNs: under -ffast-math the NaN tests compile away.
  code.Line(
      "#if defined(__FAST_MATH__) || (defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__)");
  code.Line(
      "#error \"tltl kernels need IEEE NaNs (their NaN policy): no -ffast-math, -Ofast, "
      "-ffinite-math-only\"");
  code.Line("#endif");
  code.Line("");
  code.Linef("namespace {} {{", ns);
  code.Line("");
  code.Line("/// Doubles per state row: the fields below, in order.");
  code.Linef("inline constexpr std::size_t state_dim = {};", model.state_dim);
  code.Line("");
  code.Line("namespace detail {");
  code.Line("inline constexpr double inf = std::numeric_limits<double>::infinity();");
  code.Linef("inline constexpr double rho_max = {};  // robustness of `true`",
             CppDouble(model.rho_max));
  // Two different headers with one namespace in one translation unit fail to compile here, the
  // compiler naming both headers and their specs (each with a guard of its own content).
  code.Linef("inline constexpr char header_from_spec[] = \"{}\";  // one per namespace",
             CppStringBody(options.source_name));
  code.Line("// The helpers the kernels use, defined in the helpers section below.");
  code.Line("inline double min(double a, double b) noexcept;");
  code.Line("inline double max(double a, double b) noexcept;");
  code.Line("inline double min_fast(double a, double b) noexcept;");
  code.Line("inline double max_fast(double a, double b) noexcept;");
  code.Line("inline double nan_flag(double flag, bool nan) noexcept;");
  if (sqrt) {
    code.Line("inline double scalar_sqrt(double x) noexcept;");
    code.Line("inline double lane_sqrt(double x) noexcept;");
    code.Line("inline void sqrt_lanes(double* v) noexcept;");
  }
  if (mul_add) code.Line("inline double mul_add(double x, double y, double c) noexcept;");
  PrintReductionTables(plans, code);
  code.Line("}  // namespace detail");
  for (std::size_t k = 0; k < plans.size(); ++k) {
    code.Line("");
    PrintKey(kernels(k), code);
    PrintExactKernels(kernels(k), value_kernels(k), code);
  }
  code.Line("");
  Tables(model, generic, code);
  code.Line("");
  Constants(model, names, code);
  code.Line("");
  code.Line(
      "// ---- helpers (from tltl's compiler/helpers/, emitted when a kernel uses them) ----");
  code.Line("namespace detail {");
  Embed(code, kHelperMinmax);
  if (sqrt) Embed(code, kHelperSqrt);
  if (mul_add) Embed(code, kHelperFma);
  if (generic) Embed(code, kHelperGeneric);
  code.Line("}  // namespace detail");
  code.Line("// ---- end of helpers ----");
  for (std::size_t k = 0; k < plans.size(); ++k) {
    if (generic) {
      code.Line("");
      PrintGenericKernels(kernels(k), code, options.kernels);
    }
    code.Line("");
    PrintSpecType(kernels(k), options.kernels, code);
  }
  code.Line("");
  code.Linef("}}  // namespace {}", ns);
  code.Line("");

  CodeWriter header;
  Banner(model, options, plans, value_plans, header);
  const std::string guard = Guard(ns, code.str());
  header.Linef("#ifndef {}", guard);
  header.Linef("#define {}", guard);
  return header.str() + code.str() + fmt::format("#endif  // {}\n", guard);
}

}  // namespace tltl

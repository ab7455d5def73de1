// The names table and the back end's name check (names.h).
#include "names.h"

#include <algorithm>
#include <array>
#include <map>
#include <tuple>

#include <fmt/format.h>

#include "cpp_identifiers.h"

namespace tltl {

namespace {

struct RoleInfo {
  Role role;
  std::string_view prefix;
};

constexpr std::array<RoleInfo, 34> kRoles = {{
    {Role::kArith, "a"},          {Role::kAtom, "p"},       {Role::kLeaf, "l"},
    {Role::kLaneArith, "lane_a"}, {Role::kValue, "f"},      {Role::kAccum, "g"},
    {Role::kNext, "x"},           {Role::kShift, "b"},      {Role::kShiftRight, "c"},
    {Role::kRing, "d"},           {Role::kRun, "run"},      {Role::kWindow, "w"},
    {Role::kPos, "pos"},          {Role::kScan, "r"},       {Role::kUntil, "u"},
    {Role::kUntilStep, "v"},      {Role::kThenMax, "tm"},   {Role::kThenValue, "tv"},
    {Role::kColumn, "c"},         {Role::kStepValues, "t"}, {Role::kMatrix, "m"},
    {Role::kMatrixRow, "row"},    {Role::kLowBound, "lo"},  {Role::kHighBound, "hi"},
    {Role::kWidthBound, "wd"},    {Role::kMonitor, "mon"},  {Role::kBlockAtom, "blk_p"},
    {Role::kBlockArith, "blk_a"}, {Role::kArgument, "q"},   {Role::kArgValue, "qf"},
    {Role::kArgAccum, "qg"},      {Role::kChannel, "qh"},   {Role::kKept, "kept"},
    {Role::kFinal, "fin"},
}};

// The macros of the C and C++ standard library headers (and the GNU dialect's predefined
// `unix`, `linux`, `i386`), which would replace an identifier of the header wherever the
// includer has included them.
constexpr std::string_view kStandardMacros[] = {
    "assert",
    "errno",
    "NULL",
    "EOF",
    "stdin",
    "stdout",
    "stderr",
    "offsetof",
    "setjmp",
    "va_start",
    "va_arg",
    "va_end",
    "va_copy",
    "INFINITY",
    "NAN",
    "HUGE_VAL",
    "HUGE_VALF",
    "HUGE_VALL",
    "FP_NAN",
    "FP_INFINITE",
    "FP_ZERO",
    "FP_SUBNORMAL",
    "FP_NORMAL",
    "EXIT_SUCCESS",
    "EXIT_FAILURE",
    "RAND_MAX",
    "BUFSIZ",
    "FILENAME_MAX",
    "FOPEN_MAX",
    "TMP_MAX",
    "L_tmpnam",
    "SEEK_SET",
    "SEEK_CUR",
    "SEEK_END",
    "CHAR_BIT",
    "CHAR_MIN",
    "CHAR_MAX",
    "SCHAR_MIN",
    "SCHAR_MAX",
    "UCHAR_MAX",
    "SHRT_MIN",
    "SHRT_MAX",
    "USHRT_MAX",
    "INT_MIN",
    "INT_MAX",
    "UINT_MAX",
    "LONG_MIN",
    "LONG_MAX",
    "ULONG_MAX",
    "LLONG_MIN",
    "LLONG_MAX",
    "ULLONG_MAX",
    "MB_LEN_MAX",
    "DBL_MAX",
    "DBL_MIN",
    "DBL_EPSILON",
    "DBL_DIG",
    "FLT_MAX",
    "FLT_MIN",
    "FLT_EPSILON",
    "M_PI",
    "M_E",
    "MB_CUR_MAX",
    "CLOCKS_PER_SEC",
    "SIG_DFL",
    "SIG_ERR",
    "SIG_IGN",
    "SIGABRT",
    "SIGFPE",
    "SIGILL",
    "SIGINT",
    "SIGSEGV",
    "SIGTERM",
    "EDOM",
    "ERANGE",
    "EILSEQ",
    "LC_ALL",
    "LC_COLLATE",
    "LC_CTYPE",
    "LC_MONETARY",
    "LC_NUMERIC",
    "LC_TIME",
    "WEOF",
    "WCHAR_MIN",
    "WCHAR_MAX",
    "INT8_MAX",
    "INT16_MAX",
    "INT32_MAX",
    "INT64_MAX",
    "UINT8_MAX",
    "UINT16_MAX",
    "UINT32_MAX",
    "UINT64_MAX",
    "SIZE_MAX",
    "PTRDIFF_MAX",
    "FE_ALL_EXCEPT",
    "FE_DIVBYZERO",
    "FE_INEXACT",
    "FE_INVALID",
    "FE_OVERFLOW",
    "FE_UNDERFLOW",
    "FE_TONEAREST",
    "MATH_ERRNO",
    "MATH_ERREXCEPT",
    "math_errhandling",
    "unix",
    "linux",
    "i386",
};

bool IsReservedIdentifier(std::string_view name) {
  if (name.find("__") != std::string_view::npos) return true;
  return name.size() >= 2 && name[0] == '_' && name[1] >= 'A' && name[1] <= 'Z';
}

}  // namespace

std::string_view RolePrefix(Role role) {
  for (const RoleInfo& r : kRoles) {
    if (r.role == role) return r.prefix;
  }
  return "unknown_role";
}

std::string LocalName(Role role, NodeId id) { return fmt::format("{}{}", RolePrefix(role), id); }

bool IsStandardMacro(std::string_view name) {
  return std::find(std::begin(kStandardMacros), std::end(kStandardMacros), name) !=
         std::end(kStandardMacros);
}

Names::Names(const Model& model, std::string ns) : ns_(std::move(ns)) {
  AddHeaderNames();
  for (std::size_t k = 0; k < model.outputs.size(); ++k) AddFormula(k, model.outputs[k].name);
  for (std::size_t k = 0; k < model.constants.size(); ++k) {
    AddConstant(k, model.constants[k].name);
  }
}

void Names::AddConstant(std::size_t index, const std::string& name) {
  Entry e;
  e.name = name;
  e.what = "the spec's constant";
  e.in_constants = true;
  e.constant = static_cast<int>(index);
  entries_.push_back(std::move(e));
}

std::string Names::Qualified(std::string_view name) const {
  return fmt::format("::{}::{}", ns_, name);
}

void Names::AddHeaderNames() {
  auto top = [&](const char* name, const char* what) {
    entries_.push_back({name, false, -1, what});
  };
  top("state_dim", "the header's doubles per state row");
  top("fields", "the header's table of state fields");
  top("atoms", "the header's table of atoms");
  top("Field", "the header's field type");
  top("Atom", "the header's atom type");
  top("Explanation", "the header's explanation type");
  top("detail", "the header's namespace of helpers");
  top("constants", "the header's namespace of the spec's constants");
  top("std", "the C++ standard library's namespace");
  // Helpers in namespace detail (emitted when a kernel uses them).
  for (const char* helper : {"inf",
                             "rho_max",
                             "min",
                             "max",
                             "min_fast",
                             "max_fast",
                             "is_nan",
                             "lane_sqrt",
                             "bits_to_double",
                             "double_to_bits",
                             "sqrt_lanes",
                             "sqrt_lanes_portable",
                             "scalar_sqrt",
                             "gv",
                             "gbuf",
                             "hard_ctx",
                             "soft_ctx",
                             "tape_ctx",
                             "soft_min",
                             "soft_max"}) {
    entries_.push_back({helper, true, -1, "a helper of the generated header"});
  }
}

void Names::AddFormula(std::size_t index, const std::string& name) {
  KernelNames k;
  k.value = name;
  k.work_size = name + "_work_size";
  k.batch = name + "_batch";
  k.grad = name + "_grad";
  k.grad_work_size = name + "_grad_work_size";
  k.smooth = name + "_smooth";
  k.smooth_grad = name + "_smooth_grad";
  k.spec = name + "_spec";
  k.signal = name + "_signal";
  k.signal_batch = name + "_signal_batch";
  k.prefix = name + "_prefix";
  k.prefix_batch = name + "_prefix_batch";
  k.monitor = name + "_monitor";
  k.explain = name + "_explain";
  k.lanes = name + "_lanes";
  k.eval = name + "_eval";
  k.vjp = name + "_vjp";
  k.ops = name + "_ops";
  k.eval_size = name + "_eval_size";
  const int f = static_cast<int>(index);
  auto add = [&](const std::string& id, bool detail, const char* what) {
    entries_.push_back({id, detail, f, what});
  };
  add(k.value, false, "the exact kernel");
  add(k.work_size, false, "the work size");
  add(k.batch, false, "the batch kernel");
  add(k.grad, false, "the gradient kernel");
  add(k.grad_work_size, false, "the gradient's work size");
  add(k.smooth, false, "the smooth kernel");
  add(k.smooth_grad, false, "the smooth gradient kernel");
  add(k.spec, false, "the spec type");
  add(k.signal, false, "the robustness signal kernel");
  add(k.signal_batch, false, "the batch signal kernel");
  add(k.prefix, false, "the prefix robustness kernel");
  add(k.prefix_batch, false, "the batch prefix kernel");
  add(k.monitor, false, "the online monitor");
  add(k.explain, false, "the explanation kernel");
  add(k.lanes, true, "the batch sweep");
  add(k.eval, true, "the generic evaluation");
  add(k.vjp, true, "the atoms' vector-Jacobian product");
  add(k.ops, true, "the tape length");
  add(k.eval_size, true, "the evaluation's work size");
  kernels_.push_back(std::move(k));
}

namespace {

// Why a formula's or a constant's name cannot be a C++ identifier of the header ("" if it can).
std::string NameProblem(const std::string& name) {
  if (IsCppKeyword(name)) return "is a C++ keyword";
  if (IsReservedIdentifier(name)) return "is a reserved identifier";
  if (IsStandardMacro(name)) return "is a macro of the C and C++ standard libraries";
  return "";
}

}  // namespace

bool CheckNames(const Model& model, const std::string& ns, Diagnostics& diags) {
  const int errors_before = diags.error_count();
  Names names(model, ns);
  // Where a formula's names are reported: at the formula's name.
  auto formula_range = [&](int f) { return model.outputs[static_cast<std::size_t>(f)].range; };
  auto describe = [&](const Names::Entry& e) {
    if (e.formula < 0) return std::string(e.what);
    return fmt::format("{} of formula `{}`", e.what,
                       model.outputs[static_cast<std::size_t>(e.formula)].name);
  };

  // The namespace itself: each `::` component.
  std::vector<std::string> components;
  for (std::size_t start = 0;;) {
    const std::size_t sep = ns.find("::", start);
    components.push_back(ns.substr(start, sep == std::string::npos ? sep : sep - start));
    if (sep == std::string::npos) break;
    start = sep + 2;
  }
  const SourceRange ns_range = model.name_declared ? model.name_range : SourceRange{};
  for (const std::string& c : components) {
    std::string problem;
    if (IsCppKeyword(c)) {
      problem = "is a C++ keyword";
    } else if (IsReservedIdentifier(c) || (!c.empty() && c[0] == '_')) {
      problem = "is a reserved identifier";
    } else if (IsStandardMacro(c)) {
      problem = "is a standard library macro";
    } else if (c == "std" || c == "detail") {
      problem = "is a namespace the header needs for itself";
    }
    if (problem.empty()) continue;
    diags.Error(ns_range,
                fmt::format("the header's namespace `{}` cannot be used: `{}` {}", ns, c, problem));
  }

  // Each formula-made name against keywords, reserved identifiers, macros and the namespace
  // (one error per formula: its first name that cannot be used).
  std::vector<bool> reported(model.outputs.size(), false);
  for (const Names::Entry& e : names.entries()) {
    if (e.formula < 0 || reported[static_cast<std::size_t>(e.formula)]) continue;
    const std::string problem = NameProblem(e.name);
    // A kernel may have its namespace's name (`reach::reach`): the header refers to its own
    // names fully qualified (`::reach::reach`), so that cannot go wrong.
    if (problem.empty()) continue;
    reported[static_cast<std::size_t>(e.formula)] = true;
    diags.Error(formula_range(e.formula),
                fmt::format("formula `{}` cannot be emitted: `{}`, {}, {}",
                            model.outputs[static_cast<std::size_t>(e.formula)].name, e.name,
                            describe(e), problem));
  }

  // Each constant against keywords, reserved identifiers and macros (`constants::NAME`: no
  // other name shares that namespace, and sema has rejected duplicates).
  for (const Names::Entry& e : names.entries()) {
    if (e.constant < 0) continue;
    const std::string problem = NameProblem(e.name);
    if (problem.empty()) continue;
    diags.Error(model.constants[static_cast<std::size_t>(e.constant)].range,
                fmt::format("constant `{}` cannot be emitted: `constants::{}`, {}, {}", e.name,
                            e.name, e.what, problem));
  }

  // Collisions within a scope: the first owner keeps the name.
  std::map<std::tuple<bool, bool, std::string>, const Names::Entry*> owner;
  for (const Names::Entry& e : names.entries()) {
    auto [it, inserted] = owner.emplace(std::make_tuple(e.in_detail, e.in_constants, e.name), &e);
    if (inserted) continue;
    // Entries come in order (the header's, then formula by formula), so `e` is the later.
    const Names::Entry& first = *it->second;
    if (e.formula < 0) continue;  // two header names: not the spec's doing
    if (reported[static_cast<std::size_t>(e.formula)]) continue;  // one error per formula
    reported[static_cast<std::size_t>(e.formula)] = true;
    diags.Error(formula_range(e.formula),
                fmt::format("formula `{}` cannot be emitted: `{}{}`, {}, is also {}",
                            model.outputs[static_cast<std::size_t>(e.formula)].name,
                            e.in_detail ? "detail::" : "", e.name, describe(e), describe(first)));
    if (first.formula >= 0) {
      diags.Note(formula_range(first.formula),
                 fmt::format("formula `{}` is defined here",
                             model.outputs[static_cast<std::size_t>(first.formula)].name));
    }
  }
  return diags.error_count() == errors_before;
}

}  // namespace tltl

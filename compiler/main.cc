// tltlc: the command line. `check` reports diagnostics and a summary; `eval` runs the
// reference interpreter on a trajectory CSV; `emit` writes the C++ header of a spec
// (`tltlc SPEC -o OUT` is short for `tltlc emit SPEC -o OUT`). Exit status: 0 ok, 1 bad
// input, 2 bad usage.
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "codegen.h"
#include "cpp_identifiers.h"
#include "diagnostics.h"
#include "frontend.h"
#include "interpreter.h"
#include "model.h"
#include "sema.h"
#include "summary.h"
#include "trajectory_csv.h"

namespace {

using tltl::Diagnostics;
using tltl::Model;
using tltl::SourceFile;

// Loads and compiles a spec, printing diagnostics to stderr. With `backend`, the back end's
// checks run too (the names table's, for the namespace `ns`; empty: the spec's name). Null on
// failure.
std::unique_ptr<SourceFile> LoadSpec(const std::string& path, Model& model, bool& ok,
                                     bool backend = false, const std::string& ns = "") {
  std::string text, error;
  if (!tltl::ReadFile(path, text, error)) {
    fmt::print(stderr, "{}: error: {}\n", path, error);
    ok = false;
    return nullptr;
  }
  auto file = std::make_unique<SourceFile>(path, std::move(text));
  Diagnostics diags(*file);
  ok = tltl::CompileSpec(*file, diags, model);
  if (ok && backend) {
    tltl::EmitOptions options;
    options.ns = ns;
    ok = tltl::CheckEmittable(model, options, diags);
  }
  std::string rendered = diags.Render();
  std::fputs(rendered.c_str(), stderr);
  return file;
}

int Check(const std::string& spec_path) {
  Model model;
  bool ok;
  auto file = LoadSpec(spec_path, model, ok, /*backend=*/true);
  if (!ok) return 1;
  std::fputs(tltl::Summarize(model).c_str(), stdout);
  return 0;
}

// The interpreter's work on n steps, roughly: n^2 per temporal node and n^3 per U or T
// (their left operands are read on every window [t'', t']).
constexpr double kMaxInterpreterWork = 2.5e10;  // about half a minute

double InterpreterWork(const Model& model, tltl::NodeId root, std::size_t n) {
  std::vector<bool> reach = model.Reachable(root);
  const double nn = static_cast<double>(n);
  double work = nn;
  for (std::size_t id = 0; id < reach.size(); ++id) {
    if (!reach[id]) continue;
    tltl::FormulaOp op = model.formulas.node(static_cast<tltl::NodeId>(id)).op;
    if (op == tltl::FormulaOp::kUntil || op == tltl::FormulaOp::kThen) {
      work += nn * nn * nn;
    } else if (tltl::IsTemporal(op)) {
      work += nn * nn;
    }
  }
  return work;
}

int Eval(const std::string& spec_path, const std::string& csv_path, const std::string& formula,
         bool no_limit) {
  Model model;
  bool ok;
  auto file = LoadSpec(spec_path, model, ok);
  if (!ok) return 1;
  if (model.outputs.empty()) {
    fmt::print(stderr, "{}: error: the spec declares no `formula` to evaluate\n", spec_path);
    return 1;
  }
  if (model.state_dim == 0) {
    fmt::print(stderr, "{}: error: the spec declares no state to read\n", spec_path);
    return 1;
  }
  const tltl::FormulaDef* only = nullptr;
  if (!formula.empty()) {
    only = model.FindFormula(formula);
    if (!only) {
      std::string names;
      for (const auto& f : model.outputs) names += (names.empty() ? "" : ", ") + f.name;
      fmt::print(stderr, "{}: error: no formula named `{}` (formulas: {})\n", spec_path, formula,
                 names);
      return 1;
    }
  }
  std::string text, error;
  if (!tltl::ReadFile(csv_path, text, error)) {
    fmt::print(stderr, "{}: error: {}\n", csv_path, error);
    return 1;
  }
  tltl::Trajectory traj;
  if (!tltl::ParseTrajectoryCsv(csv_path, text, model, traj, error)) {
    fmt::print(stderr, "{}\n", error);
    return 1;
  }
  if (!no_limit) {
    for (const auto& f : model.outputs) {
      if (only && &f != only) continue;
      double estimate = InterpreterWork(model, f.root, traj.rows);
      if (estimate > kMaxInterpreterWork) {
        fmt::print(stderr,
                   "{}: error: the reference interpreter would take too long on this trajectory "
                   "({} steps): formula `{}` costs about {:.1e} operations (the limit is {:.1e}); "
                   "the interpreter is meant for checking short trajectories, use the generated "
                   "kernel (`tltlc emit`) for long ones, or pass --no-limit\n",
                   csv_path, traj.rows, f.name, estimate, kMaxInterpreterWork);
        return 1;
      }
    }
  }
  tltl::Interpreter interp(model, traj.states.data(), traj.rows);
  if (only) {
    fmt::print("{}\n", tltl::FormatNumber(interp.Robustness(only->root)));
    return 0;
  }
  for (const auto& f : model.outputs) {
    fmt::print("{} {}\n", f.name, tltl::FormatNumber(interp.Robustness(f.root)));
  }
  return 0;
}

// True when `ns` is `a` or `a::b::c` with every part a valid, non-keyword identifier.
bool ValidNamespace(const std::string& ns) {
  std::size_t start = 0;
  while (true) {
    std::size_t end = ns.find("::", start);
    std::string part = ns.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (part.empty() || tltl::IsCppKeyword(part)) return false;
    if (!std::isalpha(static_cast<unsigned char>(part[0])) && part[0] != '_') return false;
    for (char c : part) {
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
    }
    if (end == std::string::npos) return true;
    start = end + 2;
  }
}

int Emit(const std::string& spec_path, const std::string& out_path, const std::string& ns,
         tltl::KernelSet kernels) {
  if (!ns.empty() && !ValidNamespace(ns)) {
    fmt::print(stderr, "tltlc: error: `{}` is not a valid C++ namespace name\n", ns);
    return 2;
  }
  Model model;
  bool ok;
  auto file = LoadSpec(spec_path, model, ok, /*backend=*/true, ns);
  if (!ok) return 1;
  tltl::EmitOptions options;
  options.ns = ns;
  options.kernels = kernels;
  std::size_t slash = spec_path.find_last_of("/\\");
  options.source_name = slash == std::string::npos ? spec_path : spec_path.substr(slash + 1);
  options.source_text = file->text();
  std::string header = tltl::EmitHeader(model, options);
  if (out_path.empty() || out_path == "-") {
    std::fputs(header.c_str(), stdout);
    return 0;
  }
  // Leave an up-to-date header untouched, so that builds depending on it do not rerun.
  std::string existing, error;
  if (tltl::ReadFile(out_path, existing, error) && existing == header) return 0;
  std::ofstream out(out_path, std::ios::binary | std::ios::trunc);
  out << header;
  out.close();
  if (!out) {
    fmt::print(stderr, "{}: error: cannot write the header: {}\n", out_path, std::strerror(errno));
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"tltlc: compiles TLTL task specifications into robustness kernels", "tltlc"};
  app.require_subcommand(1);
  std::string spec, csv, formula;

  CLI::App* check = app.add_subcommand("check", "check a spec and print its summary");
  check->add_option("SPEC", spec, "the .tltl file")->required();

  CLI::App* eval = app.add_subcommand(
      "eval", "evaluate every formula of a spec on a trajectory with the reference interpreter");
  eval->add_option("SPEC", spec, "the .tltl file")->required();
  eval->add_option("TRAJ", csv, "the trajectory: CSV, one row per step")->required();
  eval->add_option("--formula", formula, "print only this formula's value");
  bool no_limit = false;
  eval->add_flag("--no-limit", no_limit,
                 "evaluate even when the trajectory is too long for the interpreter to be quick");

  std::string out, ns;
  CLI::App* emit = app.add_subcommand("emit", "write the C++ header with the spec's kernels");
  emit->add_option("SPEC", spec, "the .tltl file")->required();
  emit->add_option("-o,--output", out, "the header to write (default: standard output)");
  emit->add_option("--namespace", ns, "the C++ namespace (default: the spec's name)");
  tltl::KernelSet kernels = tltl::KernelSet::kAll;
  const std::map<std::string, tltl::KernelSet> kernel_sets = {{"all", tltl::KernelSet::kAll},
                                                              {"exact", tltl::KernelSet::kExact},
                                                              {"grad", tltl::KernelSet::kGrad}};
  emit->add_option("--kernels", kernels,
                   "which kernels: exact (exact and batch only), grad (and the gradient), all "
                   "(and the smooth kernels; the default)")
      ->transform(CLI::CheckedTransformer(kernel_sets, CLI::ignore_case));

  // `tltlc SPEC -o OUT` is `tltlc emit SPEC -o OUT`.
  std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && args[0] != "check" && args[0] != "eval" && args[0] != "emit" &&
      args[0].rfind("-", 0) != 0) {
    args.insert(args.begin(), "emit");
  }
  std::reverse(args.begin(), args.end());  // CLI11 takes a reversed vector
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  if (check->parsed()) return Check(spec);
  if (eval->parsed()) return Eval(spec, csv, formula, no_limit);
  if (emit->parsed()) return Emit(spec, out, ns, kernels);
  return 2;
}

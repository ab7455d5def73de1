// tltlc: the command line. `check` reports diagnostics and a summary; `eval` runs the
// reference interpreter on a trajectory CSV. Exit status: 0 ok, 1 bad input, 2 bad usage.
#include <cstdio>
#include <string>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "diagnostics.h"
#include "frontend.h"
#include "interpreter.h"
#include "model.h"
#include "summary.h"
#include "trajectory_csv.h"

namespace {

using tltl::Diagnostics;
using tltl::Model;
using tltl::SourceFile;

// Loads and compiles a spec, printing diagnostics to stderr. Null on failure.
std::unique_ptr<SourceFile> LoadSpec(const std::string& path, Model& model, bool& ok) {
  std::string text, error;
  if (!tltl::ReadFile(path, text, error)) {
    fmt::print(stderr, "{}: error: {}\n", path, error);
    ok = false;
    return nullptr;
  }
  auto file = std::make_unique<SourceFile>(path, std::move(text));
  Diagnostics diags(*file);
  ok = tltl::CompileSpec(*file, diags, model);
  std::string rendered = diags.Render();
  std::fputs(rendered.c_str(), stderr);
  return file;
}

int Check(const std::string& spec_path) {
  Model model;
  bool ok;
  auto file = LoadSpec(spec_path, model, ok);
  if (!ok) return 1;
  std::fputs(tltl::Summarize(model).c_str(), stdout);
  return 0;
}

int Eval(const std::string& spec_path, const std::string& csv_path, const std::string& formula) {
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

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  if (check->parsed()) return Check(spec);
  if (eval->parsed()) return Eval(spec, csv, formula);
  return 2;
}

// tltlc: the command line. `check` reports diagnostics and a summary; `eval` runs the
// reference interpreter on a trajectory (CSV, .npy, stdin); `plot` draws a spec's regions
// and a trajectory through gnuplot (plot_command.h); `emit` writes the C++ header of a spec
// (`tltlc SPEC -o OUT` is short for `tltlc emit SPEC -o OUT`). Exit status: 0 ok, 1 bad
// input, 2 bad usage.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "codegen.h"
#include "cpp_identifiers.h"
#include "diagnostics.h"
#include "eval_report.h"
#include "frontend.h"
#include "interpreter.h"
#include "interpreter_cost.h"
#include "model.h"
#include "output_file.h"
#include "plot_command.h"
#include "sema.h"
#include "summary.h"
#include "trajectory_input.h"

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
    fmt::print(stderr, "{}: error: {}\n", tltl::EscapeControlBytes(path), error);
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
  std::fwrite(rendered.data(), 1, rendered.size(), stderr);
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

// What `eval` prints: the values, the robustness over time, or the explanations.
struct EvalOutput {
  bool signal = false, prefix = false, explain = false;
  tltl::ExplainFormat format = tltl::ExplainFormat::kText;
};

int Eval(const std::string& spec_path, const std::string& csv_path, const std::string& formula,
         bool no_limit, const EvalOutput& output) {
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
  std::string error, note;
  tltl::Trajectory traj;
  if (!tltl::ReadTrajectory(csv_path, model, traj, error, note)) {
    fmt::print(stderr, "{}\n", error);
    return 1;
  }
  if (!note.empty()) fmt::print(stderr, "{}\n", note);
  // A file without an `episode` column is one trajectory, printed without a label.
  const bool labelled = !traj.episodes.empty();
  if (!labelled) traj.episodes.push_back({"", 0, traj.rows, 0});
  if (!no_limit) {
    // The work of the whole run: every formula evaluated, sharing one memo.
    std::vector<tltl::NodeId> roots;
    for (const auto& f : model.outputs) {
      if (!only || &f == only) roots.push_back(f.root);
    }
    const tltl::RootWindows windows = output.signal   ? tltl::RootWindows::kSuffixes
                                      : output.prefix ? tltl::RootWindows::kPrefixes
                                                      : tltl::RootWindows::kWhole;
    tltl::InterpreterCost cost;  // episodes run one after another: their work adds up
    for (const tltl::Episode& ep : traj.episodes) {
      tltl::InterpreterCost one = tltl::EstimateInterpreterCost(model, roots, ep.rows, windows);
      cost.operations += one.operations;
      cost.memo_bytes = std::max(cost.memo_bytes, one.memo_bytes);
    }
    bool too_slow = cost.operations > tltl::kMaxInterpreterOperations;
    if (too_slow || cost.memo_bytes > tltl::kMaxInterpreterMemoBytes) {
      std::string what = too_slow
                             ? fmt::format("about {:.1e} operations (the limit is {:.1e})",
                                           cost.operations, tltl::kMaxInterpreterOperations)
                             : fmt::format("about {:.1f} GiB of memory (the limit is {:.1f} GiB)",
                                           cost.memo_bytes / (1 << 30),
                                           tltl::kMaxInterpreterMemoBytes / (1 << 30));
      fmt::print(
          stderr,
          "{}: error: the reference interpreter would take too {} on this trajectory ("
          "{}): {} {} {}; the interpreter is meant for checking short trajectories, "
          "use the generated kernel (`tltlc emit`) for long ones, or pass --no-limit\n",
          csv_path == "-" ? "<stdin>" : csv_path, too_slow ? "long" : "much memory",
          labelled ? fmt::format("{} episodes, {} steps in all", traj.episodes.size(), traj.rows)
                   : fmt::format("{} steps", traj.rows),
          roots.size() == 1 ? fmt::format("formula `{}`", only ? only->name : model.outputs[0].name)
                            : fmt::format("its {} formulas", roots.size()),
          roots.size() == 1 ? "costs" : "cost", what);
      return 1;
    }
  }
  std::vector<const tltl::FormulaDef*> formulas;
  for (const auto& f : model.outputs) {
    if (!only || &f == only) formulas.push_back(&f);
  }
  const bool over_time = output.signal || output.prefix || output.explain;
  // With episodes, every line starts with the episode's label: `LABEL VALUE` or
  // `LABEL NAME VALUE` (the over-time and explanation reports name it in their own way).
  std::string report = output.explain && output.format == tltl::ExplainFormat::kJson ? "[" : "";
  for (std::size_t k = 0; k < traj.episodes.size(); ++k) {
    const tltl::Episode& ep = traj.episodes[k];
    tltl::Interpreter interp(model, traj.states.data() + ep.first_row * model.state_dim, ep.rows);
    if (over_time) {
      const std::string episode = labelled ? ep.label : "";
      report += output.explain
                    ? tltl::ExplainReport(model, interp, formulas, output.format, episode, k == 0)
                    : tltl::OverTimeCsv(interp, formulas, output.prefix, episode, k == 0);
      continue;
    }
    const std::string label = labelled ? tltl::EscapeControlBytes(ep.label) + " " : "";
    if (only) {
      fmt::print("{}{}\n", label, tltl::FormatNumber(interp.Robustness(only->root)));
      continue;
    }
    for (const auto& f : model.outputs) {
      fmt::print("{}{} {}\n", label, f.name, tltl::FormatNumber(interp.Robustness(f.root)));
    }
  }
  if (!over_time) return 0;
  if (output.explain && output.format == tltl::ExplainFormat::kJson) report += "]\n";
  std::fwrite(report.data(), 1, report.size(), stdout);
  return std::fflush(stdout) == 0 ? 0 : 1;
}

// Why `ns` cannot be the namespace of generated code, or "" when it can: it must be `a` or
// `a::b::c`, every part an identifier that is not a C++ keyword and not reserved to the
// implementation (a leading `_`, a `__` anywhere), and the outermost part not one the
// standard reserves (`std`, `std` followed by digits, `posix`).
std::string NamespaceProblem(const std::string& ns) {
  std::size_t start = 0;
  for (bool outermost = true;; outermost = false) {
    std::size_t end = ns.find("::", start);
    std::string part = ns.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (part.empty()) return "a part of it is empty";
    for (char c : part) {
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') {
        return fmt::format("`{}` is not an identifier", part);
      }
    }
    if (std::isdigit(static_cast<unsigned char>(part[0]))) {
      return fmt::format("`{}` starts with a digit", part);
    }
    if (part[0] == '_' || part.find("__") != std::string::npos) {
      return fmt::format("`{}` is reserved (a name starting with `_` or holding `__`)", part);
    }
    if (tltl::IsCppKeyword(part)) return fmt::format("`{}` is a C++ keyword", part);
    bool std_digits = part.size() > 3 && part.rfind("std", 0) == 0 &&
                      std::all_of(part.begin() + 3, part.end(), [](char c) {
                        return std::isdigit(static_cast<unsigned char>(c));
                      });
    if (outermost && (part == "std" || part == "posix" || std_digits)) {
      return fmt::format("namespace `{}` is reserved to the standard library", part);
    }
    if (end == std::string::npos) return "";
    start = end + 2;
  }
}

int Emit(const std::string& spec_path, const std::string& out_path, const std::string& ns,
         tltl::KernelSet kernels) {
  if (!ns.empty()) {
    std::string problem = NamespaceProblem(ns);
    if (!problem.empty()) {
      fmt::print(stderr, "tltlc: error: `{}` is not a valid C++ namespace name: {}\n",
                 tltl::EscapeControlBytes(ns), tltl::EscapeControlBytes(problem));
      return 2;
    }
  }
  const bool to_stdout = out_path.empty() || out_path == "-";
  if (!to_stdout && tltl::SameFile(spec_path, out_path)) {
    fmt::print(stderr, "{}: error: the output is the spec itself ({}); refusing to overwrite it\n",
               out_path, spec_path);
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
  if (to_stdout) {
    std::fwrite(header.data(), 1, header.size(), stdout);
    return std::fflush(stdout) == 0 ? 0 : 1;
  }
  // An up-to-date header is left untouched, so that builds depending on it do not rerun.
  std::string error;
  if (!tltl::WriteOutputFile(out_path, header, error)) {
    fmt::print(stderr, "{}: error: cannot write the header: {}\n", out_path, error);
    return 1;
  }
  return 0;
}

int Plot(const tltl::PlotRequest& request) {
  const std::string problem = tltl::PlotUsageProblem(request);
  if (!problem.empty()) {
    fmt::print(stderr, "tltlc plot: error: {}\n", problem);
    return 2;
  }
  Model model;
  bool ok;
  auto file = LoadSpec(request.spec_path, model, ok);
  if (!ok) return 1;
  return tltl::RunPlot(model, request);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"tltlc: compiles TLTL task specifications into robustness kernels", "tltlc"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("tltlc ") + TLTL_VERSION);
  std::string spec, csv, formula;

  CLI::App* check = app.add_subcommand("check", "check a spec and print its summary");
  check->add_option("SPEC", spec, "the .tltl file")->required();

  CLI::App* eval = app.add_subcommand(
      "eval", "evaluate every formula of a spec on a trajectory with the reference interpreter");
  eval->add_option("SPEC", spec, "the .tltl file")->required();
  eval->add_option("TRAJ", csv,
                   "the trajectory: CSV (one row per step; with a header, an `episode` column "
                   "for several episodes) or .npy (2-D float64/float32); `-` reads standard input")
      ->required();
  eval->add_option("--formula", formula, "print only this formula's value");
  bool no_limit = false;
  eval->add_flag("--no-limit", no_limit,
                 "evaluate even when the trajectory is too long for the interpreter to be quick");
  EvalOutput eval_output;
  CLI::Option* signal_flag =
      eval->add_flag("--signal", eval_output.signal,
                     "print the robustness signal: rho(formula, t, n-1) for every step t (CSV)");
  CLI::Option* prefix_flag =
      eval->add_flag("--prefix", eval_output.prefix,
                     "print the prefix robustness: rho(formula, 0, t) for every step t (CSV)");
  CLI::Option* explain_flag =
      eval->add_flag("--explain", eval_output.explain,
                     "say why each formula has its value: the atom, step and sign that decide it");
  signal_flag->excludes(prefix_flag)->excludes(explain_flag);
  prefix_flag->excludes(explain_flag);
  std::string explain_format = "text";
  eval->add_option("--format", explain_format, "the format of --explain: text, csv or json")
      ->check(CLI::IsMember({"text", "csv", "json"}))
      ->needs(explain_flag);

  std::string out, ns;
  CLI::App* emit = app.add_subcommand("emit", "write the C++ header with the spec's kernels");
  emit->add_option("SPEC", spec, "the .tltl file")->required();
  emit->add_option("-o,--output", out, "the header to write (default: standard output)");
  emit->add_option("--namespace", ns, "the C++ namespace (default: the spec's name)");
  std::string kernels_name = "all";
  emit->add_option("--kernels", kernels_name,
                   "which kernels: exact (exact and batch only), grad (and the gradient), all "
                   "(and the smooth kernels; the default)")
      ->check(CLI::IsMember({"all", "exact", "grad"}));

  tltl::PlotRequest plot_request;
  CLI::App* plot = app.add_subcommand(
      "plot",
      "draw the regions of a spec's atoms and a trajectory in the plane of two state "
      "components, through gnuplot");
  plot->add_option("SPEC", plot_request.spec_path, "the .tltl file")->required();
  plot->add_option("TRAJ", plot_request.traj_path,
                   "the trajectory, as for eval (CSV, .npy, -); without it, the regions only");
  plot->add_option("--x", plot_request.x, "the state component on the x axis (e.g. ee[0])")
      ->required();
  plot->add_option("--y", plot_request.y, "the state component on the y axis (e.g. ee[1])")
      ->required();
  plot->add_option("-o,--output", plot_request.output, "the picture to write: OUT.png or OUT.svg");
  plot->add_option("--script", plot_request.script,
                   "also (or only) write the gnuplot script to this file (- for standard output)");

  // `tltlc SPEC -o OUT` is `tltlc emit SPEC -o OUT`: a first argument that is neither a
  // subcommand nor an option is a spec when it ends in `.tltl` or names an existing file;
  // anything else is a mistyped subcommand.
  std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && args[0] != "check" && args[0] != "eval" && args[0] != "emit" &&
      args[0] != "plot" && args[0].rfind("-", 0) != 0) {
    const std::string& first = args[0];
    bool spec_like = (first.size() > 5 && first.compare(first.size() - 5, 5, ".tltl") == 0) ||
                     std::ifstream(first).good();
    if (!spec_like) {
      fmt::print(stderr,
                 "tltlc: error: unknown subcommand `{}` (the subcommands are check, eval, emit "
                 "and plot; see tltlc --help)\n",
                 tltl::EscapeControlBytes(first));
      return 2;
    }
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
  if (plot->parsed()) return Plot(plot_request);
  if (eval->parsed()) {
    eval_output.format = explain_format == "csv"    ? tltl::ExplainFormat::kCsv
                         : explain_format == "json" ? tltl::ExplainFormat::kJson
                                                    : tltl::ExplainFormat::kText;
    return Eval(spec, csv, formula, no_limit, eval_output);
  }
  if (emit->parsed()) {
    const tltl::KernelSet kernels = kernels_name == "exact"  ? tltl::KernelSet::kExact
                                    : kernels_name == "grad" ? tltl::KernelSet::kGrad
                                                             : tltl::KernelSet::kAll;
    return Emit(spec, out, ns, kernels);
  }
  return 2;
}

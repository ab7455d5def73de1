// Benchmarks of the code generator (issue 3): the kernels `tltlc emit` writes for the paper's
// arm tasks (examples/arm2d/task1.tltl, task2.tltl), single and batch, against the reference
// interpreter and against hand-fused loops (hand_fused.cc), on seeded arm-like trajectories
// of N = 200, 500, 5000 and 50000 steps. Before anything is timed, main() checks that all of
// them give the same robustness (1e-12 relative) on the benchmark trajectories and aborts if
// not. Counters: ns per trajectory, ns per step, ns per step per formula node. After the runs
// a markdown summary of the figures (with the ratios the goals talk about) is printed; see
// docs/benchmarks.md for the command and the results.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <map>
#include <memory>
#include <numbers>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "arm_trajectories.h"
#include "diagnostics.h"
#include "frontend.h"
#include "hand_fused.h"
#include "interpreter.h"
#include "kernels_no_errno.h"
#include "model.h"
#include "read_floor.h"
#include "task1.hpp"
#include "task2.hpp"

namespace tltl::bench {
namespace {

constexpr std::size_t kDim = 8;            // q[3], dq[3], ee[2]
constexpr std::size_t kTrajectories = 64;  // distinct trajectories per N (8 batch sweeps)
constexpr std::size_t kLengths[] = {200, 500, 5000, 50000};
constexpr std::size_t kInterpreterMaxN = 500;  // the interpreter is benchmarked up to here
constexpr double kRelTol = 1e-12;

using SingleFn = double (*)(const double*, std::size_t);
using BatchFn = void (*)(const double*, std::size_t, std::size_t, double*);

// One implementation of a task's robustness: a single-trajectory or a batch function.
struct Impl {
  const char* name;
  SingleFn single = nullptr;
  BatchFn batch = nullptr;
};

// One spec: its model (for the interpreter and the node count) and its implementations.
struct Task {
  std::string name;
  std::string path;
  std::unique_ptr<SourceFile> file;
  Model model;
  NodeId root = 0;
  int operators = 0;  // distinct non-atom nodes of the formula DAG under the root
  int atoms = 0;      // distinct atom nodes under the root
  int nodes() const { return operators + atoms; }
  std::vector<Impl> impls;         // impls[0] is the generated single kernel, the reference
  const double* generated_scales;  // the header's atoms[k].scale, in order
  const double* hand_scales;
  std::size_t scale_count;
};

[[noreturn]] void Fail(const std::string& message) {
  std::fprintf(stderr, "codegen_bench: %s\n", message.c_str());
  std::abort();
}

void LoadTask(Task& task) {
  std::string text, error;
  if (!ReadFile(task.path, text, error)) Fail(task.path + ": " + error);
  task.file = std::make_unique<SourceFile>(task.path, text);
  Diagnostics diags(*task.file);
  if (!CompileSpec(*task.file, diags, task.model)) Fail(diags.Render());
  if (task.model.outputs.size() != 1) Fail(task.path + ": expected one formula");
  task.root = task.model.outputs[0].root;
  // Count the hash-consed DAG: every distinct node reachable from the root once.
  std::set<NodeId> seen;
  std::vector<NodeId> todo = {task.root};
  while (!todo.empty()) {
    const NodeId id = todo.back();
    todo.pop_back();
    if (!seen.insert(id).second) continue;
    const FormulaNode& node = task.model.formulas.node(id);
    switch (node.op) {
      case FormulaOp::kTrue:
      case FormulaOp::kFalse:
        ++task.operators;
        break;
      case FormulaOp::kAtom:
        ++task.atoms;
        break;
      case FormulaOp::kNot:
      case FormulaOp::kNext:
      case FormulaOp::kEventually:
      case FormulaOp::kAlways:
        ++task.operators;
        todo.push_back(node.a);
        break;
      default:
        ++task.operators;
        todo.push_back(node.a);
        todo.push_back(node.b);
        break;
    }
  }
  if (task.model.atoms.size() != task.scale_count) Fail(task.name + ": atom count changed");
  for (std::size_t k = 0; k < task.scale_count; ++k) {
    if (task.model.atoms[k].scale != task.generated_scales[k] ||
        task.hand_scales[k] != task.generated_scales[k]) {
      Fail(task.name + ": the scale of atom " + std::to_string(k) +
           " differs between the spec, the generated header and the hand loop");
    }
  }
}

std::vector<Task>& Tasks() {
  static std::vector<Task> tasks = [] {
    std::vector<Task> t(2);
    t[0].name = "task1";
    t[0].path = std::string(TLTL_BENCH_SPEC_DIR) + "/task1.tltl";
    t[0].impls = {{"kernel", &::task1::phi1, nullptr},
                  {"kernel_batch", nullptr, &::task1::phi1_batch},
                  {"hand", &HandPhi1, nullptr},
                  {"hand_batch", nullptr, &HandPhi1Batch},
                  {"kernel_no_errno", &NoErrnoPhi1, nullptr},
                  {"kernel_batch_no_errno", nullptr, &NoErrnoPhi1Batch}};
    static double scales1[3];
    for (int k = 0; k < 3; ++k) scales1[k] = ::task1::atoms[k].scale;
    t[0].generated_scales = scales1;
    t[0].hand_scales = kTask1Scales;
    t[0].scale_count = 3;
    t[1].name = "task2";
    t[1].path = std::string(TLTL_BENCH_SPEC_DIR) + "/task2.tltl";
    t[1].impls = {{"kernel", &::task2::phi2, nullptr},
                  {"kernel_batch", nullptr, &::task2::phi2_batch},
                  {"hand", &HandPhi2, nullptr},
                  {"hand_batch", nullptr, &HandPhi2Batch},
                  {"kernel_no_errno", &NoErrnoPhi2, nullptr},
                  {"kernel_batch_no_errno", nullptr, &NoErrnoPhi2Batch}};
    static double scales2[6];
    for (int k = 0; k < 6; ++k) scales2[k] = ::task2::atoms[k].scale;
    t[1].generated_scales = scales2;
    t[1].hand_scales = kTask2Scales;
    t[1].scale_count = 6;
    return t;
  }();
  return tasks;
}

// The benchmark trajectories for length n (the same for both tasks).
const std::vector<double>& Trajectories(std::size_t n) {
  static std::map<std::size_t, std::vector<double>> cache;
  auto it = cache.find(n);
  if (it == cache.end()) it = cache.emplace(n, ArmTrajectories(n, kTrajectories, n)).first;
  return it->second;
}

// "task1/kernel/200". (Built with append: GCC 12 warns falsely (-Wrestrict) about
// `"/" + std::to_string(n)` at -O3.)
std::string BenchName(const std::string& task, const char* impl, std::size_t n) {
  std::string name = task;
  name += '/';
  name += impl;
  name += '/';
  name += std::to_string(n);
  return name;
}

std::string LengthLabel(const char* prefix, std::size_t n, const char* suffix = "") {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%sN=%zu%s", prefix, n, suffix);
  return buf;
}

bool Agree(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  if (a == b) return true;
  return std::fabs(a - b) <= kRelTol * std::max(std::fabs(a), std::fabs(b));
}

double RelDiff(double a, double b) {
  if (a == b || (std::isnan(a) && std::isnan(b))) return 0;
  return std::fabs(a - b) / std::max(std::fabs(a), std::fabs(b));
}

// Checks every implementation (and, when `interpreter`, the reference interpreter) against
// the generated single kernel on `count` trajectories of n rows; aborts on any disagreement.
// Returns the largest relative difference seen.
double Check(const Task& task, const std::vector<double>& states, std::size_t n, std::size_t count,
             bool interpreter, const std::string& what) {
  std::vector<std::vector<double>> values;
  std::vector<std::string> names;
  for (const Impl& impl : task.impls) {
    std::vector<double> v(count);
    if (impl.batch) {
      impl.batch(states.data(), n, count, v.data());
    } else {
      for (std::size_t j = 0; j < count; ++j) v[j] = impl.single(states.data() + j * n * kDim, n);
    }
    values.push_back(std::move(v));
    names.push_back(impl.name);
  }
  if (interpreter) {
    std::vector<double> v(count);
    for (std::size_t j = 0; j < count; ++j) {
      v[j] = Interpreter(task.model, states.data() + j * n * kDim, n).Robustness(task.root);
    }
    values.push_back(std::move(v));
    names.push_back("interpreter");
  }
  double worst = 0;
  for (std::size_t j = 0; j < count; ++j) {
    const double reference = values[0][j];
    for (std::size_t k = 1; k < values.size(); ++k) {
      if (!Agree(reference, values[k][j])) {
        char buf[256];
        std::snprintf(buf, sizeof buf, "%s %s, trajectory %zu: kernel %.17g but %s %.17g",
                      task.name.c_str(), what.c_str(), j, reference, names[k].c_str(),
                      values[k][j]);
        Fail(buf);
      }
      worst = std::max(worst, RelDiff(reference, values[k][j]));
    }
  }
  return worst;
}

// The startup check: the benchmark trajectories at every N, plus short trajectories (N = 1 to
// 40) with and without a NaN state, so that the hand loops' semantics are checked on the
// edges too. The interpreter takes part at N = 200 (all 64 trajectories) and N = 500 (the
// first `interpreter_at_500`: it needs about a second per task2 trajectory there); beyond,
// its O(N^2) memo does not fit in memory.
void CheckAll(std::size_t interpreter_at_500) {
  for (const Task& task : Tasks()) {
    for (std::size_t n : kLengths) {
      const auto& states = Trajectories(n);
      double worst = Check(task, states, n, kTrajectories, n <= 200, LengthLabel("", n));
      std::string with = std::to_string(task.impls.size()) + " implementations";
      if (n <= 200) with += " and the interpreter";
      if (n > 200 && n <= kInterpreterMaxN) {
        worst =
            std::max(worst, Check(task, states, n, interpreter_at_500, true, LengthLabel("", n)));
        with += " (and the interpreter on the first " + std::to_string(interpreter_at_500) + ")";
      }
      std::fprintf(stderr, "check %s N=%zu x %zu: %s agree, max rel diff %.3g\n", task.name.c_str(),
                   n, kTrajectories, with.c_str(), worst);
    }
    std::mt19937_64 rng(7);
    for (std::size_t n = 1; n <= 40; ++n) {
      std::vector<double> states = ArmTrajectories(n, 16, 100 + n);
      Check(task, states, n, 16, true, LengthLabel("short ", n));
      for (std::size_t j = 0; j < 16; j += 3) {
        states[(j * n + rng() % n) * kDim + 6 + rng() % 2] = std::nan("");
      }
      Check(task, states, n, 16, true, LengthLabel("short ", n, " with NaN"));
    }
  }
  std::fprintf(stderr, "check: short trajectories N = 1..40 (with and without NaN) agree\n");
}

// Per-trajectory, per-step and per-step-per-node times, elapsed CPU time / (iterations *
// units), in seconds (the console shows them with SI prefixes: 1.5us, 7.8ns, 977ps).
void SetCounters(benchmark::State& state, std::size_t trajectories, std::size_t n, int nodes) {
  using benchmark::Counter;
  const auto flags =
      static_cast<Counter::Flags>(Counter::kIsIterationInvariantRate | Counter::kInvert);
  const double steps = static_cast<double>(trajectories) * static_cast<double>(n);
  state.counters["per_traj"] = Counter(static_cast<double>(trajectories), flags);
  state.counters["per_step"] = Counter(steps, flags);
  state.counters["per_step_node"] = Counter(steps * nodes, flags);
}

// A benchmark of `fn` on the 64 trajectories of length n in one batch call.
void RegisterBatch(const std::string& name, BatchFn fn, std::size_t n, int nodes) {
  benchmark::RegisterBenchmark(name.c_str(), [fn, n, nodes](benchmark::State& state) {
    const auto& states = Trajectories(n);
    std::vector<double> out(kTrajectories);
    for (auto _ : state) {
      fn(states.data(), n, kTrajectories, out.data());
      benchmark::DoNotOptimize(out.data());
      benchmark::ClobberMemory();
    }
    SetCounters(state, kTrajectories, n, nodes);
  });
}

void RegisterAll() {
  for (const Task& task : Tasks()) {
    for (std::size_t n : kLengths) {
      for (const Impl& impl : task.impls) {
        const std::string name = BenchName(task.name, impl.name, n);
        if (impl.single) {
          // The 64 trajectories one call each.
          benchmark::RegisterBenchmark(name.c_str(),
                                       [&task, n, fn = impl.single](benchmark::State& state) {
                                         const auto& states = Trajectories(n);
                                         for (auto _ : state) {
                                           for (std::size_t j = 0; j < kTrajectories; ++j) {
                                             double r = fn(states.data() + j * n * kDim, n);
                                             benchmark::DoNotOptimize(r);
                                           }
                                         }
                                         SetCounters(state, kTrajectories, n, task.nodes());
                                       });
        } else {
          RegisterBatch(name, impl.batch, n, task.nodes());
        }
      }
      if (n <= kInterpreterMaxN) {
        // One trajectory per iteration (constructing the interpreter included), cycling
        // through the 64.
        benchmark::RegisterBenchmark(
            BenchName(task.name, "interpreter", n).c_str(), [&task, n](benchmark::State& state) {
              const auto& states = Trajectories(n);
              std::size_t j = 0;
              for (auto _ : state) {
                Interpreter interp(task.model, states.data() + j * n * kDim, n);
                double r = interp.Robustness(task.root);
                benchmark::DoNotOptimize(r);
                j = (j + 1) % kTrajectories;
              }
              SetCounters(state, 1, n, task.nodes());
            });
      }
    }
  }
  // The read floor: the batch sweep's reads of the same 64 trajectories and nothing else.
  for (std::size_t n : kLengths) {
    RegisterBatch(BenchName("rows", "read_floor", n), &ReadFloorBatch, n, 1);
  }
}

// Forwards everything to the default display reporter and, at the end, prints the figures
// as two markdown tables (the medians when there are repetitions): times per trajectory, the
// kernel's time per step and per step and node, and the ratios the goals talk about.
class SummaryReporter : public benchmark::BenchmarkReporter {
 public:
  explicit SummaryReporter(benchmark::BenchmarkReporter* inner) : inner_(inner) {}

  bool ReportContext(const Context& context) override { return inner_->ReportContext(context); }

  void ReportRuns(const std::vector<Run>& runs) override {
    inner_->ReportRuns(runs);
    for (const Run& run : runs) {
      if (run.error_occurred) continue;
      const bool median = run.run_type == Run::RT_Aggregate && run.aggregate_name == "median";
      if (run.run_type == Run::RT_Aggregate && !median) continue;
      const std::string name = run.run_name.function_name;
      if (!median && medians_.count(name)) continue;
      if (median) medians_.insert(name);
      Figures& f = figures_[name];
      f.traj_ns = 1e9 * run.counters.at("per_traj").value;
      f.step_ns = 1e9 * run.counters.at("per_step").value;
      f.step_node_ns = 1e9 * run.counters.at("per_step_node").value;
    }
  }

  void Finalize() override {
    inner_->Finalize();
    std::ostream& out = std::cout;
    out << "\nTimes (ns, CPU time; medians when repeated):\n\n"
           "| spec | N | kernel /traj | kernel /step | kernel /step/node | hand /traj "
           "| kernel / hand | interpreter /traj | interpreter / kernel |\n"
           "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    ForEach([&](const Task& task, std::size_t n) {
      const Figures k = Get(task, "kernel", n), h = Get(task, "hand", n),
                    in = Get(task, "interpreter", n);
      out << Row({task.name, std::to_string(n), Cell(k.traj_ns, "%.0f"), Cell(k.step_ns, "%.2f"),
                  Cell(k.step_node_ns, "%.3f"), Cell(h.traj_ns, "%.0f"),
                  Cell(Ratio(k.traj_ns, h.traj_ns), "%.2f"), Cell(in.traj_ns, "%.0f"),
                  Cell(Ratio(in.traj_ns, k.traj_ns), "%.0f")});
    });
    out << "\nSingle calls against batch calls (ns per trajectory; x = single / batch):\n\n"
           "| spec | N | kernel | kernel_batch | x | hand | hand_batch | x "
           "| kernel_batch / hand_batch | kernel_no_errno | kernel_batch_no_errno | x "
           "| kernel / kernel_batch_no_errno |\n"
           "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    ForEach([&](const Task& task, std::size_t n) {
      const Figures k = Get(task, "kernel", n), kb = Get(task, "kernel_batch", n),
                    h = Get(task, "hand", n), hb = Get(task, "hand_batch", n),
                    ke = Get(task, "kernel_no_errno", n),
                    kbe = Get(task, "kernel_batch_no_errno", n);
      out << Row({task.name, std::to_string(n), Cell(k.traj_ns, "%.0f"), Cell(kb.traj_ns, "%.0f"),
                  Cell(Ratio(k.traj_ns, kb.traj_ns), "%.2f"), Cell(h.traj_ns, "%.0f"),
                  Cell(hb.traj_ns, "%.0f"), Cell(Ratio(h.traj_ns, hb.traj_ns), "%.2f"),
                  Cell(Ratio(kb.traj_ns, hb.traj_ns), "%.2f"), Cell(ke.traj_ns, "%.0f"),
                  Cell(kbe.traj_ns, "%.0f"), Cell(Ratio(ke.traj_ns, kbe.traj_ns), "%.2f"),
                  Cell(Ratio(k.traj_ns, kbe.traj_ns), "%.2f")});
    });
    out << "\nThe batch kernels against the read floor (ns per trajectory; the floor only "
           "reads the rows, in the batch sweep's order; kernel / floor bounds what batching "
           "can buy):\n\n"
           "| N | read floor | task | kernel_batch | kernel_batch / floor | kernel / floor |\n"
           "|---:|---:|---|---:|---:|---:|\n";
    ForEach([&](const Task& task, std::size_t n) {
      const Figures floor = GetName(BenchName("rows", "read_floor", n)), k = Get(task, "kernel", n),
                    kb = Get(task, "kernel_batch", n);
      out << Row({std::to_string(n), Cell(floor.traj_ns, "%.0f"), task.name,
                  Cell(kb.traj_ns, "%.0f"), Cell(Ratio(kb.traj_ns, floor.traj_ns), "%.2f"),
                  Cell(Ratio(k.traj_ns, floor.traj_ns), "%.2f")});
    });
    out << "\nnodes (distinct nodes of the formula DAG under the root):";
    for (const Task& task : Tasks()) {
      out << " " << task.name << " " << task.nodes() << " = " << task.operators << " operators + "
          << task.atoms << " atoms;";
    }
    out << "\n";
  }

 private:
  struct Figures {
    double traj_ns = 0, step_ns = 0, step_node_ns = 0;
  };

  template <typename F>
  void ForEach(F f) const {
    for (const Task& task : Tasks()) {
      for (std::size_t n : kLengths) {
        if (Get(task, "kernel", n).traj_ns > 0) f(task, n);
      }
    }
  }
  Figures Get(const Task& task, const char* impl, std::size_t n) const {
    return GetName(BenchName(task.name, impl, n));
  }
  Figures GetName(const std::string& name) const {
    auto it = figures_.find(name);
    return it == figures_.end() ? Figures{} : it->second;
  }
  static double Ratio(double a, double b) { return a > 0 && b > 0 ? a / b : 0.0; }
  static std::string Cell(double v, const char* format) {
    if (v == 0) return "-";
    char buf[64];
    std::snprintf(buf, sizeof buf, format, v);
    return buf;
  }
  static std::string Row(const std::vector<std::string>& cells) {
    std::string row = "|";
    for (const std::string& c : cells) {
      row += ' ';
      row += c;
      row += " |";
    }
    row += '\n';
    return row;
  }

  benchmark::BenchmarkReporter* inner_;
  std::map<std::string, Figures> figures_;
  std::set<std::string> medians_;
};

}  // namespace
}  // namespace tltl::bench

int main(int argc, char** argv) {
  using namespace tltl::bench;
  // Own flags, taken out before Google Benchmark sees the rest:
  //   --no_summary   only Google Benchmark's output (e.g. with --benchmark_format=json)
  //   --full_check   the interpreter checks all 64 trajectories at N = 500 too (about a
  //                  minute more)
  bool summary = true;
  std::size_t interpreter_at_500 = 16;
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--no_summary") == 0) {
      summary = false;
    } else if (std::strcmp(argv[i], "--full_check") == 0) {
      interpreter_at_500 = kTrajectories;
    } else {
      argv[kept++] = argv[i];
    }
  }
  argc = kept;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  for (Task& task : Tasks()) LoadTask(task);
  CheckAll(interpreter_at_500);
  RegisterAll();
  if (summary) {
    SummaryReporter reporter(benchmark::CreateDefaultDisplayReporter());
    benchmark::RunSpecifiedBenchmarks(&reporter);
  } else {
    benchmark::RunSpecifiedBenchmarks();
  }
  benchmark::Shutdown();
  return 0;
}

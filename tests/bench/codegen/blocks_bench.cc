// Atoms over time (issue 16, item 2): the single-trajectory kernels of task 1, task 2 and the
// three-goal sequence with distance atoms (`kernel`) against the same sweep fed precomputed
// margins (`margins`: margins_*.tltl, whose state m[j] is atom j's scaled margin, so the
// kernel is the sweep without the atoms' arithmetic), at N = 500, 5000 and 50000, on 16 seeded
// arm-like trajectories per N (arm_trajectories.h), one call per iteration, cycling through
// them. Before anything is timed, main() checks that both give the same robustness (1e-12
// relative) on every trajectory and aborts if not. Only generated headers and this file, so it
// also builds by hand against another header (docs/benchmarks.md has the commands):
//   build/bench/tests/bench/codegen/tltl_blocks_bench --benchmark_repetitions=3
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "arm_trajectories.h"
#include "goal_sequence.hpp"
#include "margins_goals.hpp"
#include "margins_task1.hpp"
#include "margins_task2.hpp"
#include "task1.hpp"
#include "task2.hpp"

namespace {

using tltl::bench::kArmDim;

constexpr std::size_t kCount = 16;  // trajectories per N
constexpr std::size_t kLengths[] = {500, 5000, 50000};

using Single = double (*)(const double*, std::size_t);

// Atom j of a spec with distance atoms: dist(ee, (x, y)) < r (inside) or > r, over `scale`.
struct DistAtom {
  double x, y, r;
  bool inside;
  double scale;
};

struct Task {
  const char* name;
  std::size_t dim;  // the kernel's state_dim: the arm's 8 (q, dq, ee) or ee's 2
  Single kernel;
  Single margins;
  std::vector<DistAtom> atoms;
};

std::vector<Task> Tasks() {
  const auto& a1 = task1::atoms;
  const auto& a2 = task2::atoms;
  const auto& a3 = goal_sequence::atoms;
  return {
      {"task1",
       task1::state_dim,
       &task1::phi1,
       &margins_task1::phi1,
       {{0.6, 0.6, 0.2, true, a1[0].scale},
        {0.3, 0.95, 0.2, false, a1[1].scale},
        {0.95, 0.2, 0.2, false, a1[2].scale}}},
      {"task2",
       task2::state_dim,
       &task2::phi2,
       &margins_task2::phi2,
       {{0.9, 0.3, 0.2, true, a2[0].scale},
        {0.3, 0.9, 0.2, true, a2[1].scale},
        {-0.5, 0.7, 0.2, true, a2[2].scale},
        {0.6, 0.6, 0.15, false, a2[3].scale},
        {-0.1, 0.8, 0.15, false, a2[4].scale},
        {0.9, -0.35, 0.15, false, a2[5].scale}}},
      {"goal_sequence",
       goal_sequence::state_dim,
       &goal_sequence::goals,
       &margins_goals::goals,
       {{0.9, 0.3, 0.2, true, a3[0].scale},
        {0.3, 0.9, 0.2, true, a3[1].scale},
        {-0.5, 0.7, 0.2, true, a3[2].scale}}},
  };
}

// The arm trajectories of N rows in each task's layout, and each task's margins of them (one
// row of atoms per row).
struct Data {
  std::vector<std::vector<double>> states;   // by task
  std::vector<std::vector<double>> margins;  // by task
};

const Data& DataFor(std::size_t n) {
  static std::map<std::size_t, Data> cache;
  auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  Data d;
  const std::vector<double> arm = tltl::bench::ArmTrajectories(n, kCount, 16);
  for (const Task& t : Tasks()) {
    const std::size_t k = t.atoms.size();
    std::vector<double> states(n * kCount * t.dim), m(n * kCount * k);
    for (std::size_t row = 0; row < n * kCount; ++row) {
      const double* const s = arm.data() + row * kArmDim;
      for (std::size_t c = 0; c < t.dim; ++c) states[row * t.dim + c] = s[kArmDim - t.dim + c];
      for (std::size_t j = 0; j < k; ++j) {
        const DistAtom& a = t.atoms[j];
        const double dx = s[6] - a.x, dy = s[7] - a.y;
        const double dist = std::sqrt(std::fma(dy, dy, dx * dx));
        m[row * k + j] = (a.inside ? a.r - dist : dist - a.r) * (1 / a.scale);
      }
    }
    d.states.push_back(std::move(states));
    d.margins.push_back(std::move(m));
  }
  return cache.emplace(n, std::move(d)).first->second;
}

void BM_Kernel(benchmark::State& state, std::size_t task, bool margins) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const Task t = Tasks()[task];
  const Data& d = DataFor(n);
  const double* const base = margins ? d.margins[task].data() : d.states[task].data();
  const std::size_t dim = margins ? t.atoms.size() : t.dim;
  const Single f = margins ? t.margins : t.kernel;
  std::size_t j = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f(base + j * n * dim, n));
    j = (j + 1) % kCount;
  }
  state.counters["ns_per_step"] =
      benchmark::Counter(static_cast<double>(state.iterations() * n),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// Both forms of every task give the same value on every trajectory (1e-12 relative).
bool Check() {
  bool ok = true;
  const std::vector<Task> tasks = Tasks();
  for (std::size_t n : kLengths) {
    const Data& d = DataFor(n);
    for (std::size_t k = 0; k < tasks.size(); ++k) {
      const Task& t = tasks[k];
      for (std::size_t j = 0; j < kCount; ++j) {
        const double a = t.kernel(d.states[k].data() + j * n * t.dim, n);
        const double b = t.margins(d.margins[k].data() + j * n * t.atoms.size(), n);
        if (std::fabs(a - b) > 1e-12 * std::fmax(1.0, std::fabs(a))) {
          std::fprintf(stderr, "%s, N = %zu, trajectory %zu: kernel %.17g, margins %.17g\n", t.name,
                       n, j, a, b);
          ok = false;
        }
      }
    }
  }
  return ok;
}

void Register() {
  const std::vector<Task> tasks = Tasks();
  for (std::size_t k = 0; k < tasks.size(); ++k) {
    for (bool margins : {false, true}) {
      const std::string name = std::string(tasks[k].name) + (margins ? "/margins" : "/kernel");
      auto* b = benchmark::RegisterBenchmark(name.c_str(), BM_Kernel, k, margins);
      for (std::size_t n : kLengths) b->Arg(static_cast<std::int64_t>(n));
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (!Check()) return 1;
  Register();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

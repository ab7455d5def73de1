// Benchmarks of the kernels over time (docs/benchmarks.md, "Robustness over time") on the
// paper's arm tasks: NAME_signal and NAME_prefix against NAME per trajectory (goal: <= 1.5x),
// and NAME_monitor::push in ns per row for N = 100 .. 10^6 rows (goal: flat) against
// re-evaluating the prefix at each row, the O(N^2) way without a monitor.
// Build with the bench preset and run build/bench/tests/bench/codegen/tltl_over_time_bench.
#include <benchmark/benchmark.h>

#include <vector>

#include "arm_trajectories.h"
#include "task1.hpp"
#include "task2.hpp"

namespace {

using tltl::bench::ArmTrajectories;
using tltl::bench::kArmDim;

constexpr std::size_t kTrajectories = 16;

const std::vector<double>& States(std::size_t n) {
  static std::vector<double> by_n[2];
  std::vector<double>& s = by_n[n == 500 ? 0 : 1];
  if (s.empty()) s = ArmTrajectories(n, kTrajectories, 7);
  return s;
}

void PerTrajectory(benchmark::State& state) {
  state.counters["per_traj_us"] =
      benchmark::Counter(kTrajectories * 1e-6, benchmark::Counter::kIsIterationInvariantRate |
                                                   benchmark::Counter::kInvert);
}

template <typename Spec>
void Value(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const auto& s = States(n);
  for (auto _ : state) {
    for (std::size_t j = 0; j < kTrajectories; ++j) {
      double r = Spec::robustness(s.data() + j * n * kArmDim, n);
      benchmark::DoNotOptimize(r);
    }
  }
  PerTrajectory(state);
}

template <typename Spec, bool kPrefix>
void OverTime(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const auto& s = States(n);
  std::vector<double> out(n);
  for (auto _ : state) {
    for (std::size_t j = 0; j < kTrajectories; ++j) {
      if (kPrefix) {
        Spec::prefix(s.data() + j * n * kArmDim, n, out.data());
      } else {
        Spec::signal(s.data() + j * n * kArmDim, n, out.data());
      }
      benchmark::DoNotOptimize(out.data());
      benchmark::ClobberMemory();
    }
  }
  PerTrajectory(state);
}

// One monitor fed N rows of one long trajectory; reported per push.
template <typename Spec>
void MonitorPush(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  static std::vector<double> rows = ArmTrajectories(1000000, 1, 11);
  for (auto _ : state) {
    typename Spec::monitor m;
    for (std::size_t t = 0; t < n; ++t) {
      double r = m.push(rows.data() + t * kArmDim);
      benchmark::DoNotOptimize(r);
    }
  }
  state.counters["ns_per_push"] = benchmark::Counter(
      static_cast<double>(n) * 1e-9,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// Without a monitor: the whole-trajectory kernel on every prefix.
template <typename Spec>
void RecomputePrefix(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  static std::vector<double> rows = ArmTrajectories(10000, 1, 11);
  for (auto _ : state) {
    for (std::size_t t = 0; t < n; ++t) {
      double r = Spec::robustness(rows.data(), t + 1);
      benchmark::DoNotOptimize(r);
    }
  }
  state.counters["ns_per_push"] = benchmark::Counter(
      static_cast<double>(n) * 1e-9,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

BENCHMARK(Value<task1::phi1_spec>)->Name("task1/value")->Arg(500)->Arg(5000);
BENCHMARK(OverTime<task1::phi1_spec, false>)->Name("task1/signal")->Arg(500)->Arg(5000);
BENCHMARK(OverTime<task1::phi1_spec, true>)->Name("task1/prefix")->Arg(500)->Arg(5000);
BENCHMARK(Value<task2::phi2_spec>)->Name("task2/value")->Arg(500)->Arg(5000);
BENCHMARK(OverTime<task2::phi2_spec, false>)->Name("task2/signal")->Arg(500)->Arg(5000);
BENCHMARK(OverTime<task2::phi2_spec, true>)->Name("task2/prefix")->Arg(500)->Arg(5000);
BENCHMARK(MonitorPush<task1::phi1_spec>)
    ->Name("task1/monitor_push")
    ->Arg(100)
    ->Arg(10000)
    ->Arg(1000000);
BENCHMARK(MonitorPush<task2::phi2_spec>)
    ->Name("task2/monitor_push")
    ->Arg(100)
    ->Arg(10000)
    ->Arg(1000000);
BENCHMARK(RecomputePrefix<task1::phi1_spec>)->Name("task1/recompute_prefix")->Arg(100)->Arg(1000);
BENCHMARK(RecomputePrefix<task2::phi2_spec>)->Name("task2/recompute_prefix")->Arg(100)->Arg(1000);

}  // namespace

BENCHMARK_MAIN();

// Past-time operators (issue 13): the value kernel of five past formulas against the future
// formula of the same shape, at N = 500, 5000 and 50000 (the quadratic pair at 500 and 5000;
// one trajectory per call, work memory allocated once), and the online monitor's push per row.
//   build/bench/tests/bench/codegen/tltl_past_bench --benchmark_repetitions=3
#include <benchmark/benchmark.h>

#include <cstddef>
#include <random>
#include <vector>

#include "past.hpp"

namespace {

std::vector<double> Trajectory(std::size_t n) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> s(n * past::state_dim);
  for (double& v : s) v = u(rng);
  return s;
}

using Kernel = double (*)(const double*, std::size_t, double*);
using WorkSize = std::size_t (*)(std::size_t);

void BM_Value(benchmark::State& state, Kernel kernel, WorkSize work_size) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const std::vector<double> s = Trajectory(n);
  std::vector<double> work(work_size(n) + 1);
  for (auto _ : state) benchmark::DoNotOptimize(kernel(s.data(), n, work.data()));
  state.counters["ns_per_row"] =
      benchmark::Counter(static_cast<double>(state.iterations() * n),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

template <typename Monitor>
void BM_Monitor(benchmark::State& state) {
  constexpr std::size_t kRows = 5000;
  const std::vector<double> s = Trajectory(kRows);
  Monitor m;
  std::size_t t = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(m.push(s.data() + t * past::state_dim));
    if (++t == kRows) {
      t = 0;
      m.reset();
    }
  }
}

#define TLTL_PAST_BENCH(name)                                             \
  BENCHMARK_CAPTURE(BM_Value, name, &past::name, &past::name##_work_size) \
      ->Arg(500)                                                          \
      ->Arg(5000)                                                         \
      ->Arg(50000)

TLTL_PAST_BENCH(p_once);
TLTL_PAST_BENCH(f_eventually);
TLTL_PAST_BENCH(p_since);
TLTL_PAST_BENCH(f_until);
TLTL_PAST_BENCH(p_hist);
TLTL_PAST_BENCH(f_glob);
TLTL_PAST_BENCH(p_over);
TLTL_PAST_BENCH(f_over);
// O(N^2): the column evaluation of the mirror, and of the mirror's formula itself.
BENCHMARK_CAPTURE(BM_Value, p_mirror, &past::p_mirror, &past::p_mirror_work_size)
    ->Arg(500)
    ->Arg(5000);
BENCHMARK_CAPTURE(BM_Value, f_mirror, &past::f_mirror, &past::f_mirror_work_size)
    ->Arg(500)
    ->Arg(5000);
// O(N^2): a pre-pass and the column evaluation, and each alone; O(N^3): a pre-pass per column.
BENCHMARK_CAPTURE(BM_Value, p_pre, &past::p_pre, &past::p_pre_work_size)->Arg(500)->Arg(5000);
BENCHMARK_CAPTURE(BM_Value, p_pre_s, &past::p_pre_s, &past::p_pre_s_work_size)->Arg(500)->Arg(5000);
BENCHMARK_CAPTURE(BM_Value, f_pre_u, &past::f_pre_u, &past::f_pre_u_work_size)->Arg(500)->Arg(5000);
BENCHMARK_CAPTURE(BM_Value, p_pre_column, &past::p_pre_column, &past::p_pre_column_work_size)
    ->Arg(100)
    ->Arg(300);
BENCHMARK_TEMPLATE(BM_Monitor, past::p_once_monitor);
BENCHMARK_TEMPLATE(BM_Monitor, past::f_eventually_monitor);
BENCHMARK_TEMPLATE(BM_Monitor, past::p_since_monitor);
BENCHMARK_TEMPLATE(BM_Monitor, past::f_until_monitor);
BENCHMARK_TEMPLATE(BM_Monitor, past::p_hist_monitor);
BENCHMARK_TEMPLATE(BM_Monitor, past::f_glob_monitor);

}  // namespace

BENCHMARK_MAIN();

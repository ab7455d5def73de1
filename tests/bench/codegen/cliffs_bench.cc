// Formulas of infinite horizon where g++'s or clang++'s kernel was far behind the other's
// (issue 16, item 3): F G[0,10] p, G F[0,10] G[0,10] p, p U q and p T q at N = 5000, single and
// batch (64 trajectories of uniform [0, 1) states, time per trajectory). Build it with each
// compiler (docs/benchmarks.md has the commands and the figures):
//   build/bench/tests/bench/codegen/tltl_cliffs_bench --benchmark_repetitions=3
#include <benchmark/benchmark.h>

#include <cstddef>
#include <random>
#include <vector>

#include "cliffs.hpp"

namespace {

constexpr std::size_t kN = 5000;
constexpr std::size_t kCount = 64;

std::vector<double> Trajectories() {
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> s(kN * kCount * cliffs::state_dim);
  for (double& v : s) v = u(rng);
  return s;
}

using Single = double (*)(const double*, std::size_t, double*);
using Batch = void (*)(const double*, std::size_t, std::size_t, double*);
using WorkSize = std::size_t (*)(std::size_t);

void BM_Single(benchmark::State& state, Single single, WorkSize work_size) {
  const std::vector<double> s = Trajectories();
  std::vector<double> work(work_size(kN) + 1);
  std::size_t j = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(single(s.data() + j * kN * cliffs::state_dim, kN, work.data()));
    j = (j + 1) % kCount;
  }
}

void BM_Batch(benchmark::State& state, Batch batch) {
  const std::vector<double> s = Trajectories();
  std::vector<double> out(kCount);
  for (auto _ : state) {
    batch(s.data(), kN, kCount, out.data());
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["ns_per_trajectory"] =
      benchmark::Counter(static_cast<double>(state.iterations() * kCount),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

#define TLTL_CLIFFS_BENCH(name)                                                 \
  BENCHMARK_CAPTURE(BM_Single, name, &cliffs::name, &cliffs::name##_work_size); \
  BENCHMARK_CAPTURE(BM_Batch, name, &cliffs::name##_batch)

TLTL_CLIFFS_BENCH(fg);
TLTL_CLIFFS_BENCH(gfg);
TLTL_CLIFFS_BENCH(u);
TLTL_CLIFFS_BENCH(t);

}  // namespace

BENCHMARK_MAIN();

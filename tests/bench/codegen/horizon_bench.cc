// Bounded formulas at N = 5000 (issue 16): G[0,w] p and F[0,w] G[0,w] p for w = 10, 100 and
// 1000, single and batch (64 trajectories, time per trajectory). Their kernels evaluate only
// rows 0..min(N-1, H), H the horizon (w and 2w), so the time grows with w, not with N.
//   build/bench/tests/bench/codegen/tltl_horizon_bench --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include <cstddef>
#include <random>
#include <vector>

#include "horizon.hpp"

namespace {

constexpr std::size_t kN = 5000;
constexpr std::size_t kCount = 64;

std::vector<double> Trajectories() {
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> s(kN * kCount * horizon::state_dim);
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
    benchmark::DoNotOptimize(single(s.data() + j * kN * horizon::state_dim, kN, work.data()));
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

#define TLTL_HORIZON_BENCH(name)                                                  \
  BENCHMARK_CAPTURE(BM_Single, name, &horizon::name, &horizon::name##_work_size); \
  BENCHMARK_CAPTURE(BM_Batch, name, &horizon::name##_batch)

TLTL_HORIZON_BENCH(g10);
TLTL_HORIZON_BENCH(g100);
TLTL_HORIZON_BENCH(g1000);
TLTL_HORIZON_BENCH(fg10);
TLTL_HORIZON_BENCH(fg100);
TLTL_HORIZON_BENCH(fg1000);

}  // namespace

BENCHMARK_MAIN();

// Benchmarks of the runtime on the point-mass task (30 samples, horizon 500): rollouts per
// second for 1 and 2 threads, the REPS updates alone, and the share of a full training
// iteration spent in the update.
#include <chrono>
#include <vector>

#include <benchmark/benchmark.h>

#include "runtime/point_mass.h"
#include "runtime/reps_update.h"
#include "runtime/rollout_engine.h"

namespace tltl::rt {
namespace {

constexpr std::size_t kSamples = 30;
constexpr std::size_t kHorizon = 500;

PointMass Env() {
  PointMassConfig config;
  config.horizon = kHorizon;
  config.dt = 0.01;
  return PointMass(config);
}

LinearGaussianPolicy Policy() {
  return LinearGaussianPolicy::Create(kHorizon, 4, 2, Eigen::Vector2d(0, 0),
                                      Eigen::MatrixXd::Identity(2, 2))
      .value();
}

// Rollouts per second: one benchmark iteration runs the 30 rollouts of a training iteration.
void BM_PointMassRollouts(benchmark::State& state) {
  const PointMass env = Env();
  const LinearGaussianPolicy policy = Policy();
  const auto threads = static_cast<unsigned>(state.range(0));
  std::vector<Rollout> rollouts;
  std::uint64_t iteration = 0;
  for (auto _ : state) {
    const Status s = RunRollouts(env, policy, {1, iteration++, kSamples, threads}, &rollouts);
    if (!s.ok()) state.SkipWithError(s.message().c_str());
    benchmark::DoNotOptimize(rollouts.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(kSamples));
  state.counters["steps_per_second"] = benchmark::Counter(
      static_cast<double>(state.iterations() * kSamples * kHorizon), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PointMassRollouts)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

struct Batch {
  std::vector<Rollout> rollouts;
  std::vector<double> returns;
  RowMatrix returns_to_go;
};

Batch MakeBatch() {
  const PointMass env = Env();
  Batch batch;
  const RewardFn reward = PointMassTerminalReward(env.config().goal);
  (void)RunRollouts(env, Policy(), {1, 0, kSamples, 1}, &batch.rollouts);
  for (const Rollout& r : batch.rollouts) batch.returns.push_back(reward(r.trajectory));
  batch.returns_to_go = ReturnsToGo(batch.rollouts, batch.returns, true, kHorizon);
  return batch;
}

void BM_EpisodicRepsUpdate(benchmark::State& state) {
  const Batch batch = MakeBatch();
  LinearGaussianPolicy policy = Policy();
  for (auto _ : state) {
    auto stats = EpisodicRepsUpdate(batch.rollouts, batch.returns, RepsOptions{}, &policy);
    if (!stats.ok()) state.SkipWithError(stats.status().message().c_str());
    benchmark::DoNotOptimize(stats);
  }
}
BENCHMARK(BM_EpisodicRepsUpdate)->Unit(benchmark::kMillisecond);

void BM_StepRepsUpdate(benchmark::State& state) {
  const Batch batch = MakeBatch();
  LinearGaussianPolicy policy = Policy();
  for (auto _ : state) {
    auto stats = StepRepsUpdate(batch.rollouts, batch.returns_to_go, RepsOptions{}, &policy);
    if (!stats.ok()) state.SkipWithError(stats.status().message().c_str());
    benchmark::DoNotOptimize(stats);
  }
}
BENCHMARK(BM_StepRepsUpdate)->Unit(benchmark::kMillisecond);

// One full training iteration (rollouts with the terminal reward evaluated on the workers,
// returns, update); the counter update_share is the fraction of its time spent updating.
void BM_TrainingIteration(benchmark::State& state) {
  const PointMass env = Env();
  LinearGaussianPolicy policy = Policy();
  const auto threads = static_cast<unsigned>(state.range(0));
  const bool step = state.range(1) != 0;
  const RewardFn reward = PointMassTerminalReward(env.config().goal);
  std::vector<Rollout> rollouts;
  std::vector<double> terminal(kSamples), returns(kSamples);
  const SampleHook hook = [&](std::size_t i, const Rollout& r) {
    terminal[i] = reward(r.trajectory);
    return Status::Ok();
  };
  double update_seconds = 0.0, total_seconds = 0.0;
  std::uint64_t iteration = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    if (Status s = RunRollouts(env, policy, {1, iteration++, kSamples, threads}, &rollouts, hook);
        !s.ok()) {
      state.SkipWithError(s.message().c_str());
      break;
    }
    const auto update_start = std::chrono::steady_clock::now();
    const RowMatrix to_go = ReturnsToGo(rollouts, terminal, step, kHorizon);
    for (std::size_t i = 0; i < kSamples; ++i) returns[i] = to_go(static_cast<Eigen::Index>(i), 0);
    auto stats = step ? StepRepsUpdate(rollouts, to_go, RepsOptions{}, &policy)
                      : EpisodicRepsUpdate(rollouts, returns, RepsOptions{}, &policy);
    if (!stats.ok()) {
      state.SkipWithError(stats.status().message().c_str());
      break;
    }
    const auto end = std::chrono::steady_clock::now();
    update_seconds += std::chrono::duration<double>(end - update_start).count();
    total_seconds += std::chrono::duration<double>(end - start).count();
  }
  state.counters["update_share"] = total_seconds > 0 ? update_seconds / total_seconds : 0.0;
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(kSamples));
}
BENCHMARK(BM_TrainingIteration)
    ->ArgNames({"threads", "step"})
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({1, 1})
    ->Args({2, 1})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace tltl::rt

BENCHMARK_MAIN();

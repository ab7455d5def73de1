// Benchmarks of the gradient and smooth kernels (issue 6, docs/gradients.md) of the paper's arm
// tasks at N = 500: the exact kernel NAME, the exact gradient NAME_grad, the smooth value
// NAME_smooth and the smooth gradient NAME_smooth_grad (beta = 10), on 64 seeded arm-like
// trajectories, and the same for G[0, 999] (x < 0.5) at N = 5000 (wide_window.tltl: the van Herk
// window in every kernel kind); then a summary of the ratios (goal: a gradient under 4x its
// value kernel).
// Build with the bench preset and run build/bench/tests/bench/codegen/tltl_grad_bench.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "arm_trajectories.h"
#include "task1.hpp"
#include "task2.hpp"
#include "wide_window.hpp"

namespace {

using tltl::bench::ArmTrajectories;

constexpr std::size_t kDim = 8;  // q[3], dq[3], ee[2]
constexpr std::size_t kTrajectories = 64;
constexpr std::size_t kN = 500;
constexpr double kBeta = 10;

const std::vector<double>& States() {
  static const std::vector<double> states = ArmTrajectories(kN, kTrajectories, kN);
  return states;
}

template <typename Spec>
void Value(benchmark::State& state) {
  const auto& s = States();
  for (auto _ : state) {
    for (std::size_t j = 0; j < kTrajectories; ++j) {
      double r = Spec::robustness(s.data() + j * kN * kDim, kN);
      benchmark::DoNotOptimize(r);
    }
  }
  state.counters["per_traj_ns"] = benchmark::Counter(
      kTrajectories, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

template <typename Spec>
void Grad(benchmark::State& state) {
  const auto& s = States();
  std::vector<double> work(Spec::grad_work_size(kN)), grad(kN * kDim);
  for (auto _ : state) {
    for (std::size_t j = 0; j < kTrajectories; ++j) {
      double r = Spec::grad(s.data() + j * kN * kDim, kN, grad.data(), work.data());
      benchmark::DoNotOptimize(r);
      benchmark::DoNotOptimize(grad.data());
    }
  }
  state.counters["per_traj_ns"] = benchmark::Counter(
      kTrajectories, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

template <typename Spec>
void Smooth(benchmark::State& state) {
  const auto& s = States();
  for (auto _ : state) {
    for (std::size_t j = 0; j < kTrajectories; ++j) {
      double r = Spec::smooth(s.data() + j * kN * kDim, kN, kBeta);
      benchmark::DoNotOptimize(r);
    }
  }
  state.counters["per_traj_ns"] = benchmark::Counter(
      kTrajectories, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

template <typename Spec>
void SmoothGrad(benchmark::State& state) {
  const auto& s = States();
  std::vector<double> work(Spec::grad_work_size(kN)), grad(kN * kDim);
  for (auto _ : state) {
    for (std::size_t j = 0; j < kTrajectories; ++j) {
      double r = Spec::smooth_grad(s.data() + j * kN * kDim, kN, kBeta, grad.data(), work.data());
      benchmark::DoNotOptimize(r);
      benchmark::DoNotOptimize(grad.data());
    }
  }
  state.counters["per_traj_ns"] = benchmark::Counter(
      kTrajectories, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// G[0, 999] on 8 random walks of N = 5000 in [0, 1].
constexpr std::size_t kWideN = 5000, kWideCount = 8;

const std::vector<double>& WideStates() {
  static const std::vector<double> states = [] {
    std::vector<double> out(kWideN * kWideCount);
    std::mt19937_64 rng(99);
    std::normal_distribution<double> step(0.0, 0.02);
    for (std::size_t j = 0; j < kWideCount; ++j) {
      double x = 0.3;
      for (std::size_t i = 0; i < kWideN; ++i) {
        x = std::clamp(x + step(rng), 0.0, 1.0);
        out[j * kWideN + i] = x;
      }
    }
    return out;
  }();
  return states;
}

void WideValue(benchmark::State& state) {
  const auto& s = WideStates();
  for (auto _ : state) {
    for (std::size_t j = 0; j < kWideCount; ++j) {
      double r = wide::g999(s.data() + j * kWideN, kWideN);
      benchmark::DoNotOptimize(r);
    }
  }
  state.counters["per_traj_ns"] = benchmark::Counter(
      kWideCount, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void WideGrad(benchmark::State& state) {
  const auto& s = WideStates();
  std::vector<double> work(wide::g999_grad_work_size(kWideN)), grad(kWideN);
  for (auto _ : state) {
    for (std::size_t j = 0; j < kWideCount; ++j) {
      double r = wide::g999_grad(s.data() + j * kWideN, kWideN, grad.data(), work.data());
      benchmark::DoNotOptimize(r);
      benchmark::DoNotOptimize(grad.data());
    }
  }
  state.counters["per_traj_ns"] = benchmark::Counter(
      kWideCount, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// Collects the per-trajectory times (medians when repeated) and prints the ratios at the end.
class Summary : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      if (run.error_occurred) continue;
      const bool median = run.run_type == Run::RT_Aggregate && run.aggregate_name == "median";
      if (run.run_type == Run::RT_Aggregate && !median) continue;
      const std::string name = run.run_name.function_name;
      if (!median && medians_.count(name)) continue;
      if (median) medians_[name] = true;
      ns_[name] = 1e9 * run.counters.at("per_traj_ns").value;
    }
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    std::printf(
        "\n| task | value | grad | grad/value | smooth | smooth/value | smooth_grad | "
        "smooth_grad/smooth | smooth_grad/value |\n"
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
    for (const char* task : {"task1", "task2"}) {
      const std::string t = task;
      const double v = ns_[t + "/value/500"], g = ns_[t + "/grad/500"];
      const double sm = ns_[t + "/smooth/500"], sg = ns_[t + "/smooth_grad/500"];
      std::printf(
          "| %s N=500 | %.0f ns | %.0f ns | %.2fx | %.0f ns | %.2fx | %.0f ns | %.2fx | %.2fx |\n",
          task, v, g, g / v, sm, sm / v, sg, sg / sm, sg / v);
    }
    const double wv = ns_["wide/value/5000"], wg = ns_["wide/grad/5000"];
    std::printf("\n| G[0, 999] N=5000 | value %.0f ns | grad %.0f ns | grad/value %.2fx |\n", wv,
                wg, wg / wv);
  }

 private:
  std::map<std::string, double> ns_;
  std::map<std::string, bool> medians_;
};

}  // namespace

BENCHMARK(Value<task1::phi1_spec>)->Name("task1/value/500");
BENCHMARK(Grad<task1::phi1_spec>)->Name("task1/grad/500");
BENCHMARK(Smooth<task1::phi1_spec>)->Name("task1/smooth/500");
BENCHMARK(SmoothGrad<task1::phi1_spec>)->Name("task1/smooth_grad/500");
BENCHMARK(Value<task2::phi2_spec>)->Name("task2/value/500");
BENCHMARK(Grad<task2::phi2_spec>)->Name("task2/grad/500");
BENCHMARK(Smooth<task2::phi2_spec>)->Name("task2/smooth/500");
BENCHMARK(SmoothGrad<task2::phi2_spec>)->Name("task2/smooth_grad/500");
BENCHMARK(WideValue)->Name("wide/value/5000");
BENCHMARK(WideGrad)->Name("wide/grad/5000");

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  Summary summary;
  benchmark::RunSpecifiedBenchmarks(&summary);
  benchmark::Shutdown();
  return 0;
}

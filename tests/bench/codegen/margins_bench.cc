// The single kernel against the same sweep on precomputed margins (issue 16, item 2's goal):
// task 1, task 2 (examples/arm2d) and the three-goal sequence with distance atoms
// (tests/codegen/goal_sequence.tltl, formula `goals`) at N = 500, 5000 and 50000, on the seeded
// arm-like trajectories of the code generator benchmark. The "margins" kernels are the same
// formulas over a state m[k] that holds atom k's scaled robustness at each step
// (margins/*.tltl, normalization off), computed before timing; so they run the same min/max
// sweep without the atoms' square roots and subtractions. Also the batch kernels (64
// trajectories per call) against single calls. Every benchmark reports per_traj (time per
// trajectory). Before timing, main() checks that the kernel and its margins twin agree
// (1e-12 relative) on every trajectory, single and batch.
//   build/bench/tests/bench/codegen/tltl_margins_bench --benchmark_repetitions=3
//       --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true
// (one command line: a backslash at the end of a // comment would continue the comment).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <utility>
#include <vector>

#include "arm_trajectories.h"
#include "goal_sequence.hpp"
#include "goals_margins.hpp"
#include "task1.hpp"
#include "task1_margins.hpp"
#include "task2.hpp"
#include "task2_margins.hpp"

namespace tltl::bench {
namespace {

constexpr std::size_t kCount = 64;  // trajectories per N (8 batch sweeps)
constexpr std::size_t kNs[] = {500, 5000, 50000};

// One distance atom: sign * (dist(ee, center) - radius) / scale (`<` has sign -1).
struct DistAtom {
  double cx, cy, radius, sign, scale;
};

using Single = double (*)(const double*, std::size_t);
using Batch = void (*)(const double*, std::size_t, std::size_t, double*);

struct Spec {
  const char* name;
  std::size_t dim;  // state doubles per row of the kernel (8 for the arm tasks, 2 for goals)
  std::vector<DistAtom> atoms;
  Single kernel, margins;
  Batch kernel_batch, margins_batch;
};

std::vector<Spec> Specs() {
  namespace c1 = ::task1::constants;
  namespace c2 = ::task2::constants;
  namespace cg = ::goal_sequence::constants;
  const auto& a1 = ::task1::atoms;
  const auto& a2 = ::task2::atoms;
  const auto& ag = ::goal_sequence::atoms;
  return {
      {"task1",
       kArmDim,
       {{c1::goal[0], c1::goal[1], c1::goal_r, -1, a1[0].scale},
        {c1::o1[0], c1::o1[1], c1::r1, 1, a1[1].scale},
        {c1::o2[0], c1::o2[1], c1::r2, 1, a1[2].scale}},
       &::task1::phi1,
       &::task1_margins::phi1,
       &::task1::phi1_batch,
       &::task1_margins::phi1_batch},
      {"task2",
       kArmDim,
       {{c2::g_r[0], c2::g_r[1], c2::goal_radius, -1, a2[0].scale},
        {c2::g_g[0], c2::g_g[1], c2::goal_radius, -1, a2[1].scale},
        {c2::g_b[0], c2::g_b[1], c2::goal_radius, -1, a2[2].scale},
        {c2::o1[0], c2::o1[1], c2::obstacle_radius, 1, a2[3].scale},
        {c2::o2[0], c2::o2[1], c2::obstacle_radius, 1, a2[4].scale},
        {c2::o3[0], c2::o3[1], c2::obstacle_radius, 1, a2[5].scale}},
       &::task2::phi2,
       &::task2_margins::phi2,
       &::task2::phi2_batch,
       &::task2_margins::phi2_batch},
      {"goals",
       2,
       {{cg::a[0], cg::a[1], cg::r, -1, ag[0].scale},
        {cg::b[0], cg::b[1], cg::r, -1, ag[1].scale},
        {cg::c[0], cg::c[1], cg::r, -1, ag[2].scale}},
       &::goal_sequence::goals,
       &::goals_margins::goals,
       &::goal_sequence::goals_batch,
       &::goals_margins::goals_batch},
  };
}

struct Data {
  std::vector<double> states;   // kCount trajectories of n rows of spec.dim
  std::vector<double> margins;  // kCount trajectories of n rows of spec.atoms.size()
};

// The arm trajectories in the spec's layout (goals: ee only), and their margins.
const Data& Get(const Spec& spec, std::size_t n) {
  static std::map<std::pair<const char*, std::size_t>, Data> cache;
  auto it = cache.find({spec.name, n});
  if (it != cache.end()) return it->second;
  const std::vector<double> arm = ArmTrajectories(n, kCount, 16);
  Data d;
  const std::size_t k = spec.atoms.size();
  d.states.resize(n * kCount * spec.dim);
  d.margins.resize(n * kCount * k);
  for (std::size_t r = 0; r < n * kCount; ++r) {
    const double* row = arm.data() + r * kArmDim;
    for (std::size_t c = 0; c < spec.dim; ++c)
      d.states[r * spec.dim + c] = row[kArmDim - spec.dim + c];
    const double x = row[6], y = row[7];  // ee
    for (std::size_t a = 0; a < k; ++a) {
      const DistAtom& t = spec.atoms[a];
      const double dist = std::sqrt((x - t.cx) * (x - t.cx) + (y - t.cy) * (y - t.cy));
      d.margins[r * k + a] = t.sign * (dist - t.radius) / t.scale;
    }
  }
  return cache.emplace(std::make_pair(spec.name, n), std::move(d)).first->second;
}

bool Close(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return std::fabs(a - b) <= 1e-12 * std::fmax(1.0, std::fabs(b));
}

// The kernel and its margins twin agree, single and batch, on every trajectory.
void Check() {
  for (const Spec& spec : Specs()) {
    for (std::size_t n : kNs) {
      const Data& d = Get(spec, n);
      const std::size_t k = spec.atoms.size();
      std::vector<double> kb(kCount), mb(kCount);
      spec.kernel_batch(d.states.data(), n, kCount, kb.data());
      spec.margins_batch(d.margins.data(), n, kCount, mb.data());
      for (std::size_t j = 0; j < kCount; ++j) {
        const double a = spec.kernel(d.states.data() + j * n * spec.dim, n);
        const double b = spec.margins(d.margins.data() + j * n * k, n);
        if (!Close(a, b) || !Close(kb[j], a) || !Close(mb[j], b)) {
          std::fprintf(stderr,
                       "%s, n = %zu, trajectory %zu: kernel %.17g, margins %.17g, "
                       "batch %.17g / %.17g\n",
                       spec.name, n, j, a, b, kb[j], mb[j]);
          std::exit(1);
        }
      }
    }
  }
}

void PerTraj(benchmark::State& state) {
  state.counters["per_traj"] =
      benchmark::Counter(static_cast<double>(state.iterations() * kCount),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_Single(benchmark::State& state, Spec spec, bool margins) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const Data& d = Get(spec, n);
  const std::size_t stride = n * (margins ? spec.atoms.size() : spec.dim);
  const double* s = margins ? d.margins.data() : d.states.data();
  const Single f = margins ? spec.margins : spec.kernel;
  for (auto _ : state) {
    for (std::size_t j = 0; j < kCount; ++j) benchmark::DoNotOptimize(f(s + j * stride, n));
  }
  PerTraj(state);
}

void BM_Batch(benchmark::State& state, Spec spec, bool margins) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const Data& d = Get(spec, n);
  const double* s = margins ? d.margins.data() : d.states.data();
  const Batch f = margins ? spec.margins_batch : spec.kernel_batch;
  std::vector<double> out(kCount);
  for (auto _ : state) {
    f(s, n, kCount, out.data());
    benchmark::DoNotOptimize(out.data());
  }
  PerTraj(state);
}

}  // namespace
}  // namespace tltl::bench

int main(int argc, char** argv) {
  using namespace tltl::bench;
  Check();
  for (const Spec& spec : Specs()) {
    const std::string name = spec.name;
    for (int margins = 0; margins < 2; ++margins) {
      const std::string what = margins ? "/margins" : "/kernel";
      auto* s = benchmark::RegisterBenchmark((name + what).c_str(), BM_Single, spec, margins != 0);
      auto* b = benchmark::RegisterBenchmark((name + what + "_batch").c_str(), BM_Batch, spec,
                                             margins != 0);
      for (std::size_t n : kNs) {
        s->Arg(static_cast<long>(n))->Unit(benchmark::kMicrosecond);
        b->Arg(static_cast<long>(n))->Unit(benchmark::kMicrosecond);
      }
    }
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

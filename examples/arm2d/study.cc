// tltl_arm2d_study: the reward comparison of the paper's 2-D arm experiments (Fig. 3). For
// tasks 1 and 2 it trains the arm with
//   - episodic REPS on the TLTL robustness, the discrete and the continuous reward,
//   - step-based REPS on the discrete and the continuous reward,
// on several seeds, after a grid search over the continuous rewards' coefficients, and scores
// every run by the TLTL robustness of its sampled trajectories. It writes one CSV log per run,
// the learning curves (mean and spread over seeds), the end-effector paths of the learned
// policies, a results table, and gnuplot scripts; it runs gnuplot when it is installed.
//
//   tltl_arm2d_study --out DIR [--quick] [--jobs N] [--seeds N] [--samples N]
//                    [--noise-knots N] [--covariance-floor F] [--gain G]
//                    [--task 1|2 [--grid POINTS]] [--gnuplot PATH|none]
//
// The exploration flags apply to every method alike; --task runs one task only, and --grid
// replaces its grid of continuous-reward coefficients (e.g. to re-run selected points).
//
// --quick runs a few iterations (the CI smoke test) and checks that the outputs exist and that
// TLTL training improved the robustness on both tasks (exit status 1 otherwise).
#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <mutex>
#include <optional>
#include <span>
#include <sstream>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "examples/arm2d/arm2d.h"
#include "examples/arm2d/exploration.h"
#include "examples/arm2d/rewards.h"
#include "examples/cli.h"
#include "examples/paths.h"
#include "runtime/output_file.h"
#include "runtime/policy_run.h"
#include "runtime/trainer.h"
#include "runtime/training_log.h"
#include "task1.hpp"

namespace {

namespace fs = std::filesystem;
using tltl::examples::Arm2dTask;
using tltl::examples::Coefficients;
using tltl::examples::RewardKind;
using tltl::rt::RepsVariant;

// ---------------------------------------------------------------------------------------
// Methods. A method is a learner plus the reward it maximises; every method is scored by the
// TLTL robustness. To add a learner (e.g. a gradient-based one): add it to `Learner`, give it
// a case in RunLearner() (which must return a TrainedRun) and append its methods to
// kMethods. The study, the table, the curves and the path plots pick it up from there.
// ---------------------------------------------------------------------------------------

enum class Learner {
  kEpisodicReps,
  kStepReps,
  // kGradient,  // the next learner goes here (see RunLearner)
};

struct Method {
  std::string_view id;     // file names: task1_<id>_seed1.csv
  std::string_view label;  // table and plot legend
  Learner learner;
  RewardKind reward;
};

constexpr Method kMethods[] = {
    {"tltl_episodic", "TLTL, episodic REPS", Learner::kEpisodicReps, RewardKind::kTltl},
    {"discrete_episodic", "discrete, episodic REPS", Learner::kEpisodicReps, RewardKind::kDiscrete},
    {"continuous_episodic", "continuous, episodic REPS", Learner::kEpisodicReps,
     RewardKind::kContinuous},
    {"discrete_step", "discrete, step-based REPS", Learner::kStepReps, RewardKind::kDiscrete},
    {"continuous_step", "continuous, step-based REPS", Learner::kStepReps, RewardKind::kContinuous},
    // Beyond the paper: the TLTL robustness of every prefix as step rewards (issue 12).
    {"tltl_dense_step", "TLTL dense, step-based REPS", Learner::kStepReps, RewardKind::kTltlDense},
};
constexpr std::size_t kNumMethods = std::size(kMethods);

// What one run of a learner produced.
struct TrainedRun {
  bool ok = false;
  std::string error;
  // Per iteration: the mean TLTL robustness and the satisfied fraction of its samples.
  std::vector<double> robustness;
  std::vector<double> satisfied;
  // The learned mean policy, evaluated on kEvalRuns noisy rollouts.
  double eval_robustness = 0.0;
  std::size_t eval_satisfied = 0;
  // End-effector path (x, y) of the first evaluation rollout, and its last joint angles.
  std::vector<std::array<double, 2>> path;
  std::array<double, 3> final_q = {0, 0, 0};
  double seconds = 0.0;
};

constexpr std::size_t kEvalRuns = 10;
// Where q and ee are in the arm's state (the layout of task1.tltl and task2.tltl).
constexpr std::size_t kQ = *tltl::examples::FieldOffset(task1::fields, "q");
constexpr std::size_t kEe = *tltl::examples::FieldOffset(task1::fields, "ee");

struct RunSpec {
  int task = 1;
  const Method* method = nullptr;
  Coefficients coefficients;
  std::uint64_t seed = 1;
  std::size_t iterations = 0;
  std::size_t samples = 30;
  tltl::examples::Exploration exploration;
  fs::path csv;
};

// Scores the mean of `policy` (the command noise stays on) on kEvalRuns episodes.
tltl::rt::Status EvaluateMeanPolicy(const Arm2dTask& env,
                                    const tltl::rt::LinearGaussianPolicy& policy,
                                    const tltl::rt::RewardFn& robustness, std::uint64_t seed,
                                    TrainedRun* run) {
  tltl::rt::PolicyRunOptions options;
  options.episodes = kEvalRuns;
  options.seed = seed;
  const auto runs = tltl::rt::RunPolicy(env, policy, robustness, options);
  if (!runs.ok()) return runs.status();
  run->eval_robustness = runs->mean_robustness;
  run->eval_satisfied = runs->satisfied;
  const tltl::rt::Trajectory& first = runs->trajectories[0];
  for (std::size_t t = 0; t < first.num_states(); ++t) {
    const auto state = first.state(t);
    run->path.push_back({state[kEe], state[kEe + 1]});
  }
  const auto last = first.state(first.num_states() - 1);
  run->final_q = {last[kQ], last[kQ + 1], last[kQ + 2]};
  return tltl::rt::Status::Ok();
}

TrainedRun RunReps(const RunSpec& spec, RepsVariant variant) {
  TrainedRun run;
  const Arm2dTask env(spec.task, spec.method->reward, spec.coefficients);
  // As tltl_arm2d_train: k_t = 0, Sigma_t = 0.16 I, the same exploration for every method.
  auto policy = tltl::examples::ArmPolicy(env.horizon(), env.state_dim(), spec.exploration);
  if (!policy.ok()) {
    run.error = policy.status().message();
    return run;
  }
  const int task = spec.task;
  tltl::rt::Objective objective;
  objective.robustness = [task](const tltl::rt::Trajectory& t) {
    return tltl::examples::TaskRobustness(task, t);
  };
  if (spec.method->reward == RewardKind::kTltl) {
    objective.reward = objective.robustness;
  } else if (spec.method->reward == RewardKind::kTltlDense) {
    objective.step_reward = [task](const tltl::rt::Trajectory& t, std::span<double> rewards) {
      tltl::examples::TaskPrefixRewards(task, t, rewards);
    };
    objective.use_step_rewards = true;
  } else {
    objective.use_step_rewards = true;  // episodic REPS: the sum; step-based: returns-to-go
  }
  tltl::rt::TrainerOptions options;
  options.iterations = spec.iterations;
  options.num_samples = spec.samples;
  options.seed = spec.seed;
  options.num_threads = 1;  // the study runs several runs at once instead
  options.variant = variant;
  options.reps.covariance_floor = spec.exploration.covariance_floor;
  options.progress.mode = tltl::rt::ProgressMode::kOff;
  auto csv = tltl::rt::OutputFile::Open(spec.csv.string());
  if (!csv.ok()) {
    run.error = csv.status().message();
    return run;
  }
  options.csv = &csv->stream();
  const auto start = std::chrono::steady_clock::now();
  tltl::rt::TrainResult result = tltl::rt::Train(env, std::move(*policy), objective, options);
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (auto s = csv->Commit(); !s.ok()) {
    run.error = s.message();
    return run;
  }
  if (!result.status.ok()) {
    run.error = result.status.message();
    return run;
  }
  for (const auto& it : result.history) {
    run.robustness.push_back(it.mean_robustness.value_or(0));
    run.satisfied.push_back(it.satisfied_fraction.value_or(0));
  }
  if (auto s = EvaluateMeanPolicy(env, result.policy, objective.robustness, spec.seed, &run);
      !s.ok()) {
    run.error = s.message();
    return run;
  }
  run.ok = true;
  return run;
}

// The one place that dispatches on the learner.
TrainedRun RunLearner(const RunSpec& spec) {
  switch (spec.method->learner) {
    case Learner::kEpisodicReps:
      return RunReps(spec, RepsVariant::kEpisodic);
    case Learner::kStepReps:
      return RunReps(spec, RepsVariant::kStepBased);
  }
  TrainedRun run;
  run.error = "unknown learner";
  return run;
}

// ---------------------------------------------------------------------------------------
// The study plan.
// ---------------------------------------------------------------------------------------

struct TaskPlan {
  int task = 1;
  std::size_t iterations = 200;
  std::vector<Coefficients> grid;
};

// c1 is fixed to 1: REPS depends on the returns only through (R - max R) / (max R - min R)
// (docs/runtime.md), so scaling every coefficient by the same factor changes nothing; only
// the ratios c2/c1, c3/c1 matter.
std::vector<TaskPlan> MakePlan(bool quick) {
  TaskPlan t1{1, quick ? 15u : 200u, {}};
  TaskPlan t2{2, quick ? 5u : 500u, {}};
  if (quick) {
    t1.grid = {{1, 0, 0}, {1, 0.2, 0}};
    t2.grid = {{1, 0, 0}, {1, 0.1, 0.1}};
  } else {
    for (double c2 : {0.0, 0.02, 0.05, 0.1, 0.2, 0.35, 0.5, 0.75, 1.0}) {
      t1.grid.push_back({1, c2, 0});
    }
    for (double c2 : {0.0, 0.05, 0.1, 0.2, 0.4}) {
      for (double c3 : {0.0, 0.05, 0.1, 0.2, 0.4}) t2.grid.push_back({1, c2, c3});
    }
  }
  return {t1, t2};
}

// The grid search's seeds: disjoint from the evaluation seeds 1..N, so the reported runs are
// not the ones the coefficients were selected on.
// (--quick uses the first only.)
constexpr std::uint64_t kTuningSeeds[] = {1000, 1001};

std::string CoefficientsText(int task, const Coefficients& c) {
  return task == 1 ? fmt::format("c1={:g} c2={:g}", c.c1, c.c2)
                   : fmt::format("c1={:g} c2={:g} c3={:g}", c.c1, c.c2, c.c3);
}

std::string CoefficientsId(int task, const Coefficients& c) {
  return task == 1 ? fmt::format("c2_{:g}", c.c2) : fmt::format("c2_{:g}_c3_{:g}", c.c2, c.c3);
}

// The grid search's score of a run: mean TLTL robustness over the last 10% of iterations.
double TailScore(const TrainedRun& run) {
  const std::size_t n = run.robustness.size();
  const std::size_t tail = std::max<std::size_t>(1, n / 10);
  double sum = 0;
  for (std::size_t i = n - tail; i < n; ++i) sum += run.robustness[i];
  return sum / static_cast<double>(tail);
}

// Runs `specs` on `jobs` threads, printing a progress line per finished run.
std::vector<TrainedRun> RunAll(const std::vector<RunSpec>& specs, unsigned jobs,
                               std::string_view phase,
                               std::chrono::steady_clock::time_point study_start) {
  std::vector<TrainedRun> runs(specs.size());
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  std::mutex print;
  auto worker = [&] {
    for (std::size_t i = next++; i < specs.size(); i = next++) {
      const RunSpec& spec = specs[i];
      runs[i] = RunLearner(spec);
      const std::size_t k = ++done;
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - study_start).count();
      std::lock_guard<std::mutex> lock(print);
      const TrainedRun& r = runs[i];
      std::string what =
          fmt::format("task {} {}{} seed {}", spec.task, spec.method->id,
                      spec.method->reward == RewardKind::kContinuous
                          ? " (" + CoefficientsText(spec.task, spec.coefficients) + ")"
                          : "",
                      spec.seed);
      if (r.ok) {
        fmt::print(
            stderr,
            "[{} {}/{}] {}: final rho {:.4f}, satisfied {:.0f}% ({:.1f} s; {:.0f} s elapsed)\n",
            phase, k, specs.size(), what, r.robustness.back(), 100 * r.satisfied.back(), r.seconds,
            elapsed);
      } else {
        fmt::print(stderr, "[{} {}/{}] {}: FAILED: {}\n", phase, k, specs.size(), what, r.error);
      }
    }
  };
  std::vector<std::thread> threads;
  for (unsigned j = 1; j < jobs; ++j) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  return runs;
}

struct Summary {
  double mean = 0;
  double std = 0;
};

Summary MeanStd(const std::vector<double>& v) {
  Summary s;
  if (v.empty()) return s;
  for (double x : v) s.mean += x;
  s.mean /= static_cast<double>(v.size());
  for (double x : v) s.std += (x - s.mean) * (x - s.mean);
  s.std = std::sqrt(s.std / static_cast<double>(v.size()));  // population std over seeds
  return s;
}

// ---------------------------------------------------------------------------------------
// Outputs.
// ---------------------------------------------------------------------------------------

// The runs of one task: [method][seed].
struct TaskResults {
  TaskPlan plan;
  std::array<Coefficients, kNumMethods> coefficients;
  std::vector<std::vector<TrainedRun>> runs;
};

tltl::rt::Status WriteCurves(const fs::path& file, const TaskResults& r) {
  std::ostringstream out;
  out << "# iteration, then per method: mean and std over seeds of the mean TLTL robustness of "
         "the samples\n# iteration";
  for (const Method& m : kMethods) out << ' ' << m.id << "_mean " << m.id << "_std";
  out << '\n';
  for (std::size_t it = 0; it < r.plan.iterations; ++it) {
    out << it;
    for (std::size_t m = 0; m < kNumMethods; ++m) {
      std::vector<double> v;
      for (const TrainedRun& run : r.runs[m]) {
        if (run.ok && it < run.robustness.size()) v.push_back(run.robustness[it]);
      }
      const Summary s = MeanStd(v);
      out << fmt::format(" {:.6g} {:.6g}", s.mean, s.std);
    }
    out << '\n';
  }
  return tltl::rt::WriteFileAtomically(file.string(), out.str());
}

tltl::rt::Status WritePaths(const fs::path& dir, const TaskResults& r) {
  for (std::size_t m = 0; m < kNumMethods; ++m) {
    std::ostringstream out;
    out << "# end-effector path (x y) of the learned mean policy, first evaluation run; one "
           "block per seed\n";
    for (const TrainedRun& run : r.runs[m]) {
      for (const auto& p : run.path) out << fmt::format("{:.5f} {:.5f}\n", p[0], p[1]);
      out << '\n';
    }
    const fs::path file = dir / fmt::format("task{}_paths_{}.dat", r.plan.task, kMethods[m].id);
    if (auto s = tltl::rt::WriteFileAtomically(file.string(), out.str()); !s.ok()) return s;
  }
  // The arm: its start pose, and the final pose of the TLTL policy of the first seed.
  std::ostringstream out;
  const tltl::examples::Arm2dConfig config;
  auto pose = [&](const std::array<double, 3>& q) {
    double x = 0, y = 0, angle = 0;
    out << "0 0\n";
    for (std::size_t j = 0; j < 3; ++j) {
      angle += q[j];
      x += config.links[j] * std::cos(angle);
      y += config.links[j] * std::sin(angle);
      out << fmt::format("{:.5f} {:.5f}\n", x, y);
    }
    out << "\n\n";
  };
  pose(config.start);
  if (!r.runs[0].empty() && r.runs[0][0].ok) pose(r.runs[0][0].final_q);
  return tltl::rt::WriteFileAtomically((dir / fmt::format("task{}_arm.dat", r.plan.task)).string(),
                                       out.str());
}

constexpr const char* kColors[] = {"#d62728", "#1f77b4", "#2ca02c", "#9467bd",
                                   "#ff7f0e", "#8c564b", "#17becf"};
static_assert(std::size(kColors) >= kNumMethods, "one plot colour per method");

std::string GnuplotScript(const std::vector<TaskResults>& tasks) {
  std::string s;
  s += "# Generated by tltl_arm2d_study. Run in the output directory: gnuplot plot.gp\n";
  for (std::string_view ext : {"png", "svg"}) {
    // Learning curves, one panel per task.
    if (ext == "png") {
      s += "set terminal pngcairo size 1400,520 font 'sans,11'\n";
    } else {
      s += "set terminal svg size 1400,520 font 'sans,11' dynamic\n";
    }
    s += fmt::format("set output 'curves.{}'\n", ext);
    s += "set multiplot layout 1,2\nset grid\nset key bottom right\n";
    for (const TaskResults& t : tasks) {
      s += fmt::format(
          "set title 'Task {}: TLTL robustness of the samples (mean, shaded = ±1 std over {} "
          "seeds)'\nset xlabel 'iteration'\nset ylabel 'robustness'\n",
          t.plan.task, t.runs[0].size());
      s += "plot ";
      for (std::size_t m = 0; m < kNumMethods; ++m) {
        const int c = 2 + 2 * static_cast<int>(m);
        s += fmt::format(
            "'task{0}_curves.dat' using 1:(${1}-${2}):(${1}+${2}) with filledcurves "
            "fc rgb '{3}' fs transparent solid 0.15 noborder notitle, "
            "'' using 1:{1} with lines lw 2 lc rgb '{3}' title '{4}'{5}",
            t.plan.task, c, c + 1, kColors[m], kMethods[m].label,
            m + 1 < kNumMethods ? ", \\\n  " : "\n");
      }
    }
    s += "unset multiplot\n";
  }
  // One picture per task: the layout, the arm and the learned paths.
  for (std::string_view ext : {"png", "svg"}) {
    for (const TaskResults& t : tasks) {
      if (ext == "png") {
        s += "set terminal pngcairo size 1000,640 font 'sans,11'\n";
      } else {
        s += "set terminal svg size 1000,640 font 'sans,11' dynamic\n";
      }
      s += fmt::format("set output 'task{}_layout.{}'\n", t.plan.task, ext);
      s += "set size ratio -1\nset grid\nset key outside right top\nset xrange [-1.0:1.4]\n"
           "set yrange [-0.6:1.4]\nset xlabel 'x (m)'\nset ylabel 'y (m)'\n"
           "unset object\nunset label\n";
      int id = 1;
      auto circle = [&](const tltl::examples::Circle& c, std::string_view color,
                        std::string_view name) {
        s += fmt::format(
            "set object {} circle at {},{} size {} fc rgb '{}' fs transparent solid 0.35 "
            "border lc rgb '{}' back\n",
            id++, c.x, c.y, c.radius, color, color);
        s += fmt::format("set label '{}' at {},{} center front\n", name, c.x, c.y);
      };
      if (t.plan.task == 1) {
        circle(tltl::examples::kTask1Goal, "#2ca02c", "g");
        circle(tltl::examples::kTask1Obstacles[0], "#555555", "o1");
        circle(tltl::examples::kTask1Obstacles[1], "#555555", "o2");
      } else {
        circle(tltl::examples::kTask2Goals[0], "#e41a1c", "r");
        circle(tltl::examples::kTask2Goals[1], "#4daf4a", "g");
        circle(tltl::examples::kTask2Goals[2], "#377eb8", "b");
        for (int o = 0; o < 3; ++o) {
          circle(tltl::examples::kTask2Obstacles[static_cast<std::size_t>(o)], "#555555",
                 fmt::format("o{}", o + 1));
        }
      }
      s += fmt::format(
          "set title 'Task {}: end-effector paths of the learned mean policies (one line per "
          "seed)'\n",
          t.plan.task);
      s += fmt::format(
          "plot 'task{0}_arm.dat' index 0 with linespoints lw 4 pt 7 lc rgb 'black' title "
          "'arm (start)', '' index 1 with linespoints lw 2 dt 2 pt 7 lc rgb 'black' title "
          "'arm (end, TLTL seed 1)', \\\n  ",
          t.plan.task);
      for (std::size_t m = 0; m < kNumMethods; ++m) {
        s += fmt::format("'task{}_paths_{}.dat' with lines lw 1.5 lc rgb '{}' title '{}'{}",
                         t.plan.task, kMethods[m].id, kColors[m], kMethods[m].label,
                         m + 1 < kNumMethods ? ", \\\n  " : "\n");
      }
      s += "unset object\nunset label\nset size noratio\nset xrange [*:*]\nset yrange [*:*]\n";
    }
  }
  return s;
}

std::string ResultsTable(const std::vector<TaskResults>& tasks) {
  std::string s;
  s += "| task | method | coefficients | final robustness (mean ± std) | satisfied (final "
       "samples) | mean policy robustness | mean policy satisfied | wall time per run |\n";
  s += "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const TaskResults& t : tasks) {
    for (std::size_t m = 0; m < kNumMethods; ++m) {
      std::vector<double> rho, sat, eval, secs;
      std::size_t eval_sat = 0, eval_total = 0;
      for (const TrainedRun& run : t.runs[m]) {
        if (!run.ok) continue;
        rho.push_back(run.robustness.back());
        sat.push_back(run.satisfied.back());
        eval.push_back(run.eval_robustness);
        secs.push_back(run.seconds);
        eval_sat += run.eval_satisfied;
        eval_total += kEvalRuns;
      }
      const Summary r = MeanStd(rho), f = MeanStd(sat), e = MeanStd(eval), w = MeanStd(secs);
      s += fmt::format(
          "| {} | {} | {} | {:.4f} ± {:.4f} | {:.0f}% | {:.4f} ± {:.4f} | {}/{} | {:.1f} s |\n",
          t.plan.task, kMethods[m].label,
          kMethods[m].reward == RewardKind::kContinuous
              ? CoefficientsText(t.plan.task, t.coefficients[m])
              : "",
          r.mean, r.std, 100 * f.mean, e.mean, e.std, eval_sat, eval_total, w.mean);
    }
  }
  return s;
}

// ---------------------------------------------------------------------------------------

struct Args {
  fs::path out;
  bool quick = false;
  unsigned jobs = 2;
  std::size_t seeds = 4;
  std::size_t samples = 30;
  bool samples_given = false;
  std::string gnuplot = "gnuplot";
  tltl::examples::Exploration exploration;
  int task = 0;      // 0: both
  std::string grid;  // replaces the grid of --task when set
};

// Parses --grid: comma-separated c2 values (task 1) or c2:c3 pairs (task 2), each finite and
// >= 0. Returns false (with `error`) on bad text.
bool ParseGrid(const std::string& text, int task, std::vector<Coefficients>* grid,
               std::string* error) {
  std::stringstream list(text);
  std::string item;
  while (std::getline(list, item, ',')) {
    std::vector<double> values;
    std::stringstream parts(item);
    std::string part;
    while (std::getline(parts, part, ':')) {
      double v = 0;
      const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), v);
      if (ec != std::errc() || end != part.data() + part.size() || !std::isfinite(v) || v < 0) {
        *error = fmt::format("--grid: not a finite number >= 0: '{}'", part);
        return false;
      }
      values.push_back(v);
    }
    if (values.size() != (task == 1 ? 1u : 2u)) {
      *error = fmt::format("--grid: task {} takes {} per point, got '{}'", task,
                           task == 1 ? "c2" : "c2:c3", item);
      return false;
    }
    grid->push_back({1, values[0], task == 1 ? 0.0 : values[1]});
  }
  if (grid->empty()) {
    *error = "--grid: no points";
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  CLI::App app(
      "The reward comparison of the 2-D arm (the paper's Fig. 3): trains tasks 1 and 2 with "
      "five methods on several seeds and writes logs, curves, paths, a results table and "
      "gnuplot scripts to --out.",
      "tltl_arm2d_study");
  // Both go into a shell command line in single quotes (running gnuplot): no quote in them.
  const CLI::Validator no_quote(
      [](const std::string& text) {
        return text.find('\'') == std::string::npos ? std::string()
                                                    : "must not contain a single quote";
      },
      "NO_QUOTE");
  app.add_option("--out", args.out, "output directory (created)")->required()->check(no_quote);
  app.add_flag("--quick", args.quick,
               "a few iterations; checks that the outputs exist and TLTL learning improves");
  app.add_option("--jobs", args.jobs, "runs trained at once")
      ->check(CLI::Range(1u, 256u))
      ->capture_default_str();
  app.add_option("--seeds", args.seeds, "evaluation seeds per method")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1000}))
      ->capture_default_str();
  tltl::examples::AddSamples(app, &args.samples)->capture_default_str();
  tltl::examples::AddExplorationFlags(app, &args.exploration);
  app.add_option("--task", args.task, "only this task (0: both)")
      ->check(CLI::IsMember({0, 1, 2}))
      ->capture_default_str();
  app.add_option("--grid", args.grid,
                 "the continuous rewards' grid for --task 1|2: c2 values (task 1) or c2:c3 pairs "
                 "(task 2), comma-separated");
  app.add_option("--gnuplot", args.gnuplot, "the gnuplot program, or none")
      ->check(no_quote)
      ->capture_default_str();
  if (const int status = tltl::examples::ParseCommandLine(app, argc, argv); status >= 0) {
    return status;
  }
  args.samples_given = app.count("--samples") > 0;
  std::vector<Coefficients> grid;
  if (!args.grid.empty()) {
    std::string error;
    if (args.task == 0) error = "--grid needs --task 1 or --task 2";
    if (error.empty()) ParseGrid(args.grid, args.task, &grid, &error);
    if (!error.empty()) {
      std::fprintf(stderr, "tltl_arm2d_study: %s\n", error.c_str());
      return 2;
    }
  }
  if (args.quick) {
    // Small enough for the ctest in a Debug+ASan build.
    args.seeds = std::min<std::size_t>(args.seeds, 2);
    if (!args.samples_given) args.samples = 10;
  }
  const std::span<const std::uint64_t> tuning_seeds(kTuningSeeds, args.quick ? 1 : 2);
  std::error_code ec;
  fs::create_directories(args.out / "runs", ec);
  fs::create_directories(args.out / "grid", ec);
  if (ec) {
    std::fprintf(stderr, "tltl_arm2d_study: cannot create %s: %s\n", args.out.c_str(),
                 ec.message().c_str());
    return 1;
  }
  const auto start = std::chrono::steady_clock::now();
  std::vector<TaskResults> tasks;
  for (TaskPlan plan : MakePlan(args.quick)) {
    if (args.task != 0 && plan.task != args.task) continue;
    if (!grid.empty()) plan.grid = grid;
    TaskResults r;
    r.plan = plan;
    r.runs.resize(kNumMethods);
    tasks.push_back(std::move(r));
  }
  fmt::print(stderr,
             "tltl_arm2d_study{}: {} methods x {} seeds, {} samples per iteration, {} jobs\n",
             args.quick ? " (quick)" : "", kNumMethods, args.seeds, args.samples, args.jobs);

  // Phase 1: the grid search of every continuous method on the tuning seeds, and the runs of
  // the methods without coefficients on the evaluation seeds 1..seeds.
  std::vector<RunSpec> specs;
  struct Slot {
    std::size_t task, method, seed_or_grid;
    bool grid;
  };
  std::vector<Slot> slots;
  for (std::size_t ti = tasks.size(); ti-- > 0;) {  // task 2 first: its runs are the longest
    const TaskPlan& plan = tasks[ti].plan;
    for (std::size_t m = 0; m < kNumMethods; ++m) {
      const Method& method = kMethods[m];
      if (method.reward == RewardKind::kContinuous) {
        for (std::size_t g = 0; g < plan.grid.size(); ++g) {
          for (std::uint64_t seed : tuning_seeds) {
            specs.push_back({plan.task, &method, plan.grid[g], seed, plan.iterations, args.samples,
                             args.exploration,
                             args.out / "grid" /
                                 fmt::format("task{}_{}_{}_seed{}.csv", plan.task, method.id,
                                             CoefficientsId(plan.task, plan.grid[g]), seed)});
            slots.push_back({ti, m, g, true});
          }
        }
      } else {
        for (std::size_t s = 0; s < args.seeds; ++s) {
          specs.push_back({plan.task,
                           &method,
                           {},
                           s + 1,
                           plan.iterations,
                           args.samples,
                           args.exploration,
                           args.out / "runs" /
                               fmt::format("task{}_{}_seed{}.csv", plan.task, method.id, s + 1)});
          slots.push_back({ti, m, s, false});
        }
      }
    }
  }
  std::vector<TrainedRun> phase1 = RunAll(specs, args.jobs, "1/2", start);

  // Select the best coefficients per task and continuous method: the highest TailScore.
  std::string grid_md =
      "| task | method | coefficients | score: robustness over the last 10% of iterations, mean "
      "over the tuning seeds |\n"
      "| --- | --- | --- | --- |\n";
  for (auto& t : tasks) {
    for (auto& v : t.runs) v.resize(args.seeds);
  }
  // score[task][method][grid point]: the mean TailScore over the tuning seeds.
  std::vector<std::vector<std::vector<double>>> score(tasks.size());
  for (std::size_t ti = 0; ti < tasks.size(); ++ti) {
    score[ti].assign(kNumMethods, std::vector<double>(tasks[ti].plan.grid.size(), 0.0));
  }
  bool failed = false;
  const double tuning_runs = static_cast<double>(tuning_seeds.size());
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const Slot& slot = slots[i];
    TaskResults& t = tasks[slot.task];
    if (!phase1[i].ok) failed = true;
    if (slot.grid) {
      score[slot.task][slot.method][slot.seed_or_grid] +=
          (phase1[i].ok ? TailScore(phase1[i]) : -HUGE_VAL) / tuning_runs;
    } else {
      t.runs[slot.method][slot.seed_or_grid] = std::move(phase1[i]);
    }
  }
  std::vector<std::vector<double>> best_score(tasks.size(),
                                              std::vector<double>(kNumMethods, -HUGE_VAL));
  for (std::size_t ti = 0; ti < tasks.size(); ++ti) {
    TaskResults& t = tasks[ti];
    for (std::size_t m = 0; m < kNumMethods; ++m) {
      if (kMethods[m].reward != RewardKind::kContinuous) continue;
      for (std::size_t g = 0; g < t.plan.grid.size(); ++g) {
        const double sc = score[ti][m][g];
        grid_md += fmt::format("| {} | {} | {} | {:.4f} |\n", t.plan.task, kMethods[m].label,
                               CoefficientsText(t.plan.task, t.plan.grid[g]), sc);
        if (sc > best_score[ti][m]) {
          best_score[ti][m] = sc;
          t.coefficients[m] = t.plan.grid[g];
        }
      }
    }
  }

  // Phase 2: the continuous methods with their selected coefficients on the evaluation seeds.
  specs.clear();
  slots.clear();
  for (std::size_t ti = tasks.size(); ti-- > 0;) {
    const TaskPlan& plan = tasks[ti].plan;
    for (std::size_t m = 0; m < kNumMethods; ++m) {
      const Method& method = kMethods[m];
      if (method.reward != RewardKind::kContinuous) continue;
      fmt::print(stderr, "task {} {}: selected {} (score {:.4f})\n", plan.task, method.id,
                 CoefficientsText(plan.task, tasks[ti].coefficients[m]), best_score[ti][m]);
      for (std::size_t s = 0; s < args.seeds; ++s) {
        specs.push_back(
            {plan.task, &method, tasks[ti].coefficients[m], s + 1, plan.iterations, args.samples,
             args.exploration,
             args.out / "runs" / fmt::format("task{}_{}_seed{}.csv", plan.task, method.id, s + 1)});
        slots.push_back({ti, m, s, false});
      }
    }
  }
  std::vector<TrainedRun> phase2 = RunAll(specs, args.jobs, "2/2", start);
  for (std::size_t i = 0; i < specs.size(); ++i) {
    if (!phase2[i].ok) failed = true;
    tasks[slots[i].task].runs[slots[i].method][slots[i].seed_or_grid] = std::move(phase2[i]);
  }
  const double total_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // Outputs.
  std::vector<tltl::rt::Status> written;
  for (const TaskResults& t : tasks) {
    written.push_back(WriteCurves(args.out / fmt::format("task{}_curves.dat", t.plan.task), t));
    written.push_back(WritePaths(args.out, t));
  }
  written.push_back(
      tltl::rt::WriteFileAtomically((args.out / "plot.gp").string(), GnuplotScript(tasks)));
  const std::string table = ResultsTable(tasks);
  std::vector<std::string> per_task;
  for (const TaskResults& t : tasks) {
    per_task.push_back(fmt::format("task {}: {} iterations", t.plan.task, t.plan.iterations));
  }
  const std::string iterations_text = fmt::format("{}", fmt::join(per_task, ", "));
  {
    written.push_back(tltl::rt::WriteFileAtomically(
        (args.out / "results.md").string(),
        fmt::format(
            "# 2-D arm reward comparison{}\n\n{} seeds per method, {} samples per iteration; {}; "
            "noise knots every {} steps, covariance floor {:g}, gain {:g}. Final robustness: the "
            "mean TLTL robustness of "
            "the samples of the last iteration, mean ± std over seeds. Mean policy: the learned "
            "mean feed-forward actions on {} noisy rollouts per seed. Wall time: one run on one "
            "thread ({} runs in parallel). Total wall time of the study: {:.0f} s.\n\n{}\n"
            "## Grid search (tuning seeds {}; the highest score is selected)\n\n{}",
            args.quick ? " (quick mode)" : "", args.seeds, args.samples, iterations_text,
            args.exploration.noise_knots, args.exploration.covariance_floor, args.exploration.gain,
            kEvalRuns, args.jobs, total_seconds, table, fmt::join(tuning_seeds, ", "), grid_md)));
  }
  for (const tltl::rt::Status& s : written) {
    if (!s.ok()) {
      std::fprintf(stderr, "tltl_arm2d_study: %s\n", s.message().c_str());
      return 1;
    }
  }
  fmt::print("{}", table);
  fmt::print("study wall time: {:.0f} s\n", total_seconds);

  bool plotted = false;
  if (args.gnuplot != "none") {
    const std::string probe = fmt::format("command -v '{}' > /dev/null 2>&1", args.gnuplot);
    if (std::system(probe.c_str()) == 0) {
      const std::string cmd =
          fmt::format("cd '{}' && '{}' plot.gp", fs::absolute(args.out).string(), args.gnuplot);
      if (std::system(cmd.c_str()) == 0) {
        plotted = true;
      } else {
        fmt::print(stderr, "tltl_arm2d_study: gnuplot failed\n");
        failed = true;
      }
    } else {
      fmt::print(stderr, "tltl_arm2d_study: {} not found; plots not drawn (plot.gp is written)\n",
                 args.gnuplot);
    }
  }
  fmt::print("outputs: {}/results.md, runs/*.csv, grid/*.csv, task*_curves.dat, plot.gp{}\n",
             args.out.string(), plotted ? ", curves.png/svg, task*_layout.png/svg" : "");
  if (failed) {
    std::fprintf(stderr, "tltl_arm2d_study: some runs failed\n");
    return 1;
  }

  if (args.quick) {
    // The smoke test: every output exists and TLTL training improved the mean robustness of
    // the samples (mean over seeds) by more than 0.05 from the first to the last iteration.
    bool ok = true;
    std::vector<fs::path> files = {"results.md", "plot.gp"};
    if (plotted) {
      files.emplace_back("curves.png");
      files.emplace_back("curves.svg");
    }
    for (const TaskResults& t : tasks) {
      files.emplace_back(fmt::format("task{}_curves.dat", t.plan.task));
      if (plotted) {
        files.emplace_back(fmt::format("task{}_layout.png", t.plan.task));
        files.emplace_back(fmt::format("task{}_layout.svg", t.plan.task));
      }
    }
    for (const TaskResults& t : tasks) {
      for (const Method& m : kMethods) {
        for (std::size_t s = 0; s < args.seeds; ++s) {
          files.push_back(fs::path("runs") /
                          fmt::format("task{}_{}_seed{}.csv", t.plan.task, m.id, s + 1));
        }
      }
    }
    for (const fs::path& f : files) {
      if (fs::file_size(args.out / f, ec) == 0 || ec) {
        fmt::print(stderr, "check failed: {} missing or empty\n", (args.out / f).string());
        ok = false;
      }
    }
    for (const TaskResults& t : tasks) {
      std::vector<double> first, last;
      for (const TrainedRun& run : t.runs[0]) {
        first.push_back(run.robustness.front());
        last.push_back(run.robustness.back());
      }
      const double a = MeanStd(first).mean, b = MeanStd(last).mean;
      const bool improved = b > a + 0.05;  // both tasks start near -0.2 / -0.45
      fmt::print(stderr, "check: task {} TLTL robustness {:.4f} -> {:.4f}: {}\n", t.plan.task, a, b,
                 improved ? "improved" : "NOT improved");
      ok = ok && improved;
    }
    if (!ok) return 1;
    fmt::print(stderr, "quick study checks passed\n");
  }
  return 0;
}

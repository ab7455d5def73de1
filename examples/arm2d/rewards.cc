// The discrete and continuous comparison rewards of the 2-D arm tasks, task 2's goal-order
// tracking, and the arm environment that pays them per step.
#include "examples/arm2d/rewards.h"

#include <cmath>
#include <limits>
#include <vector>

#include "task1.hpp"
#include "task2.hpp"
#include "task2_dense.hpp"

namespace tltl::examples {

double Distance(const Circle& c, double x, double y) { return std::hypot(x - c.x, y - c.y); }

std::string_view RewardKindName(RewardKind kind) {
  switch (kind) {
    case RewardKind::kTltl:
      return "tltl";
    case RewardKind::kDiscrete:
      return "discrete";
    case RewardKind::kContinuous:
      return "continuous";
    case RewardKind::kTltlDense:
      return "tltl_dense";
  }
  return "?";
}

double Task1DiscreteReward(double x, double y) {
  if (Distance(kTask1Goal, x, y) <= kTask1Goal.radius) return 5.0;
  for (const Circle& o : kTask1Obstacles) {
    if (Distance(o, x, y) <= o.radius) return -2.0;
  }
  return 0.0;
}

double Task1ContinuousReward(double x, double y, const Coefficients& c) {
  return -c.c1 * Distance(kTask1Goal, x, y) +
         c.c2 * (Distance(kTask1Obstacles[0], x, y) + Distance(kTask1Obstacles[1], x, y));
}

int Task2GoalAt(double x, double y) {
  for (int i = 0; i < 3; ++i) {
    const Circle& g = kTask2Goals[static_cast<std::size_t>(i)];
    if (Distance(g, x, y) < g.radius) return i;
  }
  return -1;
}

Task2Step Task2Reward(const Task2Progress& before, double x, double y, RewardKind kind,
                      const Coefficients& c) {
  Task2Step out;
  out.progress = before;
  const int goal = Task2GoalAt(x, y);
  const bool entered = goal >= 0 && goal != before.inside;
  const bool in_order = entered && goal == before.visited;
  if (in_order) ++out.progress.visited;
  out.progress.inside = goal;
  if (kind == RewardKind::kDiscrete) {
    if (entered) {
      out.reward = in_order ? 5.0 : -5.0;
    } else {
      for (const Circle& o : kTask2Obstacles) {
        if (Distance(o, x, y) <= o.radius) {
          out.reward = -2.0;
          break;
        }
      }
    }
  } else if (kind == RewardKind::kContinuous) {
    const int next = out.progress.visited;  // 3: all visited
    double d_next = 0.0;
    double d_other = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double d = Distance(kTask2Goals[static_cast<std::size_t>(i)], x, y);
      if (i == next) {
        d_next = d;
      } else if (next < 3 || i != 2) {
        d_other += d;
      }
    }
    double d_obstacles = 0.0;
    for (const Circle& o : kTask2Obstacles) d_obstacles += Distance(o, x, y);
    out.reward = -c.c1 * d_next + c.c2 * d_other + c.c3 * d_obstacles;
  }
  return out;
}

namespace {

// The arm's 8 columns of every row of `trajectory` (a copy in a per-thread buffer when it has
// more), or nullptr for a narrower state or no states.
const double* ArmRows(const rt::Trajectory& trajectory) {
  const std::size_t n = trajectory.num_states();
  const std::size_t dim = trajectory.state_dim();
  const double* states = trajectory.states_data();
  constexpr std::size_t width = task1::phi1_spec::state_dim;
  static_assert(width == task2::phi2_spec::state_dim, "tasks 1 and 2 share the arm's layout");
  static_assert(width == task2_dense::phi2_spec::state_dim, "and the dense variant");
  if (dim < width || n == 0) return nullptr;
  if (dim == width) return states;
  thread_local std::vector<double> buffer;
  buffer.resize(n * width);
  for (std::size_t t = 0; t < n; ++t) {
    for (std::size_t j = 0; j < width; ++j) buffer[t * width + j] = states[t * dim + j];
  }
  return buffer.data();
}

}  // namespace

double TaskRobustness(int task, const rt::Trajectory& trajectory) {
  // A narrower state is not the arm's: NaN (the trainer stops) instead of reading past rows.
  const double* states = ArmRows(trajectory);
  if (states == nullptr) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t n = trajectory.num_states();
  return task == 1 ? task1::phi1(states, n) : task2::phi2(states, n);
}

void TaskPrefixRewards(int task, const rt::Trajectory& trajectory, std::span<double> rewards) {
  const double* states = ArmRows(trajectory);
  if (states == nullptr) {
    for (double& r : rewards) r = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  const std::size_t n = trajectory.num_states();
  thread_local std::vector<double> prefix;
  prefix.resize(n);
  if (task == 1) {
    task1::phi1_prefix(states, n, prefix.data());
  } else {
    task2_dense::phi2_prefix(states, n, prefix.data());
  }
  for (std::size_t t = 0; t < rewards.size() && t + 1 < n; ++t) {
    rewards[t] = t == 0 ? prefix[1] : prefix[t + 1] - prefix[t];
  }
}

namespace {

Arm2dConfig ConfigFor(int task) {
  Arm2dConfig config;
  config.horizon = task == 1 ? 200 : 500;
  return config;
}

}  // namespace

Arm2dTask::Arm2dTask(int task, RewardKind kind, const Coefficients& coefficients)
    : task_(task == 1 ? 1 : 2), kind_(kind), coefficients_(coefficients), arm_(ConfigFor(task)) {}

void Arm2dTask::Reset(rt::Rng& rng, rt::VectorRef state) const {
  arm_.Reset(rng, state.head(8));
  if (task_ == 2) {
    state[8] = 0;
    state[9] = Task2GoalAt(state[6], state[7]);
  }
}

rt::StepOutcome Arm2dTask::Step(rt::ConstVectorRef state, rt::ConstVectorRef action, rt::Rng& rng,
                                rt::VectorRef next) const {
  arm_.Step(state.head(8), action, rng, next.head(8));
  const double x = next[6];
  const double y = next[7];
  rt::StepOutcome outcome;
  if (task_ == 1) {
    if (kind_ == RewardKind::kDiscrete) outcome.reward = Task1DiscreteReward(x, y);
    if (kind_ == RewardKind::kContinuous)
      outcome.reward = Task1ContinuousReward(x, y, coefficients_);
    return outcome;
  }
  const Task2Progress before{static_cast<int>(state[8]), static_cast<int>(state[9])};
  const Task2Step step = Task2Reward(before, x, y, kind_, coefficients_);
  next[8] = step.progress.visited;
  next[9] = step.progress.inside;
  outcome.reward = step.reward;
  return outcome;
}

}  // namespace tltl::examples

// The comparison rewards of the paper's 2-D arm experiments (section V.A, equations (11) and
// (14)): a discrete and a continuous per-step reward for each task, the goal-order tracking
// that task 2's rewards need, and Arm2dTask, the arm with these rewards as its step rewards.
//
// Task 2's rewards depend on which goals were already visited, so Arm2dTask appends two
// columns to the arm's state: the number of goals visited in the right order (0..3) and the
// goal the end effector is in (0, 1, 2; -1 for none). The TLTL kernels of task1.tltl /
// task2.tltl read 8 columns per row, so TaskRobustness() copies the first 8 columns of such
// a trajectory before calling the kernel (the spec stays the paper's; no kernel reads the
// bookkeeping columns).
#ifndef TLTL_EXAMPLES_ARM2D_REWARDS_H_
#define TLTL_EXAMPLES_ARM2D_REWARDS_H_

#include <array>
#include <cstddef>
#include <span>
#include <string_view>

#include "examples/arm2d/arm2d.h"
#include "runtime/environment.h"
#include "runtime/rng.h"
#include "runtime/trajectory.h"
#include "runtime/types.h"
#include "task1.hpp"
#include "task2.hpp"

namespace tltl::examples {

/// A disc in the plane (a goal or an obstacle), in metres.
struct Circle {
  double x = 0.0;
  double y = 0.0;
  double radius = 0.0;
};

/// Returns the distance of (x, y) to the centre of `c`.
double Distance(const Circle& c, double x, double y);

/// The disc at `centre` (a spec constant of two components) with `radius`.
constexpr Circle Disc(const double (&centre)[2], double radius) {
  return {centre[0], centre[1], radius};
}

/// The layouts: the constants of task1.tltl and task2.tltl, from their generated headers
/// (tested against the generated kernels in tests/examples/rewards_test.cc).
inline constexpr Circle kTask1Goal = Disc(::task1::constants::goal, ::task1::constants::goal_r);
inline constexpr std::array<Circle, 2> kTask1Obstacles = {
    {Disc(::task1::constants::o1, ::task1::constants::r1),
     Disc(::task1::constants::o2, ::task1::constants::r2)}};
/// Task 2's goals in the order they must be visited: r, g, b.
inline constexpr std::array<Circle, 3> kTask2Goals = {
    {Disc(::task2::constants::g_r, ::task2::constants::goal_radius),
     Disc(::task2::constants::g_g, ::task2::constants::goal_radius),
     Disc(::task2::constants::g_b, ::task2::constants::goal_radius)}};
inline constexpr std::array<Circle, 3> kTask2Obstacles = {
    {Disc(::task2::constants::o1, ::task2::constants::obstacle_radius),
     Disc(::task2::constants::o2, ::task2::constants::obstacle_radius),
     Disc(::task2::constants::o3, ::task2::constants::obstacle_radius)}};

/// Which reward the learner maximises.
enum class RewardKind {
  /// The TLTL robustness of the whole trajectory (terminal; no step rewards).
  kTltl,
  /// The paper's discrete per-step reward.
  kDiscrete,
  /// The paper's distance-based continuous per-step reward with coefficients c_i.
  kContinuous,
  /// Beyond the paper: the TLTL robustness of every prefix as step rewards, r_t = rho(0..t+1)
  /// - rho(0..t) (TaskPrefixRewards); they sum to the terminal robustness.
  kTltlDense,
};

/// Returns "tltl", "discrete" or "continuous".
std::string_view RewardKindName(RewardKind kind);

/// The coefficients of the continuous rewards (task 1 uses c1, c2; task 2 c1, c2, c3).
struct Coefficients {
  double c1 = 1.0;
  double c2 = 0.0;
  double c3 = 0.0;
};

/// Task 1, discrete: 5 when d_g <= 0.2, else -2 when inside an obstacle (d_oi <= r_oi), else
/// 0 (the goal and the obstacles do not overlap).
double Task1DiscreteReward(double x, double y);

/// Task 1, continuous: -c1 d_g + c2 (d_o1 + d_o2).
double Task1ContinuousReward(double x, double y, const Coefficients& c);

/// What task 2's rewards remember between steps.
struct Task2Progress {
  /// The number of goals visited in the right order (0..3); goal `visited` is the next one.
  int visited = 0;
  /// The goal (0 = r, 1 = g, 2 = b) the end effector is in, or -1.
  int inside = -1;
};

/// Returns the goal (0, 1, 2) that contains (x, y) (d < 0.2, as in the spec), or -1.
int Task2GoalAt(double x, double y);

/// One step of task 2's reward for the end effector arriving at (x, y).
struct Task2Step {
  double reward = 0.0;
  Task2Progress progress;
};

/// Updates `before` with the end effector at (x, y) and returns the step reward of `kind`
/// (0 for kTltl; the progress is tracked for every kind).
///
/// Tracking: entering goal `visited` (the next one in the order r, g, b) counts it as visited.
/// Discrete: +5 on the step that enters the next goal; -5 on a step that enters any other goal
/// (one already visited, or one whose turn has not come: visited in the wrong order); -2 on
/// every step inside an obstacle; 0 otherwise (the goals and the obstacles do not overlap).
/// The goal rewards are events, not paid per step of lingering, so the reward does not pay the
/// arm for parking in the first goal.
/// Continuous: -c1 d_next + c2 (d_other1 + d_other2) + c3 (d_o1 + d_o2 + d_o3), with d_next the
/// distance to the next goal and d_other the distances to the two other goals, after this
/// step's update; once all three goals are visited the c1 term is 0 and the others are r and g.
Task2Step Task2Reward(const Task2Progress& before, double x, double y, RewardKind kind,
                      const Coefficients& c);

/// The TLTL robustness of task 1 (phi1) or task 2 (phi2) of a trajectory whose rows start with
/// the 8 arm columns (q, dq, ee); extra columns are dropped before the kernel runs. NaN for a
/// narrower state (or no states), which the trainer reports instead of misreading rows.
/// Thread-safe.
double TaskRobustness(int task, const rt::Trajectory& trajectory);

/// The dense TLTL step rewards of a trajectory (rows as for TaskRobustness): r_0 = rho(0..1),
/// r_t = rho(0..t+1) - rho(0..t), from the prefix kernel of task1.tltl or task2_dense.tltl
/// (task 2 with rho_max = 1, so that short prefixes are finite), as PrefixDifferenceReward
/// (runtime/dense_reward.h) computes them. NaN rewards for a narrower state. Thread-safe.
void TaskPrefixRewards(int task, const rt::Trajectory& trajectory, std::span<double> rewards);

/// The arm of task 1 or 2 (horizon 200 or 500) with the step reward of a RewardKind: state
/// (q, dq, ee) for task 1; (q, dq, ee, visited, inside) for task 2. Obstacles are penetrable:
/// the episode always runs the full horizon. Models rt::Environment.
class Arm2dTask {
 public:
  Arm2dTask(int task, RewardKind kind, const Coefficients& coefficients = {});

  int task() const { return task_; }
  RewardKind kind() const { return kind_; }
  const Coefficients& coefficients() const { return coefficients_; }
  const Arm2d& arm() const { return arm_; }

  std::size_t state_dim() const { return task_ == 1 ? 8 : 10; }
  std::size_t action_dim() const { return 3; }
  std::size_t horizon() const { return arm_.horizon(); }

  /// Writes s_0: the arm at rest in its start pose (and no goal visited).
  void Reset(rt::Rng& rng, rt::VectorRef state) const;
  /// One arm step, then the step reward at the new end-effector position.
  rt::StepOutcome Step(rt::ConstVectorRef state, rt::ConstVectorRef action, rt::Rng& rng,
                       rt::VectorRef next) const;

 private:
  int task_;
  RewardKind kind_;
  Coefficients coefficients_;
  Arm2d arm_;
};

static_assert(rt::Environment<Arm2dTask>);

}  // namespace tltl::examples

#endif  // TLTL_EXAMPLES_ARM2D_REWARDS_H_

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
#include <string_view>

#include "examples/arm2d/arm2d.h"
#include "runtime/environment.h"
#include "runtime/rng.h"
#include "runtime/trajectory.h"
#include "runtime/types.h"

namespace tltl::examples {

/// A disc in the plane (a goal or an obstacle), in metres.
struct Circle {
  double x = 0.0;
  double y = 0.0;
  double radius = 0.0;
};

/// Returns the distance of (x, y) to the centre of `c`.
double Distance(const Circle& c, double x, double y);

/// The layouts; they repeat the constants of task1.tltl and task2.tltl (tested against the
/// generated kernels in tests/examples/rewards_test.cc).
inline constexpr Circle kTask1Goal = {0.6, 0.6, 0.2};
inline constexpr std::array<Circle, 2> kTask1Obstacles = {{{0.3, 0.95, 0.2}, {0.95, 0.2, 0.2}}};
/// Task 2's goals in the order they must be visited: r, g, b.
inline constexpr std::array<Circle, 3> kTask2Goals = {
    {{0.9, 0.3, 0.2}, {0.3, 0.9, 0.2}, {-0.5, 0.7, 0.2}}};
inline constexpr std::array<Circle, 3> kTask2Obstacles = {
    {{0.6, 0.6, 0.15}, {-0.1, 0.8, 0.15}, {0.9, -0.35, 0.15}}};

/// Which reward the learner maximises.
enum class RewardKind {
  /// The TLTL robustness of the whole trajectory (terminal; no step rewards).
  kTltl,
  /// The paper's discrete per-step reward.
  kDiscrete,
  /// The paper's distance-based continuous per-step reward with coefficients c_i.
  kContinuous,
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

// The comparison rewards of the 2-D arm study (examples/arm2d/rewards.h) on constructed
// end-effector paths: task 1's discrete and continuous rewards, task 2's goal-order tracking
// and its rewards, the environment wrapper's step rewards and bookkeeping columns, and the
// robustness of wrapped trajectories against the kernels on the arm columns.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "examples/arm2d/rewards.h"
#include "task1.hpp"
#include "task2.hpp"
#include "task2_dense.hpp"
#include "task2_literal.hpp"

namespace tltl::examples {
namespace {

using Point = std::pair<double, double>;

// A trajectory of 8-column arm states (q = dq = 0) through the end-effector points `path`.
rt::Trajectory ArmTrajectory(const std::vector<Point>& path, std::size_t dim = 8) {
  rt::Trajectory trajectory(dim, 3);
  Eigen::VectorXd s = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(dim));
  s[6] = path[0].first;
  s[7] = path[0].second;
  trajectory.Reset(s);
  for (std::size_t t = 1; t < path.size(); ++t) {
    s[6] = path[t].first;
    s[7] = path[t].second;
    trajectory.Append(Eigen::Vector3d::Zero(), s);
  }
  return trajectory;
}

TEST(Task1Rewards, Discrete) {
  EXPECT_EQ(Task1DiscreteReward(0.6, 0.6), 5.0);         // goal centre
  EXPECT_EQ(Task1DiscreteReward(0.6, 0.8 - 1e-9), 5.0);  // just inside the goal
  EXPECT_EQ(Task1DiscreteReward(0.6, 0.8 + 1e-9), 0.0);  // just outside
  EXPECT_EQ(Task1DiscreteReward(0.3, 0.95), -2.0);       // o1 centre
  EXPECT_EQ(Task1DiscreteReward(0.95, 0.05), -2.0);      // inside o2
  EXPECT_EQ(Task1DiscreteReward(1.2, 0.0), 0.0);         // the start
  EXPECT_EQ(Task1DiscreteReward(-1.0, -1.0), 0.0);
}

TEST(Task1Rewards, Continuous) {
  const Coefficients c{2.0, 0.5, 0.0};
  // At the start (1.2, 0): d_g = sqrt(0.36 + 0.36), d_o1 = sqrt(0.81 + 0.9025),
  // d_o2 = sqrt(0.0625 + 0.04).
  const double expected =
      -2.0 * std::sqrt(0.72) + 0.5 * (std::sqrt(0.81 + 0.9025) + std::sqrt(0.0625 + 0.04));
  EXPECT_NEAR(Task1ContinuousReward(1.2, 0.0, c), expected, 1e-14);
  // c2 = 0: the negated goal distance; 0 at the goal centre.
  EXPECT_DOUBLE_EQ(Task1ContinuousReward(0.6, 0.6, {1, 0, 0}), 0.0);
  EXPECT_DOUBLE_EQ(Task1ContinuousReward(0.6, 0.1, {1, 0, 0}), -0.5);
  // c3 is not used by task 1.
  EXPECT_EQ(Task1ContinuousReward(0.2, 0.3, {1, 0.1, 7}),
            Task1ContinuousReward(0.2, 0.3, {1, 0.1, 0}));
}

// The layouts agree with the specs: the kernels change sign where the circles' edges are.
TEST(Task1Rewards, LayoutMatchesSpec) {
  const Circle g = kTask1Goal;
  // Single-state trajectories below the goal centre (away from both obstacles).
  auto rho_at = [](double x, double y) {
    rt::Trajectory t = ArmTrajectory({{x, y}});
    return TaskRobustness(1, t);
  };
  EXPECT_GT(rho_at(g.x, g.y - g.radius + 1e-9), 0);
  EXPECT_LT(rho_at(g.x, g.y - g.radius - 1e-9), 0);
  EXPECT_NEAR(rho_at(g.x, g.y), g.radius / task1::atoms[0].scale, 1e-12);
  // At an obstacle centre: the smaller of the goal margin and -radius, each scaled.
  for (const Circle& o : kTask1Obstacles) {
    const double goal_margin =
        (g.radius - std::hypot(o.x - g.x, o.y - g.y)) / task1::atoms[0].scale;
    EXPECT_NEAR(rho_at(o.x, o.y), std::min(goal_margin, -o.radius / task1::atoms[1].scale), 1e-12);
  }
}

TEST(Task2Tracking, RightOrder) {
  // start, r, around o1, g, around o2, b, away: each goal entered once, in order.
  const std::vector<Point> path = {{1.2, 0.0},  {0.9, 0.3},  {0.85, 0.8}, {0.3, 0.9},
                                   {-0.1, 1.1}, {-0.5, 0.7}, {-0.8, 0.4}};
  const std::vector<double> rewards = {5, 0, 5, 0, 5, 0};
  const std::vector<int> visited = {1, 1, 2, 2, 3, 3};
  const std::vector<int> inside = {0, -1, 1, -1, 2, -1};
  Task2Progress p;
  EXPECT_EQ(Task2GoalAt(path[0].first, path[0].second), -1);
  for (std::size_t t = 1; t < path.size(); ++t) {
    const Task2Step step = Task2Reward(p, path[t].first, path[t].second, RewardKind::kDiscrete, {});
    EXPECT_EQ(step.reward, rewards[t - 1]) << "step " << t;
    EXPECT_EQ(step.progress.visited, visited[t - 1]) << "step " << t;
    EXPECT_EQ(step.progress.inside, inside[t - 1]) << "step " << t;
    p = step.progress;
  }
  // That path satisfies phi2 (each goal occupied for exactly one state, no obstacle touched).
  rt::Trajectory t = ArmTrajectory(path);
  EXPECT_GT(TaskRobustness(2, t), 0);
}

// The two readings of "visit each goal only once": task2.tltl (the paper's text: once left, a
// goal is never re-entered) allows staying in a goal for several steps; task2_literal.tltl
// (equation (13) as written: G (at_i -> X G !at_i)) allows one step only. Neither allows a
// revisit.
TEST(Task2Readings, LingeringAndRevisits) {
  // Two steps in each goal, around the obstacles.
  const std::vector<Point> linger = {{1.2, 0.0},   {0.9, 0.3},   {0.92, 0.32}, {0.85, 0.8},
                                     {0.3, 0.9},   {0.32, 0.92}, {-0.1, 1.1},  {-0.5, 0.7},
                                     {-0.52, 0.7}, {-0.8, 0.4}};
  const rt::Trajectory t = ArmTrajectory(linger);
  EXPECT_GT(TaskRobustness(2, t), 0);
  EXPECT_LT(task2_literal::phi2(t.states_data(), t.num_states()), 0);
  // One step in each goal: both readings are satisfied.
  const std::vector<Point> once = {{1.2, 0.0},  {0.9, 0.3},  {0.85, 0.8}, {0.3, 0.9},
                                   {-0.1, 1.1}, {-0.5, 0.7}, {-0.8, 0.4}};
  const rt::Trajectory u = ArmTrajectory(once);
  EXPECT_GT(TaskRobustness(2, u), 0);
  EXPECT_GT(task2_literal::phi2(u.states_data(), u.num_states()), 0);
  // Leaving r and coming back violates both.
  const std::vector<Point> revisit = {{1.2, 0.0}, {0.9, 0.3},  {1.1, -0.1}, {0.9, 0.3}, {0.85, 0.8},
                                      {0.3, 0.9}, {-0.1, 1.1}, {-0.5, 0.7}, {-0.8, 0.4}};
  const rt::Trajectory v = ArmTrajectory(revisit);
  EXPECT_LT(TaskRobustness(2, v), 0);
  EXPECT_LT(task2_literal::phi2(v.states_data(), v.num_states()), 0);
}

TEST(Task2Tracking, WrongOrderLingeringAndObstacles) {
  Task2Progress p;
  auto step = [&](double x, double y) {
    const Task2Step s = Task2Reward(p, x, y, RewardKind::kDiscrete, {});
    p = s.progress;
    return s.reward;
  };
  EXPECT_EQ(step(0.3, 0.9), -5);  // g before r: wrong order, not counted
  EXPECT_EQ(p.visited, 0);
  EXPECT_EQ(step(0.35, 0.9), 0);  // still in g: no new event
  EXPECT_EQ(step(0.9, 0.8), 0);   // free space
  EXPECT_EQ(step(0.9, 0.3), 5);   // r: right order
  EXPECT_EQ(p.visited, 1);
  EXPECT_EQ(step(0.95, 0.3), 0);  // lingering in r pays nothing
  EXPECT_EQ(p.visited, 1);
  EXPECT_EQ(step(-0.5, 0.7), -5);  // b before g: wrong order
  EXPECT_EQ(step(0.0, 0.5), 0);
  EXPECT_EQ(step(0.9, 0.3), -5);  // back to r: a revisit is the wrong order too
  EXPECT_EQ(p.visited, 1);
  EXPECT_EQ(step(0.6, 0.6), -2);           // o1 centre
  EXPECT_EQ(step(-0.1, 0.8 + 0.149), -2);  // just inside o2
  EXPECT_EQ(step(0.9, -0.35), -2);         // o3
  EXPECT_EQ(step(0.3, 0.9), 5);            // g, now in order
  EXPECT_EQ(p.visited, 2);
  // The TLTL kind pays nothing but tracks the same progress.
  const Task2Step s = Task2Reward(p, -0.5, 0.7, RewardKind::kTltl, {});
  EXPECT_EQ(s.reward, 0);
  EXPECT_EQ(s.progress.visited, 3);
  // Wrong orders make phi2 negative.
  rt::Trajectory wrong = ArmTrajectory({{1.2, 0.0}, {0.3, 0.9}, {0.6, 0.5}, {0.9, 0.3}});
  EXPECT_LT(TaskRobustness(2, wrong), 0);
}

TEST(Task2Rewards, ContinuousFollowsTheNextGoal) {
  const Coefficients c{1.0, 0.2, 0.3};
  auto d = [](const Circle& k, double x, double y) { return std::hypot(x - k.x, y - k.y); };
  const auto& g = kTask2Goals;
  const auto& o = kTask2Obstacles;
  auto obstacles = [&](double x, double y) {
    return d(o[0], x, y) + d(o[1], x, y) + d(o[2], x, y);
  };
  // Nothing visited: the next goal is r.
  double x = 0.0, y = 0.0;
  Task2Step s = Task2Reward({0, -1}, x, y, RewardKind::kContinuous, c);
  EXPECT_NEAR(s.reward,
              -d(g[0], x, y) + 0.2 * (d(g[1], x, y) + d(g[2], x, y)) + 0.3 * obstacles(x, y),
              1e-14);
  // Entering r switches the next goal to g on the same step.
  x = 0.9, y = 0.25;
  s = Task2Reward({0, -1}, x, y, RewardKind::kContinuous, c);
  EXPECT_EQ(s.progress.visited, 1);
  EXPECT_NEAR(s.reward,
              -d(g[1], x, y) + 0.2 * (d(g[0], x, y) + d(g[2], x, y)) + 0.3 * obstacles(x, y),
              1e-14);
  // Two visited: b is next.
  x = -0.2, y = 0.2;
  s = Task2Reward({2, -1}, x, y, RewardKind::kContinuous, c);
  EXPECT_NEAR(s.reward,
              -d(g[2], x, y) + 0.2 * (d(g[0], x, y) + d(g[1], x, y)) + 0.3 * obstacles(x, y),
              1e-14);
  // All visited: no next goal; the others are r and g.
  s = Task2Reward({3, -1}, x, y, RewardKind::kContinuous, c);
  EXPECT_NEAR(s.reward, 0.2 * (d(g[0], x, y) + d(g[1], x, y)) + 0.3 * obstacles(x, y), 1e-14);
}

// The environment pays the rewards of the end effector it reaches, and task 2's state carries
// the progress in columns 8 and 9.
TEST(Arm2dTaskEnv, StepRewardsAndBookkeeping) {
  for (RewardKind kind : {RewardKind::kTltl, RewardKind::kDiscrete, RewardKind::kContinuous}) {
    for (int task : {1, 2}) {
      const Coefficients c{1.0, 0.1, 0.2};
      const Arm2dTask env(task, kind, c);
      ASSERT_EQ(env.state_dim(), task == 1 ? 8u : 10u);
      ASSERT_EQ(env.horizon(), task == 1 ? 200u : 500u);
      rt::Rng rng(7);
      const auto dim = static_cast<Eigen::Index>(env.state_dim());
      Eigen::VectorXd s(dim), next(dim);
      env.Reset(rng, s);
      EXPECT_DOUBLE_EQ(s[6], 1.2);
      Task2Progress p;
      if (task == 2) {
        EXPECT_EQ(s[8], 0);
        EXPECT_EQ(s[9], -1);
      }
      // Swing up and bend the elbow: the end effector passes through g (before r).
      const Eigen::Vector3d action(0.6, 1.2, 0.0);
      bool entered_g = false;
      for (int t = 0; t < 40; ++t) {
        const rt::StepOutcome out = env.Step(s, action, rng, next);
        EXPECT_FALSE(out.done);
        const double x = next[6], y = next[7];
        double expected = 0;
        if (task == 1) {
          if (kind == RewardKind::kDiscrete) expected = Task1DiscreteReward(x, y);
          if (kind == RewardKind::kContinuous) expected = Task1ContinuousReward(x, y, c);
        } else {
          const Task2Step step = Task2Reward(p, x, y, kind, c);
          expected = step.reward;
          p = step.progress;
          EXPECT_EQ(next[8], p.visited);
          EXPECT_EQ(next[9], p.inside);
          entered_g = entered_g || p.inside == 1;
        }
        EXPECT_EQ(out.reward, expected) << "task " << task << " step " << t;
        s = next;
      }
      if (task == 2) {
        EXPECT_TRUE(entered_g);
        EXPECT_EQ(p.visited, 0);  // g out of order does not count
      }
    }
  }
}

// The robustness of a wrapped (10-column) trajectory is the kernel's on its 8 arm columns.
TEST(Arm2dTaskEnv, RobustnessReadsTheArmColumns) {
  const std::vector<Point> path = {{1.2, 0.0}, {0.9, 0.3}, {0.6, 0.5}, {0.3, 0.9}};
  rt::Trajectory narrow = ArmTrajectory(path, 8);
  rt::Trajectory wide = ArmTrajectory(path, 10);
  const double direct = task2::phi2(narrow.states_data(), narrow.num_states());
  EXPECT_EQ(TaskRobustness(2, narrow), direct);
  EXPECT_EQ(TaskRobustness(2, wide), direct);
  EXPECT_EQ(TaskRobustness(1, narrow), task1::phi1(narrow.states_data(), narrow.num_states()));
  // Narrower than the arm: NaN, not a read past the rows.
  rt::Trajectory too_narrow(5, 3, 1);
  too_narrow.Reset(Eigen::VectorXd::Zero(5));
  EXPECT_TRUE(std::isnan(TaskRobustness(1, too_narrow)));
  EXPECT_TRUE(std::isnan(TaskRobustness(2, rt::Trajectory(10, 3, 0))));
}

// The study's dense TLTL reward: the prefix differences sum to the terminal robustness, and
// task2_dense.tltl is task 2 with rho_max = 1 (the same value wherever task 2's is finite).
TEST(Arm2dTaskEnv, DensePrefixRewardsSumToTheRobustness) {
  std::vector<Point> path;
  for (int t = 0; t < 60; ++t) {  // through red, green and blue in order, then away
    const double a = 0.35 + 0.025 * t;
    path.push_back({std::cos(a) * 0.95, std::sin(a) * 0.95});
  }
  for (int task : {1, 2}) {
    rt::Trajectory wide = ArmTrajectory(path, 10);
    std::vector<double> rewards(wide.num_steps());
    TaskPrefixRewards(task, wide, rewards);
    double sum = 0;
    for (double r : rewards) {
      EXPECT_TRUE(std::isfinite(r)) << "task " << task;
      sum += r;
    }
    const rt::Trajectory narrow = ArmTrajectory(path, 8);
    const double terminal = task == 1
                                ? task1::phi1(narrow.states_data(), narrow.num_states())
                                : task2_dense::phi2(narrow.states_data(), narrow.num_states());
    EXPECT_NEAR(sum, terminal, 1e-12) << "task " << task;
    if (task == 2) {
      const double standard = task2::phi2(narrow.states_data(), narrow.num_states());
      ASSERT_TRUE(std::isfinite(standard));
      EXPECT_EQ(terminal, standard);
    }
  }
  std::vector<double> rewards(2, 0.0);
  rt::Trajectory too_narrow(5, 3, 2);
  too_narrow.Reset(Eigen::VectorXd::Zero(5));
  TaskPrefixRewards(1, too_narrow, rewards);
  EXPECT_TRUE(std::isnan(rewards[0]));
}

}  // namespace
}  // namespace tltl::examples

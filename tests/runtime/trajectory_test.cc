// Tests of Trajectory: layout of the row-major buffers, views, rewards and the done flag.
#include "runtime/trajectory.h"

#include <gtest/gtest.h>

namespace tltl::rt {
namespace {

Trajectory MakeTwoSteps() {
  Trajectory t(3, 2, 4);
  t.Reset(Eigen::Vector3d(1, 2, 3));
  t.Append(Eigen::Vector2d(0.1, 0.2), Eigen::Vector3d(4, 5, 6), -1.0);
  t.Append(Eigen::Vector2d(0.3, 0.4), Eigen::Vector3d(7, 8, 9), -2.0);
  return t;
}

TEST(TrajectoryTest, StatesAreRowMajorAndIncludeTheFinalState) {
  const Trajectory t = MakeTwoSteps();
  EXPECT_EQ(t.num_steps(), 2u);
  EXPECT_EQ(t.num_states(), 3u);
  const double* s = t.states_data();
  for (int i = 0; i < 9; ++i) EXPECT_EQ(s[i], i + 1.0);
  EXPECT_EQ(t.states()(2, 1), 8.0);
  EXPECT_EQ(t.state(1)[2], 6.0);
}

TEST(TrajectoryTest, ActionsAndRewards) {
  const Trajectory t = MakeTwoSteps();
  EXPECT_EQ(t.actions().rows(), 2);
  EXPECT_EQ(t.actions()(1, 0), 0.3);
  EXPECT_EQ(t.action(0)[1], 0.2);
  ASSERT_EQ(t.step_rewards().size(), 2u);
  EXPECT_EQ(t.step_rewards()[0], -1.0);
  EXPECT_EQ(t.step_rewards()[1], -2.0);
}

TEST(TrajectoryTest, ResetClearsAndDoneIsTracked) {
  Trajectory t = MakeTwoSteps();
  EXPECT_FALSE(t.done());
  t.MarkDone();
  EXPECT_TRUE(t.done());
  t.Reset(Eigen::Vector3d(0, 0, 0));
  EXPECT_FALSE(t.done());
  EXPECT_EQ(t.num_steps(), 0u);
  EXPECT_EQ(t.num_states(), 1u);
}

TEST(TrajectoryTest, EmptyTrajectoryHasNoStates) {
  const Trajectory t(3, 2);
  EXPECT_EQ(t.num_states(), 0u);
  EXPECT_EQ(t.num_steps(), 0u);
}

}  // namespace
}  // namespace tltl::rt

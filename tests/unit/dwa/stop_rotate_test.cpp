#include <gtest/gtest.h>

#include <vector>

#include "mrpb/dwa/dwa_planner.hpp"
#include "mrpb/dwa/stop_rotate_controller.hpp"
#include "test_scene.hpp"

namespace mrpb::dwa {
namespace {

const mrpb_pose2 kGoal{2.0, 1.0, 1.0};

struct Recorder {
  std::vector<mrpb_twist2> checked;
  bool verdict = true;
  StopRotateController::CommandCheck fn() {
    return [this](const mrpb_twist2& c) {
      checked.push_back(c);
      return verdict;
    };
  }
};

TEST(DwaStopRotate, LatchesInsideTheToleranceAndUntilANewPlan) {
  StopRotateController c;
  GoalSettings s;
  EXPECT_FALSE(c.isPositionReached(s, {2.3, 1.0, 0.0}, kGoal));
  EXPECT_TRUE(c.isPositionReached(s, {2.15, 1.0, 0.0}, kGoal));
  EXPECT_TRUE(c.isPositionReached(s, {2.3, 1.0, 0.0}, kGoal));  // latched
  c.resetLatching();
  EXPECT_FALSE(c.isPositionReached(s, {2.3, 1.0, 0.0}, kGoal));
  s.latch_xy_goal_tolerance = false;
  EXPECT_TRUE(c.isPositionReached(s, {2.15, 1.0, 0.0}, kGoal));
  EXPECT_FALSE(c.isPositionReached(s, {2.3, 1.0, 0.0}, kGoal));
}

TEST(DwaStopRotate, BrakesFirstWithTheAccelerationLimit) {
  StopRotateController c;
  Recorder r;
  mrpb_twist2 cmd{9, 9, 9};
  ASSERT_TRUE(c.computeCommand({}, {2.0, 1.0, 0.0}, {0.3, 0.0, 0.7}, kGoal, 0.2, r.fn(), cmd));
  EXPECT_EQ(cmd.vx, 0.0);               // 0.3 - 2.5*0.2 < 0
  EXPECT_NEAR(cmd.omega, 0.06, 1e-12);  // 0.7 - 3.2*0.2
  EXPECT_FALSE(c.rotating());
  ASSERT_TRUE(c.computeCommand({}, {2.0, 1.0, 0.0}, {-0.8, 0.0, 0.0}, kGoal, 0.2, r.fn(), cmd));
  EXPECT_NEAR(cmd.vx, -0.3, 1e-12);
  EXPECT_EQ(r.checked.size(), 2u);
}

TEST(DwaStopRotate, RotatesWithinAccelerationAndStoppingLimits) {
  StopRotateController c;
  Recorder r;
  mrpb_twist2 cmd;
  // Yaw error +1.0 from standstill: min(1, max(0.4, 1)) = 1, then reachable 0 + 0.64.
  ASSERT_TRUE(c.computeCommand({}, {2.0, 1.0, 0.0}, {0.05, 0, 0}, kGoal, 0.2, r.fn(), cmd));
  EXPECT_TRUE(c.rotating());
  EXPECT_EQ(cmd.vx, 0.0);
  EXPECT_NEAR(cmd.omega, 0.64, 1e-12);
  // Error 0.2 at 0.64 rad/s: max(0.4, 0.2) = 0.4, inside [0, 1.28], below sqrt(1.28).
  ASSERT_TRUE(c.computeCommand({}, {2.0, 1.0, 0.8}, {0, 0, 0.64}, kGoal, 0.2, r.fn(), cmd));
  EXPECT_NEAR(cmd.omega, 0.4, 1e-12);
  // Error -0.15 at 0.9 rad/s: 0.4 lies in the reachable [0.26, 1.54] and under sqrt(0.96).
  ASSERT_TRUE(c.computeCommand({}, {2.0, 1.0, 1.15}, {0, 0, 0.9}, kGoal, 0.2, r.fn(), cmd));
  EXPECT_NEAR(cmd.omega, -0.4, 1e-12);
  // Error 0.3 at 1.0 rad/s with a slow 0.5 rad/s^2: the reachable minimum 0.9 is capped by
  // the stopping speed sqrt(2 * 0.5 * 0.3).
  GoalSettings slow;
  slow.acc_lim_theta = 0.5;
  ASSERT_TRUE(c.computeCommand(slow, {2.0, 1.0, 0.7}, {0, 0, 1.0}, kGoal, 0.2, r.fn(), cmd));
  EXPECT_NEAR(cmd.omega, std::sqrt(0.3), 1e-12);
  // Within the yaw tolerance: zero, and the rotation phase ends.
  ASSERT_TRUE(c.computeCommand({}, {2.0, 1.0, 0.95}, {0, 0, 0.4}, kGoal, 0.2, r.fn(), cmd));
  EXPECT_EQ(cmd.omega, 0.0);
  EXPECT_FALSE(c.rotating());
}

TEST(DwaStopRotate, CommandInCollisionFailsWithZero) {
  StopRotateController c;
  Recorder r;
  r.verdict = false;
  mrpb_twist2 cmd{1, 1, 1};
  EXPECT_FALSE(c.computeCommand({}, {2.0, 1.0, 0.0}, {0, 0, 0}, kGoal, 0.2, r.fn(), cmd));
  EXPECT_EQ(cmd.omega, 0.0);
  EXPECT_EQ(cmd.vx, 0.0);
}

TEST(DwaStopRotate, GoalReachedNeedsYawAndStandstill) {
  StopRotateController c;
  const GoalSettings s;
  EXPECT_FALSE(c.isGoalReached(s, {2.1, 1.0, 0.5}, {0, 0, 0}, kGoal));
  EXPECT_FALSE(c.isGoalReached(s, {2.1, 1.0, 1.05}, {0.2, 0, 0}, kGoal));
  EXPECT_TRUE(c.isGoalReached(s, {2.1, 1.0, 1.05}, {0.05, 0, 0.05}, kGoal));
}

TEST(DwaStopRotate, PlannerTurnsInPlaceAtTheGoal) {
  testing::TestMap map(110, 110, 0.05, -0.75, -1.75);
  DwaPlanner planner(mrpb_robot_default());
  std::vector<mrpb_pose2> plan = testing::straightPlan(0.0, 1.0, 2.0, 1.0, 0.05);
  plan.back().theta = 1.0;
  planner.setPlan(plan);
  const PlanOutcome out =
      planner.plan(testing::observation({1.9, 1.0, 0.0}, {0, 0, 0}, map, plan), Params{});
  ASSERT_TRUE(out.ok);
  EXPECT_EQ(out.mode, Mode::kStopRotate);
  EXPECT_EQ(out.command.vx, 0.0);
  EXPECT_NEAR(out.command.omega, 0.64, 1e-12);
  const PlanOutcome done =
      planner.plan(testing::observation({1.9, 1.0, 0.98}, {0, 0, 0.05}, map, plan), Params{});
  EXPECT_TRUE(done.ok);
  EXPECT_EQ(done.mode, Mode::kGoalReached);
  EXPECT_EQ(done.command.omega, 0.0);
}

}  // namespace
}  // namespace mrpb::dwa

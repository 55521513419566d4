// Pruning and windowing of the global plan, and the local goal's yaw.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "mrpb/teb/plan_window.hpp"

namespace mrpb::teb {
namespace {

std::vector<Pose2> lineAlongX(int n, double step) {
  std::vector<Pose2> p;
  for (int i = 0; i < n; ++i) p.push_back({step * i, 0.0, 0.0});
  return p;
}

TEST(PlanWindow, PruneDropsPosesBeforeTheFirstOneNearTheRobot) {
  std::vector<Pose2> plan = lineAlongX(50, 0.1);
  prunePlan(plan, {2.0, 0.0, 0.0}, 1.0);
  EXPECT_NEAR(plan.front().x, 1.1, 1e-12);  // the first pose closer than 1 m
  std::vector<Pose2> far = lineAlongX(5, 0.1);
  prunePlan(far, {10.0, 0.0, 0.0}, 1.0);
  EXPECT_EQ(far.size(), 5u);  // nothing near: unchanged
}

TEST(PlanWindow, StartsAtTheRobotAndStopsAtTheLookaheadLength) {
  const std::vector<Pose2> plan = lineAlongX(100, 0.125);
  const PlanWindow w = planWindow(plan, {1.27, 0.05, 0.3}, {3.0, 10.0, true});
  EXPECT_EQ(w.poses.front().x, 1.27);
  EXPECT_EQ(w.poses.front().theta, 0.3);
  // From x = 1.25, TEB counts the step into the first pose too and stops after the pose that
  // brings the length past 3 m: 1.25 + 3 = 4.25.
  EXPECT_DOUBLE_EQ(w.poses.back().x, 4.25);
  EXPECT_FALSE(w.reaches_plan_end);
  EXPECT_NEAR(w.poses.back().theta, 0.0, 1e-12);
}

TEST(PlanWindow, StopsAtEightyFivePercentOfTheCostmapHalfSize) {
  const std::vector<Pose2> plan = lineAlongX(100, 0.125);
  const PlanWindow w = planWindow(plan, {0.0, 0.0, 0.0}, {0.0, 2.0, true});
  // 0.85 * 2.0 = 1.7 m; TEB also takes the first pose beyond it.
  EXPECT_DOUBLE_EQ(w.poses.back().x, 1.75);
}

TEST(PlanWindow, LocalGoalYawIsTheMeanOfTheNextBearings) {
  // A plan turning left by 90 degrees at x = 1: the window ends just past the corner.
  std::vector<Pose2> plan = lineAlongX(9, 0.125);
  for (int i = 1; i <= 8; ++i) plan.push_back({1.0, 0.125 * i, 0.0});
  const PlanWindow w = planWindow(plan, {0.0, 0.0, 0.0}, {1.0, 2.75, true});
  EXPECT_DOUBLE_EQ(w.poses.back().x, 1.0);
  EXPECT_DOUBLE_EQ(w.poses.back().y, 0.125);
  EXPECT_NEAR(w.poses.back().theta, M_PI / 2, 1e-9);
  const PlanWindow keep = planWindow(plan, {0.0, 0.0, 0.0}, {1.0, 2.75, false});
  EXPECT_EQ(keep.poses.back().theta, 0.0);
}

TEST(PlanWindow, NearThePlanEndTheGoalKeepsItsYaw) {
  std::vector<Pose2> plan = lineAlongX(20, 0.1);
  plan.back().theta = 1.2;
  const PlanWindow w = planWindow(plan, {1.5, 0.0, 0.0}, {3.0, 2.75, true});
  EXPECT_TRUE(w.reaches_plan_end);
  EXPECT_EQ(w.poses.back().theta, 1.2);
  EXPECT_GE(w.poses.size(), 2u);
}

TEST(PlanWindow, ViaPointsAreSpacedAlongTheWindow) {
  const std::vector<Pose2> window = lineAlongX(25, 0.125);
  const std::vector<Vec2> via = viaPoints(window, 1.0);
  ASSERT_EQ(via.size(), 3u);
  EXPECT_NEAR(via[0].x, 1.0, 1e-9);
  EXPECT_NEAR(via[2].x, 3.0, 1e-9);
  EXPECT_TRUE(viaPoints(window, -1.0).empty());
}

}  // namespace
}  // namespace mrpb::teb

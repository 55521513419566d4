#include <gtest/gtest.h>

#include "mrpb/dwa/critics/map_grid_critic.hpp"
#include "mrpb/dwa/critics/oscillation_critic.hpp"
#include "mrpb/dwa/critics/twirling_critic.hpp"
#include "mrpb/dwa/dwa_planner.hpp"
#include "test_scene.hpp"

namespace mrpb::dwa {
namespace {

using testing::TestMap;

Trajectory withVelocity(double vx, double vy, double omega, double cost = 0.0) {
  Trajectory t;
  t.velocity = {vx, vy, omega};
  t.cost = cost;
  return t;
}

TEST(DwaMapGridCritic, LastPoseValueShiftedForwardAndFailuresOnAnyPose) {
  TestMap map(10, 10, 1.0);
  map.set(3, 3, MRPB_COST_LETHAL);
  plugin::CostmapView view(map.view());
  MapGrid grid;
  grid.setTargetCells(view, testing::straightPlan(0.5, 5.5, 9.5, 5.5, 1.0));  // row 5
  MapGridCritic path(&grid, true), nose(&grid, false);
  path.setCostmap(&view);
  nose.setCostmap(&view);
  nose.setXShift(2.0);
  Trajectory t;
  testing::setPoses(t, {{1.5, 1.5, M_PI / 2}, {1.5, 2.5, M_PI / 2}});
  EXPECT_EQ(path.score(t), 3.0);                             // the last pose, row 2
  EXPECT_EQ(nose.score(t), 1.0);                             // 2 m ahead: row 4
  testing::setPoses(t, {{3.5, 3.5, 0.0}, {1.5, 2.5, 0.0}});  // the first pose on the obstacle
  EXPECT_EQ(path.score(t), MapGridCritic::kObstacle);
  EXPECT_EQ(nose.score(t), 4.0);             // shifted to (3.5, 2.5): around the obstacle, no stop
  testing::setPoses(t, {{1.5, 2.5, M_PI}});  // shifted 2 m west: off the map
  EXPECT_EQ(nose.score(t), MapGridCritic::kOffMap);
}

TEST(DwaMapGridCritic, UnreachableRejectsOnlyWithStopOnFailure) {
  TestMap map(10, 10, 1.0);
  for (int y = 0; y < 10; ++y) map.set(5, y, MRPB_COST_LETHAL);  // splits the map
  plugin::CostmapView view(map.view());
  MapGrid grid;
  grid.setLocalGoal(view, testing::straightPlan(0.5, 0.5, 2.5, 0.5, 1.0));
  MapGridCritic goal(&grid, true), front(&grid, false);
  goal.setCostmap(&view);
  front.setCostmap(&view);
  Trajectory t;
  testing::setPoses(t, {{7.5, 0.5, 0.0}});
  EXPECT_EQ(goal.score(t), MapGridCritic::kUnreachable);
  EXPECT_EQ(front.score(t), grid.unreachableCellCosts());
}

TEST(DwaAlignment, CheatFactorSwitchesAlignmentOffNearTheLocalGoal) {
  TestMap map(110, 110, 0.05, -2.75, -2.75);
  DwaPlanner planner(mrpb_robot_default());
  Params p;
  const auto far = testing::straightPlan(0, 0, 2, 0, 0.05);
  planner.plan(testing::observation({0, 0, 0}, {0, 0, 0}, map, far), p);
  EXPECT_DOUBLE_EQ(planner.alignmentScale(), 0.05 * 32);
  // The plan ends 0.3 m away: inside forward_point_distance (0.325) with cheat_factor 1.
  DwaPlanner near(mrpb_robot_default());
  const auto close = testing::straightPlan(0, 0, 0.3, 0, 0.05);
  near.plan(testing::observation({0, 0, 0}, {0, 0, 0}, map, close), p);
  EXPECT_EQ(near.alignmentScale(), 0.0);
  p.cheat_factor = 0.5;  // now 0.3^2 > 0.325^2 * 0.5
  near.plan(testing::observation({0, 0, 0}, {0, 0, 0}, map, close), p);
  EXPECT_DOUBLE_EQ(near.alignmentScale(), 0.05 * 32);
}

TEST(DwaOscillation, ReversingLatchesTheNewDirectionUntilTheRobotMoves) {
  OscillationCritic osc;
  osc.setResetThresholds(0.05, 0.2);
  osc.updateFlags({0, 0, 0}, withVelocity(0.3, 0, 0), 0.1);
  EXPECT_EQ(osc.score(withVelocity(-0.1, 0, 0)), 0.0);
  osc.updateFlags({0.01, 0, 0}, withVelocity(-0.1, 0, 0), 0.1);  // the flip
  EXPECT_TRUE(osc.only().forward_neg);
  EXPECT_EQ(osc.score(withVelocity(0.2, 0, 0)), OscillationCritic::kRejected);
  EXPECT_EQ(osc.score(withVelocity(-0.2, 0, 0)), 0.0);
  osc.updateFlags({-0.03, 0, 0}, withVelocity(-0.1, 0, 0), 0.1);  // 0.04 m: not yet
  EXPECT_TRUE(osc.only().forward_neg);
  osc.updateFlags({-0.05, 0, 0}, withVelocity(-0.1, 0, 0), 0.1);  // 0.06 m: reset
  EXPECT_FALSE(osc.only().forward_neg);
  EXPECT_EQ(osc.score(withVelocity(0.2, 0, 0)), 0.0);
}

TEST(DwaOscillation, RotationFlipsCountOnlyWhenBarelyTranslating) {
  OscillationCritic osc;
  osc.updateFlags({0, 0, 0}, withVelocity(0.3, 0, 0.5), 0.1);
  osc.updateFlags({0, 0, 0}, withVelocity(0.3, 0, -0.5), 0.1);
  EXPECT_FALSE(osc.only().rot_neg);
  osc.updateFlags({0, 0, 0}, withVelocity(0.0, 0, 0.5), 0.1);
  osc.updateFlags({0, 0, 0}, withVelocity(0.05, 0, -0.5), 0.1);
  EXPECT_TRUE(osc.only().rot_neg);
  EXPECT_EQ(osc.score(withVelocity(0.0, 0, 0.4)), OscillationCritic::kRejected);
  osc.updateFlags({0, 0, 0.25}, withVelocity(0.0, 0, -0.5), 0.1);  // turned 0.25 > 0.2
  EXPECT_FALSE(osc.only().rot_neg);
}

TEST(DwaOscillation, RejectedChoicesAndNewPlansLeaveOrClearFlags) {
  OscillationCritic osc;
  osc.updateFlags({0, 0, 0}, withVelocity(0.3, 0, 0), 0.1);
  osc.updateFlags({0, 0, 0}, withVelocity(-0.3, 0, 0, -7.0), 0.1);  // nothing chosen
  EXPECT_FALSE(osc.only().forward_neg);
  osc.updateFlags({0, 0, 0}, withVelocity(-0.3, 0, 0), 0.1);
  EXPECT_TRUE(osc.only().forward_neg);
  osc.resetFlags();
  EXPECT_FALSE(osc.only().forward_neg);
  osc.updateFlags({0, 0, 0}, withVelocity(0.3, 0, 0), 0.1);  // history cleared too
  EXPECT_FALSE(osc.only().forward_pos);
}

TEST(DwaTwirling, CostIsTheRotationalSpeed) {
  TwirlingCritic tw;
  EXPECT_EQ(tw.score(withVelocity(0.3, 0, -0.7)), 0.7);
  EXPECT_EQ(tw.score(withVelocity(0.3, 0, 0.0)), 0.0);
}

}  // namespace
}  // namespace mrpb::dwa

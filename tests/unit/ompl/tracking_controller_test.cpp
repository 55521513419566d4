#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "mrpb/ompl_local/tracking_controller.hpp"

namespace mrpb::ompl_local {
namespace {

const VelocityLimits kLimits{-0.2, 0.55, 1.0, 2.5, 3.2};
constexpr double kPeriod = 0.2;

std::vector<PathPoint> lShape() {
  std::vector<PathPoint> path;
  for (int i = 0; i <= 40; ++i) path.push_back({0.05 * i, 0.0, 0.0, false});
  for (int i = 1; i <= 40; ++i) path.push_back({2.0, 0.05 * i, std::numbers::pi / 2, false});
  return path;
}

// The distance field of a square costmap of 5 cm cells with its corner at (x0, y0), lethal where
// `lethal(centre)` holds at a cell's centre.
template <class Lethal>
DistanceField lethalField(int cells, double x0, double y0, Lethal lethal) {
  std::vector<std::uint8_t> costs(cells * cells, MRPB_COST_FREE);
  for (int my = 0; my < cells; ++my) {
    for (int mx = 0; mx < cells; ++mx) {
      if (lethal(mrpb_point2{x0 + (mx + 0.5) * 0.05, y0 + (my + 0.5) * 0.05}))
        costs[my * cells + mx] = 254;
    }
  }
  DistanceField field;
  field.build({sizeof(mrpb_costmap_view), static_cast<std::uint32_t>(cells),
               static_cast<std::uint32_t>(cells), 0.05, x0, y0, costs.data()},
              {});
  return field;
}

// Drives the controller in closed loop with the unicycle model; checks every command.
void driveAndCheck(TrackingController& c, mrpb_pose2 pose, int steps, double slack) {
  mrpb_twist2 measured{0.0, 0.0, 0.0};
  for (int i = 0; i < steps; ++i) {
    const mrpb_twist2 cmd = c.command(pose, measured, slack);
    ASSERT_LE(cmd.vx, kLimits.max_v + 1e-12);
    ASSERT_GE(cmd.vx, kLimits.min_v - 1e-12);
    ASSERT_LE(std::abs(cmd.omega), kLimits.max_omega + 1e-12);
    ASSERT_LE(std::abs(cmd.vx - measured.vx), kLimits.acc_v * kPeriod + 1e-12) << i;
    ASSERT_LE(std::abs(cmd.omega - measured.omega), kLimits.acc_omega * kPeriod + 1e-12) << i;
    ASSERT_EQ(cmd.vy, 0.0);
    pose = advanceArc(pose, cmd.vx, cmd.omega, kPeriod);
    measured = cmd;
  }
}

TEST(TrackingController, RespectsVelocityAndAccelerationLimits) {
  TrackingController c(kLimits, kPeriod, TrackingDef{});
  c.setPath(lShape(), true, std::numbers::pi / 2);
  driveAndCheck(c, {0.0, 0.05, 0.3}, 80, 1.0);
}

TEST(TrackingController, LimitsHoldFromAFastMeasuredVelocity) {
  TrackingController c(kLimits, kPeriod, TrackingDef{});
  c.setPath(lShape(), false, 0.0);
  // Measured beyond the limits (overshoot): the command stays inside both windows.
  const mrpb_twist2 cmd = c.command({0.0, 0.0, 2.5}, {0.9, 0.0, -1.5}, 1.0);
  EXPECT_LE(cmd.vx, kLimits.max_v);
  EXPECT_GE(cmd.vx, kLimits.max_v - kLimits.acc_v * kPeriod);
  EXPECT_GE(cmd.omega, -kLimits.max_omega);
  EXPECT_LE(cmd.omega, -kLimits.max_omega + kLimits.acc_omega * kPeriod);
}

TEST(TrackingController, ReachesTheGoalAndAlignsItsHeading) {
  TrackingController c(kLimits, kPeriod, TrackingDef{});
  c.setPath(lShape(), true, std::numbers::pi);
  mrpb_pose2 pose{0.0, 0.0, 0.0};
  mrpb_twist2 measured{0.0, 0.0, 0.0};
  for (int i = 0; i < 200; ++i) {
    measured = c.command(pose, measured, 1.0);
    pose = advanceArc(pose, measured.vx, measured.omega, kPeriod);
  }
  EXPECT_NEAR(pose.x, 2.0, 0.1);
  EXPECT_NEAR(pose.y, 2.0, 0.1);
  EXPECT_NEAR(std::remainder(pose.theta - std::numbers::pi, 2 * std::numbers::pi), 0.0, 0.1);
  EXPECT_NEAR(measured.vx, 0.0, 1e-9);
}

// A block fills the inside of the L's corner, its own corner 0.25 m from both legs of the path
// (so the path keeps the checker's 0.19 m, clearance being measured to the cells' squares).
// Pursuing a lookahead point beyond the corner cuts it; the pursuit arc check keeps the robot on
// valid ground all the way.
TEST(TrackingController, DoesNotCutACornerIntoAnObstacle) {
  const DistanceField field = lethalField(100, -0.5, -2.0, [](mrpb_point2 c) {
    return c.x >= 1.0 && c.x <= 1.75 && c.y >= 0.25 && c.y <= 2.5;
  });
  const ClearanceChecker checker(field, 0.19);
  for (const PathPoint& p : lShape()) ASSERT_TRUE(checker.isValid(p.x, p.y)) << p.x << ", " << p.y;

  TrackingController c(kLimits, kPeriod, TrackingDef{});
  c.setPath(lShape(), true, std::numbers::pi / 2);
  mrpb_pose2 pose{0.0, 0.0, 0.0};
  mrpb_twist2 measured{0.0, 0.0, 0.0};
  for (int i = 0; i < 100; ++i) {
    measured = c.command(pose, measured, 1.0, &checker);
    for (int k = 1; k <= 4; ++k) {  // between the periods too
      const mrpb_pose2 q = advanceArc(pose, measured.vx, measured.omega, kPeriod * k / 4);
      ASSERT_TRUE(checker.isValid(q.x, q.y)) << "step " << i << " at (" << q.x << ", " << q.y
                                             << "), clearance " << field.clearance(q.x, q.y);
    }
    pose = advanceArc(pose, measured.vx, measured.omega, kPeriod);
  }
  EXPECT_NEAR(pose.x, 2.0, 0.1);
  EXPECT_NEAR(pose.y, 2.0, 0.1);
}

// Off its path with a wall between it and every path point (barn_f25_s2_21, ompl_geometric): no
// pursuit arc is valid, and the robot turns on the spot (here: stands, the point is straight
// ahead) instead of driving the nearest one.
TEST(TrackingController, TurnsOnTheSpotWhenNoPursuitArcIsValid) {
  const DistanceField field =
      lethalField(60, -0.5, -1.0, [](mrpb_point2 c) { return c.y >= 0.15 && c.y <= 0.3; });
  const ClearanceChecker checker(field, 0.19);
  const mrpb_pose2 pose{1.0, 0.65, -std::numbers::pi / 2};
  ASSERT_TRUE(checker.isValid(pose.x, pose.y));
  std::vector<PathPoint> path;
  for (int i = 0; i <= 40; ++i) path.push_back({0.05 * i, 0.0, 0.0, false});
  TrackingController c(kLimits, kPeriod, TrackingDef{});
  c.setPath(path, true, 0.0);
  const mrpb_twist2 cmd = c.command(pose, {0.0, 0.0, 0.0}, 1.0, &checker);
  EXPECT_EQ(cmd.vx, 0.0);
}

// A path that starts at the robot and runs behind it, a wall close ahead (a BARN detour path,
// barn_f20_s2_21): every pursuit arc runs into the wall, and the nearest path point is the
// robot's own position, whose bearing atan2(0, 0) read "straight ahead": the robot drove into
// the wall. It must turn toward the path instead.
TEST(TrackingController, TurnsTowardAPathBehindWhenOnlyItsOwnPointIsClear) {
  const DistanceField field =
      lethalField(60, -1.0, -1.5, [](mrpb_point2 c) { return c.x >= -0.3 && c.x <= -0.25; });
  const ClearanceChecker checker(field, 0.19);
  const mrpb_pose2 pose{0.0, 0.0, std::numbers::pi};
  ASSERT_TRUE(checker.isValid(pose.x, pose.y));
  std::vector<PathPoint> path;
  for (int i = 0; i <= 20; ++i) path.push_back({0.05 * i, 0.0, 0.0, false});
  TrackingController c(kLimits, kPeriod, TrackingDef{});
  c.setPath(path, false, 0.0);
  const mrpb_twist2 cmd = c.command(pose, {0.0, 0.0, 0.0}, 1.0, &checker);
  EXPECT_EQ(cmd.vx, 0.0);
  EXPECT_NE(cmd.omega, 0.0);
}

TEST(TrackingController, ReversesOnABackwardSegment) {
  std::vector<PathPoint> path;
  for (int i = 0; i <= 20; ++i) path.push_back({-0.05 * i, 0.0, 0.0, true});
  TrackingController c(kLimits, kPeriod, TrackingDef{});
  c.setPath(path, true, 0.0);
  mrpb_pose2 pose{0.0, 0.0, 0.0};
  mrpb_twist2 measured{0.0, 0.0, 0.0};
  for (int i = 0; i < 10; ++i) {
    measured = c.command(pose, measured, 1.0);
    EXPECT_LE(measured.vx, 0.0);
    pose = advanceArc(pose, measured.vx, measured.omega, kPeriod);
  }
  EXPECT_LT(pose.x, -0.2);
  EXPECT_NEAR(pose.y, 0.0, 0.02);
}

}  // namespace
}  // namespace mrpb::ompl_local

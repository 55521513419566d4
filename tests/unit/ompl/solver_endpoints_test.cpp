// Queries whose start or goal OMPL would reject end at once with a path or a clean "no path":
// an invalid goal used to make RRTConnect wait inside OMPL (PlannerInputStates::nextGoal sleeps
// 10 ms per termination check), which hung whole episodes.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <numbers>

#include "log_capture.hpp"
#include "mrpb/ompl_local/control_solver.hpp"
#include "mrpb/ompl_local/geometric_solver.hpp"
#include "mrpb/ompl_local/unicycle.hpp"
#include "wall_scene.hpp"

namespace mrpb::ompl_local {
namespace {

constexpr double kPi = std::numbers::pi;
const mrpb_robot kRobot = mrpb_robot_default();

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct Wall {
  ompl_test::WallScene scene;
  DistanceField field;
  ClearanceChecker checker{field, kRobot.radius + 0.02};
  Wall() { field.build(scene.obs.local_costmap, {}); }
};

// OMPL's SO2 range is [-pi, pi): a global path heading along -x has yaw atan2(0, -1) = pi,
// which OMPL rejected as out of bounds.
TEST(Yaw, NormalizedIntoOmplsHalfOpenRange) {
  EXPECT_EQ(normalizeAngle(kPi), -kPi);
  EXPECT_EQ(normalizeAngle(-kPi), -kPi);
  EXPECT_EQ(normalizeAngle(3.0 * kPi), -kPi);
  EXPECT_NEAR(normalizeAngle(3.142), 3.142 - 2.0 * kPi, 1e-12);
  EXPECT_NEAR(normalizeAngle(0.5 + 4.0 * kPi), 0.5, 1e-12);
  EXPECT_LT(normalizeAngle(std::nextafter(kPi, 0.0)), kPi);
}

TEST(GeometricSolver, GoalYawOfExactlyPiIsAValidGoal) {
  const Wall w;
  ompl_test::LogCapture log;
  GeometricSolverDef def;
  def.iterations = 2000;
  const GeometricQuery query{{0.0, 0.0, 0.0}, {2.0, 0.0, kPi}, 7};
  const auto sol = solveGeometric(def, query, w.checker, log.host());
  ASSERT_TRUE(sol.has_value());
  EXPECT_TRUE(sol->exact);
  EXPECT_TRUE(log.messages().empty()) << log.messages().front();
}

TEST(ControlSolver, StartYawOfExactlyPiIsAValidStart) {
  const Wall w;
  ControlSolverDef def;
  const ControlQuery query{{0.0, 0.0, kPi, 0.0, 0.0}, {-1.5, 0.0, kPi}, 0.2, 5};
  const auto sol = solveControl(def, query, VelocityLimits::of(kRobot), w.checker, Host(nullptr));
  ASSERT_TRUE(sol.has_value());
  EXPECT_TRUE(sol->exact) << "gap " << sol->goal_distance;
}

// SST warned "No optimization object set" when it had no objective; it has path length, and
// still stops at its first exact solution (well inside the budget).
TEST(ControlSolver, SstRunsWithoutWarningsAndStopsAtItsFirstSolution) {
  const Wall w;
  ompl_test::LogCapture log;
  ControlSolverDef def;
  def.iterations = 4000;
  const ControlQuery query{{0.0, 0.0, 0.0, 0.0, 0.0}, {2.0, 0.0, 0.0}, 0.2, 5};
  const auto sol = solveControl(def, query, VelocityLimits::of(kRobot), w.checker, log.host());
  ASSERT_TRUE(sol.has_value());
  EXPECT_TRUE(sol->exact);
  EXPECT_LT(sol->iterations, def.iterations);
  EXPECT_TRUE(log.messages().empty()) << log.messages().front();
}

TEST(GeometricSolver, AnInvalidGoalOrStartIsNoPathWithoutWaiting) {
  const Wall w;
  GeometricSolverDef def;
  def.iterations = 300;  // the wait was 10 ms per check: 3 s
  const mrpb_pose2 free{0.0, 0.0, 0.0}, in_wall{1.05, 0.0, 0.0}, off_map{3.5, 0.0, 0.0};
  for (const auto& [start, goal] :
       {std::pair{free, in_wall}, std::pair{free, off_map}, std::pair{in_wall, free}}) {
    const auto t0 = std::chrono::steady_clock::now();
    EXPECT_FALSE(solveGeometric(def, {start, goal, 7}, w.checker, Host(nullptr)).has_value());
    EXPECT_LT(secondsSince(t0), 1.0) << "goal (" << goal.x << ", " << goal.y << ")";
  }
}

TEST(ControlSolver, AnInvalidGoalIsNoPath) {
  const Wall w;
  const ControlQuery query{{0.0, 0.0, 0.0, 0.0, 0.0}, {1.05, 0.0, 0.0}, 0.2, 5};
  EXPECT_FALSE(solveControl({}, query, VelocityLimits::of(kRobot), w.checker, Host(nullptr)));
}

// A goal walled in on every side: RRTConnect never connects, so only the budget ends the solve;
// a budget far beyond any sensible one is cut by the wall-clock backstop. (Checks two cells apart
// keep the walled-off goal from being recognised before the search: see reachability_test.cpp.)
TEST(GeometricSolver, TheWallClockBackstopEndsAnUnboundedSolve) {
  ompl_test::WallScene scene(false);
  for (int my = 0; my < scene.kCells; ++my) {
    for (int mx = 0; mx < scene.kCells; ++mx) {
      const double x = -2.75 + (mx + 0.5) * scene.kRes, y = -2.75 + (my + 0.5) * scene.kRes;
      const double ring = std::max(std::abs(x - 1.5), std::abs(y));
      if (ring >= 0.6 && ring <= 0.7) scene.costs[my * scene.kCells + mx] = MRPB_COST_LETHAL;
    }
  }
  DistanceField field;
  field.build(scene.obs.local_costmap, {});
  const ClearanceChecker checker(field, kRobot.radius + 0.02);
  ompl_test::LogCapture log;
  GeometricSolverDef def;
  def.iterations = 10000000;
  def.wall_backstop = 0.05;
  def.check_step = 2.0 * scene.kRes;
  const auto t0 = std::chrono::steady_clock::now();
  const auto sol = solveGeometric(def, {{-1.5, 0.0, 0.0}, {1.5, 0.0, 0.0}, 7}, checker, log.host());
  EXPECT_LT(secondsSince(t0), 1.0);
  EXPECT_FALSE(sol && sol->exact);
  ASSERT_FALSE(log.messages().empty());
  EXPECT_NE(log.messages().back().find("backstop"), std::string::npos) << log.messages().back();
}

}  // namespace
}  // namespace mrpb::ompl_local

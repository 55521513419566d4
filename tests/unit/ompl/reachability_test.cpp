// The flood that tells an unreachable local goal before a search spends its budget on it: it
// must never call a reachable goal unreachable (else a planner loses paths it had), and a goal
// walled off must send the solvers to the nearest reached point, marked approximate.
#include "mrpb/ompl_local/reachability.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <random>

#include "log_capture.hpp"
#include "mrpb/ompl_local/control_solver.hpp"
#include "mrpb/ompl_local/geometric_solver.hpp"
#include "mrpb/ompl_local/unicycle.hpp"
#include "wall_scene.hpp"

namespace mrpb::ompl_local {
namespace {

const mrpb_robot kRobot = mrpb_robot_default();
constexpr int kN = ompl_test::WallScene::kCells;
constexpr double kRes = ompl_test::WallScene::kRes;

double cellCentre(int i) { return -2.75 + (i + 0.5) * kRes; }

void fillLethal(ompl_test::WallScene& scene, double x0, double y0, double x1, double y1) {
  for (int my = 0; my < kN; ++my) {
    for (int mx = 0; mx < kN; ++mx) {
      const double x = cellCentre(mx), y = cellCentre(my);
      if (x >= x0 && x <= x1 && y >= y0 && y <= y1) scene.costs[my * kN + mx] = MRPB_COST_LETHAL;
    }
  }
}

// A 1.2 m box of 0.1 m walls around (1.5, 0): the goal inside is valid and cannot be reached.
struct Boxed {
  ompl_test::WallScene scene{false};
  DistanceField field;
  ClearanceChecker checker{field, kRobot.radius + 0.02};
  Boxed() {
    fillLethal(scene, 0.9, -0.6, 2.1, -0.5);
    fillLethal(scene, 0.9, 0.5, 2.1, 0.6);
    fillLethal(scene, 0.9, -0.6, 1.0, 0.6);
    fillLethal(scene, 2.0, -0.6, 2.1, 0.6);
    field.build(scene.obs.local_costmap, {});
  }
};

TEST(Reachability, OpenFloorReachesTheGoal) {
  ompl_test::WallScene scene(false);
  DistanceField field;
  field.build(scene.obs.local_costmap, {});
  const ClearanceChecker checker(field, kRobot.radius);
  const Reachability reach(checker, {0.0, 0.0}, {2.0, 1.0}, 0.1);
  EXPECT_TRUE(reach.goalMayBeReached());
  EXPECT_FALSE(detourFor(checker, {0.0, 0.0}, {2.0, 1.0}, 0.1, 0.05).has_value());
}

TEST(Reachability, BoxedGoalIsUnreachableAndTheDetourLiesOutsideTheBox) {
  const Boxed b;
  ASSERT_TRUE(b.checker.isValid(1.5, 0.0));
  const Reachability reach(b.checker, {0.0, 0.0}, {1.5, 0.0}, 0.1);
  EXPECT_FALSE(reach.goalMayBeReached());
  const std::optional<Point2> near = reach.nearestReached();
  ASSERT_TRUE(near.has_value());
  EXPECT_TRUE(b.checker.isValid(near->x, near->y));
  EXPECT_TRUE(near->x < 0.9 || near->x > 2.1 || std::abs(near->y) > 0.6)
      << near->x << " " << near->y;
  // Checks further apart than a cell could jump a wall: then nothing is claimed.
  EXPECT_FALSE(detourFor(b.checker, {0.0, 0.0}, {1.5, 0.0}, 0.1, 2.0 * kRes).has_value());
  EXPECT_TRUE(detourFor(b.checker, {0.0, 0.0}, {1.5, 0.0}, 0.1, kRes).has_value());
}

TEST(Reachability, AGapInTheBoxIsFound) {
  Boxed b;
  for (int my = 0; my < kN; ++my) {  // a 0.6 m door in the left wall
    for (int mx = 0; mx < kN; ++mx) {
      if (std::abs(cellCentre(my)) < 0.3 && cellCentre(mx) > 0.85 && cellCentre(mx) < 1.05)
        b.scene.costs[my * kN + mx] = MRPB_COST_FREE;
    }
  }
  b.field.build(b.scene.obs.local_costmap, {});
  EXPECT_TRUE(Reachability(b.checker, {0.0, 0.0}, {1.5, 0.0}, 0.1).goalMayBeReached());
}

// Valid cell centres joined through 4-neighbours are joined by valid segments (the clearance is
// linear between them): wherever such a chain joins start and goal, the flood must reach it.
TEST(Reachability, NeverMissesAGoalJoinedThroughValidCentres) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> at(-2.5, 2.5), size(0.05, 0.6);
  int joined = 0, apart = 0;
  for (int world = 0; world < 20; ++world) {
    ompl_test::WallScene scene(false);
    for (int k = 0; k < 25; ++k) {
      const double x = at(rng), y = at(rng);
      fillLethal(scene, x, y, x + size(rng), y + size(rng));
    }
    DistanceField field;
    field.build(scene.obs.local_costmap, {});
    const ClearanceChecker checker(field, kRobot.radius);
    auto valid = [&](int mx, int my) { return checker.isValid(cellCentre(mx), cellCentre(my)); };
    std::uniform_int_distribution<int> cell(0, kN - 1);
    for (int pair = 0; pair < 10; ++pair) {
      int sx = cell(rng), sy = cell(rng);
      while (!valid(sx, sy)) sx = cell(rng), sy = cell(rng);
      std::vector<bool> seen(kN * kN, false);
      std::deque<int> queue{sy * kN + sx};
      seen[sy * kN + sx] = true;
      while (!queue.empty()) {
        const int c = queue.front();
        queue.pop_front();
        const int cx = c % kN, cy = c / kN;
        const int next[4][2] = {{cx + 1, cy}, {cx - 1, cy}, {cx, cy + 1}, {cx, cy - 1}};
        for (const auto& n : next) {
          if (n[0] < 0 || n[1] < 0 || n[0] >= kN || n[1] >= kN) continue;
          if (seen[n[1] * kN + n[0]] || !valid(n[0], n[1])) continue;
          seen[n[1] * kN + n[0]] = true;
          queue.push_back(n[1] * kN + n[0]);
        }
      }
      std::vector<int> goals;
      for (int c = 0; c < kN * kN; ++c)
        if (seen[c]) goals.push_back(c);
      for (int k = 0; k < 5; ++k) {
        const int g = goals[std::uniform_int_distribution<std::size_t>(0, goals.size() - 1)(rng)];
        ++joined;
        const Reachability reach(checker, {cellCentre(sx), cellCentre(sy)},
                                 {cellCentre(g % kN), cellCentre(g / kN)}, 0.01);
        EXPECT_TRUE(reach.goalMayBeReached())
            << "world " << world << " start " << sx << "," << sy << " goal cell " << g;
      }
      apart += Reachability(checker, {cellCentre(sx), cellCentre(sy)}, {10.0, 10.0}, 0.01)
                       .goalMayBeReached()
                   ? 0
                   : 1;
    }
  }
  EXPECT_EQ(joined, 1000);  // 20 worlds x 10 starts x 5 goals
  EXPECT_EQ(apart, 200);    // a goal off the window is never within reach
}

TEST(GeometricSolver, BoxedGoalGivesAnApproximatePathToTheDetourWithoutTheWholeBudget) {
  const Boxed b;
  ompl_test::LogCapture log;
  GeometricSolverDef def;
  const auto sol =
      solveGeometric(def, {{0.0, 0.0, 0.0}, {1.5, 0.0, 0.0}, 3}, b.checker, log.host());
  ASSERT_TRUE(sol.has_value());
  EXPECT_FALSE(sol->exact);
  EXPECT_LT(sol->iterations, defaultIterations(def.planner));
  const PathPoint& end = sol->path.back();
  EXPECT_LT(std::hypot(end.x - 1.5, end.y), 1.5);  // it went toward the box
  EXPECT_TRUE(end.x < 0.9 || std::abs(end.y) > 0.6);
}

// teb_ompl asks for no detour: a walled-off goal gives no path, at once.
TEST(GeometricSolver, BoxedGoalWithoutDetourGivesNoPath) {
  const Boxed b;
  ompl_test::LogCapture log;
  GeometricQuery query{{0.0, 0.0, 0.0}, {1.5, 0.0, 0.0}, 3};
  query.detour = false;
  EXPECT_FALSE(solveGeometric(GeometricSolverDef{}, query, b.checker, log.host()).has_value());
}

TEST(ControlSolver, BoxedGoalIsJudgedAgainstTheGoalAskedFor) {
  const Boxed b;
  ControlSolverDef def;
  const ControlQuery query{{0.0, 0.0, 0.0, 0.0, 0.0}, {1.5, 0.0, 0.0}, 0.2, 5};
  const auto sol = solveControl(def, query, VelocityLimits::of(kRobot), b.checker, Host(nullptr));
  ASSERT_TRUE(sol.has_value());
  EXPECT_FALSE(sol->exact);
  const UnicycleState& end = sol->states.back();
  EXPECT_DOUBLE_EQ(sol->goal_distance, std::hypot(end.x - 1.5, end.y));
  EXPECT_GT(sol->goal_distance, 0.5);
}

}  // namespace
}  // namespace mrpb::ompl_local

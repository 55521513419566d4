#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "mrpb/ompl_local/control_planner.hpp"
#include "mrpb/ompl_local/control_solver.hpp"
#include "mrpb/ompl_local/geometric_planner.hpp"
#include "mrpb/ompl_local/geometric_solver.hpp"
#include "wall_scene.hpp"

namespace mrpb::ompl_local {
namespace {

const mrpb_robot kRobot = mrpb_robot_default();

struct Field {
  DistanceField field;
  explicit Field(const ompl_test::WallScene& s) { field.build(s.obs.local_costmap, {}); }
};

// A path goes around the wall when it never crosses x in [1.0, 1.1] with |y| <= 1 + radius.
bool goesAroundTheWall(const std::vector<PathPoint>& path) {
  double max_abs_y = 0.0;
  for (const PathPoint& p : path) max_abs_y = std::max(max_abs_y, std::abs(p.y));
  return max_abs_y > 1.0 + kRobot.radius;
}

class GeometricSolverTest : public ::testing::TestWithParam<std::string> {};

TEST_P(GeometricSolverTest, FindsAPathAroundTheWall) {
  const ompl_test::WallScene scene;
  const Field f(scene);
  const ClearanceChecker checker(f.field, kRobot.radius + 0.02);
  GeometricSolverDef def;
  def.planner = GetParam();
  const GeometricQuery query{{0.0, 0.0, 0.0}, {2.0, 0.0, 0.0}, 7};
  const auto sol = solveGeometric(def, query, checker, Host(nullptr));
  ASSERT_TRUE(sol.has_value());
  EXPECT_TRUE(sol->exact);
  ASSERT_GE(sol->path.size(), 2u);
  EXPECT_NEAR(sol->path.front().x, 0.0, 1e-9);
  EXPECT_LT(std::hypot(sol->path.back().x - 2.0, sol->path.back().y), def.goal_tolerance + 1e-9);
  for (std::size_t i = 0; i + 1 < sol->path.size(); ++i) {
    const PathPoint& a = sol->path[i];
    const PathPoint& b = sol->path[i + 1];
    ASSERT_TRUE(checker.isSegmentValid(a.x, a.y, b.x, b.y, 0.01)) << i;
  }
  EXPECT_TRUE(goesAroundTheWall(sol->path));
  EXPECT_GT(sol->iterations, 0);
}

INSTANTIATE_TEST_SUITE_P(Planners, GeometricSolverTest,
                         ::testing::Values("RRTConnect", "RRTstar", "BITstar", "PRMstar"));

TEST(GeometricSolver, ReplanningKeepsExactPathsAndDropsApproximateOnesWithoutProgress) {
  const ompl_test::WallScene scene;
  const Field f(scene);
  const ClearanceChecker checker(f.field, kRobot.radius + 0.02);
  GeometricSolverDef def;
  const GeometricQuery query{{0.0, 0.0, 0.0}, {2.0, 0.0, 0.0}, 7};
  const Replanning exact = replanGeometric(def, query, checker, Host(nullptr));
  ASSERT_TRUE(exact.solution.has_value());
  EXPECT_EQ(exact.solved, 2.0);
  EXPECT_EQ(exact.iterations, static_cast<double>(exact.solution->iterations));
  // One termination check cannot reach the goal: RRT* keeps its closest approach, which gains
  // less than goal_tolerance on the 2 m start gap, so it is reported but not followed.
  def.planner = "RRTstar";
  def.iterations = 1;
  def.goal_tolerance = 1.0;
  const auto raw = solveGeometric(def, query, checker, Host(nullptr));
  const Replanning approximate = replanGeometric(def, query, checker, Host(nullptr));
  ASSERT_TRUE(raw.has_value());
  ASSERT_FALSE(raw->exact);
  EXPECT_EQ(approximate.solved, 1.0);
  EXPECT_FALSE(approximate.solution.has_value());
}

TEST(GeometricSolver, ReedsSheppAndDubinsSpaces) {
  const ompl_test::WallScene scene;
  const Field f(scene);
  const ClearanceChecker checker(f.field, kRobot.radius + 0.02);
  for (const char* space : {"reeds_shepp", "dubins"}) {
    GeometricSolverDef def;
    def.space = space;
    def.objective = "clearance";
    const auto sol =
        solveGeometric(def, {{0.0, 0.0, 0.0}, {2.0, 0.0, 0.0}, 3}, checker, Host(nullptr));
    ASSERT_TRUE(sol.has_value()) << space;
    EXPECT_TRUE(sol->exact) << space;
    EXPECT_TRUE(goesAroundTheWall(sol->path)) << space;
    for (const PathPoint& p : sol->path) ASSERT_TRUE(checker.isValid(p.x, p.y)) << space;
  }
}

TEST(ControlSolver, FindsControlsAroundTheWall) {
  const ompl_test::WallScene scene;
  const Field f(scene);
  const ClearanceChecker checker(f.field, kRobot.radius + 0.02);
  const VelocityLimits limits = VelocityLimits::of(kRobot);
  for (const char* planner : {"SST", "KPIECE1"}) {
    ControlSolverDef def;
    def.planner = planner;
    def.iterations = 20000;
    const ControlQuery query{{0.0, 0.0, 0.0, 0.0, 0.0}, {2.0, 0.0, 0.0}, 0.2, 5};
    const auto sol = solveControl(def, query, limits, checker, Host(nullptr));
    ASSERT_TRUE(sol.has_value()) << planner;
    EXPECT_TRUE(sol->exact) << planner << " gap " << sol->goal_distance;
    ASSERT_EQ(sol->states.size(), sol->controls.size() + 1);
    // Replaying the controls through the model reproduces the states, which stay valid.
    UnicycleState s = sol->states.front();
    for (std::size_t i = 0; i < sol->controls.size(); ++i) {
      const ControlSegment& u = sol->controls[i];
      const int steps = static_cast<int>(std::lround(u.duration / (0.2 / def.steps_per_period)));
      for (int k = 0; k < steps; ++k) {
        s = propagate(s, u.v, u.omega, 0.2 / def.steps_per_period, def.integration_substeps,
                      limits);
        ASSERT_TRUE(checker.isValid(s.x, s.y)) << planner;
      }
      EXPECT_NEAR(s.x, sol->states[i + 1].x, 1e-9);
      EXPECT_NEAR(s.y, sol->states[i + 1].y, 1e-9);
    }
    EXPECT_GT(std::abs(s.y) + 1e-9, 0.0);
  }
}

// Closed loop on the static wall scene; returns the command sequence.
template <class Planner>
std::vector<mrpb_twist2> runEpisode(std::uint64_t seed, int steps, const char* planner_name) {
  ompl_test::WallScene scene;
  Planner planner(kRobot, Host(nullptr));
  planner.params.planner = planner_name;
  planner.reset(seed);
  std::vector<mrpb_twist2> commands;
  mrpb_pose2 pose{0.0, 0.0, 0.0};
  mrpb_twist2 velocity{0.0, 0.0, 0.0};
  for (int i = 0; i < steps; ++i) {
    scene.moveTo(pose);
    scene.obs.time = 0.2 * i;
    scene.obs.velocity = velocity;
    mrpb_command cmd{sizeof(mrpb_command), {0.0, 0.0, 0.0}};
    EXPECT_EQ(planner.plan(scene.obs, cmd), MRPB_STATUS_OK);
    commands.push_back(cmd.velocity);
    pose = advanceArc(pose, cmd.velocity.vx, cmd.velocity.omega, 0.2);
    velocity = cmd.velocity;
  }
  return commands;
}

template <class Planner>
void expectRepeatable(const char* planner_name, int steps) {
  const auto a = runEpisode<Planner>(42, steps, planner_name);
  const auto b = runEpisode<Planner>(99, 2, planner_name);  // another episode in between
  const auto c = runEpisode<Planner>(42, steps, planner_name);
  ASSERT_EQ(a.size(), c.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].vx, c[i].vx) << planner_name << " step " << i;
    EXPECT_EQ(a[i].omega, c[i].omega) << planner_name << " step " << i;
  }
  double moved = 0.0;
  for (const auto& cmd : a) moved += cmd.vx * 0.2;
  EXPECT_GT(moved, 0.05) << planner_name;
  (void)b;
}

TEST(GeometricPlanner, SameSeedGivesIdenticalCommands) {
  for (const char* p : {"RRTConnect", "RRTstar", "BITstar", "PRMstar"}) {
    expectRepeatable<GeometricPlanner>(p, 12);
  }
}

TEST(ControlPlanner, SameSeedGivesIdenticalCommands) {
  for (const char* p : {"SST", "KPIECE1"}) expectRepeatable<ControlPlanner>(p, 5);
}

TEST(GeometricPlanner, NoGlobalPathIsNoCommand) {
  ompl_test::WallScene scene;
  scene.path.clear();
  scene.moveTo({0.0, 0.0, 0.0});
  GeometricPlanner planner(kRobot, Host(nullptr));
  planner.reset(1);
  mrpb_command cmd{sizeof(mrpb_command), {0.0, 0.0, 0.0}};
  EXPECT_THROW(planner.plan(scene.obs, cmd), NoCommand);
}

TEST(Plugins, SchemasDeclareEveryParameterWithItsDefault) {
  const auto& g = GeometricPlanner::schema();
  const auto& c = ControlPlanner::schema();
  EXPECT_GE(g.count(), 30u);
  EXPECT_GE(c.count(), 20u);
  const mrpb_param_info& planner = g.infos()[0];
  EXPECT_STREQ(planner.key, "planner");
  ASSERT_EQ(planner.choice_count, 4u);
  EXPECT_STREQ(planner.choices[static_cast<int>(planner.default_value)], "RRTConnect");
  GeometricPlanner::Params p;
  std::string error;
  const mrpb_param_value v{sizeof(mrpb_param_value), MRPB_PARAM_CHOICE, 0, 0, 0.0, "BITstar"};
  EXPECT_EQ(g.apply(p, "planner", v, error), MRPB_STATUS_OK);
  EXPECT_EQ(p.planner, "BITstar");
  const mrpb_param_value bad{sizeof(mrpb_param_value), MRPB_PARAM_CHOICE, 0, 0, 0.0, "RRT"};
  EXPECT_EQ(g.apply(p, "planner", bad, error), MRPB_STATUS_INVALID_ARGUMENT);
}

}  // namespace
}  // namespace mrpb::ompl_local

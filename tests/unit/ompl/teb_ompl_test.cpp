#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "mrpb/ompl_local/teb_ompl_planner.hpp"
#include "wall_scene.hpp"

namespace mrpb::ompl_local {
namespace {

const mrpb_robot kRobot = mrpb_robot_default();

double maxAbsY(const teb::Band& band) {
  double m = 0.0;
  for (const Pose2& p : band.poses) m = std::max(m, std::abs(p.y));
  return m;
}

// The global path runs straight through the wall (x 1.0..1.1, |y| <= 1): plain TEB would lay
// its band through it; teb_ompl lays it on the OMPL path around the wall.
TEST(TebOmpl, TheFirstBandGoesAroundTheWallTheGlobalPathCrosses) {
  const ompl_test::WallScene scene;
  TebOmplPlanner planner(kRobot, Host(nullptr));
  planner.reset(3);
  mrpb_command cmd{sizeof(mrpb_command), {0.0, 0.0, 0.0}};
  ASSERT_EQ(planner.plan(scene.obs, cmd), MRPB_STATUS_OK);
  ASSERT_FALSE(planner.path().empty());
  EXPECT_GT(maxAbsY(planner.band()), 1.0 + kRobot.radius);
  for (const Pose2& p : planner.band().poses) {
    EXPECT_FALSE(p.x > 1.0 - kRobot.radius && p.x < 1.1 + kRobot.radius &&
                 std::abs(p.y) < 1.0 + kRobot.radius)
        << p.x << ", " << p.y;
  }
  // TEB may back off a little while it turns toward the detour; never beyond its limits.
  EXPECT_GE(cmd.velocity.vx, -planner.params.max_vel_x_backwards - 1e-9);
  EXPECT_LE(std::abs(cmd.velocity.omega), planner.params.max_vel_theta + 1e-9);
}

TEST(TebOmpl, WithoutObstaclesTheBandFollowsTheGlobalPathLine) {
  const ompl_test::WallScene scene(false);
  TebOmplPlanner planner(kRobot, Host(nullptr));
  planner.reset(3);
  mrpb_command cmd{sizeof(mrpb_command), {0.0, 0.0, 0.0}};
  ASSERT_EQ(planner.plan(scene.obs, cmd), MRPB_STATUS_OK);
  EXPECT_LT(maxAbsY(planner.band()), 0.3);
  EXPECT_GT(cmd.velocity.vx, 0.0);
}

// A local goal short of the wall the global path crosses (as in a partially unknown map, where
// the global planner does not know of it): the band must stop before the wall rather than follow
// the global path through it (laid through the wall, the band was cleared after every call, or
// reset before it, and never got off the wall).
TEST(TebOmpl, TheBandStopsWhereTheGlobalPathRunsIntoAnObstacle) {
  const ompl_test::WallScene scene;
  TebOmplPlanner planner(kRobot, Host(nullptr));
  planner.params.lookahead = 0.6;  // the local goal at x = 0.6, the wall at 1.0
  planner.reset(3);
  mrpb_command cmd{sizeof(mrpb_command), {0.0, 0.0, 0.0}};
  ASSERT_EQ(planner.plan(scene.obs, cmd), MRPB_STATUS_OK);
  ASSERT_FALSE(planner.path().empty());
  // TEB clears a band whose centre line crosses a lethal cell after the call (band_reset).
  ASSERT_GE(planner.band().size(), 3);
  for (const Pose2& p : planner.band().poses) EXPECT_LT(p.x, 1.0) << p.x;
}

// office01add test 2: the robot drove past the end of its OMPL path (which ended at a local goal
// short of the final one) while the host's global path shrank to the goal alone. The goal was
// then taken for the pose the path ends at and dropped, and TEB laid its band back to the old
// path's end behind the robot: it reversed and stalled there.
TEST(TebOmpl, PastItsPathsEndTheBandStillLeadsToTheGoal) {
  ompl_test::WallScene scene(false);
  TebOmplPlanner planner(kRobot, Host(nullptr));
  planner.reset(3);
  mrpb_command cmd{sizeof(mrpb_command), {0.0, 0.0, 0.0}};
  ASSERT_EQ(planner.plan(scene.obs, cmd), MRPB_STATUS_OK);
  const double path_end = planner.path().back().x;
  ASSERT_LT(path_end, scene.goal.x - 1.0);  // a local goal at the lookahead, not the goal
  // The goal closer to the path's end than half the lookahead, which alone asks for no replan.
  scene.goal = {path_end + 1.2, 0.0, 0.0};
  scene.path = {scene.goal};
  scene.moveTo({path_end + 0.3, 0.0, 0.0});
  scene.obs.local_costmap.origin_x = scene.obs.pose.x - 2.75;  // all free: just re-centred
  scene.obs.time = 1.0;
  ASSERT_EQ(planner.plan(scene.obs, cmd), MRPB_STATUS_OK);
  const Pose2& band_end = planner.band().poses.back();
  EXPECT_NEAR(band_end.x, scene.goal.x, 0.1);
  EXPECT_NEAR(band_end.y, scene.goal.y, 0.1);
  EXPECT_GE(cmd.velocity.vx, 0.0);
}

TEST(TebOmpl, SchemaHasTebAndOmplEntries) {
  const auto& s = TebOmplPlanner::schema();
  bool has_dt_ref = false, has_planner = false;
  for (std::uint32_t i = 0; i < s.count(); ++i) {
    has_dt_ref |= std::string(s.infos()[i].key) == "dt_ref";
    has_planner |= std::string(s.infos()[i].key) == "ompl.planner";
  }
  EXPECT_TRUE(has_dt_ref);
  EXPECT_TRUE(has_planner);
}

}  // namespace
}  // namespace mrpb::ompl_local

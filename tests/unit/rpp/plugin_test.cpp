// The RPP plugin through its C ABI.
#include <gtest/gtest.h>

#include <vector>

#include "mrpb/rpp/rpp_plugin.hpp"
#include "planner_scene.hpp"

namespace mrpb::rpp {
namespace {

using mrpb::testing::TestMap;

class RppPlugin : public ::testing::Test {
 protected:
  void SetUp() override {
    planner = desc->create(desc, &robot, nullptr);
    desc->reset(planner, 1);
  }
  void TearDown() override { desc->destroy(planner); }
  mrpb_status plan(const mrpb_pose2& pose, const mrpb_twist2& vel,
                   const std::vector<mrpb_pose2>& path) {
    const mrpb_observation obs = mrpb::testing::observation(pose, vel, map, path);
    cmd = {sizeof(mrpb_command), {0.0, 0.0, 0.0}};
    return desc->plan(planner, &obs, &cmd);
  }

  const mrpb_planner_descriptor* desc = mrpb::descriptorOf<Rpp>();
  const mrpb_robot robot = mrpb_robot_default();
  mrpb_planner* planner = nullptr;
  TestMap map{55, 55, 0.1, -2.75, -2.75};
  mrpb_command cmd{};
};

TEST_F(RppPlugin, CruisesAlongAStraightPath) {
  ASSERT_EQ(plan({0, 0, 0}, {0.5, 0, 0}, mrpb::testing::straightPlan(0, 0, 3, 0, 0.05)),
            MRPB_STATUS_OK);
  EXPECT_NEAR(cmd.velocity.vx, 0.55, 1e-12);
  EXPECT_NEAR(cmd.velocity.omega, 0.0, 1e-12);
}

TEST_F(RppPlugin, TurnsInPlaceTowardAPathBehind) {
  ASSERT_EQ(plan({0, 0, 0}, {0, 0, 0}, mrpb::testing::straightPlan(0, 0, -3, 0, 0.05)),
            MRPB_STATUS_OK);
  EXPECT_EQ(cmd.velocity.vx, 0.0);
  EXPECT_NEAR(std::abs(cmd.velocity.omega), 0.64, 1e-12);  // one period of acceleration
}

TEST_F(RppPlugin, TurnsToTheGoalsYawAtTheGoal) {
  std::vector<mrpb_pose2> path = mrpb::testing::straightPlan(-1, 0, 0.05, 0, 0.05);
  path.back().theta = 1.5;
  ASSERT_EQ(plan({0, 0, 0}, {0, 0, 0.6}, path), MRPB_STATUS_OK);
  EXPECT_EQ(cmd.velocity.vx, 0.0);
  EXPECT_GT(cmd.velocity.omega, 0.6);
}

TEST_F(RppPlugin, RefusesToDriveIntoAWall) {
  for (int my = 0; my < 55; ++my) map.set(33, my, MRPB_COST_LETHAL);  // x = 0.55
  EXPECT_EQ(plan({0, 0, 0}, {0.5, 0, 0}, mrpb::testing::straightPlan(0, 0, 3, 0, 0.05)),
            MRPB_STATUS_NO_COMMAND);
}

TEST_F(RppPlugin, WithoutAPathThereIsNoCommand) {
  EXPECT_EQ(plan({0, 0, 0}, {0, 0, 0}, {}), MRPB_STATUS_NO_COMMAND);
}

}  // namespace
}  // namespace mrpb::rpp

// The MPPI plugin through its C ABI, as the host drives it.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "mrpb/mppi/mppi_plugin.hpp"
#include "planner_scene.hpp"

namespace mrpb::mppi {
namespace {

using mrpb::testing::TestMap;

class MppiPlugin : public ::testing::Test {
 protected:
  void SetUp() override { planner = desc->create(desc, &robot, nullptr); }
  void TearDown() override { desc->destroy(planner); }

  // Drives the planner on a free map along a straight 4 m plan for `calls` periods, feeding
  // each command back as the measured velocity, and returns the commands.
  std::vector<mrpb_twist2> drive(std::uint64_t seed, int calls) {
    desc->reset(planner, seed);
    const TestMap map(55, 55, 0.1, -2.75, -2.75);
    const std::vector<mrpb_pose2> plan = mrpb::testing::straightPlan(0.0, 0.0, 4.0, 0.0, 0.1);
    mrpb_observation obs = mrpb::testing::observation({0.0, 0.0, 0.3}, {0, 0, 0}, map, plan);
    std::vector<mrpb_twist2> commands;
    for (int i = 0; i < calls; ++i) {
      mrpb_command cmd{sizeof(mrpb_command), {0.0, 0.0, 0.0}};
      EXPECT_EQ(desc->plan(planner, &obs, &cmd), MRPB_STATUS_OK) << desc->last_error(planner);
      commands.push_back(cmd.velocity);
      obs.velocity = cmd.velocity;
    }
    return commands;
  }

  const mrpb_planner_descriptor* desc = mrpb::descriptorOf<Mppi>();
  const mrpb_robot robot = mrpb_robot_default();
  mrpb_planner* planner = nullptr;
};

TEST_F(MppiPlugin, TheSameSeedGivesTheSameCommandsBitForBit) {
  const std::vector<mrpb_twist2> a = drive(42, 6), b = drive(42, 6), c = drive(43, 6);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(mrpb_twist2)), 0);
  EXPECT_NE(std::memcmp(a.data(), c.data(), a.size() * sizeof(mrpb_twist2)), 0);
}

TEST_F(MppiPlugin, DrivesAlongAFreePathWithinTheLimits) {
  const std::vector<mrpb_twist2> commands = drive(1, 8);
  for (const mrpb_twist2& c : commands) {
    EXPECT_LE(c.vx, robot.max_vx);
    EXPECT_GE(c.vx, robot.min_vx);
    EXPECT_LE(std::abs(c.omega), robot.max_omega);
  }
  EXPECT_GT(commands.back().vx, 0.1);
  EXPECT_LT(commands.back().omega, 0.0);  // turning from yaw 0.3 back onto the path
}

TEST_F(MppiPlugin, WithoutAPathThereIsNoCommand) {
  desc->reset(planner, 1);
  const TestMap map(55, 55, 0.1, -2.75, -2.75);
  const mrpb_observation obs = mrpb::testing::observation({0, 0, 0}, {0, 0, 0}, map, {});
  mrpb_command cmd{sizeof(mrpb_command), {0.0, 0.0, 0.0}};
  EXPECT_EQ(desc->plan(planner, &obs, &cmd), MRPB_STATUS_NO_COMMAND);
}

TEST_F(MppiPlugin, DeclaresEachCriticsParameters) {
  std::vector<std::string> keys;
  for (std::uint32_t i = 0; i < desc->param_count; ++i) keys.push_back(desc->params[i].key);
  for (const char* key :
       {"batch_size", "critics", "constraint.weight", "cost.critical_cost",
        "obstacles.repulsion_weight", "goal.weight", "goal_angle.weight",
        "path_align.offset_from_furthest", "path_follow.weight", "path_angle.max_angle_to_furthest",
        "prefer_forward.weight", "twirling.weight"})
    EXPECT_NE(std::find(keys.begin(), keys.end(), key), keys.end()) << key;
}

TEST_F(MppiPlugin, SettingTheCriticListReloadsTheCritics) {
  mrpb_param_value v{sizeof(mrpb_param_value),
                     MRPB_PARAM_CHOICE,
                     0,
                     0,
                     0.0,
                     "constraint,obstacles,goal,goal_angle,path_align,path_follow,path_angle,"
                     "prefer_forward"};
  EXPECT_EQ(desc->set_param(planner, "critics", &v), MRPB_STATUS_OK);
  EXPECT_EQ(drive(3, 2).size(), 2u);
}

}  // namespace
}  // namespace mrpb::mppi

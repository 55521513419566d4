// The planner through its C ABI: the statically linked descriptor and the built module.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "mrpb/dwa/dwa_plugin.hpp"
#include "mrpb/plugin_loader.hpp"
#include "test_scene.hpp"

namespace mrpb::dwa {
namespace {

using testing::TestMap;

class DwaAbiTest : public ::testing::Test {
 protected:
  void SetUp() override {
    desc = mrpb::descriptorOf<Dwa>();
    const mrpb_robot robot = mrpb_robot_default();
    planner = desc->create(desc, &robot, nullptr);
    ASSERT_NE(planner, nullptr);
    ASSERT_EQ(desc->reset(planner, 7), MRPB_STATUS_OK);
  }
  void TearDown() override { desc->destroy(planner); }

  // A 1.4 m wide corridor along x around the robot at the origin, the plan down its middle.
  mrpb_status planInCorridor(mrpb_command& cmd) {
    for (int mx = 0; mx < map.width; ++mx) {
      map.set(mx, 41, MRPB_COST_LETHAL);  // y in [-0.70, -0.65)
      map.set(mx, 68, MRPB_COST_LETHAL);  // y in [0.65, 0.70)
    }
    const mrpb_path_view view{sizeof(mrpb_path_view), static_cast<std::uint32_t>(plan.size()),
                              plan.data()};
    EXPECT_EQ(desc->set_global_path(planner, &view), MRPB_STATUS_OK);
    const mrpb_observation obs = testing::observation({0, 0, 0}, {0.3, 0, 0}, map, plan);
    cmd = {sizeof(mrpb_command), {0, 0, 0}};
    return desc->plan(planner, &obs, &cmd);
  }

  double stat(const char* name) {
    auto* ext =
        static_cast<const mrpb_stats_extension*>(desc->get_extension(planner, MRPB_EXT_STATS));
    EXPECT_NE(ext, nullptr);
    for (std::uint32_t i = 0; i < ext->count(planner); ++i) {
      const char* n;
      double v;
      ext->get(planner, i, &n, &v);
      if (std::strcmp(n, name) == 0) return v;
    }
    ADD_FAILURE() << "no statistic " << name;
    return 0.0;
  }

  const mrpb_planner_descriptor* desc = nullptr;
  mrpb_planner* planner = nullptr;
  TestMap map{110, 110, 0.05, -2.75, -2.75};
  std::vector<mrpb_pose2> plan = testing::straightPlan(0, 0, 5, 0, 0.05);
};

TEST_F(DwaAbiTest, DescriptorDeclaresMrpbDefaults) {
  EXPECT_STREQ(desc->id, "dwa");
  auto find = [&](const char* key) -> const mrpb_param_info* {
    for (std::uint32_t i = 0; i < desc->param_count; ++i)
      if (std::strcmp(desc->params[i].key, key) == 0) return &desc->params[i];
    return nullptr;
  };
  ASSERT_NE(find("path_distance_bias"), nullptr);
  EXPECT_EQ(find("path_distance_bias")->default_value, 32.0);
  EXPECT_EQ(find("goal_distance_bias")->default_value, 20.0);
  EXPECT_EQ(find("occdist_scale")->default_value, 0.02);
  EXPECT_EQ(find("vth_samples")->kind, MRPB_PARAM_INT);
  EXPECT_EQ(find("vth_samples")->default_value, 20.0);
  EXPECT_EQ(find("latch_xy_goal_tolerance")->default_value, 1.0);
  for (std::uint32_t i = 0; i < desc->param_count; ++i) {
    const mrpb_param_info& p = desc->params[i];
    EXPECT_GT(std::strlen(p.help), 10u) << p.key;
    if (p.kind != MRPB_PARAM_BOOL) {
      EXPECT_LE(p.min_value, p.default_value) << p.key;
      EXPECT_GE(p.max_value, p.default_value) << p.key;
    }
  }
}

TEST_F(DwaAbiTest, CorridorGivesAForwardCommand) {
  mrpb_command cmd;
  ASSERT_EQ(planInCorridor(cmd), MRPB_STATUS_OK) << desc->last_error(planner);
  EXPECT_GT(cmd.velocity.vx, 0.25);
  EXPECT_LE(cmd.velocity.vx, 0.55);
  EXPECT_LT(std::fabs(cmd.velocity.omega), 0.2);
  EXPECT_EQ(cmd.velocity.vy, 0.0);
  EXPECT_EQ(stat("mode"), 0.0);
  EXPECT_EQ(stat("samples"), 3.0 * 21.0);
  EXPECT_GT(stat("valid_samples"), 0.0);
  EXPECT_GE(stat("best_cost"), 0.0);
}

TEST_F(DwaAbiTest, SameInputsGiveTheSameCommand) {
  mrpb_command a, b;
  ASSERT_EQ(planInCorridor(a), MRPB_STATUS_OK);
  ASSERT_EQ(desc->reset(planner, 7), MRPB_STATUS_OK);
  ASSERT_EQ(planInCorridor(b), MRPB_STATUS_OK);
  EXPECT_EQ(std::memcmp(&a.velocity, &b.velocity, sizeof(a.velocity)), 0);
}

TEST_F(DwaAbiTest, BoxedInGivesNoCommand) {
  map.ring(0.0, 0.0, 0.13, 0.23, MRPB_COST_LETHAL);  // every footprint edge cell
  mrpb_command cmd;
  EXPECT_EQ(planInCorridor(cmd), MRPB_STATUS_NO_COMMAND);
  EXPECT_NE(std::string(desc->last_error(planner)), "");
  EXPECT_EQ(stat("valid_samples"), 0.0);
  EXPECT_EQ(stat("best_cost"), -7.0);
}

TEST_F(DwaAbiTest, ParametersAreRangeChecked) {
  mrpb_param_value v{sizeof(mrpb_param_value), MRPB_PARAM_INT, 0, 5, 0.0, nullptr};
  EXPECT_EQ(desc->set_param(planner, "vx_samples", &v), MRPB_STATUS_OK);
  v.integer = 0;
  EXPECT_EQ(desc->set_param(planner, "vx_samples", &v), MRPB_STATUS_INVALID_ARGUMENT);
  EXPECT_EQ(desc->set_param(planner, "no_such_key", &v), MRPB_STATUS_UNKNOWN_PARAM);
  mrpb_command cmd;
  ASSERT_EQ(planInCorridor(cmd), MRPB_STATUS_OK);
  EXPECT_EQ(stat("samples"), 5.0 * 21.0);
}

TEST(DwaModule, BuiltModuleExportsThePlanner) {
  mrpb::PluginRegistry registry;
  registry.loadFile(MRPB_DWA_MODULE);
  const auto type = registry.get("dwa");
  ASSERT_NE(type, nullptr);
  EXPECT_EQ(type->params().size(), Dwa::schema().count());
}

}  // namespace
}  // namespace mrpb::dwa

// The plugin through its C ABI (dlopen, descriptors, set_param, plan), driving a simulated
// unicycle along the corridor scene.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "mrpb/error.hpp"
#include "mrpb/planner.h"
#include "mrpb/planner_instance.hpp"
#include "mrpb/plugin_loader.hpp"
#include "mrpb/teb/corridor_scene.hpp"
#include "mrpb/teb/nlopt_solver.hpp"

namespace {

using mrpb::teb::testing::CorridorScene;

class TebPluginAbi : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    const char* env = std::getenv("MRPB_PLUGIN_PATH");
    const char* dir = env != nullptr ? env : MRPB_TEB_PLUGIN_DIR;
    const std::string path = std::string(dir) + "/libmrpb_teb.so";
    lib_ = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    ASSERT_NE(lib_, nullptr) << dlerror();
    auto entry = reinterpret_cast<mrpb_planner_entry_fn>(dlsym(lib_, MRPB_PLANNER_ENTRY_NAME));
    ASSERT_NE(entry, nullptr);
    for (std::uint32_t i = 0; entry(i) != nullptr; ++i) {
      if (std::strcmp(entry(i)->id, GetParam()) == 0) d_ = entry(i);
    }
    ASSERT_NE(d_, nullptr) << "no planner " << GetParam();
  }
  void TearDown() override {
    if (lib_ != nullptr) dlclose(lib_);
  }
  const mrpb_param_info* param(const char* key) const {
    for (std::uint32_t k = 0; k < d_->param_count; ++k) {
      if (std::strcmp(d_->params[k].key, key) == 0) return &d_->params[k];
    }
    return nullptr;
  }

  void* lib_ = nullptr;
  const mrpb_planner_descriptor* d_ = nullptr;
};

TEST_P(TebPluginAbi, DeclaresMrpbDefaults) {
  EXPECT_EQ(d_->abi_major, static_cast<std::uint32_t>(MRPB_PLANNER_ABI_MAJOR));
  ASSERT_NE(param("max_vel_theta"), nullptr);
  EXPECT_EQ(param("max_vel_theta")->default_value, 0.3);
  EXPECT_EQ(param("acc_lim_x")->default_value, 0.3);
  EXPECT_EQ(param("min_obstacle_dist")->default_value, 0.4);
  EXPECT_EQ(param("obstacle_cost_exponent")->default_value, 4.0);
  EXPECT_EQ(param("weight_inflation")->default_value, 0.2);
  EXPECT_EQ(param("include_dynamic_obstacles")->kind, MRPB_PARAM_BOOL);
  EXPECT_EQ(param("include_dynamic_obstacles")->default_value, 1.0);
  EXPECT_EQ(param("global_plan_viapoint_sep")->default_value, -1.0);
  ASSERT_NE(param("stats.objective_gap"), nullptr);
  EXPECT_EQ(param("stats.objective_gap")->kind, MRPB_PARAM_BOOL);
  EXPECT_EQ(param("stats.objective_gap")->default_value, 0.0);
}

// teb_nlopt declares NloptDef's defaults, which the solver benchmark and the tests take as its
// own: the Gauss-Newton variables with L-BFGS.
TEST(TebNloptParams, DefaultsAreTheSolversOwn) {
  const char* env = std::getenv("MRPB_PLUGIN_PATH");
  mrpb::PluginRegistry registry;
  registry.loadFile(std::filesystem::path(env != nullptr ? env : MRPB_TEB_PLUGIN_DIR) /
                    "libmrpb_teb.so");
  const mrpb_planner_descriptor& d = registry.get("teb_nlopt")->descriptor();
  auto param = [&d](const char* key) -> const mrpb_param_info& {
    for (std::uint32_t k = 0; k < d.param_count; ++k)
      if (std::strcmp(d.params[k].key, key) == 0) return d.params[k];
    ADD_FAILURE() << "no parameter " << key;
    return d.params[0];
  };
  const mrpb::teb::NloptDef def;
  EXPECT_EQ(param("nlopt.gauss_newton").default_value, def.gauss_newton ? 1.0 : 0.0);
  EXPECT_EQ(param("nlopt.evaluation_factor").default_value, def.evaluation_factor);
  EXPECT_EQ(param("nlopt.ftol_rel").default_value, def.ftol_rel);
  EXPECT_EQ(param("nlopt.lbfgs_history").default_value, def.lbfgs_history);
  EXPECT_EQ(param("nlopt.damping").default_value, def.damping);
  EXPECT_EQ(param("nlopt.run_evaluations").default_value, def.run_evaluations);
  const mrpb_param_info& algorithm = param("nlopt.algorithm");
  ASSERT_EQ(algorithm.kind, MRPB_PARAM_CHOICE);
  EXPECT_STREQ(algorithm.choices[static_cast<int>(algorithm.default_value)], "lbfgs");
  EXPECT_TRUE(def.gauss_newton);
  EXPECT_EQ(def.algorithm, mrpb::teb::NloptAlgorithm::kLbfgs);
}

TEST_P(TebPluginAbi, DrivesDownTheCorridorWithoutTouchingTheWalls) {
  const mrpb_robot robot = mrpb_robot_default();
  mrpb_planner* p = d_->create(d_, &robot, nullptr);
  ASSERT_NE(p, nullptr);
  mrpb_param_value bad{sizeof(mrpb_param_value), MRPB_PARAM_DOUBLE, 0, 0, 1e9, nullptr};
  EXPECT_EQ(d_->set_param(p, "max_vel_x", &bad), MRPB_STATUS_INVALID_ARGUMENT);
  EXPECT_EQ(d_->set_param(p, "no_such_key", &bad), MRPB_STATUS_UNKNOWN_PARAM);
  ASSERT_EQ(d_->reset(p, 1), MRPB_STATUS_OK);

  CorridorScene scene(/*with_pedestrian=*/true);
  const mrpb_path_view path{sizeof(mrpb_path_view), static_cast<std::uint32_t>(scene.path().size()),
                            scene.path().data()};
  ASSERT_EQ(d_->set_global_path(p, &path), MRPB_STATUS_OK);
  auto stats = static_cast<const mrpb_stats_extension*>(d_->get_extension(p, MRPB_EXT_STATS));
  ASSERT_NE(stats, nullptr);

  mrpb_pose2 pose{0.0, 0.0, 0.0};
  mrpb_twist2 vel{0.0, 0.0, 0.0};
  double min_clearance = 1e9;
  for (int step = 0; step < 30; ++step) {
    scene.setRobot(pose, vel);
    const mrpb_observation obs = scene.observation(0.2 * step);
    mrpb_command cmd{sizeof(mrpb_command), {0.0, 0.0, 0.0}};
    ASSERT_EQ(d_->plan(p, &obs, &cmd), MRPB_STATUS_OK) << d_->last_error(p) << " at " << step;
    ASSERT_TRUE(std::isfinite(cmd.velocity.vx) && std::isfinite(cmd.velocity.omega));
    EXPECT_LE(cmd.velocity.vx, 0.55 + 1e-12);
    EXPECT_GE(cmd.velocity.vx, -0.2 - 1e-12);
    EXPECT_LE(std::abs(cmd.velocity.omega), 0.3 + 1e-12);
    if (step == 0) {
      double band_size = 0.0, iterations = 0.0;
      for (std::uint32_t k = 0; k < stats->count(p); ++k) {
        const char* name;
        double value;
        stats->get(p, k, &name, &value);
        if (std::strcmp(name, "band_size") == 0) band_size = value;
        if (std::strcmp(name, "iterations") == 0) iterations = value;
      }
      EXPECT_GE(band_size, 3.0);
      EXPECT_GT(iterations, 0.0);
    }
    // The unicycle over one control period, in small steps.
    vel = cmd.velocity;
    for (int k = 0; k < 20; ++k) {
      pose.x += 0.01 * vel.vx * std::cos(pose.theta);
      pose.y += 0.01 * vel.vx * std::sin(pose.theta);
      pose.theta += 0.01 * vel.omega;
    }
    scene.movePedestrians(0.2);
    const double r = std::hypot(pose.x, pose.y - CorridorScene::kCentreY);
    min_clearance = std::min(min_clearance,
                             CorridorScene::kHalfWidth - std::abs(r - CorridorScene::kArcRadius));
  }
  // Six seconds at up to 0.55 m/s along the arc, never closer to a wall than the robot radius.
  const double travelled =
      std::atan2(pose.x, CorridorScene::kCentreY - pose.y) * CorridorScene::kArcRadius;
  EXPECT_GT(travelled, 1.5);
  EXPECT_GT(min_clearance, robot.radius);
  d_->destroy(p);
}

INSTANTIATE_TEST_SUITE_P(Planners, TebPluginAbi, ::testing::Values("teb_ipopt", "teb_nlopt"));

}  // namespace

// The host's loader accepts both planners, and their solver choices switch through set_param.
TEST(TebPluginHost, LoaderRunsEverySolverChoice) {
  const char* env = std::getenv("MRPB_PLUGIN_PATH");
  mrpb::PluginRegistry registry;
  registry.loadFile(std::filesystem::path(env != nullptr ? env : MRPB_TEB_PLUGIN_DIR) /
                    "libmrpb_teb.so");
  const std::pair<const char*, std::vector<std::pair<const char*, const char*>>> cases[] = {
      {"teb_ipopt",
       {{"ipopt.hessian", "limited_memory"},
        {"ipopt.mu_strategy", "adaptive"},
        {"stats.objective_gap", "true"}}},
      {"teb_nlopt",
       {{"nlopt.algorithm", "slsqp"},
        {"nlopt.algorithm", "auglag"},
        {"nlopt.algorithm", "tnewton"},
        {"nlopt.algorithm", "tnewton_precond_restart"},
        {"nlopt.algorithm", "mma"},
        {"nlopt.algorithm", "ccsaq"},
        {"nlopt.algorithm", "var2"},
        {"nlopt.gauss_newton", "false"},
        {"nlopt.run_evaluations", "0"},
        {"nlopt.run_evaluations", "1"},
        {"nlopt.damping", "1000"},
        {"stats.objective_gap", "true"}}}};
  CorridorScene scene;
  const mrpb_observation obs = scene.observation();
  for (const auto& [id, settings] : cases) {
    for (const auto& [key, value] : settings) {
      mrpb::PlannerInstance planner(registry.get(id), mrpb_robot_default());
      planner.setParam(key, value);
      ASSERT_EQ(planner.reset(7), MRPB_STATUS_OK);
      mrpb_command cmd{sizeof(mrpb_command), {0.0, 0.0, 0.0}};
      double seconds = 0.0;
      ASSERT_EQ(planner.plan(obs, cmd, seconds), MRPB_STATUS_OK)
          << id << " " << key << "=" << value << ": " << planner.lastError();
      EXPECT_GT(cmd.velocity.vx, 0.0) << id << " " << key << "=" << value;
      EXPECT_THROW(planner.setParam(key, "no_such_choice"), mrpb::Error);
    }
  }
}

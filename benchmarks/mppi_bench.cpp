// MPPI's plan() through the plugin's C ABI at its defaults (1000 x 56), each of its critics
// alone on the batch that call rolled out (the goal critics with the plan cut short, as near
// the goal), its noise and its motion model; and one RPP plan().
// The scene: the paper preset's local costmap (5.5 m at 0.1 m) with corridor walls and a
// doorway, a curved 5 m global plan, the robot moving at 0.4 m/s.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "mrpb/mppi/critic_manager.hpp"
#include "mrpb/mppi/motion_model.hpp"
#include "mrpb/mppi/mppi_plugin.hpp"
#include "mrpb/mppi/noise.hpp"
#include "mrpb/mppi/optimizer.hpp"
#include "mrpb/rpp/rpp_plugin.hpp"

namespace {

struct CorridorScene {
  static constexpr int kCells = 55;
  static constexpr double kRes = 0.1;
  std::vector<std::uint8_t> cells = std::vector<std::uint8_t>(kCells * kCells, MRPB_COST_FREE);
  std::vector<mrpb_pose2> path;
  mrpb_observation obs{};

  CorridorScene() {
    const double origin = -0.5 * kCells * kRes;  // robot at the window's centre
    auto lethal = [&](double x0, double y0, double x1, double y1) {
      for (int my = 0; my < kCells; ++my)
        for (int mx = 0; mx < kCells; ++mx) {
          const double x = origin + (mx + 0.5) * kRes, y = origin + (my + 0.5) * kRes;
          if (x >= x0 && x <= x1 && y >= y0 && y <= y1) cells[my * kCells + mx] = MRPB_COST_LETHAL;
        }
    };
    lethal(-3.0, 0.85, 1.8, 0.95);  // corridor walls up to the doorway's wall
    lethal(-3.0, -0.95, 1.8, -0.85);
    lethal(1.8, -0.95, 1.9, -0.15);  // the wall across, with a 0.8 m doorway
    lethal(1.8, 0.65, 1.9, 3.0);
    // An arc through the doorway's centre (1.85, 0.25): radius (x^2 + y^2) / 2y.
    const double radius = (1.85 * 1.85 + 0.25 * 0.25) / 0.5;
    for (double s = 0.0; s <= 5.0; s += 0.05)
      path.push_back(
          {radius * std::sin(s / radius), radius * (1 - std::cos(s / radius)), s / radius});
    obs.struct_size = sizeof(obs);
    obs.velocity = {0.4, 0.0, 0.0};
    obs.goal = path.back();
    obs.local_costmap = {
        sizeof(mrpb_costmap_view), kCells, kCells, kRes, origin, origin, cells.data()};
    obs.global_path = {sizeof(mrpb_path_view), static_cast<std::uint32_t>(path.size()),
                       path.data()};
  }
};

// Calls plan() of planner class T on the scene, the warm start carrying over between calls.
template <class T>
void planThroughAbi(benchmark::State& state) {
  const CorridorScene scene;
  const mrpb_planner_descriptor* desc = mrpb::descriptorOf<T>();
  const mrpb_robot robot = mrpb_robot_default();
  mrpb_planner* planner = desc->create(desc, &robot, nullptr);
  desc->reset(planner, 1);
  mrpb_command cmd{sizeof(mrpb_command), {0.0, 0.0, 0.0}};
  for (auto _ : state) {
    if (desc->plan(planner, &scene.obs, &cmd) != MRPB_STATUS_OK) {
      state.SkipWithError(desc->last_error(planner));
      break;
    }
    benchmark::DoNotOptimize(cmd);
  }
  state.counters["vx"] = cmd.velocity.vx;
  state.counters["omega"] = cmd.velocity.omega;
  desc->destroy(planner);
}

void BM_MppiPlan(benchmark::State& state) { planThroughAbi<mrpb::mppi::Mppi>(state); }
BENCHMARK(BM_MppiPlan)->Unit(benchmark::kMillisecond);

void BM_RppPlan(benchmark::State& state) { planThroughAbi<mrpb::rpp::Rpp>(state); }
BENCHMARK(BM_RppPlan)->Unit(benchmark::kMicrosecond);

// The batch one default optimiser step rolls out on the scene, and what the critics read.
struct RolledOutBatch {
  CorridorScene scene;
  mrpb::mppi::Params params;
  mrpb::mppi::LocalMap map;
  mrpb::mppi::LocalPath path;
  // The same plan cut to its first 0.4 m, as near the goal: the goal critics score only there.
  mrpb::mppi::LocalPath near_goal_path;
  mrpb::mppi::Optimizer optimizer{mrpb_robot_default()};

  RolledOutBatch() {
    map.update(scene.obs.local_costmap,
               {0.17, params.inflation_radius, params.cost_scaling_factor});
    path = mrpb::mppi::makeLocalPath(scene.obs.global_path, scene.obs.pose, params.path_step,
                                     params.prune_distance);
    near_goal_path =
        mrpb::mppi::makeLocalPath(scene.obs.global_path, scene.obs.pose, params.path_step, 0.4);
    optimizer.reset(1);
    optimizer.step({scene.obs, path, map}, mrpb::mppi::CriticManager(params.critics, params),
                   params);
  }
};

const mrpb::mppi::Limits kLimits{-0.2f, 0.55f, 1.0f, 2.5f, 3.2f};

void BM_MppiCritic(benchmark::State& state, const char* name) {
  const RolledOutBatch batch;
  const auto critic = mrpb::mppi::makeCritic(name, batch.params);
  const bool goal_critic = std::string(name).starts_with("goal");
  const mrpb::mppi::LocalPath& path = goal_critic ? batch.near_goal_path : batch.path;
  const mrpb_pose2 goal = path.size() > 0
                              ? mrpb_pose2{path.x[path.size() - 1], path.y[path.size() - 1], 0.0}
                              : batch.scene.obs.goal;
  Eigen::ArrayXf costs = Eigen::ArrayXf::Zero(batch.params.batch_size);
  for (auto _ : state) {
    // Fresh data each time: the furthest point and the path's validity are cached in it.
    mrpb::mppi::CriticData data(batch.optimizer.rollouts(), path, batch.map, batch.scene.obs.pose,
                                goal, kLimits, 0.05f, costs);
    critic->score(data);
    benchmark::DoNotOptimize(costs.data());
  }
}
BENCHMARK_CAPTURE(BM_MppiCritic, constraint, "constraint")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_MppiCritic, cost, "cost")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_MppiCritic, obstacles, "obstacles")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_MppiCritic, goal, "goal")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_MppiCritic, goal_angle, "goal_angle")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_MppiCritic, path_align, "path_align")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_MppiCritic, path_follow, "path_follow")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_MppiCritic, path_angle, "path_angle")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_MppiCritic, prefer_forward, "prefer_forward")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_MppiCritic, twirling, "twirling")->Unit(benchmark::kMicrosecond);

void BM_MppiNoise(benchmark::State& state) {
  mrpb::mppi::Batch noise(1000, 56);
  mrpb::mppi::GaussianNoise generator;
  std::uint64_t call = 0;
  for (auto _ : state) {
    generator.fill(noise, 0.2f, mrpb::mppi::callSeed(1, call++));
    benchmark::DoNotOptimize(noise.data());
  }
}
BENCHMARK(BM_MppiNoise)->Unit(benchmark::kMicrosecond);

void BM_MppiMotionModel(benchmark::State& state) {
  const RolledOutBatch batch;
  mrpb::mppi::Rollouts r = batch.optimizer.rollouts();
  for (auto _ : state) {
    mrpb::mppi::predictVelocities(r, 0.4f, 0.0f, kLimits, 0.05f);
    mrpb::mppi::integratePoses(r, batch.scene.obs.pose, 0.05f);
    benchmark::DoNotOptimize(r.x.data());
  }
}
BENCHMARK(BM_MppiMotionModel)->Unit(benchmark::kMicrosecond);

}  // namespace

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

#include "corridor_scene.hpp"
#include "mrpb/mppi/critic_manager.hpp"
#include "mrpb/mppi/motion_model.hpp"
#include "mrpb/mppi/mppi_plugin.hpp"
#include "mrpb/mppi/noise.hpp"
#include "mrpb/mppi/optimizer.hpp"
#include "mrpb/rpp/rpp_plugin.hpp"

namespace {

// The paper preset's local costmap: 5.5 m at 0.1 m.
mrpb::bench::CorridorScene paperScene() { return {55, 0.1, false}; }

void BM_MppiPlan(benchmark::State& state) {
  mrpb::bench::planThroughAbi<mrpb::mppi::Mppi>(state, paperScene());
}
BENCHMARK(BM_MppiPlan)->Unit(benchmark::kMillisecond);

void BM_RppPlan(benchmark::State& state) {
  mrpb::bench::planThroughAbi<mrpb::rpp::Rpp>(state, paperScene());
}
BENCHMARK(BM_RppPlan)->Unit(benchmark::kMicrosecond);

// The batch one default optimiser step rolls out on the scene, and what the critics read.
struct RolledOutBatch {
  mrpb::bench::CorridorScene scene = paperScene();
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

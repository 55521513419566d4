// One DWA plan() through the plugin's C ABI with MRPB's settings (3 x 20 samples, sim_time
// 1.7 s) on a synthetic scene: a 5.5 m local costmap at 0.05 m with corridor walls and a
// doorway, a curved 5 m global plan, the robot moving at 0.4 m/s.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "mrpb/dwa/dwa_plugin.hpp"

namespace {

struct DwaScene {
  static constexpr int kCells = 110;
  static constexpr double kRes = 0.05;
  std::vector<std::uint8_t> cells = std::vector<std::uint8_t>(kCells * kCells, MRPB_COST_FREE);
  std::vector<mrpb_pose2> path;
  mrpb_observation obs{};

  DwaScene() {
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
    lethal(-0.6, -0.85, -0.4, -0.5);  // a box against the lower wall, behind the robot
    // An arc through the doorway's centre (1.85, 0.25): radius (x^2 + y^2) / 2y.
    const double radius = (1.85 * 1.85 + 0.25 * 0.25) / 0.5;
    for (double s = 0.0; s <= 5.0; s += kRes)
      path.push_back(
          {radius * std::sin(s / radius), radius * (1 - std::cos(s / radius)), s / radius});
    obs.struct_size = sizeof(obs);
    obs.pose = {0.0, 0.0, 0.0};
    obs.velocity = {0.4, 0.0, 0.0};
    obs.goal = path.back();
    obs.local_costmap = {
        sizeof(mrpb_costmap_view), kCells, kCells, kRes, origin, origin, cells.data()};
    obs.global_path = {sizeof(mrpb_path_view), static_cast<std::uint32_t>(path.size()),
                       path.data()};
  }
};

void BM_DwaPlan(benchmark::State& state) {
  const DwaScene scene;
  const mrpb_planner_descriptor* desc = mrpb::descriptorOf<mrpb::dwa::Dwa>();
  const mrpb_robot robot = mrpb_robot_default();
  mrpb_planner* planner = desc->create(desc, &robot, nullptr);
  desc->reset(planner, 1);
  desc->set_global_path(planner, &scene.obs.global_path);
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
BENCHMARK(BM_DwaPlan)->Unit(benchmark::kMicrosecond);

}  // namespace

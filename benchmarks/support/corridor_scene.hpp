// The synthetic scene of the planners' single-call benchmarks: a 5.5 m local costmap centred on
// the robot, corridor walls up to a wall with a 0.8 m doorway, a curved 5 m global plan through
// the doorway's centre, the robot at the origin moving at 0.4 m/s; and plan() of a planner class
// through its C ABI on it.
#pragma once

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "mrpb/planner.hpp"

namespace mrpb::bench {

struct CorridorScene {
  int cells = 0;
  double resolution = 0.0;
  std::vector<std::uint8_t> map;
  std::vector<mrpb_pose2> path;
  mrpb_observation obs{};

  // `cells` x `cells` at `resolution` m; `box_behind` adds a box against the lower wall behind
  // the robot.
  CorridorScene(int cells_, double resolution_, bool box_behind)
      : cells(cells_),
        resolution(resolution_),
        map(static_cast<std::size_t>(cells_) * cells_, MRPB_COST_FREE) {
    const double origin = -0.5 * cells * resolution;  // robot at the window's centre
    auto lethal = [&](double x0, double y0, double x1, double y1) {
      for (int my = 0; my < cells; ++my)
        for (int mx = 0; mx < cells; ++mx) {
          const double x = origin + (mx + 0.5) * resolution, y = origin + (my + 0.5) * resolution;
          if (x >= x0 && x <= x1 && y >= y0 && y <= y1) map[my * cells + mx] = MRPB_COST_LETHAL;
        }
    };
    lethal(-3.0, 0.85, 1.8, 0.95);  // corridor walls up to the doorway's wall
    lethal(-3.0, -0.95, 1.8, -0.85);
    lethal(1.8, -0.95, 1.9, -0.15);  // the wall across, with a 0.8 m doorway
    lethal(1.8, 0.65, 1.9, 3.0);
    if (box_behind) lethal(-0.6, -0.85, -0.4, -0.5);
    // An arc through the doorway's centre (1.85, 0.25): radius (x^2 + y^2) / 2y.
    const double radius = (1.85 * 1.85 + 0.25 * 0.25) / 0.5;
    for (double s = 0.0; s <= 5.0; s += 0.05)
      path.push_back(
          {radius * std::sin(s / radius), radius * (1 - std::cos(s / radius)), s / radius});
    obs.struct_size = sizeof(obs);
    obs.pose = {0.0, 0.0, 0.0};
    obs.velocity = {0.4, 0.0, 0.0};
    obs.goal = path.back();
    obs.local_costmap = {sizeof(mrpb_costmap_view),
                         static_cast<std::uint32_t>(cells),
                         static_cast<std::uint32_t>(cells),
                         resolution,
                         origin,
                         origin,
                         map.data()};
    obs.global_path = {sizeof(mrpb_path_view), static_cast<std::uint32_t>(path.size()),
                       path.data()};
  }
};

// plan() of planner class T on the scene, call after call (its warm start carrying over), after
// reset(1) and set_global_path as a host does. Counters: the last command's vx and omega.
template <class T>
void planThroughAbi(benchmark::State& state, const CorridorScene& scene) {
  const mrpb_planner_descriptor* desc = descriptorOf<T>();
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

}  // namespace mrpb::bench

// A synthetic observation shared by the OMPL plugin's tests and benchmark: the MRPB rolling
// local costmap (5.5 x 5.5 m at 0.05 m) around a robot at the origin facing +x, a straight
// global path to (5, 0), and a lethal wall across it at x = 1.0..1.1 m, |y| <= 1 m.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "mrpb/planner.h"

namespace mrpb::ompl_test {

struct WallScene {
  static constexpr int kCells = 110;
  static constexpr double kRes = 0.05;
  std::vector<std::uint8_t> costs = std::vector<std::uint8_t>(kCells * kCells, MRPB_COST_FREE);
  mrpb_pose2 goal{5.0, 0.0, 0.0};  // the end of `path`, kept apart: tests clear the path
  std::vector<mrpb_pose2> path;
  mrpb_observation obs{};

  explicit WallScene(bool wall = true) {
    for (int i = 0; i <= 100; ++i) path.push_back({0.05 * i, 0.0, 0.0});
    if (wall) {
      for (int my = 0; my < kCells; ++my) {
        for (int mx = 0; mx < kCells; ++mx) {
          const double x = -2.75 + (mx + 0.5) * kRes, y = -2.75 + (my + 0.5) * kRes;
          if (x >= 1.0 && x <= 1.1 && std::abs(y) <= 1.0)
            costs[my * kCells + mx] = MRPB_COST_LETHAL;
        }
      }
    }
    moveTo({0.0, 0.0, 0.0});
  }

  // Puts the robot at `pose` with the window centred on it (cells keep their world place only
  // for the first window; the scene is static, so the window is re-rasterised).
  void moveTo(const mrpb_pose2& pose) {
    obs.struct_size = sizeof(obs);
    obs.pose = pose;
    obs.goal = goal;
    obs.local_costmap = {
        sizeof(mrpb_costmap_view), kCells, kCells, kRes, -2.75, -2.75, costs.data()};
    obs.global_path = {sizeof(mrpb_path_view), static_cast<std::uint32_t>(path.size()),
                       path.data()};
  }
};

}  // namespace mrpb::ompl_test

// Hand-made costmaps, plans and observations for planner unit tests.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "mrpb/planner.h"

namespace mrpb::testing {

struct TestMap {
  int width, height;
  double resolution, origin_x, origin_y;
  std::vector<std::uint8_t> data;

  TestMap(int w, int h, double res, double ox = 0.0, double oy = 0.0, std::uint8_t fill = 0)
      : width(w),
        height(h),
        resolution(res),
        origin_x(ox),
        origin_y(oy),
        data(static_cast<std::size_t>(w) * h, fill) {}

  void set(int mx, int my, std::uint8_t c) { data[static_cast<std::size_t>(my) * width + mx] = c; }
  // Every cell whose centre is within [r0, r1] of (cx, cy).
  void ring(double cx, double cy, double r0, double r1, std::uint8_t c) {
    for (int my = 0; my < height; ++my)
      for (int mx = 0; mx < width; ++mx) {
        const double d = std::hypot(origin_x + (mx + 0.5) * resolution - cx,
                                    origin_y + (my + 0.5) * resolution - cy);
        if (d >= r0 && d <= r1) set(mx, my, c);
      }
  }
  mrpb_costmap_view view() const {
    return {sizeof(mrpb_costmap_view),
            static_cast<std::uint32_t>(width),
            static_cast<std::uint32_t>(height),
            resolution,
            origin_x,
            origin_y,
            data.data()};
  }
};

// A straight plan from (x0, y0) to (x1, y1) with points every `step` metres.
inline std::vector<mrpb_pose2> straightPlan(double x0, double y0, double x1, double y1,
                                            double step) {
  const double len = std::hypot(x1 - x0, y1 - y0), yaw = std::atan2(y1 - y0, x1 - x0);
  const int n = static_cast<int>(std::ceil(len / step));
  std::vector<mrpb_pose2> plan;
  for (int i = 0; i <= n; ++i) {
    const double t = std::min(1.0, i * step / len);
    plan.push_back({x0 + t * (x1 - x0), y0 + t * (y1 - y0), yaw});
  }
  return plan;
}

inline mrpb_observation observation(const mrpb_pose2& pose, const mrpb_twist2& vel,
                                    const TestMap& map, const std::vector<mrpb_pose2>& plan) {
  mrpb_observation obs{};
  obs.struct_size = sizeof(mrpb_observation);
  obs.pose = pose;
  obs.velocity = vel;
  obs.goal = plan.empty() ? pose : plan.back();
  obs.local_costmap = map.view();
  obs.global_path = {sizeof(mrpb_path_view), static_cast<std::uint32_t>(plan.size()), plan.data()};
  return obs;
}

}  // namespace mrpb::testing

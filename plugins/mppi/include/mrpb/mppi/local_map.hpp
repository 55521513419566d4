// The local costmap as the critics read it. MRPB's local costmap has only the static and
// obstacle layers; Nav2's MPPI expects an inflation layer, so the planner inflates the map
// itself, with costmap_2d's formula, from the exact distance to the nearest lethal cell.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "mrpb/planner.h"
#include "mrpb/plugin/distance_field.hpp"

namespace mrpb::mppi {

struct InflationParams {
  double inscribed_radius;     // m: the robot's radius
  double inflation_radius;     // m
  double cost_scaling_factor;  // 1/m
};

class LocalMap {
 public:
  // Recomputes distances and inflated costs for `map`.
  void update(const mrpb_costmap_view& map, const InflationParams& inflation);

  // The cell index of a world point, or -1 off the map. In floats with the inverse resolution:
  // the critics look up every rollout point, and a double division each was a third of them.
  int index(float x, float y) const {
    const float fx = std::floor((x - origin_x_) * inverse_resolution_);
    const float fy = std::floor((y - origin_y_) * inverse_resolution_);
    if (!(fx >= 0.0f && fy >= 0.0f && fx < width_ && fy < height_)) return -1;
    return static_cast<int>(fy) * static_cast<int>(width_) + static_cast<int>(fx);
  }
  // Inflated cost of cell i: 254 lethal, 253 within the inscribed radius, 252..1 decaying to
  // the inflation radius, 0 beyond; unknown cells stay 255 unless within the inscribed radius.
  std::uint8_t cost(int i) const { return cost_[static_cast<std::size_t>(i)]; }
  // The cost under a world point, 255 (unknown) off the map.
  std::uint8_t costAt(float x, float y) const {
    const int i = index(x, y);
    return i < 0 ? std::uint8_t{MRPB_COST_UNKNOWN} : cost(i);
  }
  // Metres from cell i's centre to the nearest lethal cell's centre.
  float distance(int i) const { return distance_[static_cast<std::size_t>(i)]; }
  const InflationParams& inflation() const { return inflation_; }

 private:
  plugin::DistanceField field_;
  std::vector<float> distance_;
  float origin_x_ = 0.0f, origin_y_ = 0.0f, inverse_resolution_ = 1.0f, width_ = 0.0f,
        height_ = 0.0f;
  std::vector<std::uint8_t> cost_;
  InflationParams inflation_{};
};

// costmap_2d's inflation cost at `distance` metres from the nearest lethal cell.
std::uint8_t inflatedCost(double distance, const InflationParams& inflation);

}  // namespace mrpb::mppi

#include "mrpb/mppi/local_map.hpp"

#include <cmath>

namespace mrpb::mppi {

std::uint8_t inflatedCost(double distance, const InflationParams& inflation) {
  if (distance <= 0.0) return MRPB_COST_LETHAL;
  if (distance <= inflation.inscribed_radius) return MRPB_COST_INSCRIBED;
  if (distance > inflation.inflation_radius) return MRPB_COST_FREE;
  const double factor =
      std::exp(-inflation.cost_scaling_factor * (distance - inflation.inscribed_radius));
  return static_cast<std::uint8_t>((MRPB_COST_INSCRIBED - 1) * factor);
}

void LocalMap::update(const mrpb_costmap_view& map, const InflationParams& inflation) {
  inflation_ = inflation;
  field_.build(map, {MRPB_COST_LETHAL, false});
  origin_x_ = static_cast<float>(map.origin_x);
  origin_y_ = static_cast<float>(map.origin_y);
  inverse_resolution_ = static_cast<float>(1.0 / map.resolution);
  width_ = static_cast<float>(map.width);
  height_ = static_cast<float>(map.height);
  const int w = static_cast<int>(map.width), h = static_cast<int>(map.height);
  cost_.resize(static_cast<std::size_t>(w) * h);
  distance_.resize(cost_.size());
  for (int my = 0; my < h; ++my)
    for (int mx = 0; mx < w; ++mx) {
      const std::size_t i = static_cast<std::size_t>(my) * w + mx;
      distance_[i] = static_cast<float>(field_.cellDistance(mx, my));
      const std::uint8_t inflated = inflatedCost(distance_[i], inflation);
      // As costmap_2d's inflation layer: unknown stays unknown unless the robot would touch an
      // obstacle there.
      cost_[i] = map.data[i] == MRPB_COST_UNKNOWN && inflated < MRPB_COST_INSCRIBED
                     ? std::uint8_t{MRPB_COST_UNKNOWN}
                     : inflated;
    }
}

}  // namespace mrpb::mppi

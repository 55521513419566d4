// Read-only queries on a borrowed mrpb_costmap_view, for planners. Header-only; links nothing.
#pragma once

#include <cmath>
#include <cstdint>

#include "mrpb/planner.h"

namespace mrpb::plugin {

class CostmapView {
 public:
  explicit CostmapView(const mrpb_costmap_view& v) : v_(v) {}

  int width() const { return static_cast<int>(v_.width); }
  int height() const { return static_cast<int>(v_.height); }
  double resolution() const { return v_.resolution; }
  double originX() const { return v_.origin_x; }
  double originY() const { return v_.origin_y; }

  bool contains(int mx, int my) const {
    return mx >= 0 && my >= 0 && mx < width() && my < height();
  }
  // floor((w - o) / res), as costmap_2d's worldToMap; false when outside the map.
  bool worldToMap(double wx, double wy, int& mx, int& my) const {
    mx = static_cast<int>(std::floor((wx - v_.origin_x) / v_.resolution));
    my = static_cast<int>(std::floor((wy - v_.origin_y) / v_.resolution));
    return contains(mx, my);
  }
  double mapToWorldX(int mx) const { return v_.origin_x + (mx + 0.5) * v_.resolution; }
  double mapToWorldY(int my) const { return v_.origin_y + (my + 0.5) * v_.resolution; }

  std::uint8_t cost(int mx, int my) const {
    return v_.data[static_cast<std::size_t>(my) * v_.width + static_cast<std::size_t>(mx)];
  }
  // The cost under a world point, or MRPB_COST_UNKNOWN off the map.
  std::uint8_t costAt(double wx, double wy) const {
    int mx, my;
    return worldToMap(wx, wy, mx, my) ? cost(mx, my) : std::uint8_t{MRPB_COST_UNKNOWN};
  }

 private:
  mrpb_costmap_view v_;
};

}  // namespace mrpb::plugin

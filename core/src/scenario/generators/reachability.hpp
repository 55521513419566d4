// Where a round robot fits and where it can go: the free space shrunk by the robot's radius
// and breadth-first search over it (8-connected).
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "layout.hpp"

namespace mrpb::generators {

class Clearance {
 public:
  // Cells whose centre is farther than `radius` from every occupied cell's centre.
  Clearance(const OccupancyGrid& map, double radius);

  bool clearAt(Vec2 p) const;
  bool clearAt(int mx, int my) const {
    return info_.contains(mx, my) && mask_[info_.index(mx, my)];
  }
  // BFS step counts from p; -1 where unreachable.
  std::vector<int> stepsFrom(Vec2 p) const;
  // Shortest 8-connected route lengths (m) from p over the clear cells; -1 where unreachable.
  std::vector<double> routeLengthsFrom(Vec2 p) const;
  // Sizes: cells in the largest 8-connected clear component, and clear cells in total.
  std::pair<long, long> largestComponent() const;
  // Marks the cells near a newly occupied cell as not clear.
  void occupy(int mx, int my);
  const GridInfo& info() const { return info_; }
  const std::vector<std::uint8_t>& mask() const { return mask_; }

 private:
  GridInfo info_;
  std::vector<std::pair<int, int>> stencil_;
  std::vector<std::uint8_t> mask_;
};

// Draws an object (furniture) with `draw` unless that would cut the free space for a robot of
// `radius` into pieces (the largest component holding less than 99.5% of the clear cells): dense
// rooms stay passable. Returns whether the object was kept.
bool placeKeepingConnected(Canvas& canvas, Clearance& clearance,
                           const std::function<void(Canvas&)>& draw);

}  // namespace mrpb::generators

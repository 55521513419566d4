// Cell distances to the plan or to the local goal (base_local_planner MapGrid): a 4-connected
// breadth-first wave, one per step, that does not enter cells of cost 253, 254 or 255.
#pragma once

#include <span>
#include <vector>

#include "mrpb/plugin/costmap_view.hpp"

namespace mrpb::dwa {

// MapGrid::adjustPlanResolution: inserts evenly spaced points so that consecutive plan points
// are at most `resolution` apart (each inserted point takes the later pose's yaw).
void densifyPlan(std::span<const mrpb_pose2> plan, double resolution, std::vector<mrpb_pose2>& out);

class MapGrid {
 public:
  // Seeds every cell of the densified plan that lies on the map and is not unknown, up to where
  // the plan first leaves it; with no such cell, every cell stays unreachable.
  void setTargetCells(const mrpb::plugin::CostmapView& map, std::span<const mrpb_pose2> plan);
  // Seeds only the last of those cells (the local goal).
  void setLocalGoal(const mrpb::plugin::CostmapView& map, std::span<const mrpb_pose2> plan);

  // The value of an obstacle cell (width * height) and of an unreached one (one more).
  double obstacleCosts() const { return static_cast<double>(width_) * height_; }
  double unreachableCellCosts() const { return obstacleCosts() + 1.0; }
  double at(int mx, int my) const { return dist_[padded(mx, my)]; }
  int width() const { return width_; }
  int height() const { return height_; }
  // Whether any cell was seeded by the last set call.
  bool seeded() const { return seeded_; }

 private:
  // The grids carry a one-cell border that the wave treats as visited, so that it needs no
  // bounds checks; this is the index of map cell (mx, my) in them.
  int padded(int mx, int my) const { return (my + 1) * (width_ + 2) + mx + 1; }
  void resetTo(const mrpb::plugin::CostmapView& map);
  // Indices of the seed cells of the densified plan, in plan order.
  void collectSeeds(const mrpb::plugin::CostmapView& map, std::span<const mrpb_pose2> plan);
  void seed(int index);
  void propagate();

  int width_ = 0, height_ = 0;
  bool seeded_ = false;
  std::vector<double> dist_;
  enum State : unsigned char { kOpen, kVisited, kBlocked };  // kBlocked: 253, 254, 255, unvisited
  std::vector<State> state_;
  std::vector<int> queue_;
  std::vector<int> seeds_;
  std::vector<mrpb_pose2> dense_;
};

}  // namespace mrpb::dwa

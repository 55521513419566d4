// The footprint cost along a trajectory (base_local_planner ObstacleCostFunction): rejects a
// trajectory whose footprint touches a lethal or unknown cell, else its worst cell cost.
#pragma once

#include <vector>

#include "mrpb/dwa/critics/trajectory_critic.hpp"
#include "mrpb/dwa/footprint.hpp"
#include "mrpb/dwa/occupancy_index.hpp"

namespace mrpb::dwa {

class ObstacleCritic : public TrajectoryCritic {
 public:
  static constexpr double kFootprintInCollision = -6.0;
  static constexpr double kOffMap = -7.0;

  struct Settings {
    double max_vel_trans = 0.55;      // m/s
    double scaling_speed = 0.25;      // m/s
    double max_scaling_factor = 0.2;  // footprint growth at max_vel_trans
    bool sum_scores = false;          // sum over poses instead of the maximum
  };

  void configure(const Settings& s) { settings_ = s; }
  void setFootprint(std::vector<Point2> footprint);
  void setCostmap(const mrpb::plugin::CostmapView* map) { map_ = map; }
  // Indexes the costmap's current contents; call after the map changes and before score().
  void prepare() { index_.build(*map_); }

  // 1 + max_scaling_factor * (|v| - scaling_speed) / (max_vel_trans - scaling_speed) above
  // scaling_speed, else 1.
  static double scalingFactor(const mrpb_twist2& v, const Settings& s);
  double score(const Trajectory& traj) const override;

 private:
  // True when every cell the footprint (scaled by `scale`) at `p` can touch is on the map and
  // free, so that its cost is 0 without rasterising it.
  bool surelyFree(const mrpb_pose2& p, double scale) const;

  Settings settings_;
  std::vector<Point2> footprint_;
  double circumradius_ = 0.0;  // m, largest vertex distance from the centre
  OccupancyIndex index_;
  const mrpb::plugin::CostmapView* map_ = nullptr;
};

}  // namespace mrpb::dwa

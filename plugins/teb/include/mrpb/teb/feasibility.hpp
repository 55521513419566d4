// TEB's isTrajectoryFeasible: the robot's circular footprint, as costmap_2d's 16-gon outline,
// must touch no lethal cell at the first poses of the band (and at interpolated poses where a
// step is longer than the inscribed radius), and its centre must lie on the costmap.
#pragma once

#include "mrpb/planner.h"
#include "mrpb/teb/band.hpp"

namespace mrpb::teb {

bool footprintFree(const mrpb_costmap_view& costmap, const Pose2& pose, double radius);

// Checks poses 0..min(look_ahead, n-1) of the band.
bool bandFeasible(const mrpb_costmap_view& costmap, const Band& band, double radius,
                  int look_ahead);

// Whether the band's centre line, pose to pose, passes through no lethal cell of the costmap.
bool bandPathFree(const mrpb_costmap_view& costmap, const Band& band);

}  // namespace mrpb::teb

// RPP's forward collision check: the command (v, w) projected along its arc, pose by pose, for
// at most a time horizon and no further than the carrot.
#pragma once

#include "mrpb/planner.h"
#include "mrpb/plugin/distance_grid.hpp"

namespace mrpb::rpp {

struct Projection {
  double v, omega;      // the command
  double horizon;       // s
  double max_distance;  // m from the robot: the carrot's distance
};

// Whether a projected pose puts the robot's disc (radius `radius`) on a lethal cell. Steps are
// one cell of travel, or, turning in place, the rotation that moves the disc's rim by one cell.
// Off the map and unknown space count as free, as Nav2's checker with tracked unknown space.
bool collisionImminent(const mrpb_pose2& pose, const Projection& proj, double radius,
                       const plugin::DistanceGrid& grid);

}  // namespace mrpb::rpp

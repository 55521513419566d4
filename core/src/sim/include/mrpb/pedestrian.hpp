// A scripted pedestrian: a disc that walks through timed waypoints (Gazebo <actor> semantics:
// linear between waypoints, looping after the last one when `loop` is set).
#pragma once

#include <string>
#include <vector>

#include "mrpb/geometry.hpp"

namespace mrpb {

struct PedestrianWaypoint {
  double time = 0.0;  // s since the start of the script
  Vec2 position;      // map frame
};

struct Pedestrian {
  std::string name;
  double radius = 0.25;  // m; the laser and d_i see this disc
  bool loop = true;
  std::vector<PedestrianWaypoint> waypoints;  // times strictly increasing, first at 0

  // Position and velocity at simulated time t (implemented in core/src/sim/pedestrian.cpp).
  Vec2 positionAt(double t) const;
  Vec2 velocityAt(double t) const;
};

}  // namespace mrpb

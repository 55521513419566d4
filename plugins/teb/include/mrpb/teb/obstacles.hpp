// Obstacles of the band: the local costmap's lethal cells as points, tracked moving obstacles as
// constant-velocity discs, and TEB's association of obstacles to band poses.
#pragma once

#include <span>
#include <vector>

#include "mrpb/geometry.hpp"
#include "mrpb/planner.h"
#include "mrpb/teb/band.hpp"

namespace mrpb::teb {

struct MovingObstacle {
  Vec2 position;        // m, map frame, at the planning time
  Vec2 velocity;        // m/s, map frame
  double radius = 0.0;  // m
};

// Centres of the lethal cells (TEB's updateObstacleContainerWithCostmap, including its loop bound
// i < width-1, j < height-1), skipping cells behind the robot farther than behind_robot_dist.
std::vector<Vec2> costmapObstacles(const mrpb_costmap_view& costmap, const Pose2& robot,
                                   double behind_robot_dist);

struct AssociationDef {
  double min_obstacle_dist = 0.4;  // m
  double force_inclusion_factor = 1.5;
  double cutoff_factor = 5.0;
};

struct ObstacleLink {
  int pose;      // band pose index, 1..n-2
  int obstacle;  // index into the obstacle list
};

// TEB's AddEdgesObstacles (non-legacy): for each interior pose, every obstacle closer than
// min_obstacle_dist * force_inclusion_factor, plus the nearest one on each side (sign of
// cross(heading, obstacle - pose)) within min_obstacle_dist * cutoff_factor.
std::vector<ObstacleLink> associateObstacles(const Band& band, std::span<const Vec2> obstacles,
                                             const AssociationDef& def);

}  // namespace mrpb::teb

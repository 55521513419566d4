// The part of the global plan the critics follow: from the pose nearest the robot, resampled
// every `step` metres, up to `prune_distance` of arc length.
#pragma once

#include <Eigen/Core>

#include "mrpb/planner.h"

namespace mrpb::mppi {

struct LocalPath {
  Eigen::ArrayXf x, y;
  Eigen::ArrayXf arc;  // arc length from the first point, m
  float length = 0.0f;

  int size() const { return static_cast<int>(x.size()); }
};

// The local path of `plan` for a robot at `pose`. Resampling at a fixed step makes the
// critics' index offsets mean a fixed distance, whatever the global planner's spacing.
LocalPath makeLocalPath(const mrpb_path_view& plan, const mrpb_pose2& pose, double step,
                        double prune_distance);

}  // namespace mrpb::mppi

// One planar laser scan, in the map frame of the sensor pose it was taken from.
#pragma once

#include <vector>

#include "mrpb/geometry.hpp"

namespace mrpb {

struct LaserScan {
  Pose2 origin;                  // sensor pose in the map frame when the scan was taken
  double angle_min = 0.0;        // rad, relative to origin.theta
  double angle_increment = 0.0;  // rad
  double range_min = 0.1;        // m
  double range_max = 30.0;       // m
  // One range per beam (m). A beam that hit nothing holds +infinity (ROS inf_is_valid).
  std::vector<float> ranges;

  double angleOf(std::size_t i) const {
    return angle_min + static_cast<double>(i) * angle_increment;
  }
};

}  // namespace mrpb

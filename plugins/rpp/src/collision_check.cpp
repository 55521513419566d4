#include "mrpb/rpp/collision_check.hpp"

#include <cmath>

namespace mrpb::rpp {

namespace {

// Seconds per projected pose: one cell of travel, or, turning in place, the rotation that
// moves the disc's rim by one cell (the chord of one cell on a circle of the robot's radius).
double projectionStep(const Projection& proj, double radius, double resolution) {
  if (std::abs(proj.v) < 0.01 && std::abs(proj.omega) > 0.01)
    return 2.0 * std::sin(0.5 * resolution / radius) / std::abs(proj.omega);
  return std::abs(proj.v) > 0.0 ? resolution / std::abs(proj.v) : INFINITY;
}

bool discOnObstacle(double x, double y, double radius, const plugin::DistanceGrid& grid) {
  const int cell = grid.index(x, y);
  return cell >= 0 && grid.distance(cell) < radius;
}

}  // namespace

bool collisionImminent(const mrpb_pose2& pose, const Projection& proj, double radius,
                       const plugin::DistanceGrid& grid) {
  const double step = projectionStep(proj, radius, grid.resolution());
  double x = pose.x, y = pose.y, theta = pose.theta;
  for (int i = 1; i * step < proj.horizon; ++i) {
    x += step * proj.v * std::cos(theta);
    y += step * proj.v * std::sin(theta);
    theta += step * proj.omega;
    // Beyond the carrot the command no longer means anything.
    if (std::hypot(x - pose.x, y - pose.y) > proj.max_distance) return false;
    if (discOnObstacle(x, y, radius, grid)) return true;
  }
  return false;
}

}  // namespace mrpb::rpp

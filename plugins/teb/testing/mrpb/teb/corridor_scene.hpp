// A synthetic scene for TEB tests and benchmarks: a 1.6 m wide corridor bending left along a
// circle of radius 3 m, a box near its centre line, an optional pedestrian, and the MRPB local
// costmap (110 x 110 cells of 0.05 m, 0 / 254) rasterised around the robot. Header-only.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "mrpb/planner.h"

namespace mrpb::teb::testing {

class CorridorScene {
 public:
  static constexpr double kArcRadius = 3.0;      // m, centre line
  static constexpr double kHalfWidth = 0.8;      // m
  static constexpr double kWallThickness = 0.1;  // m
  static constexpr double kCentreY = 3.0;        // arc centre (0, 3): the robot starts at (0, 0)
  static constexpr double kArcEnd = 1.3;         // rad of arc the global plan covers
  static constexpr int kCells = 110;
  static constexpr double kResolution = 0.05;

  explicit CorridorScene(bool with_pedestrian = false) {
    for (double a = 0.0; a <= kArcEnd + 1e-9; a += 0.05 / kArcRadius) path_.push_back(arcPose(a));
    if (with_pedestrian) pedestrian_.push_back({arcPose(1.0).x, arcPose(1.0).y, -0.2, -0.3, 0.25});
    setRobot({0.0, 0.0, 0.0}, {0.3, 0.0, 0.1});
  }

  static mrpb_pose2 arcPose(double a) {
    return {kArcRadius * std::sin(a), kCentreY - kArcRadius * std::cos(a), a};
  }

  // Whether a world point is inside a wall or the box.
  static bool occupied(double x, double y) {
    const double r = std::hypot(x, y - kCentreY);
    const double off = std::abs(r - kArcRadius);
    if (off >= kHalfWidth && off <= kHalfWidth + kWallThickness) return true;
    // A 0.3 m box whose inner edge sits 0.25 m outside the centre line at arc angle 0.6 rad.
    const double a = std::atan2(x, kCentreY - y);
    return std::abs(a - 0.6) * kArcRadius < 0.15 && r - kArcRadius > 0.25 && r - kArcRadius < 0.55;
  }

  // Moves the robot and re-centres the rolling costmap on it.
  void setRobot(const mrpb_pose2& pose, const mrpb_twist2& velocity) {
    pose_ = pose;
    velocity_ = velocity;
    origin_x_ = pose.x - 0.5 * kCells * kResolution;
    origin_y_ = pose.y - 0.5 * kCells * kResolution;
    cells_.assign(kCells * kCells, MRPB_COST_FREE);
    for (int j = 0; j < kCells; ++j) {
      for (int i = 0; i < kCells; ++i) {
        if (occupied(origin_x_ + (i + 0.5) * kResolution, origin_y_ + (j + 0.5) * kResolution)) {
          cells_[j * kCells + i] = MRPB_COST_LETHAL;
        }
      }
    }
  }

  // Advances the pedestrians by dt at their constant velocity.
  void movePedestrians(double dt) {
    for (mrpb_moving_obstacle& p : pedestrian_) {
      p.x += p.vx * dt;
      p.y += p.vy * dt;
    }
  }

  // Borrows this scene's buffers: valid until the scene changes.
  mrpb_observation observation(double time = 0.0) const {
    mrpb_observation o{};
    o.struct_size = sizeof(o);
    o.time = time;
    o.pose = pose_;
    o.velocity = velocity_;
    o.goal = path_.back();
    o.local_costmap = {sizeof(mrpb_costmap_view),
                       kCells,
                       kCells,
                       kResolution,
                       origin_x_,
                       origin_y_,
                       cells_.data()};
    o.scan = {sizeof(mrpb_scan_view), 0, 0.0, 0.0, 0.0, 0.0, {0.0, 0.0, 0.0}, nullptr};
    o.global_path = {sizeof(mrpb_path_view), static_cast<std::uint32_t>(path_.size()),
                     path_.data()};
    o.moving_obstacle_count = static_cast<std::uint32_t>(pedestrian_.size());
    o.moving_obstacles = pedestrian_.empty() ? nullptr : pedestrian_.data();
    return o;
  }

  const std::vector<mrpb_pose2>& path() const { return path_; }

 private:
  std::vector<mrpb_pose2> path_;
  std::vector<mrpb_moving_obstacle> pedestrian_;
  std::vector<std::uint8_t> cells_;
  mrpb_pose2 pose_{};
  mrpb_twist2 velocity_{};
  double origin_x_ = 0.0, origin_y_ = 0.0;
};

}  // namespace mrpb::teb::testing

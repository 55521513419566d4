#include "mrpb/ompl_local/tracking_controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mrpb::ompl_local {

namespace {

double window(double desired, double measured, double lo, double hi, double step) {
  // A measured velocity outside the limits (noise, overshoot) must not widen the window.
  const double m = std::clamp(measured, lo, hi);
  return std::clamp(desired, std::max(lo, m - step), std::min(hi, m + step));
}

// The lookahead point in the robot frame and the pure pursuit curvature toward it.
struct Pursuit {
  double xr = 0.0, yr = 0.0, curvature = 0.0;
};

Pursuit pursuitTo(const mrpb_pose2& pose, const PathPoint& target) {
  const double dx = target.x - pose.x;
  const double dy = target.y - pose.y;
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  Pursuit p{c * dx + s * dy, -s * dx + c * dy, 0.0};
  p.curvature = 2.0 * p.yr / std::max(p.xr * p.xr + p.yr * p.yr, 1e-12);
  return p;
}

// Whether the circular arc pure pursuit drives from the pose to the target stays valid.
bool isArcValid(const mrpb_pose2& pose, const Pursuit& p, bool reverse,
                const ClearanceChecker& checker) {
  const double chord = std::hypot(p.xr, p.yr);
  // The arc subtends twice the angle between the driving direction and the chord.
  const double half_angle = reverse ? std::atan2(-p.yr, -p.xr) : std::atan2(p.yr, p.xr);
  const double length =
      std::abs(p.curvature) < 1e-9 ? chord : std::abs(2.0 * half_angle / p.curvature);
  const double step = 0.5 * checker.field().resolution();
  const int n = std::max(1, static_cast<int>(std::ceil(length / step)));
  const double v = reverse ? -1.0 : 1.0;
  for (int i = 1; i <= n; ++i) {
    const mrpb_pose2 q = advanceArc(pose, v, p.curvature * v, length * i / n);
    if (!checker.isValid(q.x, q.y)) return false;
  }
  return true;
}

}  // namespace

void TrackingController::setPath(std::vector<PathPoint> path, bool ends_at_goal, double goal_yaw) {
  path_ = std::move(path);
  ends_at_goal_ = ends_at_goal;
  goal_yaw_ = goal_yaw;
  progress_ = 0;
}

mrpb_twist2 TrackingController::limit(const mrpb_twist2& desired,
                                      const mrpb_twist2& measured) const {
  return {window(desired.vx, measured.vx, limits_.min_v, limits_.max_v, limits_.acc_v * period_),
          0.0,
          window(desired.omega, measured.omega, -limits_.max_omega, limits_.max_omega,
                 limits_.acc_omega * period_)};
}

std::size_t TrackingController::segmentEnd() const {
  for (std::size_t i = progress_ + 1; i + 1 < path_.size(); ++i) {
    if (path_[i].reverse != path_[progress_].reverse) return i;
  }
  return path_.size() - 1;
}

double TrackingController::remainingLength(std::size_t from, std::size_t to) const {
  double length = 0.0;
  for (std::size_t i = from; i < to; ++i) {
    length += std::hypot(path_[i + 1].x - path_[i].x, path_[i + 1].y - path_[i].y);
  }
  return length;
}

void TrackingController::advanceProgress(const mrpb_pose2& pose) {
  // Nearest point of the current direction segment only, so that a path folding back at a
  // cusp cannot pull the progress ahead.
  for (;;) {
    const std::size_t end = segmentEnd();
    std::span<const PathPoint> segment(path_.data() + progress_, end - progress_ + 1);
    progress_ += nearestIndex(segment, pose.x, pose.y);
    const bool at_cusp =
        end + 1 < path_.size() && progress_ == end &&
        std::hypot(path_[end].x - pose.x, path_[end].y - pose.y) < def_.cusp_tolerance;
    if (!at_cusp) return;
    ++progress_;
  }
}

mrpb_twist2 TrackingController::alignHeading(const mrpb_pose2& pose, const mrpb_twist2& measured,
                                             double yaw) const {
  const double error = normalizeAngle(yaw - pose.theta);
  if (std::abs(error) < def_.yaw_tolerance) return limit({0.0, 0.0, 0.0}, measured);
  // Never faster than what still allows stopping on the target heading.
  const double w = std::min({def_.heading_gain * std::abs(error), limits_.max_omega,
                             std::sqrt(2.0 * limits_.acc_omega * std::abs(error))});
  return limit({0.0, 0.0, std::copysign(w, error)}, measured);
}

mrpb_twist2 TrackingController::pursue(const mrpb_pose2& pose, const mrpb_twist2& measured,
                                       double free_clearance, const ClearanceChecker* checker) {
  const std::size_t end = segmentEnd();
  const bool reverse = path_[progress_].reverse;
  const double lookahead = std::clamp(std::abs(measured.vx) * def_.lookahead_time,
                                      def_.min_lookahead, def_.max_lookahead);
  std::size_t target = progress_;
  while (target < end &&
         std::hypot(path_[target].x - pose.x, path_[target].y - pose.y) < lookahead) {
    ++target;
  }
  Pursuit p = pursuitTo(pose, path_[target]);
  while (checker != nullptr && target > progress_ && !isArcValid(pose, p, reverse, *checker)) {
    p = pursuitTo(pose, path_[--target]);
  }
  // A point at the robot itself has no bearing (atan2(0, 0) reads straight ahead, and its arc of
  // length 0 is always clear: that drove a robot away from a path behind it into a BARN wall).
  // The first point a step away stands in for it.
  const double step = checker != nullptr ? 0.5 * checker->field().resolution() : 0.0;
  while (target < end && std::hypot(p.xr, p.yr) < step) p = pursuitTo(pose, path_[++target]);
  // Not even the arc to the nearest path point is clear (the robot is off its path, next to what
  // blocks the arc): driving it would hit that, turning on the spot toward the point cannot.
  const bool blocked = checker != nullptr && !isArcValid(pose, p, reverse, *checker);
  // Bearing from the driving direction (the back when reversing) to the lookahead point.
  const double bearing = reverse ? std::atan2(-p.yr, -p.xr) : std::atan2(p.yr, p.xr);
  if (blocked || std::abs(bearing) > def_.rotate_in_place_angle) {
    return alignHeading(pose, measured, pose.theta + bearing);
  }
  const double curvature = p.curvature;
  double speed = reverse ? -limits_.min_v : limits_.max_v;
  if (std::abs(curvature) * def_.regulation_radius > 1.0) {
    speed /= std::abs(curvature) * def_.regulation_radius;
  }
  if (free_clearance < def_.proximity_distance) {
    speed *=
        std::max(def_.min_proximity_scale, std::max(0.0, free_clearance) / def_.proximity_distance);
  }
  if (end + 1 < path_.size() || ends_at_goal_) {  // a stop ahead: a cusp or the goal
    const double remaining = remainingLength(progress_, end) +
                             std::hypot(path_[progress_].x - pose.x, path_[progress_].y - pose.y);
    speed = std::min(
        speed, std::max(def_.min_approach_speed, std::sqrt(2.0 * def_.approach_decel * remaining)));
  }
  if (std::abs(curvature) * speed > limits_.max_omega) {
    speed = limits_.max_omega / std::abs(curvature);
  }
  const double v = reverse ? -speed : speed;
  mrpb_twist2 cmd = limit({v, 0.0, 0.0}, measured);
  cmd.omega = curvature * cmd.vx;  // keep the curvature at the speed actually reachable
  return limit(cmd, measured);
}

mrpb_twist2 TrackingController::command(const mrpb_pose2& pose, const mrpb_twist2& measured,
                                        double free_clearance, const ClearanceChecker* checker) {
  if (path_.empty()) return limit({0.0, 0.0, 0.0}, measured);
  advanceProgress(pose);
  const PathPoint& last = path_.back();
  if (ends_at_goal_ && std::hypot(last.x - pose.x, last.y - pose.y) < def_.goal_xy_tolerance) {
    if (std::abs(measured.vx) > 1e-3) return limit({0.0, 0.0, 0.0}, measured);
    return alignHeading(pose, measured, goal_yaw_);
  }
  return pursue(pose, measured, free_clearance, checker);
}

}  // namespace mrpb::ompl_local

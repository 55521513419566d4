#include "mrpb/rpp/regulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace mrpb::rpp {

std::vector<Point> toRobotFrame(const mrpb_path_view& plan, const mrpb_pose2& pose) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  std::vector<Point> out;
  out.reserve(plan.count);
  for (std::uint32_t i = 0; i < plan.count; ++i) {
    const double dx = plan.poses[i].x - pose.x, dy = plan.poses[i].y - pose.y;
    out.push_back({c * dx + s * dy, -s * dx + c * dy});
  }
  return out;
}

double lookaheadDistance(const Params& p, double speed) {
  if (!p.use_velocity_scaled_lookahead_dist) return p.lookahead_dist;
  return std::clamp(std::abs(speed) * p.lookahead_time, p.min_lookahead_dist, p.max_lookahead_dist);
}

Point carrot(const std::vector<Point>& path, double lookahead) {
  const auto outside = std::find_if(
      path.begin(), path.end(), [&](const Point& q) { return std::hypot(q.x, q.y) >= lookahead; });
  if (outside == path.end()) return path.back();
  if (outside == path.begin()) return *outside;
  // The segment a (inside) -> b (outside) meets the circle at a + t (b - a), t in [0, 1].
  const Point a = *(outside - 1), b = *outside;
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double qa = dx * dx + dy * dy, qb = 2.0 * (a.x * dx + a.y * dy);
  const double qc = a.x * a.x + a.y * a.y - lookahead * lookahead;
  const double t = (-qb + std::sqrt(std::max(0.0, qb * qb - 4.0 * qa * qc))) / (2.0 * qa);
  return {a.x + t * dx, a.y + t * dy};
}

double curvature(const Point& carrot) {
  const double d2 = carrot.x * carrot.x + carrot.y * carrot.y;
  return d2 > 0.001 ? 2.0 * carrot.y / d2 : 0.0;
}

double curvatureConstraint(double speed, double curvature, double min_radius) {
  const double radius = std::abs(1.0 / curvature);
  return radius < min_radius ? speed * radius / min_radius : speed;
}

double proximityConstraint(double speed, double clearance, const Params& p) {
  if (clearance >= p.cost_scaling_dist) return speed;
  return speed * p.cost_scaling_gain * clearance / p.cost_scaling_dist;
}

double approachConstraint(double speed, double remaining_length, double distance_to_end,
                          const Params& p) {
  if (remaining_length >= p.approach_velocity_scaling_dist) return speed;
  const double approach = speed * distance_to_end / p.approach_velocity_scaling_dist;
  return std::min(speed, std::max(approach, p.min_approach_linear_velocity));
}

double regulatedSpeed(const Params& p, double max_speed, double curvature, double clearance,
                      double remaining_length, double distance_to_end) {
  double speed = max_speed;
  if (p.use_regulated_linear_velocity_scaling)
    speed = curvatureConstraint(speed, curvature, p.regulated_linear_scaling_min_radius);
  if (p.use_cost_regulated_linear_velocity_scaling)
    speed = std::min(speed, proximityConstraint(max_speed, clearance, p));
  speed = std::max(speed, p.regulated_linear_scaling_min_speed);
  speed = approachConstraint(speed, remaining_length, distance_to_end, p);
  return std::clamp(speed, 0.0, max_speed);
}

double rotateToHeading(double angle, double omega, double max_speed, double acc, double period) {
  const double sign = angle > 0.0 ? 1.0 : -1.0;
  double turn = std::clamp(sign * max_speed, omega - acc * period, omega + acc * period);
  // Slow enough to stop on the heading, and not past it before the next call.
  const double stoppable =
      std::min(std::sqrt(2.0 * acc * std::abs(angle)), std::abs(angle) / period);
  if (std::abs(turn) > stoppable) turn = sign * stoppable;
  return turn;
}

double pathLength(const std::vector<Point>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i)
    length += std::hypot(path[i].x - path[i - 1].x, path[i].y - path[i - 1].y);
  return length;
}

}  // namespace mrpb::rpp

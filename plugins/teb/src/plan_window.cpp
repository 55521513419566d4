#include "mrpb/teb/plan_window.hpp"

#include <algorithm>
#include <cmath>

namespace mrpb::teb {

namespace {

double squaredDistance(const Pose2& a, const Pose2& b) {
  const double dx = a.x - b.x, dy = a.y - b.y;
  return dx * dx + dy * dy;
}

// The plan index nearest the robot, taking the first local minimum once within ~22 cm
// (TEB's 0.05 m^2), which prefers the current lap of a looping plan.
int nearestIndex(const std::vector<Pose2>& plan, const Pose2& robot, double& sq_dist) {
  constexpr double kReachedSqDist = 0.05;
  int nearest = 0;
  bool reached = false;
  sq_dist = 1e10;
  for (int j = 0; j < static_cast<int>(plan.size()); ++j) {
    const double d = squaredDistance(robot, plan[j]);
    if (reached && d > sq_dist) break;
    if (d < sq_dist) {
      sq_dist = d;
      nearest = j;
      if (sq_dist < kReachedSqDist) reached = true;
    }
  }
  return nearest;
}

double circularMean(const std::vector<double>& angles) {
  double s = 0.0, c = 0.0;
  for (double a : angles) {
    s += std::sin(a);
    c += std::cos(a);
  }
  return std::atan2(s, c);
}

// estimateLocalGoalOrientation with TEB's moving average over 3 bearings.
double localGoalYaw(const std::vector<Pose2>& plan, int goal_idx) {
  constexpr int kAverage = 3;
  const int n = static_cast<int>(plan.size());
  if (goal_idx > n - kAverage - 2)
    return goal_idx >= n - 1 ? plan[goal_idx].theta : plan.back().theta;
  const int count = std::min(kAverage, n - goal_idx - 1);
  std::vector<double> bearings;
  Pose2 from = plan[goal_idx];
  for (int i = goal_idx; i < goal_idx + count; ++i) {
    const Pose2& to = plan[i + 1];
    bearings.push_back(std::atan2(to.y - from.y, to.x - from.x));
    if (i < goal_idx + count - 1) from = to;
  }
  return circularMean(bearings);
}

}  // namespace

void prunePlan(std::vector<Pose2>& plan, const Pose2& robot, double prune_distance) {
  const double threshold = prune_distance * prune_distance;
  auto it = std::find_if(plan.begin(), plan.end(),
                         [&](const Pose2& p) { return squaredDistance(robot, p) < threshold; });
  if (it != plan.end()) plan.erase(plan.begin(), it);
}

PlanWindow planWindow(const std::vector<Pose2>& plan, const Pose2& robot,
                      const PlanWindowDef& def) {
  const double dist_threshold = 0.85 * def.costmap_half_size;
  double sq_dist = 0.0;
  int i = nearestIndex(plan, robot, sq_dist);
  PlanWindow w;
  double length = 0.0;
  const int n = static_cast<int>(plan.size());
  // As TEB, the pose that first leaves the threshold is still taken.
  while (i < n && sq_dist <= dist_threshold * dist_threshold &&
         (def.max_lookahead_dist <= 0.0 || length <= def.max_lookahead_dist)) {
    w.poses.push_back(plan[i]);
    sq_dist = squaredDistance(robot, plan[i]);
    if (i > 0) length += std::sqrt(squaredDistance(plan[i - 1], plan[i]));
    ++i;
  }
  int goal_idx = i - 1;
  if (w.poses.empty()) {
    w.poses.push_back(plan.back());
    goal_idx = n - 1;
  }
  w.reaches_plan_end = goal_idx >= n - 1;
  if (def.overwrite_orientation) w.poses.back().theta = localGoalYaw(plan, goal_idx);
  // A one-pose window is the goal alone: the band then runs from the robot to it.
  if (w.poses.size() == 1) w.poses.insert(w.poses.begin(), robot);
  w.poses.front() = robot;
  return w;
}

std::vector<Vec2> viaPoints(const std::vector<Pose2>& window, double separation) {
  std::vector<Vec2> via;
  if (separation <= 0.0) return via;
  std::size_t prev = 0;
  for (std::size_t i = 1; i < window.size(); ++i) {
    if (distance(window[prev], window[i]) < separation) continue;
    via.push_back({window[i].x, window[i].y});
    prev = i;
  }
  return via;
}

}  // namespace mrpb::teb

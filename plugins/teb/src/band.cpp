#include "mrpb/teb/band.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "mrpb/error.hpp"

namespace mrpb::teb {

double Band::duration() const { return std::accumulate(dts.begin(), dts.end(), 0.0); }

Pose2 averagePose(const Pose2& a, const Pose2& b) {
  return {0.5 * (a.x + b.x), 0.5 * (a.y + b.y),
          std::atan2(std::sin(a.theta) + std::sin(b.theta), std::cos(a.theta) + std::cos(b.theta))};
}

double estimateDeltaT(const Pose2& a, const Pose2& b, double max_vel_x, double max_vel_theta,
                      double dt_min) {
  double dt = 0.1;  // TEB's constant-motion guess when no limit is given
  if (max_vel_x > 0.0) dt = distance(a, b) / max_vel_x;
  if (max_vel_theta > 0.0) {
    dt = std::max(dt, std::abs(normalizeAngle(b.theta - a.theta)) / max_vel_theta);
  }
  return std::max(dt, dt_min);
}

namespace {

void appendPose(Band& band, const Pose2& p, const BandInitDef& def) {
  band.dts.push_back(
      estimateDeltaT(band.poses.back(), p, def.max_vel_x, def.max_vel_theta, def.dt_min));
  band.poses.push_back(p);
}

}  // namespace

Band initBandFromPlan(std::span<const Pose2> plan, const BandInitDef& def) {
  if (plan.size() < 2) throw Error("teb band: initialisation needs a plan of at least 2 poses");
  const Pose2& start = plan.front();
  const Pose2& goal = plan.back();
  const bool backwards =
      def.allow_backwards &&
      (goal.x - start.x) * std::cos(start.theta) + (goal.y - start.y) * std::sin(start.theta) < 0.0;
  Band band;
  band.poses.push_back(start);
  for (std::size_t i = 1; i + 1 < plan.size(); ++i) {
    Pose2 p = plan[i];
    if (def.overwrite_orientation) {
      p.theta = std::atan2(plan[i + 1].y - p.y, plan[i + 1].x - p.x);
      if (backwards) p.theta = normalizeAngle(p.theta + std::numbers::pi);
    }
    appendPose(band, p, def);
  }
  while (band.size() < def.min_samples - 1)
    appendPose(band, averagePose(band.poses.back(), goal), def);
  appendPose(band, goal, def);
  return band;
}

void updateAndPruneBand(Band& band, const Pose2& start, const Pose2& goal, int min_samples) {
  if (band.empty()) return;
  const int lookahead = std::min(band.size() - min_samples, 10);
  int nearest = 0;
  double best = distance(start, band.poses[0]);
  for (int i = 1; i <= lookahead; ++i) {
    const double d = distance(start, band.poses[i]);
    if (d >= best) break;
    best = d;
    nearest = i;
  }
  if (nearest > 0) {
    // Pose 0 is overwritten below, so TEB deletes poses 1..nearest and intervals 1..nearest.
    band.poses.erase(band.poses.begin() + 1, band.poses.begin() + 1 + nearest);
    band.dts.erase(band.dts.begin() + 1, band.dts.begin() + 1 + nearest);
  }
  band.poses.front() = start;
  band.poses.back() = goal;
}

}  // namespace mrpb::teb

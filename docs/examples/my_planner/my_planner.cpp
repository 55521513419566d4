// my_planner: the planner of docs/writing-a-planner.md. It drives toward a "carrot" point on the
// global path, turns toward it in proportion to the heading error, brakes when the laser sees
// something close ahead, and at the goal turns on the spot to the goal's yaw.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "mrpb/planner.hpp"

namespace {

double wrapAngle(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

// Moves `from` toward `to` by at most `step`: commands stay within the acceleration limits.
double approach(double from, double to, double step) {
  return std::clamp(to, from - step, from + step);
}

class MyPlanner {
 public:
  static constexpr const char* kId = "my_planner";
  static constexpr const char* kName = "My planner (carrot follower)";
  static constexpr const char* kVersion = "1.0.0";
  static constexpr const char* kSummary = "Follows the global path's carrot, brakes for obstacles.";
  // What it reads of the observation, for `mrpb plugins` and reports (planner.h's MRPB_FEATURE_*).
  static constexpr const char* kFeatures[] = {MRPB_FEATURE_USES_GLOBAL_PATH, MRPB_FEATURE_USES_SCAN,
                                              nullptr};

  struct Params {
    double lookahead = 0.8;       // m
    double max_speed = 0.5;       // m/s
    double turn_gain = 2.0;       // 1/s
    double brake_distance = 0.8;  // m
    bool reverse_at_walls = false;
  };

  static const mrpb::ParamSchema<Params>& schema() {
    using S = mrpb::ParamSchema<Params>;
    static const S s{
        S::real("lookahead", &Params::lookahead, 0.1, 5.0, "m", "Distance to the carrot point."),
        S::real("max_speed", &Params::max_speed, 0.05, 2.0, "m/s", "Cruise speed."),
        S::real("turn_gain", &Params::turn_gain, 0.1, 10.0, "1/s", "Turn rate per rad of error."),
        S::real("brake_distance", &Params::brake_distance, 0.1, 3.0, "m",
                "Clearance ahead below which the robot slows down."),
        S::flag("reverse_at_walls", &Params::reverse_at_walls,
                "Back off instead of stopping when the clearance ahead is gone.")};
    return s;
  }

  MyPlanner(const mrpb_robot& robot, const mrpb::Host& host) : robot_(robot) {
    host.log(MRPB_LOG_INFO, "my_planner created");
  }

  void reset(std::uint64_t /*seed*/) {  // nothing random; forget the last episode's stats
    for (mrpb::Stat& s : stats_) s.value = 0.0;
  }

  void setGlobalPath(const mrpb_path_view& /*path*/) {}  // plan() reads the pruned path

  mrpb_status plan(const mrpb_observation& obs, mrpb_command& cmd) {
    const mrpb_path_view& path = obs.global_path;
    if (path.count == 0) throw mrpb::NoCommand("no global path yet");
    const mrpb_pose2 carrot = path.poses[carrotIndex(obs)];
    const double heading_error =
        wrapAngle(std::atan2(carrot.y - obs.pose.y, carrot.x - obs.pose.x) - obs.pose.theta);
    const double clearance = clearanceAhead(obs.scan, obs.pose.theta);

    double v = 0.0, omega = 0.0;
    if (std::hypot(obs.goal.x - obs.pose.x, obs.goal.y - obs.pose.y) < 0.15) {
      omega = params.turn_gain * wrapAngle(obs.goal.theta - obs.pose.theta);  // final turn
    } else {
      omega = params.turn_gain * heading_error;
      const double speed = std::min(params.max_speed, robot_.max_vx);
      v = speed * std::max(0.0, std::cos(heading_error)) *
          std::min(1.0, clearance / params.brake_distance);
      if (clearance <= 0.0 && params.reverse_at_walls) v = robot_.min_vx;
    }
    const double dt = robot_.control_period;
    cmd.velocity.vx = approach(obs.velocity.vx, v, robot_.acc_vx * dt);
    cmd.velocity.omega = std::clamp(approach(obs.velocity.omega, omega, robot_.acc_omega * dt),
                                    -robot_.max_omega, robot_.max_omega);
    stats_[kClearance].value = clearance;
    return MRPB_STATUS_OK;
  }

  std::span<const mrpb::Stat> stats() const { return stats_; }

  Params params;

 private:
  // The first pose of the (pruned) global path at least `lookahead` from the robot.
  std::uint32_t carrotIndex(const mrpb_observation& obs) {
    std::uint32_t i = 0;
    const mrpb_path_view& path = obs.global_path;
    while (i + 1 < path.count && std::hypot(path.poses[i].x - obs.pose.x,
                                            path.poses[i].y - obs.pose.y) < params.lookahead)
      ++i;
    stats_[kCarrotIndex].value = i;
    return i;
  }

  // Free distance in front of the robot's disc: the shortest beam within 30 degrees of the
  // heading, minus the radius.
  double clearanceAhead(const mrpb_scan_view& scan, double heading) const {
    double nearest = scan.range_max;
    for (std::uint32_t i = 0; i < scan.count; ++i) {
      const double a = scan.sensor_pose.theta + scan.angle_min + i * scan.angle_increment;
      if (std::abs(wrapAngle(a - heading)) < std::numbers::pi / 6 &&
          scan.ranges[i] >= scan.range_min)
        nearest = std::min(nearest, static_cast<double>(scan.ranges[i]));
    }
    return nearest - robot_.radius;
  }

  mrpb_robot robot_;
  // Statistics by name, never by a bare index: the slots in the order of their names below.
  enum StatSlot { kCarrotIndex, kClearance, kStatCount };
  std::array<mrpb::Stat, kStatCount> stats_{{{"carrot_index", 0.0}, {"clearance", 0.0}}};
};

}  // namespace

MRPB_PLANNER_PLUGIN(MyPlanner)

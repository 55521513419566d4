#include "mrpb/episode.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>
#include <tuple>
#include <utility>

#include "mrpb/distance_field.hpp"
#include "mrpb/error.hpp"
#include "mrpb/global_planner.hpp"
#include "mrpb/input_limits.hpp"
#include "mrpb/reference_path.hpp"
#include "mrpb/surface_distance.hpp"
#include "sensor_noise.hpp"
#include "supervisor.hpp"

namespace mrpb {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Progress must beat the best remaining length by this much to count (m).
constexpr double kProgressMargin = 0.05;

// Time until two discs moving at constant velocity touch; 0 if they overlap, inf if never.
double timeToCollision(Vec2 dp, Vec2 dv, double radius_sum) {
  double c = dp.x * dp.x + dp.y * dp.y - radius_sum * radius_sum;
  if (c <= 0.0) return 0.0;
  double a = dv.x * dv.x + dv.y * dv.y;
  double b = dp.x * dv.x + dp.y * dv.y;
  if (a <= 0.0 || b >= 0.0) return kInf;
  double disc = b * b - a * c;
  if (disc < 0.0) return kInf;
  return (-b - std::sqrt(disc)) / a;
}

mrpb_pose2 toC(const Pose2& p) { return {p.x, p.y, p.theta}; }

mrpb_costmap_view viewOf(const CostGrid& g) {
  return {sizeof(mrpb_costmap_view),
          static_cast<uint32_t>(g.info.width),
          static_cast<uint32_t>(g.info.height),
          g.info.resolution,
          g.info.origin_x,
          g.info.origin_y,
          g.data.data()};
}

mrpb_scan_view viewOf(const LaserScan& s) {
  return {sizeof(mrpb_scan_view),
          static_cast<uint32_t>(s.ranges.size()),
          s.angle_min,
          s.angle_increment,
          s.range_min,
          s.range_max,
          toC(s.origin),
          s.ranges.data()};
}

class EpisodeRunner {
 public:
  EpisodeRunner(const EpisodeDef& def, PlannerInstance& planner, const EpisodeHooks& hooks)
      : def_(def),
        planner_(planner),
        hooks_(hooks),
        scene_(sceneOf(def)),
        world_(worldDef(def, *scene_)),
        laser_(def.laser, scene_->laserGrid()),
        truth_field_(scene_->field()),
        surface_(scene_->surface()),
        local_(def.local_costmap, &def.prior),
        global_(globalCostmapDef(def), &def.prior),
        global_planner_(def.global_planner),
        supervisor_(def.supervision),
        noise_(def.noise, def.seed) {
    requireOnMap(def.start, "start");
    requireOnMap(def.goal, "goal");
  }

  EpisodeResult run() {
    result_.reference =
        shortestDiscPath(surface_, {def_.start.x, def_.start.y}, {def_.goal.x, def_.goal.y},
                         {def_.robot.radius, def_.goal_xy_tolerance}, &truth_field_);
    result_.shortest_path_length = result_.reference.length;
    result_.time_limit = def_.time_limit > 0.0 ? def_.time_limit : defaultTimeLimit();
    result_.stat_names = planner_.statNames();
    if (planner_.reset(def_.seed) != MRPB_STATUS_OK) {
      finish(Outcome::kPlannerError, "reset() failed: " + planner_.lastError());
    }
    while (!done_) tick();
    rowDone();
    result_.collisions = world_.collisions();
    MetricsDef md = def_.metrics;
    md.shortest_path_length = result_.shortest_path_length;
    md.max_speed = def_.robot.v_max;
    result_.metrics = computeMetrics(result_.log, md, result_.outcome == Outcome::kSuccess);
    result_.wall_time =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count();
    return std::move(result_);
  }

 private:
  // A fixed costmap takes the resolution of its static map, as costmap_2d's static layer
  // resizes the master grid to the map (MRPB's global costmap is 10 cm, its prior's).
  static CostmapDef globalCostmapDef(const EpisodeDef& def) {
    CostmapDef d = def.global_costmap;
    if (!d.rolling_window) d.resolution = def.prior.info.resolution;
    return d;
  }

  static std::shared_ptr<const EpisodeScene> sceneOf(const EpisodeDef& def) {
    if (!def.scene) return std::make_shared<const EpisodeScene>(def.truth);
    if (!def.truth.data.empty() && !def.scene->builtFrom(def.truth))
      throw Error("episode: the scene it was given was built from another truth map");
    return def.scene;
  }

  // The world needs only the map's geometry: the scene has the obstacles merged.
  static WorldDef worldDef(const EpisodeDef& def, const EpisodeScene& scene) {
    WorldDef w;
    w.truth.info = scene.truth().info;
    w.obstacles = scene.obstacles();
    w.pedestrians = def.pedestrians;
    w.robot = def.robot;
    w.start = def.start;
    w.start.theta = normalizeYaw(def.start.theta);  // Box2D's float angle: no 1e300
    w.time_step = def.sim_step;
    return w;
  }

  void requireOnMap(const Pose2& p, const char* what) const {
    const GridInfo& g = scene_->truth().info;
    if (!g.contains(g.worldToMapX(p.x), g.worldToMapY(p.y)))
      throw Error(std::string("episode: ") + what + " (" + std::to_string(p.x) + ", " +
                  std::to_string(p.y) + ") is outside the map");
  }

  // 4 x the reference path's time at full speed + 30 s; the straight line stands in for a
  // reference that does not exist.
  double defaultTimeLimit() const {
    const double length = std::isnan(result_.reference.length_to_goal)
                              ? distance(def_.start, def_.goal)
                              : result_.reference.length_to_goal;
    return 4.0 * length / def_.robot.v_max + 30.0;
  }

  void finish(Outcome outcome, std::string detail) {
    if (done_) return;
    done_ = true;
    result_.outcome = outcome;
    result_.detail = std::move(detail);
  }

  bool atGoal(const Pose2& p) const {
    return distance(p, def_.goal) <= def_.goal_xy_tolerance &&
           std::abs(normalizeAngle(p.theta - def_.goal.theta)) <= def_.goal_yaw_tolerance;
  }

  // Where the robot ended against the goal, so that an episode that stops beside the goal but
  // turned the wrong way says so instead of only "no progress".
  std::string goalGap(const Pose2& p) const {
    char text[160];
    std::snprintf(text, sizeof text,
                  "; stopped %.3f m and %.3f rad from the goal (tolerances %.3g m, %.3g rad)",
                  distance(p, def_.goal), std::abs(normalizeAngle(p.theta - def_.goal.theta)),
                  def_.goal_xy_tolerance, def_.goal_yaw_tolerance);
    return text;
  }

  void tick() {
    const double t = world_.time();
    const Pose2 truth = world_.robotPose();
    if (atGoal(truth)) return finish(Outcome::kSuccess, "goal reached");
    if (t >= result_.time_limit)
      return finish(Outcome::kTimeout, "time limit reached" + goalGap(truth));
    const Pose2 pose = sense(t, truth);
    if (supervisor_.clearing()) return recover(t, pose);
    bool new_path = false;
    if (t >= next_replan_ || supervisor_.planning()) {
      next_replan_ = t + def_.replan_period - 1e-9;
      new_path = replan(t, pose);
      if (done_) return;
    }
    prunePath(pose);
    trackProgress(t);
    const double patience =
        supervisor_.enabled() ? def_.supervision.no_progress_timeout : def_.no_progress_timeout;
    if (t - last_progress_time_ >= patience)
      return finish(Outcome::kNoProgress, "no progress toward the goal for " +
                                              std::to_string(patience) + " s" + goalGap(truth));
    if (supervisor_.planning() || supervisor_.clearing()) return drive({});  // move_base waits
    callPlanner(t, pose, new_path);
  }

  // The scan at the true pose, the costmaps at the pose the stack believes (with noise the scan
  // is placed there too); returns that pose.
  Pose2 sense(double t, const Pose2& truth) {
    const Pose2 pose = noise_.pose(truth);
    laser_.scan(truth, world_.pedestrianStates(), scan_);
    noise_.scan(scan_);
    scan_.origin = pose;
    local_.update(pose, &scan_);
    if (t >= next_global_update_) {
      next_global_update_ = t + def_.global_costmap_period - 1e-9;
      global_.update(pose, &scan_);
    }
    return pose;
  }

  // Returns whether a new path was handed to the planner.
  bool replan(double t, const Pose2& pose) {
    std::vector<Pose2> path;
    if (!global_planner_.makePlan(global_.grid(), pose, def_.goal, path) || path.empty()) {
      supervisor_.planFailed(t);
      return false;
    }
    supervisor_.planFound();
    const double before = remainingLength();
    plan_ = std::move(path);
    plan_steps_.assign(plan_.size(), 0.0);
    for (std::size_t i = 1; i < plan_.size(); ++i)
      plan_steps_[i] = distance(plan_[i - 1], plan_[i]);
    nearest_ = 0;
    prunePath(pose);
    forgiveLongerRoute(before, remainingLength());
    fillPrunedView();
    if (planner_.setGlobalPath(pruned_c_) == MRPB_STATUS_ERROR) {
      finish(Outcome::kPlannerError, "set_global_path() failed: " + planner_.lastError());
      return false;
    }
    return true;
  }

  double footprintRadius() const {
    return def_.footprint_radius > 0.0 ? def_.footprint_radius : def_.robot.radius;
  }

  // The supervision's next recovery behaviour, or the end of the goal when none is left.
  void recover(double t, const Pose2& pose) {
    const auto recovery = supervisor_.nextRecovery(t);
    if (!recovery)
      return finish(Outcome::kAborted, "no valid command or plan even after every recovery");
    result_.recoveries.push_back({t, *recovery});
    const SupervisionDef& s = def_.supervision;
    switch (*recovery) {
      case SupervisionDef::Recovery::kConservativeReset:
        return clearObstaclesOutside(pose, s.conservative_reset_distance);
      case SupervisionDef::Recovery::kAggressiveReset:
        return clearObstaclesOutside(pose, s.aggressive_reset_distance > 0.0
                                               ? s.aggressive_reset_distance
                                               : 4.0 * footprintRadius());
      case SupervisionDef::Recovery::kRotate:
        return rotateInPlace(pose);
    }
  }

  void clearObstaclesOutside(const Pose2& pose, double side) {
    local_.clearObstaclesOutside(pose, side);
    global_.clearObstaclesOutside(pose, side);
  }

  // rotate_recovery: one full turn counter-clockwise, at sqrt(2 a d) for the angle d still to
  // turn, between its minimum and the robot's maximum; it stops where the local costmap shows a
  // lethal or unknown cell on the footprint. The costmaps keep updating, which is the point of it.
  void rotateInPlace(Pose2 pose) {
    constexpr double kTolerance = 0.10;  // rad, rotate_recovery's tolerance
    const double start = pose.theta;
    bool got_180 = false;
    while (!done_ && world_.time() < result_.time_limit) {
      const double to_180 = std::abs(normalizeAngle(pose.theta - (start + std::numbers::pi)));
      got_180 = got_180 || to_180 < kTolerance;
      const double left =
          got_180 ? std::abs(normalizeAngle(pose.theta - start)) : std::numbers::pi + to_180;
      if ((got_180 && left <= kTolerance) || footprintBlocked(pose)) break;
      const double omega = std::clamp(std::sqrt(2.0 * def_.robot.acc_angular * left),
                                      def_.supervision.rotate_min_velocity, def_.robot.omega_max);
      drive({0.0, omega});
      pose = sense(world_.time(), world_.robotPose());
    }
    if (!done_) drive({});
  }

  // costmap_model's footprint check for a disc: a lethal or unknown cell on its outline in the
  // local costmap.
  bool footprintBlocked(const Pose2& pose) const {
    const CostGrid& g = local_.grid();
    const double r = footprintRadius();
    const int reach = static_cast<int>(std::ceil(r / g.info.resolution)) + 1;
    const int cx = g.info.worldToMapX(pose.x), cy = g.info.worldToMapY(pose.y);
    for (int y = cy - reach; y <= cy + reach; ++y) {
      for (int x = cx - reach; x <= cx + reach; ++x) {
        if (!g.info.contains(x, y) || g.at(x, y) < kCostLethal) continue;  // lethal or unknown
        const double d = std::hypot(g.info.mapToWorldX(x) - pose.x, g.info.mapToWorldY(y) - pose.y);
        if (std::abs(d - r) <= 0.5 * g.info.resolution) return true;
      }
    }
    return false;
  }

  // A new plan that makes the route longer (a wall seen in unknown space, a pedestrian in the
  // way) raises the best length so far by as much: what the stack learns does not cost the robot
  // progress. A robot backing up on the same route gains nothing from it, and a shorter route
  // counts as progress, so a robot wavering between two routes is given time to choose one.
  void forgiveLongerRoute(double before, double after) {
    if (std::isfinite(before) && std::isfinite(best_remaining_) && after > before)
      best_remaining_ += after - before;
  }

  // Moves `nearest_` to the plan pose closest to the robot (the first nearest by distance()),
  // searching a bounded stretch ahead so that a path passing near itself cannot make the robot
  // skip ahead. Squared sums, within a few ulps of hypot's square, rule out all but the poses
  // tied with the nearest; near underflow, where they lose that precision, all are compared.
  void prunePath(const Pose2& pose) {
    const std::size_t end = std::min(plan_.size(), nearest_ + 400);
    const auto squared = [&](std::size_t i) {
      const double dx = plan_[i].x - pose.x, dy = plan_[i].y - pose.y;
      return dx * dx + dy * dy;
    };
    double least = kInf;
    for (std::size_t i = nearest_; i < end; ++i) least = std::min(least, squared(i));
    const double cutoff = least > 1e-250 ? least * (1.0 + 1e-12) : kInf;
    std::size_t best = nearest_;
    double best_d = kInf;
    for (std::size_t i = nearest_; i < end; ++i) {
      if (!(squared(i) <= cutoff)) continue;
      const double d = distance(plan_[i], pose);
      if (d < best_d) best_d = d, best = i;
    }
    nearest_ = best;
  }

  void fillPrunedView() {
    pruned_c_.clear();
    for (std::size_t i = nearest_; i < plan_.size(); ++i) pruned_c_.push_back(toC(plan_[i]));
  }

  // The length left on the plan from the robot (infinite without a plan).
  double remainingLength() const {
    if (plan_.empty()) return kInf;
    double rest = 0.0;  // summed from the robot's end, as a polyline's length is
    for (std::size_t i = nearest_ + 1; i < plan_.size(); ++i) rest += plan_steps_[i];
    return rest + distance(world_.robotPose(), plan_[nearest_]);
  }

  void trackProgress(double t) {
    const double remaining = remainingLength();
    if (remaining < best_remaining_ - kProgressMargin) {
      best_remaining_ = remaining;
      last_progress_time_ = t;
    }
  }

  void fillMovingObstacles() {
    moving_.clear();
    if (!def_.track_pedestrians) return;
    for (const PedestrianState& p : world_.pedestrianStates())
      moving_.push_back({p.position.x, p.position.y, p.velocity.x, p.velocity.y, p.radius});
  }

  mrpb_observation observation(double t, const Pose2& pose) {
    fillPrunedView();
    fillMovingObstacles();
    const Twist2 vel = noise_.velocity(world_.robotVelocity());
    mrpb_observation obs{};
    obs.struct_size = sizeof(mrpb_observation);
    obs.time = t;
    obs.pose = toC(pose);
    obs.velocity = {vel.v, 0.0, vel.omega};
    obs.goal = toC({def_.goal.x, def_.goal.y, normalizeYaw(def_.goal.theta)});
    obs.local_costmap = viewOf(local_.grid());
    obs.scan = viewOf(scan_);
    obs.global_path = {sizeof(mrpb_path_view), static_cast<uint32_t>(pruned_c_.size()),
                       pruned_c_.empty() ? nullptr : pruned_c_.data()};
    obs.moving_obstacle_count = static_cast<uint32_t>(moving_.size());
    obs.moving_obstacles = moving_.empty() ? nullptr : moving_.data();
    return obs;
  }

  void callPlanner(double t, const Pose2& pose, bool new_path) {
    rowDone();
    const mrpb_observation obs = observation(t, pose);
    mrpb_command cmd{};
    double seconds = 0.0;
    const mrpb_status status = planner_.plan(obs, cmd, seconds);
    if (hooks_.on_call) {
      std::span<const mrpb_pose2> fresh =
          new_path ? std::span<const mrpb_pose2>(pruned_c_) : std::span<const mrpb_pose2>();
      hooks_.on_call(CallView{obs, fresh, cmd, world_.pedestrianStates(), status});
    }
    logRow(t, world_.robotPose(), seconds, status);  // the log is the truth, not the belief
    if (status == MRPB_STATUS_ERROR)
      return finish(Outcome::kPlannerError, "plan() failed: " + planner_.lastError());
    Twist2 command{cmd.velocity.vx, cmd.velocity.omega};
    if (status != MRPB_STATUS_OK) {
      ++result_.no_command_calls;
      command = {};
      supervisor_.commandMissing(t);
    } else if (!std::isfinite(command.v) || !std::isfinite(command.omega) ||
               !std::isfinite(cmd.velocity.vy)) {
      world_.setCommand({});
      return finish(Outcome::kInvalidCommand, "plan() returned a NaN or infinite velocity");
    } else {
      supervisor_.commandValid(t);
    }
    if (beyondLimits(command)) ++result_.limit_violations;
    drive(command, latencySteps(seconds));
  }

  // World steps from a call to its command taking effect.
  int latencySteps(double call_seconds) const {
    const LatencyDef& l = def_.latency;
    const double seconds = l.kind == LatencyDef::Kind::kMeasured ? call_seconds
                           : l.kind == LatencyDef::Kind::kNone   ? 0.0
                                                                 : l.seconds;
    return static_cast<int>(std::lround(seconds / def_.sim_step));
  }

  // Control periods under `command`, applied after `delay` world steps (the previous command
  // holds until then): one period, or as many as the delay spans. A contact ends the episode.
  void drive(const Twist2& command, int delay = 0) {
    const int steps = static_cast<int>(std::lround(def_.control_period / def_.sim_step));
    const int periods = std::max(1, (delay + steps - 1) / steps);
    result_.skipped_periods += periods - 1;
    if (delay == 0) world_.setCommand(command);
    advancePeriod(periods * steps, delay, command);
    if (!world_.collisions().empty()) {
      const CollisionEvent& c = world_.collisions().front();
      finish(Outcome::kCollision,
             c.kind == CollisionEvent::Kind::kStatic
                 ? "collision with static geometry"
                 : "collision with pedestrian " + std::to_string(c.pedestrian));
    }
  }

  // `steps` world steps, `command` taking effect at step `delay` (when > 0). The row of the last
  // call gets the smallest clearance and the distance travelled over the steps, up to the next
  // call (a recovery's or a wait's steps too): a contact between two calls is seen.
  void advancePeriod(int steps, int delay, const Twist2& command) {
    Pose2 last = world_.robotPose();
    for (int k = 0; k < steps; ++k) {
      if (k == delay && delay > 0) world_.setCommand(command);
      world_.step();
      const Pose2 now = world_.robotPose();
      if (!result_.log.empty()) {
        LogRow& row = result_.log.back();
        row.travel += distance(last, now);
        row.d_min = std::min(row.d_min, clearance(now).first);
      }
      last = now;
    }
    if (delay == steps) world_.setCommand(command);  // it acts from the next step on
  }

  // The robot centre's distance to the truth's obstacle surface and to the pedestrians' discs
  // (their minimum, and the pedestrians' alone).
  std::pair<double, double> clearance(const Pose2& pose) const {
    double person = kInf;
    for (const PedestrianState& p : world_.pedestrianStates())
      person =
          std::min(person, std::hypot(p.position.x - pose.x, p.position.y - pose.y) - p.radius);
    return {std::min(surface_.distance({pose.x, pose.y}), person), person};
  }

  // Velocity bounds, and the change from the measured velocity over one period.
  bool beyondLimits(const Twist2& c) const {
    const RobotDef& r = def_.robot;
    const Twist2 now = world_.robotVelocity();
    const double tol = 1e-6, dt = def_.control_period;
    return c.v > r.v_max + tol || c.v < r.v_min - tol || std::abs(c.omega) > r.omega_max + tol ||
           std::abs(c.v - now.v) > r.acc_linear * dt + tol ||
           std::abs(c.omega - now.omega) > r.acc_angular * dt + tol;
  }

  void rowDone() {
    if (hooks_.on_row && !result_.log.empty())
      hooks_.on_row(result_.log.back(), result_.call_status.back());
  }

  void logRow(double t, const Pose2& pose, double seconds, mrpb_status status) {
    const Twist2 vel = world_.robotVelocity();
    LogRow row{t, pose.x, pose.y, pose.theta, vel.v, vel.omega, 0.0, seconds};
    std::tie(row.d, row.person_d) = clearance(pose);
    row.d_min = row.d;
    row.travel = 0.0;
    row.d_mrpb = std::min(truth_field_.distance(pose.x, pose.y), row.person_d);
    const Vec2 robot_v{vel.v * std::cos(pose.theta), vel.v * std::sin(pose.theta)};
    for (const PedestrianState& p : world_.pedestrianStates()) {
      const Vec2 dp{p.position.x - pose.x, p.position.y - pose.y};
      row.ttc = std::min(row.ttc,
                         timeToCollision(dp, {p.velocity.x - robot_v.x, p.velocity.y - robot_v.y},
                                         p.radius + def_.robot.radius));
    }
    result_.log.push_back(row);
    result_.call_status.push_back(static_cast<int>(status));
    if (!result_.stat_names.empty()) {
      planner_.readStats(stat_values_);
      result_.stats.push_back(stat_values_);
    }
  }

  const EpisodeDef& def_;
  PlannerInstance& planner_;
  const EpisodeHooks& hooks_;
  // Before the members below: the episode's wall time includes building its world and costmaps.
  std::chrono::steady_clock::time_point wall0_ = std::chrono::steady_clock::now();
  std::shared_ptr<const EpisodeScene> scene_;  // before the world, which takes its obstacles
  World world_;
  Laser laser_;
  const DistanceField& truth_field_;  // MRPB's clearance, d_mrpb
  const SurfaceDistance& surface_;    // the exact clearance d and the reference path
  LayeredCostmap local_;
  LayeredCostmap global_;
  GlobalPlanner global_planner_;
  Supervisor supervisor_;
  SensorNoise noise_;

  LaserScan scan_;
  std::vector<Pose2> plan_;
  std::vector<double> plan_steps_;  // [i]: distance(plan_[i - 1], plan_[i]), made once a plan
  std::size_t nearest_ = 0;
  std::vector<mrpb_pose2> pruned_c_;
  std::vector<mrpb_moving_obstacle> moving_;
  std::vector<double> stat_values_;
  double next_replan_ = 0.0;
  double next_global_update_ = 0.0;
  double best_remaining_ = kInf;
  double last_progress_time_ = 0.0;
  bool done_ = false;
  EpisodeResult result_;
};

}  // namespace

mrpb_robot toPluginRobot(const EpisodeDef& def) {
  const RobotDef& r = def.robot;
  mrpb_robot robot = mrpb_robot_default();
  robot.radius = def.footprint_radius > 0.0 ? def.footprint_radius : r.radius;
  robot.max_vx = r.v_max;
  robot.min_vx = r.v_min;
  robot.max_omega = r.omega_max;
  robot.acc_vx = r.acc_linear;
  robot.acc_omega = r.acc_angular;
  robot.control_period = def.control_period;
  return robot;
}

EpisodeResult runEpisode(const EpisodeDef& def, PlannerInstance& planner,
                         const EpisodeHooks& hooks) {
  // Before Box2D sees them: it asserts (aborts the process) on a non-finite or huge float.
  limits::checkedPose(def.start, "episode: start");
  limits::checkedPose(def.goal, "episode: goal");
  return EpisodeRunner(def, planner, hooks).run();
}

}  // namespace mrpb

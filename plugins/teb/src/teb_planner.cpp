#include "mrpb/teb/teb_planner.hpp"

#include <algorithm>
#include <cmath>

#include "mrpb/error.hpp"
#include "mrpb/teb/command.hpp"
#include "mrpb/teb/feasibility.hpp"
#include "mrpb/teb/obstacles.hpp"
#include "mrpb/teb/optimizer.hpp"
#include "mrpb/teb/plan_window.hpp"

namespace mrpb::teb {

namespace {

std::vector<Pose2> copyPath(const mrpb_path_view& path) {
  std::vector<Pose2> poses;
  poses.reserve(path.count);
  for (std::uint32_t k = 0; k < path.count; ++k) {
    const mrpb_pose2& p = path.poses[k];
    poses.push_back({p.x, p.y, p.theta});
  }
  return poses;
}

void checkObservation(const mrpb_observation& obs) {
  const mrpb_costmap_view& c = obs.local_costmap;
  if (c.data == nullptr || c.width < 2 || c.height < 2 || !(c.resolution > 0.0)) {
    throw Error("teb plan: observation.local_costmap is empty or has no positive resolution");
  }
  if (obs.global_path.count > 0 && obs.global_path.poses == nullptr) {
    throw Error("teb plan: observation.global_path has poses == NULL with count > 0");
  }
  if (obs.moving_obstacle_count > 0 && obs.moving_obstacles == nullptr) {
    throw Error("teb plan: observation.moving_obstacles is NULL with count > 0");
  }
}

std::vector<MovingObstacle> movingObstacles(const mrpb_observation& obs) {
  std::vector<MovingObstacle> moving;
  for (std::uint32_t k = 0; k < obs.moving_obstacle_count; ++k) {
    const mrpb_moving_obstacle& m = obs.moving_obstacles[k];
    moving.push_back({{m.x, m.y}, {m.vx, m.vy}, m.radius});
  }
  return moving;
}

SaturationLimits limitsOf(const TebConfig& cfg, const mrpb_robot& robot) {
  const double trans = cfg.max_vel_trans > 0.0 ? cfg.max_vel_trans : cfg.max_vel_x;
  return {std::min(cfg.max_vel_x, robot.max_vx),
          std::max(0.0, std::min(cfg.max_vel_x_backwards, -robot.min_vx)),
          std::min(cfg.max_vel_theta, robot.max_omega), std::min(trans, robot.max_vx),
          cfg.use_proportional_saturation};
}

}  // namespace

void TebPlanner::reset() {
  global_path_.clear();
  band_.clear();
  oscillation_.reset();
  stats_.reset();
}

void TebPlanner::setGlobalPath(const mrpb_path_view& path) {
  if (path.count > 0 && path.poses == nullptr) {
    throw Error("teb set_global_path: path.poses is NULL with count > 0");
  }
  global_path_ = copyPath(path);
}

std::vector<Pose2> TebPlanner::planSource(const mrpb_observation& obs) const {
  std::vector<Pose2> plan = obs.global_path.count > 0 ? copyPath(obs.global_path) : global_path_;
  if (plan.empty()) return plan;
  // A plan that ends at the goal takes the goal's yaw there (planners often leave it unset).
  const Pose2 goal{obs.goal.x, obs.goal.y, obs.goal.theta};
  if (distance(plan.back(), goal) < 1e-6) plan.back().theta = goal.theta;
  return plan;
}

bool TebPlanner::goalReached(const TebConfig& cfg, const mrpb_observation& obs) const {
  const double d = std::hypot(obs.goal.x - obs.pose.x, obs.goal.y - obs.pose.y);
  const double yaw = std::abs(normalizeAngle(obs.goal.theta - obs.pose.theta));
  const bool stopped = std::abs(obs.velocity.omega) <= cfg.theta_stopped_vel &&
                       std::hypot(obs.velocity.vx, obs.velocity.vy) <= cfg.trans_stopped_vel;
  return d < cfg.xy_goal_tolerance && yaw < cfg.yaw_goal_tolerance &&
         (stopped || cfg.free_goal_vel);
}

void TebPlanner::prepareBand(const TebConfig& cfg, const std::vector<Pose2>& window) {
  const Pose2& start = window.front();
  const Pose2& goal = window.back();
  if (!band_.empty()) {
    const Pose2& old_goal = band_.poses.back();
    const bool goal_moved =
        distance(goal, old_goal) >= cfg.force_reinit_new_goal_dist ||
        std::abs(normalizeAngle(goal.theta - old_goal.theta)) >= cfg.force_reinit_new_goal_angular;
    if (goal_moved) {
      band_.clear();
    } else {
      updateAndPruneBand(band_, start, goal, cfg.min_samples);
    }
  }
  if (band_.empty()) {
    band_ = initBandFromPlan(
        window, {cfg.max_vel_x, cfg.max_vel_theta, cfg.global_plan_overwrite_orientation,
                 cfg.allow_init_with_backwards_motion, cfg.min_samples, cfg.dt_min});
  }
}

void TebPlanner::fail(const TebConfig& cfg, double time, const std::string& why) {
  band_.clear();
  oscillation_.record(cfg, time, 0.0, 0.0);  // the call sends the zero command
  throw NoCommand("teb: " + why);
}

void TebPlanner::keepBand() const {
  auto& band = geometry_->item("band", MRPB_GEOMETRY_POLYLINES, MRPB_STYLE_CHOSEN);
  double t = 0.0;
  for (int i = 0; i < band_.size(); ++i) {
    band.add(band_.poses[i].x, band_.poses[i].y, t);
    if (i < static_cast<int>(band_.dts.size())) t += band_.dts[i];
  }
}

void TebPlanner::plan(const TebConfig& cfg, Solver& solver, const mrpb_observation& obs,
                      mrpb_command& cmd) {
  checkObservation(obs);
  stats_.reset();
  cmd.velocity = {0.0, 0.0, 0.0};
  if (goalReached(cfg, obs)) {
    stats_[StatSlot::kGoalReached] = 1.0;
    band_.clear();
    return;
  }
  std::vector<Pose2> plan = planSource(obs);
  if (plan.empty()) fail(cfg, obs.time, "no global plan");
  const Pose2 robot{obs.pose.x, obs.pose.y, obs.pose.theta};
  prunePlan(plan, robot, cfg.global_plan_prune_distance);
  const mrpb_costmap_view& costmap = obs.local_costmap;
  const double half_size = 0.5 * std::max(costmap.width, costmap.height) * costmap.resolution;
  const PlanWindow window = planWindow(
      plan, robot,
      {cfg.max_global_plan_lookahead_dist, half_size, cfg.global_plan_overwrite_orientation});
  prepareBand(cfg, window.poses);

  const std::vector<Vec2> via = viaPoints(window.poses, cfg.global_plan_viapoint_sep);
  const std::vector<Vec2> obstacles =
      cfg.include_costmap_obstacles
          ? costmapObstacles(costmap, robot, cfg.costmap_obstacles_behind_robot_dist)
          : std::vector<Vec2>{};
  const std::vector<MovingObstacle> moving = movingObstacles(obs);
  const int turn = oscillation_.preferredTurn(cfg, obs.time, obs.velocity.omega);
  stats_[StatSlot::kPreferredTurn] = turn;
  const ProblemInputs inputs{obstacles, moving, via, {obs.velocity.vx, obs.velocity.omega}, turn};
  if (cfg.stats_objective_gap && !reference_) reference_ = std::make_shared<ReferenceSolve>();
  const OptimizeReport r = optimizeBand(band_, cfg, inputs, solver,
                                        cfg.stats_objective_gap ? reference_.get() : nullptr);
  stats_[StatSlot::kSolverStatus] = r.status;
  stats_[StatSlot::kIterations] = r.iterations;
  stats_[StatSlot::kObjective] = r.objective;
  stats_[StatSlot::kBandSize] = band_.size();
  stats_[StatSlot::kObstacles] = static_cast<double>(obstacles.size());
  stats_[StatSlot::kObstacleEdges] = r.obstacle_edges;
  stats_[StatSlot::kObjectiveGap] = r.objective_gap;
  if (!r.ok)
    fail(cfg, obs.time, "the optimiser failed (solver status " + std::to_string(r.status) + ")");
  if (!bandFeasible(costmap, band_, robot_.radius, cfg.feasibility_check_no_poses)) {
    fail(cfg, obs.time, "trajectory not feasible: the first poses collide with lethal cells");
  }
  const std::optional<Twist2> raw = extractCommand(band_, cfg);
  if (!raw || !std::isfinite(raw->v) || !std::isfinite(raw->omega)) {
    fail(cfg, obs.time, "no finite velocity command from the band");
  }
  const Twist2 out = saturate(*raw, limitsOf(cfg, robot_));
  cmd.velocity = {out.v, 0.0, out.omega};
  oscillation_.record(cfg, obs.time, out.v, out.omega);
  if (geometry_ != nullptr && geometry_->enabled()) keepBand();
  // The obstacle edges act on poses only: once consecutive poses straddle an obstacle (a thin
  // wall seen after the band was laid across it), the band sits in a local minimum no round
  // leaves, beyond the poses checked above, while the poses in front of the obstacle keep the
  // robot from ever bringing the cut into them. TEB's answer to an infeasible band applies: the
  // next call starts again from the global plan. This command stands, its poses having passed.
  if (!bandPathFree(costmap, band_)) {
    band_.clear();
    stats_[StatSlot::kBandReset] = 1.0;
  }
}

}  // namespace mrpb::teb

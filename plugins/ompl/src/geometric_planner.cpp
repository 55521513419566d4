#include "mrpb/ompl_local/geometric_planner.hpp"

#include <cmath>

#include "mrpb/ompl_local/debug_geometry.hpp"

namespace mrpb::ompl_local {

const ParamSchema<GeometricPlanner::Params>& GeometricPlanner::schema() {
  using S = ParamSchema<Params>;
  using E = SceneEntries<Params>;
  using G = GeometricSolverEntries<Params>;
  static const S s{
      G::planner(),
      S::choice("space", &Params::space, kStateSpaces,
                "State space: SE2 (turns on the spot), Reeds-Shepp or Dubins curves."),
      S::real("turning_radius", &Params::turning_radius, 0.01, 5.0, "m",
              "Turning radius of the Reeds-Shepp and Dubins spaces."),
      S::choice("objective", &Params::objective, kObjectives,
                "Path length, or length plus a penalty on low clearance."),
      S::real("clearance_weight", &Params::clearance_weight, 0.0, 100.0, "",
              "Clearance objective: weight of the clearance shortfall integral."),
      S::real("preferred_clearance", &Params::preferred_clearance, 0.01, 2.0, "m",
              "Clearance objective: free space beyond the radius that costs nothing."),
      G::range(),
      S::real("goal_bias", &Params::goal_bias, 0.0, 1.0, "", "RRT* goal sampling probability."),
      S::real("rewire_factor", &Params::rewire_factor, 1.0, 10.0, "",
              "RRT* and BIT* rewiring radius factor."),
      S::integer("samples_per_batch", &Params::samples_per_batch, 1, 100000, "",
                 "BIT* samples per batch."),
      G::iterations(),
      G::timeBudget(),
      G::wallBackstop(),
      G::simplify(),
      G::goalTolerance(),
      G::checkStep(),
      G::pathSpacing(),
      S::real("replan_period", &Params::replan_period, 0.0, 60.0, "s",
              "Time a still valid local path is kept before replanning; 0 = every call."),
      E::lookahead(),
      E::windowMargin(),
      E::clearanceMargin(),
      E::unknownIsObstacle(),
      E::lethalThreshold(),
      S::real("tracking.lookahead_time", &Params::lookahead_time, 0.0, 10.0, "s",
              "Pure pursuit lookahead distance per unit of speed."),
      S::real("tracking.min_lookahead", &Params::min_lookahead, 0.05, 5.0, "m",
              "Shortest pure pursuit lookahead."),
      S::real("tracking.max_lookahead", &Params::max_lookahead, 0.05, 5.0, "m",
              "Longest pure pursuit lookahead."),
      S::real("tracking.rotate_in_place_angle", &Params::rotate_in_place_angle, 0.0, 3.15, "rad",
              "Bearing error to the lookahead point beyond which the robot turns on the spot."),
      S::real("tracking.heading_gain", &Params::heading_gain, 0.1, 20.0, "1/s",
              "Turn rate per rad of heading error when turning on the spot."),
      S::real("tracking.regulation_radius", &Params::regulation_radius, 0.0, 10.0, "m",
              "Curves tighter than this radius slow the robot proportionally."),
      S::real("tracking.proximity_distance", &Params::proximity_distance, 0.0, 5.0, "m",
              "Free clearance below which the robot slows down."),
      S::real("tracking.min_proximity_scale", &Params::min_proximity_scale, 0.0, 1.0, "",
              "Lowest speed factor from proximity to obstacles."),
      S::real("tracking.approach_decel", &Params::approach_decel, 0.01, 10.0, "m/s^2",
              "Deceleration planned toward a stop at the goal or at a cusp."),
      S::real("tracking.min_approach_speed", &Params::min_approach_speed, 0.0, 1.0, "m/s",
              "Slowest speed while approaching a stop."),
      S::real("tracking.goal_xy_tolerance", &Params::goal_xy_tolerance, 0.01, 1.0, "m",
              "Distance to the final goal at which the robot stops and aligns its heading."),
      S::real("tracking.yaw_tolerance", &Params::yaw_tolerance, 0.001, 1.0, "rad",
              "Final heading error that counts as aligned."),
      S::real("tracking.cusp_tolerance", &Params::cusp_tolerance, 0.01, 1.0, "m",
              "Distance at which a Reeds-Shepp cusp counts as reached."),
  };
  return s;
}

GeometricPlanner::GeometricPlanner(const mrpb_robot& robot, const Host& host)
    : robot_(robot),
      host_(host),
      tracker_(VelocityLimits::of(robot), robot.control_period, params) {}

void GeometricPlanner::reset(std::uint64_t seed) {
  episode_.reset(seed);
  tracker_ = TrackingController(VelocityLimits::of(robot_), robot_.control_period, params);
  planned_at_ = 0.0;
}

bool GeometricPlanner::needsReplan(const mrpb_observation& obs, const Scene& scene) const {
  if (tracker_.path().empty() || params.replan_period <= 0.0) return true;
  if (obs.time - planned_at_ >= params.replan_period) return true;
  const PathPoint& end = tracker_.path().back();
  const mrpb_pose2& goal = scene.goal().pose;
  if (std::hypot(end.x - goal.x, end.y - goal.y) > params.goal_tolerance + 0.5 * params.lookahead) {
    return true;  // the local goal has moved on well beyond the old path
  }
  return !isPathValidAhead(tracker_.path(), obs.pose.x, obs.pose.y, scene.checker(),
                           params.check_step);
}

bool GeometricPlanner::replan(const mrpb_observation& obs, const Scene& scene) {
  tree_.clear();
  const GeometricQuery query{obs.pose, scene.goal().pose, episode_.nextQuerySeed(),
                             geometry_.enabled() ? &tree_ : nullptr};
  Replanning r = replanGeometric(params, query, scene.checker(), host_);
  keepTree(geometry_, tree_);
  stats_[StatSlot::kReplanned] = 1;
  stats_[StatSlot::kSolved] = r.solved;
  stats_[StatSlot::kIterations] = r.iterations;
  if (!r.solution) return false;
  GeometricSolution& sol = *r.solution;
  stats_[StatSlot::kPathCost] = sol.cost;
  stats_[StatSlot::kPathPoints] = static_cast<double>(sol.path.size());
  tracker_.setPath(std::move(sol.path), sol.exact && scene.goal().is_final, obs.goal.theta);
  planned_at_ = obs.time;
  return true;
}

mrpb_status GeometricPlanner::plan(const mrpb_observation& obs, mrpb_command& cmd) {
  stats_.reset();
  const Scene scene(obs, episode_.globalPath(), robot_.radius, params);
  stats_[StatSlot::kGoalDistance] =
      std::hypot(scene.goal().pose.x - obs.pose.x, scene.goal().pose.y - obs.pose.y);
  tracker_.setDef(params);
  if (needsReplan(obs, scene) && !replan(obs, scene) &&
      !isPathValidAhead(tracker_.path(), obs.pose.x, obs.pose.y, scene.checker(),
                        params.check_step)) {
    tracker_.setPath({}, false, 0.0);
    throw NoCommand("no valid local path to the local goal");
  }
  if (geometry_.enabled()) keepPolyline(geometry_, "path", MRPB_STYLE_CHOSEN, tracker_.path());
  cmd.velocity = tracker_.command(obs.pose, obs.velocity, scene.freeClearance(), &scene.checker());
  return MRPB_STATUS_OK;
}

}  // namespace mrpb::ompl_local

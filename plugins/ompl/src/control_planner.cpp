#include "mrpb/ompl_local/control_planner.hpp"

#include <algorithm>
#include <cmath>

#include "mrpb/ompl_local/debug_geometry.hpp"

namespace mrpb::ompl_local {

const ParamSchema<ControlPlanner::Params>& ControlPlanner::schema() {
  using S = ParamSchema<Params>;
  using E = SceneEntries<Params>;
  static const S s{
      S::choice("planner", &Params::planner, kControlPlanners, "OMPL control-based planner."),
      S::real("goal_bias", &Params::goal_bias, 0.0, 1.0, "", "Goal sampling probability."),
      S::real("selection_radius", &Params::selection_radius, 0.0, 10.0, "",
              "SST selection radius, in state-space distance."),
      S::real("pruning_radius", &Params::pruning_radius, 0.0, 10.0, "",
              "SST pruning radius, in state-space distance."),
      S::real("border_fraction", &Params::border_fraction, 0.0, 1.0, "",
              "KPIECE1 fraction of expansions from border cells."),
      S::real("projection_cell", &Params::projection_cell, 0.01, 5.0, "m",
              "KPIECE1 grid cell size on the (x, y) projection."),
      S::real("velocity_weight", &Params::velocity_weight, 0.0, 10.0, "",
              "Weight of (v, omega) in the state distance."),
      S::integer("steps_per_period", &Params::steps_per_period, 1, 100, "",
                 "Propagation steps (validity checks) per control period."),
      S::integer("max_control_periods", &Params::max_control_periods, 1, 100, "",
                 "Longest duration of one control, in control periods."),
      S::integer("integration_substeps", &Params::integration_substeps, 1, 100, "",
                 "Integration steps per propagation step."),
      S::integer("iterations", &Params::iterations, 0, 10000000, "",
                 "Planning budget in termination checks (about one per planner iteration); 0 = the "
                 "planner's default."),
      S::real("time_budget", &Params::time_budget, 0.0, 10.0, "s",
              "Extra wall-clock limit per solve (breaks repeatability); 0 = none."),
      S::real("wall_backstop", &Params::wall_backstop, 0.01, 60.0, "s",
              "Wall-clock guard per solve; fires only on a pathological solve (which is then not "
              "repeatable)."),
      S::real("goal_tolerance", &Params::goal_tolerance, 0.01, 2.0, "m",
              "Distance to the local goal that solves a query."),
      S::flag("stop_at_first_solution", &Params::stop_at_first_solution,
              "End a solve at its first exact solution instead of refining to the budget's end."),
      S::real("min_progress", &Params::min_progress, 0.0, 5.0, "m",
              "Gain toward the local goal an approximate solution needs to be used."),
      E::lookahead(),
      E::windowMargin(),
      E::clearanceMargin(),
      E::unknownIsObstacle(),
      E::lethalThreshold(),
      S::real("goal_xy_tolerance", &Params::goal_xy_tolerance, 0.01, 1.0, "m",
              "Distance to the final goal at which the robot stops and aligns its heading."),
      S::real("yaw_tolerance", &Params::yaw_tolerance, 0.001, 1.0, "rad",
              "Final heading error that counts as aligned."),
      S::real("heading_gain", &Params::heading_gain, 0.1, 20.0, "1/s",
              "Turn rate per rad of heading error when aligning at the goal."),
  };
  return s;
}

ControlPlanner::ControlPlanner(const mrpb_robot& robot, const Host& host)
    : robot_(robot), limits_(VelocityLimits::of(robot)), host_(host) {}

void ControlPlanner::reset(std::uint64_t seed) { episode_.reset(seed); }

mrpb_twist2 ControlPlanner::alignAtGoal(const mrpb_observation& obs) const {
  TrackingDef def;
  def.goal_xy_tolerance = params.goal_xy_tolerance;
  def.yaw_tolerance = params.yaw_tolerance;
  def.heading_gain = params.heading_gain;
  TrackingController align(limits_, robot_.control_period, def);
  align.setPath({{obs.goal.x, obs.goal.y, obs.goal.theta, false}}, true, obs.goal.theta);
  return align.command(obs.pose, obs.velocity, 0.0);
}

mrpb_status ControlPlanner::plan(const mrpb_observation& obs, mrpb_command& cmd) {
  stats_.reset();
  const Scene scene(obs, episode_.globalPath(), robot_.radius, params);
  const mrpb_pose2& goal = scene.goal().pose;
  const double gap = std::hypot(goal.x - obs.pose.x, goal.y - obs.pose.y);
  stats_[StatSlot::kGoalDistance] = gap;
  if (scene.goal().is_final && gap < params.goal_xy_tolerance) {
    cmd.velocity = alignAtGoal(obs);
    return MRPB_STATUS_OK;
  }
  const UnicycleState start{obs.pose.x, obs.pose.y, obs.pose.theta,
                            std::clamp(obs.velocity.vx, limits_.min_v, limits_.max_v),
                            std::clamp(obs.velocity.omega, -limits_.max_omega, limits_.max_omega)};
  tree_.clear();
  const ControlQuery query{start, goal, robot_.control_period, episode_.nextQuerySeed(),
                           geometry_.enabled() ? &tree_ : nullptr};
  std::optional<ControlSolution> sol = solveControl(params, query, limits_, scene.checker(), host_);
  keepTree(geometry_, tree_);
  if (sol && geometry_.enabled()) keepPolyline(geometry_, "path", MRPB_STYLE_CHOSEN, sol->states);
  stats_[StatSlot::kSolved] = !sol ? 0 : sol->exact ? 2 : 1;
  if (!sol) throw NoCommand("no control solution");
  stats_[StatSlot::kIterations] = static_cast<double>(sol->iterations);
  stats_[StatSlot::kControls] = static_cast<double>(sol->controls.size());
  stats_[StatSlot::kGoalGap] = sol->goal_distance;
  if (!sol->exact && sol->goal_distance > gap - params.min_progress) {
    throw NoCommand("control solution makes no progress toward the local goal");
  }
  // The velocity the first control reaches after one period: the planned motion, and by
  // construction inside the acceleration window of the measured velocity.
  const ControlSegment& first = sol->controls.front();
  const UnicycleState next =
      propagate(start, first.v, first.omega, robot_.control_period,
                params.steps_per_period * params.integration_substeps, limits_);
  cmd.velocity = {next.v, 0.0, next.omega};
  return MRPB_STATUS_OK;
}

}  // namespace mrpb::ompl_local

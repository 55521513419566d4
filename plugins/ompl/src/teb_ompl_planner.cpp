#include "mrpb/ompl_local/teb_ompl_planner.hpp"

#include <algorithm>
#include <cmath>

#include "mrpb/ompl_local/debug_geometry.hpp"
#include "mrpb/teb/schema.hpp"

namespace mrpb::ompl_local {

const ParamSchema<TebOmplPlanner::Params>& TebOmplPlanner::schema() {
  using S = ParamSchema<Params>;
  using E = SceneEntries<Params>;
  using G = GeometricSolverEntries<Params>;
  static const S s = teb::tebSchema<Params>(
      S::choice("band_solver", &Params::band_solver, {"nlopt", "ipopt"},
                "Band optimiser with its teb_nlopt / teb_ipopt defaults: L-BFGS or Ipopt."),
      G::planner("ompl.planner"), G::range("ompl.range"), G::iterations("ompl.iterations"),
      G::wallBackstop("ompl.wall_backstop"), G::simplify("ompl.simplify"),
      G::goalTolerance("ompl.goal_tolerance"), G::checkStep("ompl.check_step"),
      G::pathSpacing("ompl.path_spacing"), E::lookahead("ompl.lookahead"),
      E::windowMargin("ompl.window_margin"), E::clearanceMargin("ompl.clearance_margin"),
      E::unknownIsObstacle("ompl.unknown_is_obstacle"),
      E::lethalThreshold("ompl.lethal_threshold"));
  return s;
}

TebOmplPlanner::TebOmplPlanner(const mrpb_robot& robot, const Host& host)
    : robot_(robot), host_(host), teb_(robot) {
  teb_.collectGeometry(&geometry_);
}

void TebOmplPlanner::reset(std::uint64_t seed) {
  episode_.reset(seed);
  path_.clear();
  teb_.reset();
}

TebOmplPlanner::Replan TebOmplPlanner::replanReason(const mrpb_observation& obs,
                                                    const Scene& scene) const {
  if (!isPathValidAhead(path_, obs.pose.x, obs.pose.y, scene.checker(), params.check_step)) {
    return Replan::kInvalid;
  }
  const PathPoint& end = path_.back();
  const mrpb_pose2& goal = scene.goal().pose;
  const double end_to_goal = std::hypot(end.x - goal.x, end.y - goal.y);
  const bool moved_on = end_to_goal > params.goal_tolerance + 0.5 * params.lookahead;
  // A robot at the path's last pose with the goal elsewhere has nothing left to follow.
  const bool used_up = nearestIndex(path_, obs.pose.x, obs.pose.y) + 1 == path_.size() &&
                       end_to_goal > params.goal_tolerance;
  return moved_on || used_up ? Replan::kProgress : Replan::kNo;
}

bool TebOmplPlanner::replan(const mrpb_observation& obs, const Scene& scene) {
  tree_.clear();
  // A goal walled off for OMPL's clearance is often open to TEB's (the radius and half a cell,
  // not the margin too): the global path guides the band better than a path that stops short,
  // so no detour is searched for.
  const GeometricQuery query{obs.pose, scene.goal().pose, episode_.nextQuerySeed(),
                             geometry_.enabled() ? &tree_ : nullptr, false};
  Replanning r = replanGeometric(params, query, scene.checker(), host_);
  keepTree(geometry_, tree_);
  stats_[StatSlot::kReplanned] = 1;
  stats_[StatSlot::kSolved] = r.solved;
  stats_[StatSlot::kIterations] = r.iterations;
  if (!r.solution) return false;
  path_ = std::move(r.solution->path);
  return true;
}

ClearanceChecker TebOmplPlanner::touchChecker(const Scene& scene) const {
  // The radius (TEB keeps its own distance) plus the half cell by which a lethal square can lie
  // off its surface (see Scene): with the radius alone TEB drove bands into 3 BARN walls. A
  // robot already closer keeps its clearance.
  return ClearanceChecker(scene.field(), std::min(robot_.radius + 0.5 * scene.field().resolution(),
                                                  scene.checker().required()));
}

bool TebOmplPlanner::bandBlocked(const Scene& scene) const {
  const teb::Band& band = teb_.band();
  const ClearanceChecker touch = touchChecker(scene);
  return std::any_of(band.poses.begin() + std::min(1, band.size()), band.poses.end(),
                     [&](const Pose2& p) { return !touch.isValid(p.x, p.y); });
}

std::vector<mrpb_pose2> TebOmplPlanner::bandSource(const mrpb_observation& obs,
                                                   const Scene& scene) const {
  const std::span<const mrpb_pose2> global = scene.globalPath();
  if (path_.empty()) return {global.begin(), global.end()};
  std::vector<mrpb_pose2> source;
  for (std::size_t i = nearestIndex(path_, obs.pose.x, obs.pose.y); i < path_.size(); ++i) {
    source.push_back({path_[i].x, path_[i].y, path_[i].theta});
  }
  // The path ends at a global pose, which it replaces; but not at the goal when it ends short
  // of it (a global path pruned past the path's end is the goal alone, which it would drop).
  const PathPoint& end = path_.back();
  std::size_t join = nearestIndex(global, end.x, end.y) + 1;
  if (join == global.size() &&
      std::hypot(global.back().x - end.x, global.back().y - end.y) > params.goal_tolerance) {
    --join;
  }
  // The global path goes on only as far as the robot fits on it in the costmap: beyond an
  // obstacle the global planner did not know of (partially unknown maps), a band laid on it
  // would be reset on every call (bandBlocked) and never optimised off the obstacle.
  const ClearanceChecker touch = touchChecker(scene);
  for (std::size_t i = join; i < global.size(); ++i) {
    const mrpb_pose2& p = global[i];
    if (touch.field().containsPoint(p.x, p.y) && !touch.isValid(p.x, p.y)) break;
    source.push_back(p);
  }
  return source;
}

teb::Solver& TebOmplPlanner::solver() {
  if (params.band_solver == "ipopt") return ipopt_;
  return nlopt_;
}

mrpb_status TebOmplPlanner::plan(const mrpb_observation& obs, mrpb_command& cmd) {
  stats_.reset();
  const Scene scene(obs, episode_.globalPath(), robot_.radius, params);
  const Replan why = replanReason(obs, scene);
  const bool replanned = why != Replan::kNo && replan(obs, scene);
  if (why == Replan::kInvalid && !replanned) path_.clear();  // TEB follows the global path
  // A band laid on a path that became invalid, or through an obstacle, starts afresh on the path.
  if ((replanned && why == Replan::kInvalid) || bandBlocked(scene)) {
    teb_.reset();
    stats_[StatSlot::kBandReset] = 1;
  }
  stats_[StatSlot::kFallback] = path_.empty() ? 1 : 0;
  if (geometry_.enabled()) keepPolyline(geometry_, "path", MRPB_STYLE_REFERENCE, path_);
  const std::vector<mrpb_pose2> source = bandSource(obs, scene);
  mrpb_observation shown = obs;
  shown.global_path = {sizeof(mrpb_path_view), static_cast<std::uint32_t>(source.size()),
                       source.data()};
  auto copyTebStats = [&] { stats_.copyFrom(StatSlot::kTebSolverStatus, teb_.stats()); };
  try {
    teb_.plan(params, solver(), shown, cmd);
  } catch (const NoCommand&) {
    copyTebStats();
    throw;
  }
  copyTebStats();
  return MRPB_STATUS_OK;
}

}  // namespace mrpb::ompl_local

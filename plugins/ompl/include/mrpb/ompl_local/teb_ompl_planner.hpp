// teb_ompl: TEB whose band is initialised on an OMPL path through the local window instead of on
// the global plan, so that the band can start in another homotopy class than the plan (the
// free side of an obstacle the plan runs into). The band optimisation, the feasibility check and
// the command are TEB's (mrpb_teb_band_optimizer), unchanged.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "mrpb/ompl_local/geometric_solver.hpp"
#include "mrpb/ompl_local/local_path.hpp"
#include "mrpb/ompl_local/planner_episode.hpp"
#include "mrpb/ompl_local/scene.hpp"
#include "mrpb/planner.hpp"
#include "mrpb/plugin/stat_slots.hpp"
#include "mrpb/teb/config.hpp"
#include "mrpb/teb/ipopt_solver.hpp"
#include "mrpb/teb/nlopt_solver.hpp"
#include "mrpb/teb/teb_planner.hpp"

namespace mrpb::ompl_local {

class TebOmplPlanner {
 public:
  static constexpr const char* kId = "teb_ompl";
  // An OMPL path (seeded) through the costmap scene, then TEB, which also avoids the moving
  // obstacles.
  static constexpr const char* kFeatures[] = {
      MRPB_FEATURE_USES_COSTMAP, MRPB_FEATURE_USES_GLOBAL_PATH, MRPB_FEATURE_TRACKS_PEDESTRIANS,
      MRPB_FEATURE_RANDOMIZED, nullptr};
  static constexpr const char* kName = "TEB on an OMPL initial band";
  static constexpr const char* kVersion = "1.0.0";
  static constexpr const char* kSummary =
      "Timed elastic band initialised on an OMPL path to the local goal (free of the costmap's "
      "obstacles) instead of on the global plan; NLopt or Ipopt optimises the band.";

  struct Params : teb::TebConfig, SceneDef, GeometricSolverDef {
    // The OMPL path covers TEB's window. Set here, not after construction, so that the declared
    // default is the value that runs: a recorded parameter set reruns the same episode.
    Params() { lookahead = max_global_plan_lookahead_dist; }
    std::string band_solver = "nlopt";  // "nlopt" (L-BFGS) or "ipopt" (Gauss-Newton), defaults
  };
  static const ParamSchema<Params>& schema();

  TebOmplPlanner(const mrpb_robot& robot, const Host& host);
  void reset(std::uint64_t seed);
  void setGlobalPath(const mrpb_path_view& path) { episode_.setGlobalPath(path); }
  mrpb_status plan(const mrpb_observation& obs, mrpb_command& cmd);
  std::span<const Stat> stats() const { return stats_.view(); }
  const teb::Band& band() const { return teb_.band(); }
  // The OMPL path the band was laid on (empty when TEB follows the global path).
  const std::vector<PathPoint>& path() const { return path_; }
  // TEB's band ("band", with its times), the OMPL path it was laid on ("path") and, on calls
  // that replanned, the search tree ("tree").
  DebugGeometry& debugGeometry() { return geometry_; }

  Params params;

 private:
  // Why the OMPL path must be planned again, if it must.
  enum class Replan { kNo, kProgress, kInvalid };
  Replan replanReason(const mrpb_observation& obs, const Scene& scene) const;
  ClearanceChecker touchChecker(const Scene& scene) const;
  bool bandBlocked(const Scene& scene) const;
  // Plans a new OMPL path; false (old path kept) when the solve found none.
  bool replan(const mrpb_observation& obs, const Scene& scene);
  // The plan TEB follows: the OMPL path from the robot on, then the global path beyond it.
  std::vector<mrpb_pose2> bandSource(const mrpb_observation& obs, const Scene& scene) const;
  teb::Solver& solver();

  mrpb_robot robot_;
  Host host_;
  PlannerEpisode episode_;
  std::vector<PathPoint> path_;  // the current OMPL path
  DebugGeometry geometry_;
  std::vector<mrpb_point2> tree_;
  teb::TebPlanner teb_;
  teb::NloptSolver nlopt_;
  teb::IpoptSolver ipopt_;
  // The host reads the names once, before the first call: TEB's first seven are named here, in
  // the order of TebPlanner::stats().
  enum class StatSlot {
    kReplanned,
    kSolved,
    kIterations,
    kBandReset,
    kFallback,
    kTebSolverStatus,
    kTebIterations,
    kTebObjective,
    kTebBandSize,
    kTebObstacles,
    kTebObstacleEdges,
    kTebGoalReached,
    kCount
  };
  plugin::StatSlots<StatSlot> stats_{
      Stat{"ompl_replanned", 0}, Stat{"ompl_solved", 0},    Stat{"ompl_iterations", 0},
      Stat{"band_reset", 0},     Stat{"fallback", 0},       Stat{"solver_status", 0},
      Stat{"iterations", 0},     Stat{"objective", 0},      Stat{"band_size", 0},
      Stat{"obstacles", 0},      Stat{"obstacle_edges", 0}, Stat{"goal_reached", 0}};
};

}  // namespace mrpb::ompl_local

// ompl_geometric: plans a geometric OMPL path in the local window to the lookahead point of
// the global path and tracks it with regulated pure pursuit.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "mrpb/ompl_local/geometric_solver.hpp"
#include "mrpb/ompl_local/planner_episode.hpp"
#include "mrpb/ompl_local/scene.hpp"
#include "mrpb/ompl_local/tracking_controller.hpp"
#include "mrpb/planner.hpp"
#include "mrpb/plugin/stat_slots.hpp"

namespace mrpb::ompl_local {

class GeometricPlanner {
 public:
  static constexpr const char* kId = "ompl_geometric";
  // OMPL samples from the seed in a scene of the costmap, toward a point on the global path.
  static constexpr const char* kFeatures[] = {
      MRPB_FEATURE_USES_COSTMAP, MRPB_FEATURE_USES_GLOBAL_PATH, MRPB_FEATURE_RANDOMIZED, nullptr};
  static constexpr const char* kName = "OMPL geometric planner + regulated pure pursuit";
  static constexpr const char* kVersion = "1.0.0";
  static constexpr const char* kSummary =
      "Plans in the local costmap with an OMPL geometric planner (RRTConnect, RRT*, BIT*, PRM*) "
      "and tracks the path with regulated pure pursuit.";

  struct Params : SceneDef, GeometricSolverDef, TrackingDef {
    // s a still valid path is kept; 0 replans every call (RRTConnect then flips between
    // homotopy classes from one call to the next, so the default keeps a path for a while).
    double replan_period = 1.0;
  };
  static const ParamSchema<Params>& schema();

  GeometricPlanner(const mrpb_robot& robot, const Host& host);
  void reset(std::uint64_t seed);
  void setGlobalPath(const mrpb_path_view& path) { episode_.setGlobalPath(path); }
  mrpb_status plan(const mrpb_observation& obs, mrpb_command& cmd);
  std::span<const Stat> stats() const { return stats_.view(); }
  // The path it tracks ("path") and, on calls that replanned, the search tree ("tree").
  DebugGeometry& debugGeometry() { return geometry_; }

  Params params;

 private:
  bool needsReplan(const mrpb_observation& obs, const Scene& scene) const;
  // Plans anew; false when no solution makes progress (the old path is then kept).
  bool replan(const mrpb_observation& obs, const Scene& scene);

  mrpb_robot robot_;
  Host host_;
  PlannerEpisode episode_;
  TrackingController tracker_;
  double planned_at_ = 0.0;
  enum class StatSlot {
    kReplanned,
    kSolved,
    kIterations,
    kPathCost,
    kPathPoints,
    kGoalDistance,
    kCount
  };
  plugin::StatSlots<StatSlot> stats_{Stat{"replanned", 0},   Stat{"solved", 0},
                                     Stat{"iterations", 0},  Stat{"path_cost", 0},
                                     Stat{"path_points", 0}, Stat{"goal_distance", 0}};
  DebugGeometry geometry_;
  std::vector<mrpb_point2> tree_;
};

}  // namespace mrpb::ompl_local

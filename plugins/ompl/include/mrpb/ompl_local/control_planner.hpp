// ompl_control: plans with OMPL's control-based SST or KPIECE1 over the unicycle model each
// period and commands the first control of the solution.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "mrpb/ompl_local/control_solver.hpp"
#include "mrpb/ompl_local/planner_episode.hpp"
#include "mrpb/ompl_local/scene.hpp"
#include "mrpb/ompl_local/tracking_controller.hpp"
#include "mrpb/planner.hpp"
#include "mrpb/plugin/stat_slots.hpp"

namespace mrpb::ompl_local {

class ControlPlanner {
 public:
  static constexpr const char* kId = "ompl_control";
  // OMPL samples from the seed in a scene of the costmap, toward a point on the global path.
  static constexpr const char* kFeatures[] = {
      MRPB_FEATURE_USES_COSTMAP, MRPB_FEATURE_USES_GLOBAL_PATH, MRPB_FEATURE_RANDOMIZED, nullptr};
  static constexpr const char* kName = "OMPL control-based planner (SST / KPIECE1)";
  static constexpr const char* kVersion = "1.0.0";
  static constexpr const char* kSummary =
      "Plans velocity commands with OMPL's SST or KPIECE1 over an acceleration-limited "
      "differential-drive model and sends the first one.";

  struct Params : SceneDef, ControlSolverDef {
    double min_progress = 0.02;      // m an approximate solution must gain toward the goal
    double goal_xy_tolerance = 0.1;  // m from the final goal at which the robot aligns its heading
    double yaw_tolerance = 0.05;     // rad
    double heading_gain = 2.0;       // 1/s
  };
  static const ParamSchema<Params>& schema();

  ControlPlanner(const mrpb_robot& robot, const Host& host);
  void reset(std::uint64_t seed);
  void setGlobalPath(const mrpb_path_view& path) { episode_.setGlobalPath(path); }
  mrpb_status plan(const mrpb_observation& obs, mrpb_command& cmd);
  std::span<const Stat> stats() const { return stats_.view(); }
  // The call's solution ("path", its states) and search tree ("tree").
  DebugGeometry& debugGeometry() { return geometry_; }

  Params params;

 private:
  mrpb_twist2 alignAtGoal(const mrpb_observation& obs) const;

  mrpb_robot robot_;
  VelocityLimits limits_;
  Host host_;
  PlannerEpisode episode_;
  enum class StatSlot { kSolved, kIterations, kControls, kGoalGap, kGoalDistance, kCount };
  plugin::StatSlots<StatSlot> stats_{Stat{"solved", 0}, Stat{"iterations", 0}, Stat{"controls", 0},
                                     Stat{"goal_gap", 0}, Stat{"goal_distance", 0}};
  DebugGeometry geometry_;
  std::vector<mrpb_point2> tree_;
};

}  // namespace mrpb::ompl_local

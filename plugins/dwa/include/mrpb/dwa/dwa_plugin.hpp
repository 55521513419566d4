// The DWA planner as an mrpb plugin class (see mrpb/planner.hpp); the module exports it with
// MRPB_PLANNER_PLUGIN(mrpb::dwa::Dwa).
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "mrpb/dwa/dwa_planner.hpp"
#include "mrpb/planner.hpp"
#include "mrpb/plugin/stat_slots.hpp"

namespace mrpb::dwa {

class Dwa {
 public:
  static constexpr const char* kId = "dwa";
  // Scores samples on the costmap and the pruned global path; deterministic, no scan, no
  // pedestrians.
  static constexpr const char* kFeatures[] = {MRPB_FEATURE_USES_COSTMAP,
                                              MRPB_FEATURE_USES_GLOBAL_PATH, nullptr};
  static constexpr const char* kName = "DWA (dwa_local_planner)";
  static constexpr const char* kVersion = "1.0.0";
  static constexpr const char* kSummary =
      "Dynamic window approach as ROS dwa_local_planner, with MRPB's parameters as defaults.";

  using Params = mrpb::dwa::Params;
  static const mrpb::ParamSchema<Params>& schema();

  Dwa(const mrpb_robot& robot, const mrpb::Host& host);
  void reset(std::uint64_t seed);
  void setGlobalPath(const mrpb_path_view& path);
  // Throws mrpb::NoCommand when no trajectory is admissible.
  mrpb_status plan(const mrpb_observation& obs, mrpb_command& cmd);
  // mode (0 sampling, 1 stop and rotate, 2 goal reached), samples in the window, trajectories
  // generated, valid ones, best cost (-7 when none).
  std::span<const mrpb::Stat> stats() const { return stats_.view(); }
  // Every rollout of the last call ("samples", "rejected"), the chosen one ("best") and the
  // plan cut to the window ("local_plan").
  mrpb::DebugGeometry& debugGeometry() { return geometry_; }

  Params params;

 private:
  enum class StatSlot { kMode, kSamples, kGenerated, kValidSamples, kBestCost, kCount };
  void keepChosen(const PlanOutcome& out);
  mrpb::Host host_;
  mrpb::DebugGeometry geometry_;
  DwaPlanner planner_;
  mrpb::plugin::StatSlots<StatSlot> stats_{
      mrpb::Stat{"mode", 0.0}, mrpb::Stat{"samples", 0.0}, mrpb::Stat{"generated", 0.0},
      mrpb::Stat{"valid_samples", 0.0}, mrpb::Stat{"best_cost", -7.0}};
};

}  // namespace mrpb::dwa

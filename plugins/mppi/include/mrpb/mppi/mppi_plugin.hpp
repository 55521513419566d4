// The MPPI planner as an mrpb plugin class (see mrpb/planner.hpp).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "mrpb/mppi/critic_manager.hpp"
#include "mrpb/mppi/local_map.hpp"
#include "mrpb/mppi/optimizer.hpp"
#include "mrpb/mppi/params.hpp"
#include "mrpb/planner.hpp"
#include "mrpb/plugin/stat_slots.hpp"

namespace mrpb::mppi {

class Mppi {
 public:
  static constexpr const char* kId = "mppi";
  // Samples noise from the seed; critics read the costmap and the pruned global path.
  static constexpr const char* kFeatures[] = {
      MRPB_FEATURE_USES_COSTMAP, MRPB_FEATURE_USES_GLOBAL_PATH, MRPB_FEATURE_RANDOMIZED, nullptr};
  static constexpr const char* kName = "MPPI (Nav2 MPPI controller)";
  static constexpr const char* kVersion = "1.0.0";
  static constexpr const char* kSummary =
      "Model predictive path integral control with Nav2's critics, adapted to the MRPB robot.";

  using Params = mrpb::mppi::Params;
  static const mrpb::ParamSchema<Params>& schema() { return paramSchema(); }

  Mppi(const mrpb_robot& robot, const mrpb::Host& host);
  void reset(std::uint64_t seed);
  void setGlobalPath(const mrpb_path_view& path);
  // Throws mrpb::NoCommand when there is no path yet or every rollout collides.
  mrpb_status plan(const mrpb_observation& obs, mrpb_command& cmd);
  void onParamsChanged();
  // retries (resets after an all-colliding batch), min_cost, local path length (m).
  std::span<const mrpb::Stat> stats() const { return stats_.view(); }
  // Every kGeometryRolloutStride-th rollout of the last iteration ("rollouts") and the optimal
  // sequence driven from the pose ("optimal"); the whole batch (56 000 points) would exceed the
  // host's cap.
  mrpb::DebugGeometry& debugGeometry() { return geometry_; }

  Params params;
  static constexpr int kGeometryRolloutStride = 20;

 private:
  enum class StatSlot { kRetries, kMinCost, kPathLength, kCount };
  void keepGeometry(const mrpb_pose2& pose);
  mrpb_robot robot_;
  Optimizer optimizer_;
  std::unique_ptr<CriticManager> critics_;
  LocalMap map_;
  mrpb::DebugGeometry geometry_;
  mrpb::plugin::StatSlots<StatSlot> stats_{mrpb::Stat{"retries", 0.0}, mrpb::Stat{"min_cost", 0.0},
                                           mrpb::Stat{"path_length", 0.0}};
};

}  // namespace mrpb::mppi

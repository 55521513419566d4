// The Regulated Pure Pursuit planner as an mrpb plugin class (see mrpb/planner.hpp).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "mrpb/planner.hpp"
#include "mrpb/plugin/stat_slots.hpp"
#include "mrpb/rpp/params.hpp"
#include "mrpb/rpp/regulation.hpp"

namespace mrpb::rpp {

class Rpp {
 public:
  static constexpr const char* kId = "rpp";
  // Tracks the pruned global path, checks the costmap for collisions; deterministic.
  static constexpr const char* kFeatures[] = {MRPB_FEATURE_USES_COSTMAP,
                                              MRPB_FEATURE_USES_GLOBAL_PATH, nullptr};
  static constexpr const char* kName = "Regulated Pure Pursuit (Nav2)";
  static constexpr const char* kVersion = "1.0.0";
  static constexpr const char* kSummary =
      "Pure pursuit with curvature, proximity and approach speed regulation and a forward "
      "collision check, as Nav2's controller.";

  using Params = mrpb::rpp::Params;
  static const mrpb::ParamSchema<Params>& schema();

  Rpp(const mrpb_robot& robot, const mrpb::Host& host);
  void reset(std::uint64_t seed);
  void setGlobalPath(const mrpb_path_view& path);
  // Throws mrpb::NoCommand without a path, or when the command would collide soon.
  mrpb_status plan(const mrpb_observation& obs, mrpb_command& cmd);
  // mode (0 tracking, 1 turning to the path, 2 turning to the goal's yaw), lookahead (m),
  // curvature (1/m).
  std::span<const mrpb::Stat> stats() const { return stats_.view(); }
  // The carrot ("carrot") and the arc through it that tracking steers along ("arc").
  mrpb::DebugGeometry& debugGeometry() { return geometry_; }

  Params params;

 private:
  enum class Mode { kTrack = 0, kRotateToPath = 1, kRotateToGoal = 2 };
  enum class StatSlot { kMode, kLookahead, kCurvature, kCount };
  // The velocities reachable within one control period from the measured ones.
  struct Window {
    double v_lo, v_hi, w_lo, w_hi;
  };
  Window reachable(const mrpb_observation& obs) const;
  mrpb_twist2 command(const mrpb_observation& obs, Mode& mode, double& carrot_distance);
  mrpb_twist2 turnInPlace(double angle, const mrpb_observation& obs) const;
  mrpb_twist2 track(const mrpb_observation& obs, const std::vector<Point>& path,
                    const Point& target);

  void keepCarrot(const mrpb_pose2& pose, const Point& target);

  mrpb_robot robot_;
  mrpb::DebugGeometry geometry_;
  mrpb::plugin::StatSlots<StatSlot> stats_{mrpb::Stat{"mode", 0.0}, mrpb::Stat{"lookahead", 0.0},
                                           mrpb::Stat{"curvature", 0.0}};
};

}  // namespace mrpb::rpp

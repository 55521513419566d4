// One TEB planning step as teb_local_planner_ros's computeVelocityCommands runs it with a single
// band (TebOptimalPlanner), independent of the inner solver.
#pragma once

#include <array>
#include <cmath>
#include <memory>
#include <span>
#include <vector>

#include "mrpb/planner.hpp"
#include "mrpb/plugin/stat_slots.hpp"
#include "mrpb/teb/band.hpp"
#include "mrpb/teb/config.hpp"
#include "mrpb/teb/oscillation.hpp"
#include "mrpb/teb/reference_solve.hpp"
#include "mrpb/teb/solver.hpp"

namespace mrpb::teb {

class TebPlanner {
 public:
  explicit TebPlanner(const mrpb_robot& robot) : robot_(robot) {}

  void reset();
  void setGlobalPath(const mrpb_path_view& path);

  // Plans one control period: warm-starts or initialises the band, optimises it with `solver`,
  // checks it against the costmap and writes the saturated command. Throws mrpb::NoCommand
  // (after clearing the band) when no admissible command exists, mrpb::Error on bad input.
  void plan(const TebConfig& cfg, Solver& solver, const mrpb_observation& obs, mrpb_command& cmd);

  const Band& band() const { return band_; }
  // Where plan() adds the optimised band ("band", stamped with its times) while `geometry` is
  // enabled (nullptr: nowhere); before a band through a lethal cell is dropped.
  void collectGeometry(DebugGeometry* geometry) { geometry_ = geometry; }
  // solver_status, iterations, objective, band_size, obstacles, obstacle_edges, goal_reached,
  // band_reset (1 when the band was dropped after this call because it runs through a lethal
  // cell, see bandPathFree), preferred_turn (oscillation recovery: +1 left, -1 right, 0 none),
  // objective_gap (OptimizeReport::objective_gap with stats_objective_gap, else NaN).
  std::span<const Stat> stats() const { return stats_.view(); }

 private:
  enum class StatSlot {
    kSolverStatus,
    kIterations,
    kObjective,
    kBandSize,
    kObstacles,
    kObstacleEdges,
    kGoalReached,
    kBandReset,
    kPreferredTurn,
    kObjectiveGap,
    kCount
  };

  std::vector<Pose2> planSource(const mrpb_observation& obs) const;
  bool goalReached(const TebConfig& cfg, const mrpb_observation& obs) const;
  void prepareBand(const TebConfig& cfg, const std::vector<Pose2>& window);
  void keepBand() const;
  [[noreturn]] void fail(const TebConfig& cfg, double time, const std::string& why);

  mrpb_robot robot_;
  std::vector<Pose2> global_path_;
  Band band_;
  OscillationRecovery oscillation_;
  // Named before the first call: the host reads the names once, up front.
  plugin::StatSlots<StatSlot> stats_{
      Stat{"solver_status", 0.0},  Stat{"iterations", 0.0},
      Stat{"objective", 0.0},      Stat{"band_size", 0.0},
      Stat{"obstacles", 0.0},      Stat{"obstacle_edges", 0.0},
      Stat{"goal_reached", 0.0},   Stat{"band_reset", 0.0},
      Stat{"preferred_turn", 0.0}, Stat{"objective_gap", std::nan("")}};
  // Made on the first call that asks for it; copies of the planner share it.
  std::shared_ptr<ReferenceSolve> reference_;
  DebugGeometry* geometry_ = nullptr;
};

}  // namespace mrpb::teb

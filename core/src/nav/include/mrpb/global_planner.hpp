// The global planner: Konolige's gradient method as ROS global_planner/GlobalPlanner runs it
// (the planner MRPB's move_base used), re-planned by the host at 1 Hz over the global costmap.
//
// A potential (accumulated cell cost) is propagated from the robot over the costmap until it
// reaches the goal, then the path descends its gradient from the goal back to the robot in
// half-cell steps. Costmap value c < 252 costs neutral_cost + cost_factor * c per cell (capped at
// lethal_cost - 1); values 252..254 (and 255 unless allow_unknown) are impassable, as is the
// map's outer ring of cells.
#pragma once

#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "mrpb/geometry.hpp"
#include "mrpb/grid.hpp"

namespace mrpb {

// How plan poses get their yaw.
enum class PlanOrientation {
  kNone,     // yaw 0, except the last pose, which keeps the goal's yaw (ROS mode 0)
  kForward,  // each pose faces the next one; the last keeps the goal's yaw (ROS mode 1)
};

struct GlobalPlannerDef {
  // Planner cell costs are in [neutral_cost, lethal_cost - 1]; lethal_cost itself is impassable.
  // With the default 253, costmap values >= 252 (inscribed, lethal) cannot be entered.
  int lethal_cost = 253;
  // Cost of a free cell: the potential grows by this per cell of distance in free space.
  int neutral_cost = 50;
  // Weight of the costmap value in the cell cost (50 + 3 c saturates for c >= 68).
  double cost_factor = 3.0;
  // Bucketed Dijkstra wavefront (true) or A* with a Manhattan x neutral_cost heuristic (false).
  bool use_dijkstra = true;
  // Eikonal (two-neighbour quadratic fit) potential update (true) or 4-connected sums (false).
  bool use_quadratic = true;
  // Steepest descent over the 8 neighbours cell by cell (true) instead of the gradient path.
  bool use_grid_path = false;
  // Unknown cells (255) cost lethal_cost - 1 instead of being impassable.
  bool allow_unknown = true;
  // m. When the goal cannot be reached, plan to the reachable point nearest to it within a
  // square of this half-width (sampled at the map resolution). 0: the goal or nothing.
  double default_tolerance = 0.0;
  PlanOrientation orientation = PlanOrientation::kForward;
};

// Potential of a cell the wavefront did not reach.
inline constexpr float kPotentialUnreached = 1e10f;

class GlobalPlanner {
 public:
  // Throws mrpb::Error naming the GlobalPlannerDef field that is out of range.
  explicit GlobalPlanner(const GlobalPlannerDef& def = {});
  ~GlobalPlanner();
  GlobalPlanner(GlobalPlanner&&) noexcept;
  GlobalPlanner& operator=(GlobalPlanner&&) noexcept;

  // Plans from start to goal (map frame, m, rad) on `costmap`. On success `plan` runs from the
  // start position to the goal pose (or to the tolerance point), poses about half a cell apart;
  // on failure (start or goal outside the map's inner cells, goal unreachable) it is empty and
  // lastFailure() says why. The start cell itself counts as free. Buffers are kept between
  // calls. Throws mrpb::Error when the costmap's data does not match its GridInfo or the grid is
  // smaller than 3 x 3.
  bool makePlan(const CostGrid& costmap, const Pose2& start, const Pose2& goal,
                std::vector<Pose2>& plan);

  // The potential of the last makePlan, row-major over its costmap (kPotentialUnreached where
  // the wavefront did not get to; empty if that call stopped before propagating); for
  // visualisation and tests.
  const std::vector<float>& potential() const;
  // Why the last makePlan failed; empty after a success.
  const std::string& lastFailure() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

// The part of `plan` from its pose nearest to `robot` on (the first of equally near poses). Only
// the first `search_length` metres along the plan are searched, so that a path doubling back
// close to itself is not cut short. What the host hands to local planners between re-plans.
std::vector<Pose2> prunePlan(const std::vector<Pose2>& plan, const Pose2& robot,
                             double search_length = std::numeric_limits<double>::infinity());

}  // namespace mrpb

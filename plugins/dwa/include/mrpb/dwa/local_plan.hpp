// The part of the global plan DWA works on (base_local_planner transformGlobalPlan): from the
// first pose within half the costmap's larger side of the robot, up to and including the first
// pose after that beyond it.
#pragma once

#include <span>
#include <vector>

#include "mrpb/plugin/costmap_view.hpp"

namespace mrpb::dwa {

void cutPlanToWindow(std::span<const mrpb_pose2> plan, const mrpb_pose2& robot,
                     const mrpb::plugin::CostmapView& map, std::vector<mrpb_pose2>& out);

}  // namespace mrpb::dwa

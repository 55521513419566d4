// Hand-made trajectories for the DWA tests; costmaps, plans and observations are shared.
#pragma once

#include <initializer_list>

#include "mrpb/dwa/trajectory.hpp"
#include "planner_scene.hpp"

namespace mrpb::dwa::testing {

using mrpb::testing::observation;
using mrpb::testing::straightPlan;
using mrpb::testing::TestMap;

inline void setPoses(Trajectory& t, std::initializer_list<mrpb_pose2> poses) {
  t.clearPoses();
  for (const mrpb_pose2& p : poses) t.addPose(p);
}

}  // namespace mrpb::dwa::testing

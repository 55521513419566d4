// The MPPI planner's parameters: the optimiser's own, then each critic's (declared in the
// critic's header, under the critic's name as key prefix).
#pragma once

#include <string>

#include "mrpb/mppi/critics/constraint_critic.hpp"
#include "mrpb/mppi/critics/cost_critic.hpp"
#include "mrpb/mppi/critics/goal_angle_critic.hpp"
#include "mrpb/mppi/critics/goal_critic.hpp"
#include "mrpb/mppi/critics/obstacles_critic.hpp"
#include "mrpb/mppi/critics/path_align_critic.hpp"
#include "mrpb/mppi/critics/path_angle_critic.hpp"
#include "mrpb/mppi/critics/path_follow_critic.hpp"
#include "mrpb/mppi/critics/prefer_forward_critic.hpp"
#include "mrpb/mppi/critics/twirling_critic.hpp"

namespace mrpb::mppi {

// Nav2's default critic list; the other choices of the `critics` parameter add Twirling or
// replace Cost by Obstacles (Nav2 Humble's list).
inline constexpr const char* kDefaultCritics =
    "constraint,cost,goal,goal_angle,path_align,path_follow,path_angle,prefer_forward";

struct OptimizerParams {
  int batch_size = 1000;
  int time_steps = 56;
  double model_dt = 0.05;
  int iteration_count = 1;
  double temperature = 0.3;
  double gamma = 0.015;
  double vx_std = 0.2;
  double wz_std = 0.4;
  int retry_attempt_limit = 1;
  double prune_distance = 1.7;
  double path_step = 0.05;
  double inflation_radius = 0.55;
  double cost_scaling_factor = 10.0;
  std::string critics = kDefaultCritics;
};

struct Params : OptimizerParams,
                ConstraintCriticParams,
                CostCriticParams,
                ObstaclesCriticParams,
                GoalCriticParams,
                GoalAngleCriticParams,
                PathAlignCriticParams,
                PathFollowCriticParams,
                PathAngleCriticParams,
                PreferForwardCriticParams,
                TwirlingCriticParams {};

const mrpb::ParamSchema<Params>& paramSchema();

}  // namespace mrpb::mppi

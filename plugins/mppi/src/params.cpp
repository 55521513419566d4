#include "mrpb/mppi/params.hpp"

#include <tuple>

namespace mrpb::mppi {

namespace {

using S = mrpb::ParamSchema<Params>;

// The lists the `critics` parameter offers (the ABI has no free-form strings).
const std::vector<const char*> kCriticLists = {
    kDefaultCritics,
    "constraint,cost,goal,goal_angle,path_align,path_follow,path_angle,prefer_forward,twirling",
    "constraint,obstacles,goal,goal_angle,path_align,path_follow,path_angle,prefer_forward",
    "constraint,cost,obstacles,goal,goal_angle,path_align,path_follow,path_angle,prefer_forward,"
    "twirling"};

auto optimizerSchema() {
  using O = OptimizerParams;
  return std::array{
      S::integer("batch_size", &O::batch_size, 1, 100000, "", "Rollouts sampled per iteration."),
      S::integer("time_steps", &O::time_steps, 2, 1000, "", "Steps of each rollout."),
      S::real("model_dt", &O::model_dt, 0.001, 1.0, "s", "Duration of one rollout step."),
      S::integer("iteration_count", &O::iteration_count, 1, 100, "",
                 "Sample-score-average iterations per call."),
      S::real("temperature", &O::temperature, 1e-6, 1e6, "",
              "Softmax temperature: lower follows the best rollouts more closely."),
      S::real("gamma", &O::gamma, 0.0, 1e3, "",
              "Weight of the control cost that trades the sequence against the noise."),
      S::real("vx_std", &O::vx_std, 0.0, 10.0, "m/s", "Standard deviation of the vx noise."),
      S::real("wz_std", &O::wz_std, 0.0, 10.0, "rad/s", "Standard deviation of the wz noise."),
      S::integer("retry_attempt_limit", &O::retry_attempt_limit, 0, 100, "",
                 "Resets tried when every rollout collides, before giving up the call."),
      S::real("prune_distance", &O::prune_distance, 0.1, 100.0, "m",
              "Arc length of the global plan the critics follow."),
      S::real("path_step", &O::path_step, 0.005, 1.0, "m",
              "Spacing the followed plan is resampled at."),
      S::real("inflation_radius", &O::inflation_radius, 0.0, 10.0, "m",
              "Distance from an obstacle at which the inflated cost reaches zero."),
      S::real("cost_scaling_factor", &O::cost_scaling_factor, 0.0, 1000.0, "1/m",
              "Decay rate of the inflated cost beyond the robot's radius."),
      S::choice("critics", &O::critics, kCriticLists, "The critics, in the order they run.")};
}

}  // namespace

const S& paramSchema() {
  static const S schema = std::apply(
      [](auto&&... entries) { return S{entries...}; },
      std::tuple_cat(optimizerSchema(), ConstraintCritic::schema<Params>(),
                     CostCritic::schema<Params>(), ObstaclesCritic::schema<Params>(),
                     GoalCritic::schema<Params>(), GoalAngleCritic::schema<Params>(),
                     PathAlignCritic::schema<Params>(), PathFollowCritic::schema<Params>(),
                     PathAngleCritic::schema<Params>(), PreferForwardCritic::schema<Params>(),
                     TwirlingCritic::schema<Params>()));
  return schema;
}

}  // namespace mrpb::mppi

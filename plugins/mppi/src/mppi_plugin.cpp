#include "mrpb/mppi/mppi_plugin.hpp"

namespace mrpb::mppi {

Mppi::Mppi(const mrpb_robot& robot, const mrpb::Host&) : robot_(robot), optimizer_(robot) {
  onParamsChanged();
}

void Mppi::onParamsChanged() { critics_ = std::make_unique<CriticManager>(params.critics, params); }

void Mppi::reset(std::uint64_t seed) { optimizer_.reset(seed); }

// The plan arrives with every observation, already pruned to the robot.
void Mppi::setGlobalPath(const mrpb_path_view&) {}

mrpb_status Mppi::plan(const mrpb_observation& obs, mrpb_command& cmd) {
  const LocalPath path =
      makeLocalPath(obs.global_path, obs.pose, params.path_step, params.prune_distance);
  stats_[2].value = path.length;
  if (path.size() == 0) throw mrpb::NoCommand("no global path yet");
  map_.update(obs.local_costmap,
              {robot_.radius, params.inflation_radius, params.cost_scaling_factor});
  const StepResult out = optimizer_.step({obs, path, map_}, *critics_, params);
  stats_[0].value = out.retries;
  stats_[1].value = out.min_cost;
  if (!out.ok) throw mrpb::NoCommand("every rollout collides");
  cmd.velocity = out.command;
  return MRPB_STATUS_OK;
}

}  // namespace mrpb::mppi

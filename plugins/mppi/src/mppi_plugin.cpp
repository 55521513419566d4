#include "mrpb/mppi/mppi_plugin.hpp"

#include <cmath>

namespace mrpb::mppi {

Mppi::Mppi(const mrpb_robot& robot, const mrpb::Host&) : robot_(robot), optimizer_(robot) {
  onParamsChanged();
}

void Mppi::onParamsChanged() { critics_ = std::make_unique<CriticManager>(params.critics, params); }

void Mppi::reset(std::uint64_t seed) { optimizer_.reset(seed); }

// The plan arrives with every observation, already pruned to the robot.
void Mppi::setGlobalPath(const mrpb_path_view&) {}

void Mppi::keepGeometry(const mrpb_pose2& pose) {
  const Rollouts& r = optimizer_.rollouts();
  auto& rollouts = geometry_.item("rollouts", MRPB_GEOMETRY_POLYLINES, MRPB_STYLE_CANDIDATE);
  for (int k = 0; k < r.batch(); k += kGeometryRolloutStride) {
    rollouts.add(pose.x, pose.y);
    for (int j = 0; j < r.steps(); ++j) rollouts.add(r.x(k, j), r.y(k, j));
    rollouts.endPart();
  }
  const ControlSequence& u = optimizer_.optimal();
  if (u.vx.size() == 0) return;
  auto& optimal = geometry_.item("optimal", MRPB_GEOMETRY_POLYLINES, MRPB_STYLE_CHOSEN);
  double x = pose.x, y = pose.y, yaw = pose.theta;
  optimal.add(x, y);
  for (Eigen::Index j = 0; j < u.vx.size(); ++j) {  // as integratePoses: move, then turn
    x += params.model_dt * u.vx[j] * std::cos(yaw);
    y += params.model_dt * u.vx[j] * std::sin(yaw);
    yaw += params.model_dt * u.wz[j];
    optimal.add(x, y);
  }
}

mrpb_status Mppi::plan(const mrpb_observation& obs, mrpb_command& cmd) {
  const LocalPath path =
      makeLocalPath(obs.global_path, obs.pose, params.path_step, params.prune_distance);
  stats_[StatSlot::kPathLength] = path.length;
  if (path.size() == 0) throw mrpb::NoCommand("no global path yet");
  optimizer_.keepOptimal(geometry_.enabled());
  map_.update(obs.local_costmap,
              {robot_.radius, params.inflation_radius, params.cost_scaling_factor});
  const StepResult out = optimizer_.step({obs, path, map_}, *critics_, params);
  stats_[StatSlot::kRetries] = out.retries;
  stats_[StatSlot::kMinCost] = out.min_cost;
  if (geometry_.enabled()) keepGeometry(obs.pose);
  if (!out.ok) throw mrpb::NoCommand("every rollout collides");
  cmd.velocity = out.command;
  return MRPB_STATUS_OK;
}

}  // namespace mrpb::mppi

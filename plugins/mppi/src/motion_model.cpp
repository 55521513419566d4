#include "mrpb/mppi/motion_model.hpp"

#include <cmath>

namespace mrpb::mppi {

namespace {

// The control clamped to within `delta` of the previous velocity.
template <class Control, class Previous>
auto reachable(const Control& control, const Previous& previous, float delta) {
  return control.min(previous + delta).max(previous - delta);
}

}  // namespace

void predictVelocities(Rollouts& r, float v0, float w0, const Limits& limits, float dt) {
  const float dv = limits.acc_vx * dt, dw = limits.acc_wz * dt;
  const Eigen::ArrayXf v_start = Eigen::ArrayXf::Constant(r.batch(), v0);
  const Eigen::ArrayXf w_start = Eigen::ArrayXf::Constant(r.batch(), w0);
  r.vx.col(0) = reachable(r.cvx.col(0), v_start, dv);
  r.wz.col(0) = reachable(r.cwz.col(0), w_start, dw).min(limits.max_wz).max(-limits.max_wz);
  for (int j = 1; j < r.steps(); ++j) {
    r.vx.col(j) = reachable(r.cvx.col(j), r.vx.col(j - 1), dv);
    r.wz.col(j) =
        reachable(r.cwz.col(j), r.wz.col(j - 1), dw).min(limits.max_wz).max(-limits.max_wz);
  }
}

void integratePoses(Rollouts& r, const mrpb_pose2& start, float dt) {
  const float yaw0 = static_cast<float>(start.theta);
  r.yaw.col(0) = yaw0 + dt * r.wz.col(0);
  for (int j = 1; j < r.steps(); ++j) r.yaw.col(j) = r.yaw.col(j - 1) + dt * r.wz.col(j);
  // Step j moves along the heading it starts with, yaw_{j-1}; the cos and sin of all of them
  // at once vectorise, one column at a time would not.
  r.x.col(0) = static_cast<float>(start.x) + (dt * std::cos(yaw0)) * r.vx.col(0);
  r.y.col(0) = static_cast<float>(start.y) + (dt * std::sin(yaw0)) * r.vx.col(0);
  const int rest = r.steps() - 1;
  r.heading_cos = r.yaw.leftCols(rest).cos();
  r.heading_sin = r.yaw.leftCols(rest).sin();
  for (int j = 1; j <= rest; ++j) {
    r.x.col(j) = r.x.col(j - 1) + dt * r.vx.col(j) * r.heading_cos.col(j - 1);
    r.y.col(j) = r.y.col(j - 1) + dt * r.vx.col(j) * r.heading_sin.col(j - 1);
  }
}

}  // namespace mrpb::mppi

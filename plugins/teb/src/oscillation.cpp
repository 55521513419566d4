#include "mrpb/teb/oscillation.hpp"

#include <cmath>

namespace mrpb::teb {

namespace {

int sign(double x) { return x > 0.0 ? 1 : x < 0.0 ? -1 : 0; }

}  // namespace

void OscillationRecovery::record(const TebConfig& cfg, double time, double v, double omega) {
  if (!cfg.oscillation_recovery) return;
  const double v_limit = v >= 0.0 ? cfg.max_vel_x : cfg.max_vel_x_backwards;
  window_.push_back({time, v_limit > 0.0 ? v / v_limit : v,
                     cfg.max_vel_theta > 0.0 ? omega / cfg.max_vel_theta : omega});
  while (!window_.empty() && window_.front().time <= time - cfg.oscillation_filter_duration) {
    window_.pop_front();
  }
}

// As TEB's detector, which starts once its buffer is half full: here once the window holds
// half the filter duration of commands.
bool OscillationRecovery::oscillating(const TebConfig& cfg, double time) const {
  if (window_.empty() || time - window_.front().time < 0.5 * cfg.oscillation_filter_duration) {
    return false;
  }
  double v_mean = 0.0, omega_mean = 0.0;
  int omega_sign_changes = 0;
  for (std::size_t k = 0; k < window_.size(); ++k) {
    v_mean += window_[k].v;
    omega_mean += window_[k].omega;
    if (k > 0 && sign(window_[k].omega) != sign(window_[k - 1].omega)) ++omega_sign_changes;
  }
  const double n = static_cast<double>(window_.size());
  return std::abs(v_mean / n) < cfg.oscillation_v_eps &&
         std::abs(omega_mean / n) < cfg.oscillation_omega_eps && omega_sign_changes > 1;
}

int OscillationRecovery::preferredTurn(const TebConfig& cfg, double time, double measured_omega) {
  if (!cfg.oscillation_recovery) return 0;
  const bool recently =
      last_detection_ && time - *last_detection_ < cfg.oscillation_recovery_min_duration;
  if (oscillating(cfg, time)) {
    if (!recently) preferred_ = measured_omega > 0.0 ? 1 : -1;
    last_detection_ = time;
  } else if (!recently) {
    preferred_ = 0;
  }
  return preferred_;
}

void OscillationRecovery::reset() {
  window_.clear();
  last_detection_.reset();
  preferred_ = 0;
}

}  // namespace mrpb::teb

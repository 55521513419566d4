#include "sensor_noise.hpp"

#include <algorithm>
#include <cmath>

namespace mrpb {

// The episode seed is mixed with a constant so that the noise stream differs from the planner's
// own stream (reset() gets the bare seed).
SensorNoise::SensorNoise(const NoiseDef& def, std::uint64_t seed)
    : def_(def), rng_(seed ^ 0x6e6f697365ull) {}

double SensorNoise::draw(double sigma) { return sigma > 0.0 ? sigma * normal_(rng_) : 0.0; }

Pose2 SensorNoise::pose(const Pose2& truth) {
  if (!def_.any()) return truth;
  const double dx = draw(def_.pose_xy), dy = draw(def_.pose_xy);
  return {truth.x + dx, truth.y + dy, normalizeAngle(truth.theta + draw(def_.pose_yaw))};
}

Twist2 SensorNoise::velocity(const Twist2& truth) {
  if (!def_.any()) return truth;
  const double dv = draw(def_.velocity);
  return {truth.v + dv, truth.omega + draw(def_.omega)};
}

void SensorNoise::scan(LaserScan& scan) {
  if (!(def_.laser_range > 0.0)) return;
  // Ranges are floats: the bounds must be floats too, or range_max's predecessor rounds to it.
  const float bottom = static_cast<float>(scan.range_min);
  const float top = std::nextafter(static_cast<float>(scan.range_max), 0.0f);
  for (float& r : scan.ranges) {
    if (!std::isfinite(r)) continue;
    r = std::clamp(static_cast<float>(r + draw(def_.laser_range)), bottom, top);
  }
}

}  // namespace mrpb

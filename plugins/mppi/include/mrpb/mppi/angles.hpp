// Angle wrapping for batches of yaws.
#pragma once

#include <Eigen/Core>
#include <numbers>

namespace mrpb::mppi {

// Each angle wrapped into [-pi, pi): a - 2 pi floor((a + pi) / 2 pi), vectorised.
template <class Derived>
auto wrapAngle(const Eigen::ArrayBase<Derived>& a) {
  constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;
  constexpr float kPi = std::numbers::pi_v<float>;
  return a - kTwoPi * ((a + kPi) * (1.0f / kTwoPi)).floor();
}

}  // namespace mrpb::mppi

// NoiseDef applied to what the planner stack sees, from one seeded generator per episode, in a
// fixed order (scan ranges, pose, velocity each period), so that an episode stays a pure function
// of its definition and seed.
#pragma once

#include <cstdint>
#include <random>

#include "mrpb/episode.hpp"
#include "mrpb/laser_scan.hpp"

namespace mrpb {

class SensorNoise {
 public:
  SensorNoise(const NoiseDef& def, std::uint64_t seed);

  Pose2 pose(const Pose2& truth);
  Twist2 velocity(const Twist2& truth);
  // Each return moves by the range noise, kept within [range_min, range_max); no return stays.
  void scan(LaserScan& scan);

 private:
  double draw(double sigma);

  NoiseDef def_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace mrpb

// Gaussian noise for the batch, from a counter-based seed: the same (seed, call) always gives
// the same numbers, whatever happened before, so an episode replays bit for bit.
#pragma once

#include <cstdint>

#include "mrpb/mppi/rollouts.hpp"

namespace mrpb::mppi {

// A seed for call `call` of the episode seeded with `seed` (splitmix64 of both).
std::uint64_t callSeed(std::uint64_t seed, std::uint64_t call);

class GaussianNoise {
 public:
  // Fills `out` with independent N(0, sigma^2) samples drawn from `seed` (Box-Muller on
  // xoshiro256+ uniforms; the transcendental part runs vectorised over the whole array).
  void fill(Batch& out, float sigma, std::uint64_t seed);

 private:
  // Scratch, kept between calls: allocating it anew cost more page faults than the maths.
  Eigen::ArrayXf radius_, angle_;
};

}  // namespace mrpb::mppi

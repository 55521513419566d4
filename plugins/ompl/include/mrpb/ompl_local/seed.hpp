// Seeds for OMPL queries, derived from the episode seed so that each query of an episode is
// repeatable on its own.
#pragma once

#include <cstdint>

namespace mrpb::ompl_local {

// splitmix64 of (episode seed, query index), folded to a non-zero 32-bit seed (OMPL rejects 0).
inline std::uint32_t mixSeed(std::uint64_t episode_seed, std::uint64_t query) {
  std::uint64_t z = episode_seed + 0x9E3779B97F4A7C15ull * (query + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  const auto seed = static_cast<std::uint32_t>(z ^ (z >> 32));
  return seed == 0 ? 1u : seed;
}

}  // namespace mrpb::ompl_local

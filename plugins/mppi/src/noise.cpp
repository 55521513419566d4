#include "mrpb/mppi/noise.hpp"

#include <cmath>
#include <numbers>

namespace mrpb::mppi {

namespace {

std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// xoshiro256+ (Blackman and Vigna): fast, and its high bits, all a float uses, are good.
class Xoshiro256Plus {
 public:
  explicit Xoshiro256Plus(std::uint64_t seed) {
    for (std::uint64_t& word : s_) word = splitmix64(seed);
  }
  std::uint64_t next() {
    const std::uint64_t result = s_[0] + s_[3];
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = (s_[3] << 45) | (s_[3] >> 19);
    return result;
  }

 private:
  std::uint64_t s_[4];
};

// Two uniforms from one draw: 24 bits each, the first in (0, 1] (a logarithm's argument), the
// second in [0, 1).
void uniformPair(Xoshiro256Plus& rng, float& open_low, float& closed_low) {
  const std::uint64_t bits = rng.next();
  constexpr float kScale = 1.0f / 16777216.0f;
  open_low = static_cast<float>((bits >> 40) + 1) * kScale;
  closed_low = static_cast<float>((bits >> 16) & 0xffffffULL) * kScale;
}

}  // namespace

std::uint64_t callSeed(std::uint64_t seed, std::uint64_t call) {
  std::uint64_t state = seed;
  std::uint64_t mixed = splitmix64(state) ^ call;
  return splitmix64(mixed);
}

void GaussianNoise::fill(Batch& out, float sigma, std::uint64_t seed) {
  const Eigen::Index n = out.size(), half = (n + 1) / 2;
  radius_.resize(half);
  angle_.resize(half);
  Xoshiro256Plus rng(seed);
  for (Eigen::Index i = 0; i < half; ++i) uniformPair(rng, radius_[i], angle_[i]);
  radius_ = sigma * (-2.0f * radius_.log()).sqrt();
  angle_ *= 2.0f * std::numbers::pi_v<float>;
  Eigen::Map<Eigen::ArrayXf> flat(out.data(), n);
  flat.head(half) = radius_ * angle_.cos();
  flat.tail(n - half) = (radius_ * angle_.sin()).head(n - half);
}

}  // namespace mrpb::mppi

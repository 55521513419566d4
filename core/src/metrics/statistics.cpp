#include "mrpb/statistics.hpp"

#include <algorithm>
#include <cmath>

namespace mrpb {

namespace {

// SplitMix64 (Steele, Lea, Flood 2014): fully specified by its constants, unlike the standard
// library's distributions, so a report's intervals are the same wherever it is made.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  // Uniform in [0, n) without modulo bias: draws below 2^64 mod n are redrawn (as OpenBSD's
  // arc4random_uniform), at most one draw in n / 2^64 of the time.
  std::size_t below(std::size_t n) {
    const std::uint64_t bound = n, skip = (0 - bound) % bound;
    for (;;)
      if (const std::uint64_t x = next(); x >= skip) return static_cast<std::size_t>(x % bound);
  }

 private:
  std::uint64_t state_;
};

// The type-7 median of `v`, reordering it: the same number quantileSorted(sorted v, 0.5) gives.
double medianInPlace(std::vector<double>& v) {
  const std::size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
  if (v.size() % 2 == 1) return v[mid];
  const double below = *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid));
  return below + 0.5 * (v[mid] - below);
}

}  // namespace

double quantileSorted(std::span<const double> sorted, double p) {
  if (sorted.empty()) return kNotANumber;
  const double h = p * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

Spread spreadOf(std::vector<double> values) {
  std::erase_if(values, [](double v) { return !std::isfinite(v); });
  std::sort(values.begin(), values.end());
  return {values.size(), quantileSorted(values, 0.5), quantileSorted(values, 0.25),
          quantileSorted(values, 0.75)};
}

Interval wilsonInterval(std::size_t successes, std::size_t n, double z) {
  if (n == 0) return {0.0, 1.0};
  const double nn = static_cast<double>(n);
  const double p = static_cast<double>(successes) / nn;
  const double z2 = z * z;
  const double centre = (p + z2 / (2.0 * nn)) / (1.0 + z2 / nn);
  const double half = z / (1.0 + z2 / nn) * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn));
  // At p = 0 or 1 the bound is 0 or 1 exactly, which rounding misses by an ulp.
  return {successes == 0 ? 0.0 : centre - half, successes == n ? 1.0 : centre + half};
}

Interval bootstrapMedianInterval(std::span<const double> values, const BootstrapDef& def) {
  if (values.empty() || def.resamples < 1) return {};
  SplitMix64 rng(def.seed);
  std::vector<double> medians, sample(values.size());
  medians.reserve(static_cast<std::size_t>(def.resamples));
  for (int r = 0; r < def.resamples; ++r) {
    for (double& s : sample) s = values[rng.below(values.size())];
    medians.push_back(medianInPlace(sample));
  }
  std::sort(medians.begin(), medians.end());
  const double tail = (1.0 - def.level) / 2.0;
  return {quantileSorted(medians, tail), quantileSorted(medians, 1.0 - tail)};
}

}  // namespace mrpb

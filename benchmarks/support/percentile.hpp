// Percentiles of per-call times, for the benchmarks' p50/p95 counters.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace mrpb::bench {

// The q-quantile (0 <= q <= 1) of a non-empty sample, interpolated linearly between order
// statistics (as the episode metrics' compute_p95).
inline double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

}  // namespace mrpb::bench

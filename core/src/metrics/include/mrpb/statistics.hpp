// The few statistics the report rests on: quantiles as numpy computes them, the Wilson score
// interval of a success rate, and a seeded percentile bootstrap of a median. Exact definitions,
// and why these ones, are in docs/report.md.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace mrpb {

inline constexpr double kNotANumber = std::numeric_limits<double>::quiet_NaN();
// z of a two-sided 95 % normal interval (the 97.5 % quantile of the standard normal).
inline constexpr double kZ95 = 1.959963984540054;

struct Interval {
  double lo = kNotANumber;
  double hi = kNotANumber;
};

// The p-quantile (p in [0, 1]) of ascending `sorted`, linear between order statistics:
// h = p (n - 1), x_(floor h) + (h - floor h) (x_(floor h + 1) - x_(floor h)) (Hyndman-Fan type 7,
// numpy's default). NaN when empty.
double quantileSorted(std::span<const double> sorted, double p);

struct Spread {
  std::size_t n = 0;  // finite values
  double median = kNotANumber;
  double q1 = kNotANumber;  // 25 % quantile
  double q3 = kNotANumber;  // 75 % quantile
};

// Median and quartiles (type 7) of the finite values; non-finite ones are left out of n.
Spread spreadOf(std::vector<double> values);

// Wilson score interval of `successes` out of `n` trials at `z`; [0, 1] when n is 0.
Interval wilsonInterval(std::size_t successes, std::size_t n, double z = kZ95);

struct BootstrapDef {
  std::uint64_t seed = 1;
  int resamples = 2000;
  double level = 0.95;
};

// Percentile bootstrap interval of the median: `resamples` samples of size n drawn with
// replacement (indices from SplitMix64 seeded with `seed`, so the same input and seed give the
// same interval on every platform), and the (1 - level) / 2 and (1 + level) / 2 type-7 quantiles
// of their medians. NaN when `values` is empty.
Interval bootstrapMedianInterval(std::span<const double> values, const BootstrapDef& def);

}  // namespace mrpb

// Quantiles, Wilson intervals and the bootstrap against values worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mrpb/statistics.hpp"

namespace {

using mrpb::BootstrapDef;

TEST(Quantile, InterpolatesBetweenOrderStatisticsAsNumpy) {
  // h = p (n - 1): for n = 4, the quartiles sit at h = 0.75, 1.5, 2.25.
  const std::vector<double> v = {1.0, 2.0, 3.0, 4.0};
  EXPECT_DOUBLE_EQ(mrpb::quantileSorted(v, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(mrpb::quantileSorted(v, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(mrpb::quantileSorted(v, 0.75), 3.25);
  EXPECT_DOUBLE_EQ(mrpb::quantileSorted(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(mrpb::quantileSorted(v, 1.0), 4.0);
  EXPECT_TRUE(std::isnan(mrpb::quantileSorted({}, 0.5)));
}

TEST(Spread, IsTheMedianAndQuartilesOfTheFiniteValues) {
  // Unsorted, with an outlier: sorted 1 2 3 4 10, h = 1, 2, 3.
  const mrpb::Spread s = mrpb::spreadOf({10.0, 3.0, 1.0, 4.0, 2.0});
  EXPECT_EQ(s.n, 5u);
  EXPECT_DOUBLE_EQ(s.median, 3.0);
  EXPECT_DOUBLE_EQ(s.q1, 2.0);
  EXPECT_DOUBLE_EQ(s.q3, 4.0);
  const mrpb::Spread f = mrpb::spreadOf({INFINITY, 1.0, NAN, 2.0});
  EXPECT_EQ(f.n, 2u);
  EXPECT_DOUBLE_EQ(f.median, 1.5);
  EXPECT_DOUBLE_EQ(f.q1, 1.25);
  EXPECT_DOUBLE_EQ(f.q3, 1.75);
  const mrpb::Spread none = mrpb::spreadOf({NAN});
  EXPECT_EQ(none.n, 0u);
  EXPECT_TRUE(std::isnan(none.median));
}

TEST(Wilson, MatchesHandComputedIntervals) {
  // 7 of 10, z^2 = 3.841459: centre (0.7 + 0.192073) / 1.384146 = 0.644494,
  // half 1.416008 * sqrt(0.021 + 0.009604) = 0.247715.
  const mrpb::Interval i = mrpb::wilsonInterval(7, 10);
  EXPECT_NEAR(i.lo, 0.396778, 1e-6);
  EXPECT_NEAR(i.hi, 0.892209, 1e-6);
  // 0 of 10: [0, (z^2/n) / (1 + z^2/n)] = [0, 0.384146 / 1.384146].
  EXPECT_EQ(mrpb::wilsonInterval(0, 10).lo, 0.0);
  EXPECT_NEAR(mrpb::wilsonInterval(0, 10).hi, 0.277533, 1e-6);
  // 10 of 10 mirrors it; the upper bound is 1 exactly.
  EXPECT_NEAR(mrpb::wilsonInterval(10, 10).lo, 0.722467, 1e-6);
  EXPECT_EQ(mrpb::wilsonInterval(10, 10).hi, 1.0);
  // 1 of 2 is symmetric about 1/2.
  EXPECT_NEAR(mrpb::wilsonInterval(1, 2).lo, 0.094531, 1e-6);
  EXPECT_NEAR(mrpb::wilsonInterval(1, 2).hi, 0.905469, 1e-6);
  EXPECT_EQ(mrpb::wilsonInterval(0, 0).lo, 0.0);
  EXPECT_EQ(mrpb::wilsonInterval(0, 0).hi, 1.0);
}

TEST(Bootstrap, IsDeterministicForASeedAndChangesWithIt) {
  const std::vector<double> v = {0.3, -1.2, 2.5, 0.9, 1.1, -0.4, 3.3, 0.0, 0.7, 1.8};
  const mrpb::Interval a = mrpb::bootstrapMedianInterval(v, BootstrapDef{42});
  const mrpb::Interval b = mrpb::bootstrapMedianInterval(v, BootstrapDef{42});
  EXPECT_EQ(a.lo, b.lo);
  EXPECT_EQ(a.hi, b.hi);
  // Sorted v: -1.2 -0.4 0 0.3 0.7 0.9 1.1 1.8 2.5 3.3, median 0.8, inside the interval.
  EXPECT_LE(a.lo, 0.8);
  EXPECT_GE(a.hi, 0.8);
  EXPECT_LT(a.lo, a.hi);
  bool any_differs = false;
  for (std::uint64_t seed = 43; seed < 53; ++seed) {
    const mrpb::Interval c = mrpb::bootstrapMedianInterval(v, BootstrapDef{seed});
    any_differs = any_differs || c.lo != a.lo || c.hi != a.hi;
  }
  EXPECT_TRUE(any_differs) << "the seed does not reach the resampling";
}

TEST(Bootstrap, DegenerateSamplesGiveDegenerateIntervals) {
  const mrpb::Interval one = mrpb::bootstrapMedianInterval(std::vector{2.5}, BootstrapDef{});
  EXPECT_EQ(one.lo, 2.5);
  EXPECT_EQ(one.hi, 2.5);
  const mrpb::Interval same = mrpb::bootstrapMedianInterval(std::vector(7, -1.0), BootstrapDef{});
  EXPECT_EQ(same.lo, -1.0);
  EXPECT_EQ(same.hi, -1.0);
  const mrpb::Interval none = mrpb::bootstrapMedianInterval({}, BootstrapDef{});
  EXPECT_TRUE(std::isnan(none.lo) && std::isnan(none.hi));
}

TEST(Bootstrap, TwoValuesSpanBothAtNinetyFivePercent) {
  // Resampled medians of {0, 1} are 0, 0.5, 1 with probabilities 1/4, 1/2, 1/4: the 2.5 % and
  // 97.5 % quantiles of 2000 of them are 0 and 1.
  const mrpb::Interval i = mrpb::bootstrapMedianInterval(std::vector{0.0, 1.0}, BootstrapDef{7});
  EXPECT_EQ(i.lo, 0.0);
  EXPECT_EQ(i.hi, 1.0);
  // At 40 %, the 30 % and 70 % quantiles both fall on 0.5.
  const mrpb::Interval narrow =
      mrpb::bootstrapMedianInterval(std::vector{0.0, 1.0}, BootstrapDef{7, 2000, 0.4});
  EXPECT_EQ(narrow.lo, 0.5);
  EXPECT_EQ(narrow.hi, 0.5);
}

TEST(Bootstrap, CoversTheTrueMedianAboutNinetyFivePercentOfTheTime) {
  // 400 samples of 25 draws of N(0.3, 1): a 95 % interval should miss 0.3 about 20 times. The
  // bounds are 4 standard errors (0.011) either side, wide enough for the percentile method's
  // small-sample bias, narrow enough to catch a wrong tail or a broken resampler.
  std::mt19937_64 gen(2024);
  std::normal_distribution<double> normal(0.3, 1.0);
  int covered = 0;
  constexpr int kSamples = 400;
  for (int s = 0; s < kSamples; ++s) {
    std::vector<double> v(25);
    for (double& x : v) x = normal(gen);
    const mrpb::Interval i =
        mrpb::bootstrapMedianInterval(v, BootstrapDef{static_cast<std::uint64_t>(s), 1000});
    covered += i.lo <= 0.3 && 0.3 <= i.hi;
  }
  EXPECT_GE(covered, 0.90 * kSamples);
  EXPECT_LE(covered, 0.99 * kSamples);
}

}  // namespace

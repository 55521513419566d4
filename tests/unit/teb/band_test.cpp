// Band initialisation, warm-start pruning and autoResize, on hand-checked bands.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "mrpb/teb/band.hpp"

namespace mrpb::teb {
namespace {

Band straight(std::vector<double> dts) {
  Band b;
  for (std::size_t i = 0; i <= dts.size(); ++i) b.poses.push_back({0.1 * i, 0.0, 0.0});
  b.dts = std::move(dts);
  return b;
}

TEST(AutoResize, SplitsLongIntervalsAndShiftsTheRest) {
  Band b;
  b.poses = {{0, 0, 0}, {1, 0, 0}};
  b.dts = {1.0};
  autoResize(b, 0.25, 0.125, 1, 500, true);
  // 1.0 > 2 dt_ref: halved with a midpoint; 0.5 is set to dt_ref and 0.25 moves on; the next
  // 0.75 is halved again.
  ASSERT_EQ(b.size(), 4);
  EXPECT_EQ(b.poses[1].x, 0.5);
  EXPECT_EQ(b.poses[2].x, 0.75);
  EXPECT_EQ(b.dts, (std::vector<double>{0.25, 0.375, 0.375}));
}

TEST(AutoResize, ALongLastIntervalIsCutToDtRefAsInTeb) {
  Band b = straight({0.25, 0.4375});
  autoResize(b, 0.25, 0.125, 1, 500, true);
  EXPECT_EQ(b.dts, (std::vector<double>{0.25, 0.25}));  // 0.1875 s dropped
}

TEST(AutoResize, MergesShortIntervalsDownToMinSamples) {
  Band b = straight({0.1, 0.1, 0.1, 0.1, 0.1});
  autoResize(b, 0.3, 0.1, 3, 500, true);
  ASSERT_EQ(b.dts.size(), 3u);
  EXPECT_NEAR(b.dts[0], 0.2, 1e-12);
  EXPECT_NEAR(b.dts[1], 0.2, 1e-12);
  EXPECT_NEAR(b.dts[2], 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(b.poses[1].x, 0.2);
  EXPECT_DOUBLE_EQ(b.poses[2].x, 0.4);
  EXPECT_DOUBLE_EQ(b.poses[3].x, 0.5);
}

TEST(AutoResize, MergesTheLastIntervalIntoThePreviousOne) {
  Band b = straight({0.3, 0.3, 0.3, 0.1});
  autoResize(b, 0.3, 0.1, 3, 500, true);
  ASSERT_EQ(b.dts.size(), 3u);
  EXPECT_NEAR(b.dts[2], 0.4, 1e-12);
  EXPECT_DOUBLE_EQ(b.poses[2].x, 0.2);
  EXPECT_DOUBLE_EQ(b.poses[3].x, 0.4);  // the goal stays
}

TEST(AutoResize, RespectsMaxSamplesAndConvergesWhenNotFast) {
  Band capped = straight({5.0});
  autoResize(capped, 0.3, 0.1, 1, 4, false);
  EXPECT_EQ(capped.dts.size(), 4u);
  Band full = straight({2.4, 0.05, 0.05, 0.05, 0.05, 0.05, 0.05, 0.05, 1.3});
  const double before = full.duration();
  autoResize(full, 0.3, 0.1, 3, 500, false);
  for (double dt : full.dts) EXPECT_LE(dt, 0.3 + 0.1 + 1e-12);
  EXPECT_LE(full.duration(), before + 1e-12);
  EXPECT_EQ(full.poses.back().x, 0.9);
}

TEST(BandInit, UsesBearingsAndTheVelocityLimitsForTime) {
  const std::vector<Pose2> plan{{0, 0, 0}, {1, 0, 0}, {2, 1, 0.5}};
  const Band b = initBandFromPlan(plan, {0.55, 0.3, true, false, 3, 1e-3});
  ASSERT_EQ(b.size(), 3);
  EXPECT_NEAR(b.poses[1].theta, M_PI / 4, 1e-12);
  EXPECT_NEAR(b.dts[0], (M_PI / 4) / 0.3, 1e-12);       // turning dominates
  EXPECT_NEAR(b.dts[1], std::sqrt(2.0) / 0.55, 1e-12);  // driving dominates
  EXPECT_EQ(b.poses[2].theta, 0.5);
}

TEST(BandInit, InsertsMidpointsUpToMinSamples) {
  const std::vector<Pose2> plan{{0, 0, 0}, {1, 0, 0}};
  const Band b = initBandFromPlan(plan, {0.5, 0.3, true, false, 5, 1e-3});
  ASSERT_EQ(b.size(), 5);
  EXPECT_DOUBLE_EQ(b.poses[1].x, 0.5);
  EXPECT_DOUBLE_EQ(b.poses[2].x, 0.75);
  EXPECT_DOUBLE_EQ(b.poses[3].x, 0.875);
  EXPECT_NEAR(b.duration(), 1.0 / 0.5, 1e-12);
}

TEST(BandInit, RejectsAOnePosePlan) {
  const std::vector<Pose2> plan{{0, 0, 0}};
  EXPECT_THROW(initBandFromPlan(plan, {}), std::exception);
}

TEST(BandUpdate, DropsPassedPosesAndOverwritesTheEnds) {
  Band b = straight(std::vector<double>(10, 0.3));
  updateAndPruneBand(b, {0.32, 0.01, 0.1}, {1.0, 0.2, 0.3}, 3);
  ASSERT_EQ(b.size(), 8);
  EXPECT_EQ(b.poses[0].x, 0.32);
  EXPECT_DOUBLE_EQ(b.poses[1].x, 0.4);
  EXPECT_EQ(b.poses.back().y, 0.2);
  EXPECT_EQ(b.dts.size(), 7u);
}

TEST(BandUpdate, LooksAtMostTenPosesAndKeepsMinSamples) {
  Band b = straight(std::vector<double>(20, 0.3));
  updateAndPruneBand(b, {1.9, 0, 0}, {2.0, 0, 0}, 3);
  EXPECT_EQ(b.size(), 11);  // poses 1..10 dropped
  Band small = straight({0.3, 0.3, 0.3});
  updateAndPruneBand(small, {0.3, 0, 0}, {0.3, 0, 0}, 3);
  EXPECT_EQ(small.size(), 3);
}

}  // namespace
}  // namespace mrpb::teb

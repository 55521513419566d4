// Paired comparisons use only the keys both labels succeeded in, and count wins by direction.
#include <gtest/gtest.h>

#include <cmath>

#include "episode_rows.hpp"

namespace {

using mrpb::testing::episode;

mrpb::MetricSpec lowerT() { return *mrpb::findMetric("T"); }
mrpb::MetricSpec higherDo() { return *mrpb::findMetric("d_o"); }

// a and b on five keys; they both succeeded on test1 and test3 (seed 1) only.
std::vector<mrpb::EpisodeRow> fiveKeys() {
  return {
      episode(1, "a", "test1", 1, "success", 10.0, 0.30),
      episode(2, "b", "test1", 1, "success", 12.0, 0.25),
      episode(3, "a", "test2", 1, "success", 1.0, 0.90),  // b collided here
      episode(4, "b", "test2", 1, "collision", 99.0, 0.0),
      episode(5, "a", "test3", 1, "success", 8.0, 0.20),
      episode(6, "b", "test3", 1, "success", 7.0, 0.20),
      episode(7, "a", "test4", 1, "success", 5.0, 0.50),   // b never ran test4
      episode(8, "b", "test1", 2, "success", 3.0, 0.50),   // a never ran seed 2
      episode(9, "a", "test1", 1, "success", 500.0, 0.0),  // a repeat of key 1: the first counts
  };
}

TEST(CommonSuccesses, PairOnlyKeysBothSucceededIn) {
  const auto rows = fiveKeys();
  const auto pairs = mrpb::commonSuccesses(rows, "a", "b");
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[0].first->id, 1);
  EXPECT_EQ(pairs[0].second->id, 2);
  EXPECT_EQ(pairs[1].first->id, 5);
  EXPECT_EQ(pairs[1].second->id, 6);
  EXPECT_TRUE(mrpb::commonSuccesses(rows, "a", "nobody").empty());
}

TEST(PairedStat, TakesTheMedianOfTheDifferencesOverCommonSuccesses) {
  // T differences a - b: 10 - 12 = -2 and 8 - 7 = 1; median -0.5.
  const mrpb::PairedStat s = mrpb::pairedStat(fiveKeys(), "a", "b", lowerT());
  EXPECT_EQ(s.a, "a");
  EXPECT_EQ(s.b, "b");
  EXPECT_EQ(s.metric, "T");
  EXPECT_EQ(s.n, 2u);
  EXPECT_DOUBLE_EQ(s.median, -0.5);
  // Resampled medians of {-2, 1} are -2, -0.5, 1: the 95 % interval spans both ends.
  EXPECT_DOUBLE_EQ(s.ci.lo, -2.0);
  EXPECT_DOUBLE_EQ(s.ci.hi, 1.0);
  EXPECT_EQ(s.wins, 1);  // T is lower-better: 10 < 12 wins, 8 > 7 loses
  EXPECT_EQ(s.losses, 1);
  EXPECT_EQ(s.ties, 0);
}

TEST(PairedStat, CountsWinsByTheMetricsDirectionWithRelativeTies) {
  auto rows = fiveKeys();
  // d_o is higher-better: 0.30 > 0.25 wins; 0.20 against 0.20 (1 + 1e-12) ties.
  rows[5].metrics["d_o"] = 0.20 * (1.0 + 1e-12);
  const mrpb::PairedStat d = mrpb::pairedStat(rows, "a", "b", higherDo());
  EXPECT_EQ(d.wins, 1);
  EXPECT_EQ(d.ties, 1);
  EXPECT_EQ(d.losses, 0);
  // 1e-6 relative is no tie.
  rows[5].metrics["d_o"] = 0.20 * (1.0 + 1e-6);
  const mrpb::PairedStat e = mrpb::pairedStat(rows, "a", "b", higherDo());
  EXPECT_EQ(e.ties, 0);
  EXPECT_EQ(e.losses, 1);
  // From b's side the same pairs are a loss and a win on T.
  const mrpb::PairedStat r = mrpb::pairedStat(rows, "b", "a", lowerT());
  EXPECT_EQ(r.wins, 1);
  EXPECT_EQ(r.losses, 1);
  EXPECT_DOUBLE_EQ(r.median, 0.5);
}

TEST(PairedStat, LeavesOutPairsWithoutAFiniteValue) {
  auto rows = fiveKeys();
  rows[0].metrics["T"] = NAN;
  const mrpb::PairedStat s = mrpb::pairedStat(rows, "a", "b", lowerT());
  EXPECT_EQ(s.n, 1u);
  EXPECT_DOUBLE_EQ(s.median, 1.0);
  EXPECT_EQ(s.wins + s.ties + s.losses, 1);
  const mrpb::PairedStat none = mrpb::pairedStat(rows, "a", "nobody", lowerT());
  EXPECT_EQ(none.n, 0u);
  EXPECT_TRUE(std::isnan(none.median) && std::isnan(none.ci.lo));
}

TEST(PairedComparisons, CoverEveryOrderedPairAndEveryMetric) {
  mrpb::Results r;
  r.metrics = {lowerT(), higherDo()};
  r.episodes = fiveKeys();
  r.episodes.push_back(episode(10, "c", "test1", 1, "success", 11.0, 0.3));
  const auto pairs = mrpb::pairedComparisons(r);
  ASSERT_EQ(pairs.size(), 6u);
  EXPECT_EQ(pairs[0].a, "a");
  EXPECT_EQ(pairs[0].b, "b");
  EXPECT_EQ(pairs[0].common, 2u);
  ASSERT_EQ(pairs[0].stats.size(), 2u);
  EXPECT_EQ(pairs[0].stats[1].metric, "d_o");
  // Each entry is what pairedStat gives for it, with the report's seed.
  const mrpb::PairedStat direct = mrpb::pairedStat(r.episodes, "c", "a", lowerT());
  const auto& ca = pairs[4];
  ASSERT_EQ(ca.a + ca.b, "ca");
  EXPECT_EQ(ca.common, 1u);
  EXPECT_EQ(ca.stats[0].median, direct.median);
  EXPECT_EQ(ca.stats[0].ci.lo, direct.ci.lo);
  EXPECT_DOUBLE_EQ(direct.median, 1.0);  // 11 - 10
  EXPECT_EQ(direct.losses, 1);
}

}  // namespace

// Per-family success rates with Wilson intervals, and metric spreads over successes.
#include <gtest/gtest.h>

#include "episode_rows.hpp"

namespace {

using mrpb::testing::episode;

mrpb::Results results() {
  mrpb::Results r;
  r.metrics = {*mrpb::findMetric("T"), *mrpb::findMetric("d_o")};
  r.episodes = {
      episode(1, "a", "test1", 1, "success", 10.0, 0.3),
      episode(2, "a", "test2", 1, "success", 20.0, 0.1),
      episode(3, "a", "test3", 1, "timeout", 90.0, 0.2),
      episode(4, "a", "test1", 1, "success", 40.0, 0.4, "dynamic"),
      episode(5, "b", "test1", 1, "collision", 5.0, 0.0, "dynamic"),
      episode(6, "b", "test1", 1, "success", 30.0, 0.2, "partially_unknown"),
  };
  return r;
}

TEST(FamilySummaries, FollowThePapersOrderThenAll) {
  const auto f = mrpb::familySummaries(results());
  ASSERT_EQ(f.size(), 4u);
  EXPECT_EQ(f[0].family, "static");
  EXPECT_EQ(f[1].family, "partially_unknown");
  EXPECT_EQ(f[2].family, "dynamic");
  EXPECT_EQ(f[3].family, "all");
  ASSERT_EQ(f[0].labels.size(), 1u);  // b ran no static scenario
  EXPECT_EQ(f[0].labels[0].label, "a");
  EXPECT_EQ(f[2].labels.size(), 2u);
}

TEST(FamilySummaries, CountSuccessesAndSpreadMetricsOverThemOnly) {
  const auto f = mrpb::familySummaries(results());
  const mrpb::LabelSummary& a_static = f[0].labels[0];
  EXPECT_EQ(a_static.episodes, 3u);
  EXPECT_EQ(a_static.successes, 2u);
  EXPECT_EQ(a_static.outcomes,
            (std::map<std::string, std::size_t>{{"success", 2}, {"timeout", 1}}));
  EXPECT_NEAR(a_static.success_ci.lo, 0.207660, 1e-6);  // Wilson 2 of 3
  EXPECT_NEAR(a_static.success_ci.hi, 0.938509, 1e-6);
  // T of the two successes, 10 and 20 (the timeout's 90 left out): h = 0.25, 0.5, 0.75.
  EXPECT_EQ(a_static.metrics[0].n, 2u);
  EXPECT_DOUBLE_EQ(a_static.metrics[0].median, 15.0);
  EXPECT_DOUBLE_EQ(a_static.metrics[0].q1, 12.5);
  EXPECT_DOUBLE_EQ(a_static.metrics[0].q3, 17.5);
  const mrpb::LabelSummary& a_all = f[3].labels[0];
  EXPECT_EQ(a_all.episodes, 4u);
  EXPECT_EQ(a_all.successes, 3u);
  EXPECT_DOUBLE_EQ(a_all.metrics[0].median, 20.0);  // 10 20 40
  EXPECT_DOUBLE_EQ(a_all.metrics[1].median, 0.3);   // d_o 0.1 0.3 0.4
  const mrpb::LabelSummary& b_dynamic = f[2].labels[1];
  EXPECT_EQ(b_dynamic.label, "b");
  EXPECT_EQ(b_dynamic.successes, 0u);
  EXPECT_EQ(b_dynamic.metrics[0].n, 0u);
  EXPECT_EQ(b_dynamic.success_ci.lo, 0.0);
}

}  // namespace

// Repeated seeds of one test give its spread per label; tests of one seed are left out.
TEST(SeedSpreads, SpreadEachRepeatedTestOverItsSeeds) {
  mrpb::Results r;
  r.metrics = {*mrpb::findMetric("T"), *mrpb::findMetric("d_o")};
  r.episodes = {
      episode(1, "a", "test10", 1, "success", 10.0, 0.3),
      episode(2, "a", "test10", 2, "success", 14.0, 0.3),
      episode(3, "a", "test10", 3, "timeout", 90.0, 0.2),
      episode(4, "b", "test10", 1, "success", 30.0, 0.2),
      episode(5, "a", "test2", 1, "success", 20.0, 0.1),
      episode(6, "a", "test2", 2, "success", 22.0, 0.1),
      episode(7, "a", "test3", 1, "success", 20.0, 0.1),
  };
  const auto s = mrpb::seedSpreads(r);
  ASSERT_EQ(s.size(), 2u) << "test3 ran once";
  EXPECT_EQ(s[0].test, "test2") << "natural order: test2 before test10";
  EXPECT_EQ(s[1].test, "test10");
  ASSERT_EQ(s[1].labels.size(), 2u);
  const mrpb::LabelSummary& a = s[1].labels[0];
  EXPECT_EQ(a.label, "a");
  EXPECT_EQ(a.episodes, 3u);
  EXPECT_EQ(a.successes, 2u);
  EXPECT_DOUBLE_EQ(a.metrics[0].median, 12.0);  // over the two successful seeds
  EXPECT_EQ(s[1].labels[1].episodes, 1u);
}

// The replay path both `mrpb bench` and mrpb_bench use: percentiles, the per-pass summary,
// stable names, cache keys that change with everything a recording depends on, and the cache.
#include "mrpb/planner_bench.hpp"

#include <benchmark/benchmark.h>
#include <gtest/gtest.h>

#include <fstream>

#include "mrpb/plugin_catalog.hpp"
#include "mrpb/results_db.hpp"
#include "mrpb/scenario.hpp"
#include "test_scenes.hpp"

namespace {

namespace fs = std::filesystem;

TEST(Percentile, InterpolatesBetweenOrderStatistics) {
  EXPECT_DOUBLE_EQ(mrpb::percentile({3, 1, 2}, 0.5), 2.0);
  EXPECT_DOUBLE_EQ(mrpb::percentile({1, 2, 3, 4}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(mrpb::percentile({1, 2, 3, 4, 5}, 0.95), 4.8);
  EXPECT_DOUBLE_EQ(mrpb::percentile({7}, 0.99), 7.0);
}

TEST(Summarize, TimesOverEveryCallCountsAndStatisticsPerCountedPass) {
  mrpb::CallTimes t;
  t.seconds = {0.001, 0.002, 0.003, 0.004, 0.001, 0.002, 0.003, 0.004};  // two passes of four
  t.counted_passes = 1;
  t.counted_calls = 4;
  t.no_command = 1;
  t.errors = 0;
  t.stat_names = {"iterations"};
  t.stat_sums = {20.0};
  const mrpb::CallSummary s = mrpb::summarize(t);
  EXPECT_EQ(s.calls, 4u);
  EXPECT_DOUBLE_EQ(s.mean_ms, 2.5);
  EXPECT_DOUBLE_EQ(s.median_ms, 2.5);
  EXPECT_DOUBLE_EQ(s.max_ms, 4.0);
  EXPECT_EQ(s.no_command, 1);
  EXPECT_DOUBLE_EQ(s.stats.at("iterations"), 5.0);
  EXPECT_EQ(mrpb::summarize({}).calls, 0u);
}

class BenchCaseTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = mrpb::testing::freshDir("bench");
    const auto catalog = mrpb::PluginCatalog::discover({}, {MRPB_PLUGIN_BUILD_DIR});
    c.planner = catalog.get("pure_pursuit_c");
    c.full = mrpb::resolveParamValues(c.planner, {});
    c.scenario_file = mrpb::testing::writeCorridorScenario(dir);
    const mrpb::Scenario s = mrpb::loadScenario(c.scenario_file);
    c.scenario = s.name;
    c.test = s.tests[0].name;
  }
  fs::path dir;
  mrpb::BenchCase c;
};

TEST_F(BenchCaseTest, NamesAreStableAndCarryTheConfigurationOnlyWhenParametersAreSet) {
  EXPECT_EQ(mrpb::benchName(c), "PlannerCall/pure_pursuit_c/corridor/" + c.test);
  c.default_params = false;
  c.full = mrpb::resolveParamValues(c.planner, {{"lookahead", "0.8"}});
  EXPECT_EQ(mrpb::benchName(c),
            "PlannerCall/pure_pursuit_c@" + mrpb::configId(c.full) + "/corridor/" + c.test);
}

TEST_F(BenchCaseTest, TheCacheKeyChangesWithEverythingTheRecordingDependsOn) {
  const std::string key = mrpb::recordingKey(c);
  EXPECT_EQ(key.size(), 64u);
  EXPECT_EQ(mrpb::recordingKey(c), key);
  auto changed = [&](auto&& edit) {
    mrpb::BenchCase other = c;
    edit(other);
    return mrpb::recordingKey(other) != key;
  };
  EXPECT_TRUE(changed([](auto& o) { o.seed = 2; }));
  EXPECT_TRUE(changed([](auto& o) { o.planner.library_sha256 = "another build"; }));
  EXPECT_TRUE(changed([](auto& o) { o.full["lookahead"] = "0.9"; }));
  EXPECT_TRUE(changed([](auto& o) { o.test_index = 1; }));
  EXPECT_TRUE(changed([](auto& o) { o.setup.track_pedestrians = true; }));
  std::ofstream(c.scenario_file, std::ios::app) << "# edited\n";
  EXPECT_NE(mrpb::recordingKey(c), key);
}

TEST_F(BenchCaseTest, ARecordingIsMadeOnceThenReadFromTheCacheAndADamagedEntryIsMadeAgain) {
  const fs::path cache = dir / "cache";
  const mrpb::CaseRecording first = mrpb::loadOrRecord(c, cache);
  EXPECT_FALSE(first.cached);
  EXPECT_EQ(first.outcome, "success");
  ASSERT_GT(first.log->size(), 10u);
  const mrpb::CaseRecording second = mrpb::loadOrRecord(c, cache);
  EXPECT_TRUE(second.cached);
  EXPECT_EQ(second.outcome, "success");
  EXPECT_EQ(second.log->size(), first.log->size());
  EXPECT_EQ(second.log->observation(5).pose.x, first.log->observation(5).pose.x);
  std::ofstream(cache / (mrpb::recordingKey(c) + ".json")) << "{ not json";
  const mrpb::CaseRecording third = mrpb::loadOrRecord(c, cache);
  EXPECT_FALSE(third.cached);
  EXPECT_EQ(third.log->size(), first.log->size());
}

// Collects the runs Google Benchmark reports.
class Collector : public benchmark::BenchmarkReporter {
 public:
  bool ReportContext(const Context&) override { return true; }
  void ReportRuns(const std::vector<Run>& runs) override {
    collected.insert(collected.end(), runs.begin(), runs.end());
  }
  std::vector<Run> collected;
};

TEST_F(BenchCaseTest, AReplayTimesEveryRecordedCallUnderTheGivenNameWithItsCounters) {
  const mrpb::CaseRecording rec = mrpb::loadOrRecord(c, dir / "cache");
  mrpb::CallTimes all;
  const mrpb::PlannerInfo info = c.planner;
  mrpb::registerReplay(
      "Replay/pure_pursuit_c",
      [info](const mrpb_robot& robot) { return mrpb::createPlanner(info, {}, robot); }, rec.log, 1,
      &all);
  benchmark::SetBenchmarkFilter("^Replay/pure_pursuit_c$");
  Collector collector;
  benchmark::RunSpecifiedBenchmarks(&collector);
  ASSERT_EQ(collector.collected.size(), 1u);
  const auto& run = collector.collected.front();
  EXPECT_EQ(run.benchmark_name(), "Replay/pure_pursuit_c");  // nothing appended
  EXPECT_FALSE(run.error_occurred);
  EXPECT_EQ(run.counters.at("calls").value, static_cast<double>(rec.log->size()));
  EXPECT_EQ(run.counters.at("errors").value, 0.0);
  EXPECT_GT(run.counters.at("p99_ms").value, 0.0);
  EXPECT_LE(run.counters.at("median_ms").value, run.counters.at("max_ms").value);
  ASSERT_FALSE(all.seconds.empty());
  EXPECT_EQ(all.seconds.size() % rec.log->size(), 0u);  // whole passes only
  EXPECT_EQ(mrpb::summarize(all).calls, rec.log->size());
}

}  // namespace

// runBench: each configuration in its own sandbox, one crashing planner failing only its own
// benchmarks; the merged Google Benchmark JSON, the bench_runs rows and what scaled latency
// reads back from them.
#include "mrpb/bench_runner.hpp"

#include <benchmark/benchmark.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "mrpb/plugin_catalog.hpp"
#include "mrpb/results_db.hpp"
#include "mrpb/scenario.hpp"
#include "test_scenes.hpp"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class BenchRunner : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = mrpb::testing::freshDir("bench-runner");
    benchmark::SetBenchmarkFilter(".");
    def.cache_dir = dir / "cache";
    def.db = dir / "bench.db";
    def.json_out = dir / "bench.json";
    def.limits.wall_limit = 60;
    def.limits.cpu_limit = 60;
    scenario = mrpb::testing::writeCorridorScenario(dir, 2);
  }
  mrpb::BenchCase caseOf(const mrpb::PlannerInfo& info, std::size_t test) const {
    mrpb::BenchCase c;
    c.planner = info;
    c.full = mrpb::resolveParamValues(info, {});
    c.scenario_file = scenario;
    const mrpb::Scenario s = mrpb::loadScenario(scenario);
    c.scenario = s.name;
    c.test = s.tests[test].name;
    c.test_index = test;
    return c;
  }
  fs::path dir, scenario;
  mrpb::BenchDef def;
};

TEST_F(BenchRunner, ACrashingPlannerFailsItsOwnBenchmarksAndTheOthersAreKept) {
  const auto catalog = mrpb::PluginCatalog::discover(
      {fs::path(MRPB_TEST_PLUGIN_DIR) / "libtest_crash.so"}, {MRPB_PLUGIN_BUILD_DIR});
  def.cases = {caseOf(catalog.get("test_crash"), 0), caseOf(catalog.get("pure_pursuit_c"), 0),
               caseOf(catalog.get("pure_pursuit_c"), 1)};
  std::FILE* out = std::tmpfile();
  const mrpb::BenchSummary s = mrpb::runBench(def, out);
  std::fclose(out);
  EXPECT_EQ(s.benchmarks, 2);
  EXPECT_EQ(s.recorded, 2);
  ASSERT_EQ(s.failures.size(), 1u);
  EXPECT_THAT(s.failures[0], HasSubstr("test_crash: "));
  EXPECT_THAT(s.failures[0], HasSubstr("SIGSEGV"));

  std::ifstream json_file(def.json_out);
  const nlohmann::json gb = nlohmann::json::parse(json_file);
  ASSERT_TRUE(gb.contains("context"));
  ASSERT_EQ(gb["benchmarks"].size(), 2u);
  EXPECT_EQ(gb["benchmarks"][0]["name"], mrpb::benchName(def.cases[1]));
  EXPECT_EQ(gb["benchmarks"][1]["name"], mrpb::benchName(def.cases[2]));

  mrpb::ResultsDb db(def.db);
  const auto median = db.benchMedianMs(def.cases[1].planner.library_sha256, "pure_pursuit_c",
                                       mrpb::configId(def.cases[1].full));
  ASSERT_TRUE(median.has_value());
  EXPECT_GT(*median, 0.0);
  EXPECT_LT(*median, 50.0);
  EXPECT_FALSE(
      db.benchMedianMs("another build", "pure_pursuit_c", mrpb::configId(def.cases[1].full))
          .has_value());

  // The second run reads both recordings from the cache and adds rows.
  const mrpb::BenchSummary again = mrpb::runBench(
      {{def.cases[1], def.cases[2]}, def.cache_dir, def.limits, def.db, {}}, std::tmpfile());
  EXPECT_EQ(again.benchmarks, 2);
  EXPECT_EQ(again.recorded, 0);
}

mrpb::BenchRecord record(const std::string& name, double median, const std::string& started) {
  static const std::string planner = "p", config = "c", library = "lib";
  mrpb::BenchRecord r;
  r.name = name;
  r.planner_id = planner;
  r.config_id = config;
  r.library_sha256 = library;
  r.calls = 10;
  r.median_ms = median;
  r.started = started;
  return r;
}

TEST(BenchRuns, TheMedianOfAConfigurationIsTheMedianOfItsNewestBenchmarksPerTest) {
  const fs::path dir = mrpb::testing::freshDir("bench-runs");
  mrpb::ResultsDb db(dir / "a.db");
  const mrpb::MachineInfo m = mrpb::currentMachine();
  db.insertBench(record("PlannerCall/p/s/t1", 9.0, "2026-01-01T00:00:00+0000"), m);
  db.insertBench(record("PlannerCall/p/s/t1", 1.0, "2026-01-02T00:00:00+0000"), m);  // newer
  db.insertBench(record("PlannerCall/p/s/t2", 2.0, "2026-01-01T00:00:00+0000"), m);
  db.insertBench(record("PlannerCall/p/s/t3", 4.0, "2026-01-01T00:00:00+0000"), m);
  EXPECT_DOUBLE_EQ(*db.benchMedianMs("lib", "p", "c"), 2.0);  // of 1, 2, 4
  EXPECT_FALSE(db.benchMedianMs("lib", "p", "other").has_value());

  mrpb::ResultsDb merged(dir / "merged.db");
  merged.mergeFrom(dir / "a.db");
  merged.mergeFrom(dir / "a.db");  // twice: rows are not doubled
  EXPECT_DOUBLE_EQ(*merged.benchMedianMs("lib", "p", "c"), 2.0);
}

TEST(BenchFilter, FollowsGoogleBenchmarksFilterIncludingNegation) {
  benchmark::SetBenchmarkFilter("teb_");
  EXPECT_TRUE(mrpb::selectedByFilter("PlannerCall/teb_ipopt/office02/test1"));
  EXPECT_FALSE(mrpb::selectedByFilter("PlannerCall/dwa/office02/test1"));
  benchmark::SetBenchmarkFilter("-teb_");
  EXPECT_FALSE(mrpb::selectedByFilter("PlannerCall/teb_ipopt/office02/test1"));
  EXPECT_TRUE(mrpb::selectedByFilter("PlannerCall/dwa/office02/test1"));
  benchmark::SetBenchmarkFilter(".");
}

}  // namespace

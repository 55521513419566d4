// `mrpb bench` as a user runs it: each planner timed on its own recorded episode, names that
// stay the same from run to run, the recording cached, JSON that Google Benchmark's compare.py
// reads, and rows in the database's bench_runs table.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "mrpb/results_db.hpp"
#include "mrpb/sqlite_db.hpp"
#include "process.hpp"
#include "test_scenes.hpp"

namespace {

namespace fs = std::filesystem;
using mrpb::testing::ProcessResult;
using ::testing::HasSubstr;
using ::testing::Not;

const fs::path kComparePy = "/usr/share/benchmark/compare.py";

class BenchCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = mrpb::testing::freshDir("bench-command");
    scenario = mrpb::testing::writeCorridorScenario(dir);
  }
  ProcessResult bench(const std::string& json) {
    return mrpb::testing::runProcess(
        {MRPB_CLI, "bench", "--planners", "pure_pursuit_c,dwa", "--scenarios", scenario.string(),
         "--cache", (dir / "cache").string(), "--db", (dir / "bench.db").string(),
         "--benchmark_min_time=0.05", "--benchmark_out=" + (dir / json).string()},
        dir);
  }
  fs::path dir, scenario;
};

TEST_F(BenchCommand, TimesEachPlannerOnItsCachedRecordingInJsonThatCompareReads) {
  const ProcessResult first = bench("a.json");
  ASSERT_EQ(first.status, 0) << first.err;
  EXPECT_THAT(first.out, HasSubstr("PlannerCall/pure_pursuit_c/corridor/"));
  EXPECT_THAT(first.out, HasSubstr("PlannerCall/dwa/corridor/"));
  EXPECT_THAT(first.out, HasSubstr("median_ms"));
  EXPECT_THAT(first.out, Not(HasSubstr("iterations:")));
  EXPECT_THAT(first.err, HasSubstr("2 benchmarks, 2 recorded now, 0 failed"));

  const ProcessResult second = bench("b.json");
  ASSERT_EQ(second.status, 0) << second.err;
  EXPECT_THAT(second.err, HasSubstr("recording from the cache"));
  EXPECT_THAT(second.out, Not(HasSubstr("recording from the cache")));  // stdout: the table
  EXPECT_THAT(second.out, HasSubstr("PlannerCall/dwa/corridor/"));
  EXPECT_THAT(second.err, HasSubstr("2 benchmarks, 0 recorded now, 0 failed"));

  const auto a = nlohmann::json::parse(mrpb::testing::readWholeFile(dir / "a.json"));
  const auto b = nlohmann::json::parse(mrpb::testing::readWholeFile(dir / "b.json"));
  ASSERT_EQ(a["benchmarks"].size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(a["benchmarks"][i]["name"], b["benchmarks"][i]["name"]);
    EXPECT_GT(a["benchmarks"][i]["calls"].get<double>(), 10.0);
    EXPECT_EQ(a["benchmarks"][i]["calls"], b["benchmarks"][i]["calls"]);
  }

  if (!fs::exists(kComparePy)) GTEST_SKIP() << kComparePy << " missing (libbenchmark-tools)";
  const ProcessResult cmp =
      mrpb::testing::runProcess({"/usr/bin/python3", kComparePy.string(), "benchmarks",
                                 (dir / "a.json").string(), (dir / "b.json").string()},
                                dir);
  ASSERT_EQ(cmp.status, 0) << cmp.out << cmp.err;
  EXPECT_THAT(cmp.out, HasSubstr("PlannerCall/dwa/corridor/"));
  EXPECT_THAT(cmp.out, HasSubstr("OVERALL_GEOMEAN"));
}

// scaled=K: L is K times the median call `mrpb bench` stored for that build and configuration,
// resolved when the suite starts and recorded with each episode; no benchmark, no suite.
TEST_F(BenchCommand, AScaledLatencyIsKTimesTheStoredMedianAndNeedsABenchmark) {
  const std::string db = (dir / "suite.db").string();
  auto suite = [&](const std::string& latency) {
    return mrpb::testing::runProcess(
        {MRPB_CLI, "suite", "--planners", "pure_pursuit_c", "--scenarios", scenario.string(),
         "--db", db, "--latency", latency, "--quiet"},
        dir);
  };
  const ProcessResult refused = suite("scaled=2");
  EXPECT_EQ(refused.status, 2);
  EXPECT_THAT(refused.err, HasSubstr("holds no `mrpb bench` result of planner 'pure_pursuit_c'"));

  const ProcessResult b = mrpb::testing::runProcess(
      {MRPB_CLI, "bench", "--planners", "pure_pursuit_c", "--scenarios", scenario.string(),
       "--cache", (dir / "cache").string(), "--db", db, "--benchmark_min_time=0.05"},
      dir);
  ASSERT_EQ(b.status, 0) << b.err;
  const ProcessResult ran = suite("none,scaled=1000");
  ASSERT_EQ(ran.status, 0) << ran.err;
  EXPECT_THAT(ran.out, HasSubstr("latency none: "));
  EXPECT_THAT(ran.out, HasSubstr("latency scaled=1000: "));

  mrpb::SqliteDb h(db, mrpb::SqliteDb::Mode::kReadOnly);
  mrpb::SqliteStatement st = h.prepare(
      "SELECT json_extract(setup_json, '$.latency.seconds'),"
      " (SELECT median_ms FROM bench_runs) FROM episodes"
      " WHERE json_extract(setup_json, '$.latency.kind') = 'scaled'");
  ASSERT_TRUE(st.step());
  EXPECT_DOUBLE_EQ(st.real(0), 1000 * st.real(1) / 1e3);
  EXPECT_FALSE(st.step());  // one test, one scaled episode
}

}  // namespace

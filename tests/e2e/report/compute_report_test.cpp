// The report's compute-time part: `mrpb bench` rows beside the closed loop's C, and the
// compute-budget table and plot of a suite run at several latencies, each number read back
// against the database.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <regex>

#include "mrpb/bench_runner.hpp"
#include "mrpb/plugin_catalog.hpp"
#include "mrpb/scenario.hpp"
#include "mrpb/suite.hpp"
#include "test_scenes.hpp"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string readFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(ComputeReport, ShowsBenchmarksBesideTheClosedLoopAndSuccessAndTAgainstLatency) {
  if (std::system("/usr/bin/python3 -c 'import matplotlib' > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "/usr/bin/python3 has no matplotlib";
  const fs::path dir = mrpb::testing::freshDir("compute-report");
  mrpb::SuiteDef def;
  def.scenarios = {mrpb::testing::writeCorridorScenario(dir, 2)};
  def.planners = {{"pure_pursuit_c", {}}};
  def.db = dir / "results.db";
  def.progress = false;
  for (double latency : {0.0, 0.1, 0.4}) {
    def.setup.latency.kind =
        latency > 0 ? mrpb::LatencyDef::Kind::kFixed : mrpb::LatencyDef::Kind::kNone;
    def.setup.latency.seconds = latency;
    ASSERT_EQ(mrpb::runSuite(def).ran, 2);
  }
  mrpb::BenchDef bench;
  mrpb::BenchCase c;
  c.planner = mrpb::PluginCatalog::discover({}, {MRPB_PLUGIN_BUILD_DIR}).get("pure_pursuit_c");
  c.full = mrpb::resolveParamValues(c.planner, {});
  c.scenario_file = def.scenarios[0];
  const mrpb::Scenario s = mrpb::loadScenario(c.scenario_file);
  c.scenario = s.name;
  c.test = s.tests[0].name;
  bench.cases = {c};
  bench.cache_dir = dir / "cache";
  bench.db = def.db;
  ASSERT_EQ(mrpb::runBench(bench, std::tmpfile()).benchmarks, 1);

  const fs::path out = dir / "report";
  const std::string cmd = std::string(MRPB_CLI) + " report " + def.db.string() + " --out " +
                          out.string() + " > " + (dir / "report.txt").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << readFile(dir / "report.txt");

  const std::string times = readFile(out / "tables" / "compute_time.md");
  EXPECT_THAT(times, HasSubstr("| " + mrpb::benchName(c) + " |"));
  const std::string budget = readFile(out / "tables" / "compute_budget.md");
  for (const char* level : {"| pure_pursuit_c | none | 2 |", "| pure_pursuit_c | 100 ms | 2 |",
                            "| pure_pursuit_c | 400 ms | 2 |"})
    EXPECT_THAT(budget, HasSubstr(level)) << budget;
  EXPECT_EQ(readFile(out / "plots" / "compute_budget.png").substr(0, 8), "\x89PNG\r\n\x1a\n");
  EXPECT_THAT(readFile(out / "index.html"), HasSubstr("plots/compute_budget.png"));
  fs::remove_all(dir);
}

}  // namespace

// `mrpb report` and `mrpb export-ompl` on real suites: every number of the tables matches the
// database, the CSVs hold every episode and call, every plot is shown; OMPL's own parser reads
// the export with one run per episode and one progress sample per call.
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "mrpb/scenario.hpp"
#include "mrpb/scenario_import.hpp"
#include "mrpb/suite.hpp"
#include "mrpb_test_data.hpp"
#include "process.hpp"
#include "report_check.hpp"
#include "sqlite_rows.hpp"
#include "test_scenes.hpp"

namespace {

namespace fs = std::filesystem;

int runCli(const std::string& args, const fs::path& log) {
  const std::string cmd = std::string(MRPB_CLI) + " " + args + " > " + log.string() + " 2>&1";
  return std::system(cmd.c_str());
}

mrpb::SuiteDef suiteOn(const fs::path& scenario, const fs::path& dir) {
  mrpb::SuiteDef def;
  def.scenarios = {scenario};
  def.db = dir / "results.db";
  def.jobs = 2;
  def.progress = false;
  return def;
}

// pure_pursuit_c with two parameter sets, dwa, and a planner that always fails, on a corridor.
class CorridorReport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // One folder per process: CTest runs each test of this suite in its own process, in parallel.
    dir_ = new fs::path(fs::temp_directory_path() /
                        ("mrpb-report-corridor-" + std::to_string(getpid())));
    fs::remove_all(*dir_);
    fs::create_directories(*dir_);
    mrpb::SuiteDef def = suiteOn(mrpb::testing::writeCorridorScenario(*dir_, 2), *dir_);
    def.planners = {{"pure_pursuit_c", {}},
                    {"pure_pursuit_c", {{"max_speed", "0.3"}}},
                    {"dwa", {}},
                    {"test_nan", {}}};
    def.plugin_files = {fs::path(MRPB_TEST_PLUGIN_DIR) / "libtest_nan.so"};
    summary_ = mrpb::runSuite(def);
  }
  static void TearDownTestSuite() {
    const auto* suite = ::testing::UnitTest::GetInstance()->current_test_suite();
    if (suite != nullptr && suite->Passed()) fs::remove_all(*dir_);  // else kept to look at
    delete dir_;
  }
  static fs::path db() { return *dir_ / "results.db"; }
  static fs::path* dir_;
  static mrpb::SuiteSummary summary_;
};
fs::path* CorridorReport::dir_ = nullptr;
mrpb::SuiteSummary CorridorReport::summary_;

TEST_F(CorridorReport, TablesCsvsAndPlotsMatchTheDatabase) {
  ASSERT_EQ(summary_.ran, 8);
  ASSERT_GE(summary_.succeeded, 1);
  ASSERT_GE(summary_.failed, 2);  // test_nan on both tests: the tables must show "-"
  const fs::path out = *dir_ / "report";
  ASSERT_EQ(runCli("report " + db().string() + " --out " + out.string(), *dir_ / "report.txt"), 0);
  mrpb::testing::expectReportMatchesDb(db(), out);
}

// The check is no rubber stamp: a report whose T column lost its values fails it, naming why.
TEST_F(CorridorReport, TheCheckFailsWhereAColumnIsEmptyThoughTheDatabaseHoldsIt) {
  const fs::path out = *dir_ / "report-emptied";
  ASSERT_EQ(runCli("report " + db().string() + " --out " + out.string(), *dir_ / "emptied.txt"), 0);
  const fs::path table = out / "tables/family_all_efficiency.md";
  std::stringstream in(mrpb::testing::readWholeFile(table)), emptied;
  int row = 0;
  for (std::string line; std::getline(in, line); emptied << line << "\n") {
    if (!line.starts_with("| ") || row++ < 1) continue;  // the header keeps its names
    std::vector<std::string> cells;
    std::stringstream cs(line);
    for (std::string c; std::getline(cs, c, '|');) cells.push_back(c);
    if (cells.size() > 3) cells[3] = " - ";  // after "", label, successes: the first metric, T
    line.clear();
    for (const auto& c : cells) line += c + "|";
  }
  std::ofstream(table) << emptied.str();
  ::testing::TestPartResultArray failures;
  {
    ::testing::ScopedFakeTestPartResultReporter reporter(
        ::testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD, &failures);
    mrpb::testing::expectReportMatchesDb(db(), out);
  }
  bool named = false;
  for (int i = 0; i < failures.size(); ++i)
    named = named || std::string(failures.GetTestPartResult(i).message())
                             .find("column T (s) is empty though the database holds values") !=
                         std::string::npos;
  EXPECT_TRUE(named) << failures.size() << " failures, none about the emptied T column";
}

// A claims table (the paper reproduction's) is shown as stored: every column, in order.
TEST_F(CorridorReport, AClaimsTableIsShownAsStoredInTheHeadline) {
  const fs::path with_claims = *dir_ / "claims.db";
  fs::copy_file(db(), with_claims, fs::copy_options::overwrite_existing);
  const std::string sql =
      "CREATE TABLE claims (claim TEXT, metric TEXT, share REAL, tests INTEGER, note TEXT);"
      "INSERT INTO claims VALUES ('TEB is safer than DWA', 'd_o', 0.875, 8, NULL),"
      " ('TEB is faster', 'T', 0.25, 8, 'not reproduced');";
  mrpb::SqliteDb(with_claims, mrpb::SqliteDb::Mode::kReadWrite).exec(sql);
  const fs::path out = *dir_ / "report-claims";
  ASSERT_EQ(
      runCli("report " + with_claims.string() + " --out " + out.string(), *dir_ / "claims.txt"), 0);
  const std::string md = mrpb::testing::readWholeFile(out / "tables/claims.md");
  EXPECT_NE(md.find("| claim | metric | share | tests | note |"), std::string::npos) << md;
  EXPECT_NE(md.find("| TEB is safer than DWA | d_o | 0.875 | 8 | - |"), std::string::npos) << md;
  EXPECT_NE(md.find("| TEB is faster | T | 0.25 | 8 | not reproduced |"), std::string::npos) << md;
  const std::string index = mrpb::testing::readWholeFile(out / "index.html");
  EXPECT_LT(index.find("Claims of the paper"), index.find("2. Per family"))
      << "claims not in the headline";
}

TEST_F(CorridorReport, OmplsParserReadsOneRunPerEpisodeAndOneSamplePerCall) {
  const char* parser = "/usr/bin/ompl_benchmark_statistics";
  if (!fs::exists(parser)) GTEST_SKIP() << parser << " not found (Debian package ompl-demos)";
  const fs::path out = *dir_ / "ompl";
  ASSERT_EQ(runCli("export-ompl " + db().string() + " --out " + out.string(), *dir_ / "export.txt"),
            0);
  const fs::path sql = *dir_ / "ompl.db";
  const std::string cmd = std::string(parser) + " " + (out / "corridor.log").string() + " -d " +
                          sql.string() + " > " + (*dir_ / "parser.txt").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  using mrpb::testing::queryRows;
  EXPECT_EQ(queryRows(sql, "SELECT COUNT(*) FROM runs"),
            queryRows(db(), "SELECT COUNT(*) FROM episodes"));
  EXPECT_EQ(queryRows(sql, "SELECT COUNT(*) FROM progress"),
            queryRows(db(), "SELECT COUNT(*) FROM calls"));
  EXPECT_EQ(queryRows(sql, "SELECT name FROM plannerConfigs ORDER BY name"),
            queryRows(db(),
                      "SELECT DISTINCT CASE WHEN planner_id = 'pure_pursuit_c' THEN planner_id || "
                      "'@' || config_id"
                      " ELSE planner_id END AS n FROM episodes ORDER BY n"));
  EXPECT_EQ(
      queryRows(sql, "SELECT SUM(solved), SUM(status = 5) FROM runs"),
      queryRows(db(),
                "SELECT SUM(outcome = 'success'), SUM(outcome = 'invalid_command') FROM episodes"));
  // Each run's metrics, as the paper's (C in ms), in the planners' order.
  EXPECT_EQ(
      queryRows(sql,
                "SELECT ROUND(time, 9), ROUND(S, 9), ROUND(C, 9) FROM runs r JOIN plannerConfigs p"
                " ON p.id = r.plannerid ORDER BY p.name, r.test"),
      queryRows(
          db(),
          "SELECT ROUND(T, 9), ROUND(S, 9), ROUND(C * 1000, 9) FROM episodes"
          " ORDER BY CASE WHEN planner_id = 'pure_pursuit_c' THEN planner_id || '@' || config_id"
          " ELSE planner_id END, test"));
}

// Per family of the MRPB scenarios, the one whose first test is shortest, with dwa and
// teb_nlopt: a real suite of each family, so the people metrics have values too.
TEST(MrpbReport, TablesMatchTheDatabaseOnEachMrpbFamily) {
  MRPB_REQUIRE_DATA(data);
  const fs::path dir = mrpb::testing::freshDir("report");
  const auto imported = mrpb::importMrpb(data, dir / "imported");
  std::map<mrpb::ScenarioFamily, std::pair<double, mrpb::Scenario>> shortest;
  for (const auto& file : imported.scenario_files) {
    mrpb::Scenario s = mrpb::loadScenario(file);
    const auto& t = s.tests.front();
    const double d = std::hypot(t.goal.x - t.start.x, t.goal.y - t.start.y);
    auto [it, fresh] = shortest.try_emplace(s.family, d, s);
    if (!fresh && d < it->second.first) it->second = {d, std::move(s)};
  }
  mrpb::SuiteDef def = suiteOn({}, dir);
  def.scenarios.clear();
  for (auto& [family, entry] : shortest) {
    entry.second.tests.resize(1);
    def.scenarios.push_back(dir / "imported" / (entry.second.name + "_one_test.yaml"));
    mrpb::saveScenario(entry.second, def.scenarios.back());
  }
  ASSERT_EQ(def.scenarios.size(), 3u);
  def.planners = {{"dwa", {}}, {"teb_nlopt", {}}};
  ASSERT_EQ(mrpb::runSuite(def).ran, 6);
  ASSERT_EQ(runCli("report " + def.db.string() + " --out " + (dir / "report").string(),
                   dir / "report.txt"),
            0);
  mrpb::testing::expectReportMatchesDb(def.db, dir / "report");
  fs::remove_all(dir);
}

}  // namespace

// The OMPL benchmark log export: exact text for a hand-made database, the suite filter, and a
// round trip through OMPL's own parser (ompl_benchmark_statistics, Debian's ompl-demos).
#include <gtest/gtest.h>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

#include "mrpb/error.hpp"
#include "mrpb/ompl_export.hpp"
#include "mrpb/results_db.hpp"
#include "mrpb/version.hpp"
#include "sqlite_rows.hpp"
#include "test_scenes.hpp"

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const std::map<std::string, std::string> kAlpha = {{"gain", "2"}};

struct Paper {
  double d_o, p_o, T, C, f_ps, f_vs, S;
};

mrpb::EpisodeRecord record(const std::string& planner,
                           const std::map<std::string, std::string>& params,
                           const std::string& scenario, const std::string& test, std::uint64_t seed,
                           mrpb::Outcome outcome, std::vector<mrpb::LogRow> log, Paper m) {
  mrpb::EpisodeRecord r;
  r.key = {planner, mrpb::configId(params), "setup0", scenario, test, seed};
  r.suite = "unit";
  r.planner_version = "1.0";
  r.params = params;
  r.scenario_file = "/s/" + scenario + ".yaml";
  r.family = "static";
  r.started = r.finished = "2026-01-01T00:00:0" + std::to_string(seed) + "+0000";
  r.result.outcome = outcome;
  r.result.call_status.assign(log.size(), 0);
  r.result.log = std::move(log);
  auto& x = r.result.metrics;
  x.d_o = m.d_o, x.p_o = m.p_o, x.T = m.T, x.C = m.C, x.f_ps = m.f_ps, x.f_vs = m.f_vs, x.S = m.S;
  return r;
}

mrpb::LogRow row(double t, double v, double d, double c) {
  return {t, 0.0, 0.0, 0.0, v, 0.0, d, c};
}

// Scenario "lane": alpha on test2 (seeds 1, 2) and test10, on two machines; scenario "hall":
// two parameter sets of beta; one more alpha episode in another suite.
std::filesystem::path handMadeDb(const std::filesystem::path& dir) {
  const mrpb::MachineInfo a{"hostA", "Test CPU", 4, "Linux"}, b{"hostB", "Other CPU", 2, "Linux"};
  mrpb::ResultsDb db(dir / "r.db");
  auto success = mrpb::Outcome::kSuccess;
  auto r = record("alpha", kAlpha, "lane", "test10", 1, success,
                  {row(0, 0, 0.5, 0.001), row(0.2, 0.25, 0.75, 0.002)},
                  {0.5, 0, 0.2, 0.0015, 0, 1.25, 0.05});
  r.result.time_limit = 40, r.result.wall_time = 0.5;
  db.insert(r, a);
  r = record("alpha", kAlpha, "lane", "test2", 1, mrpb::Outcome::kCollision,
             {row(0, 0, 0.1, 0.004)}, {0.1, 100, 0, 0.004, 0, kNaN, 0});
  r.result.time_limit = 30, r.result.wall_time = 0.25;
  db.insert(r, a);
  r = record("alpha", kAlpha, "lane", "test2", 2, success,
             {row(0, 0, 0.4, 0.001), row(0.2, 0.5, kInf, 0.001)},
             {0.4, 0, 0.2, 0.001, 0, 2.5, 0.1});
  r.result.time_limit = 30, r.result.wall_time = 0.125;
  db.insert(r, b);
  for (const char* k : {"1", "2"})
    db.insert(record("beta", {{"k", k}}, "hall", "test1", 1, success, {row(0, 0, 1, 0.001)},
                     {1, 0, 0, 0.001, 0, 0, 0}),
              a);
  r = record("alpha", kAlpha, "lane", "test2", 3, success, {row(0, 0, 1, 0.001)},
             {1, 0, 0, 0.001, 0, 0, 0});
  r.suite = "other";
  db.insert(r, a);
  return dir / "r.db";
}

std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string expectedLane() {
  const std::string v(mrpb::version()), g(mrpb::gitRevision());
  return "mrpb version " + v +
         "\n"
         "Experiment lane\n"
         "3 experiment properties\n"
         "family TEXT = static\n"
         "scenario_file TEXT = /s/lane.yaml\n"
         "suite TEXT = unit\n"
         "Running on hostA,hostB\n"
         "Starting at 2026-01-01T00:00:01+0000\n"
         "<<<|\n"
         "mrpb closed-loop episodes of scenario lane (static)\n"
         "scenario file: /s/lane.yaml\n"
         "suite: unit\n"
         "run by mrpb " +
         v + " (git " + g +
         ")\n"
         "test 1 = test2\n"
         "test 2 = test10\n"
         "run properties: time = T (s, simulated travel time), d_o (m), p_o (%), C (ms, mean "
         "plan() time),"
         " f_ps (m^2), f_vs (m/s^2), S (m), time_limit (s), wall_time (s)\n"
         "progress properties, one per plan() call: time = t (s, simulated), d (m, clearance),"
         " c (s, plan() time), v (m/s)\n"
         "|>>>\n"
         "<<<|\n"
         "hostA: Test CPU, 4 hardware threads\n"
         "hostB: Other CPU, 2 hardware threads\n"
         "|>>>\n"
         "1,2 is the random seed\n"
         "40 seconds per run\n"
         "-1 MB per run\n"
         "3 runs per planner\n"
         "0.875 seconds spent to collect the data\n"
         "1 enum types\n"
         "status|success|collision|timeout|no progress|planner error|invalid command|crash|hang\n"
         "1 planners\n"
         "alpha\n"
         "4 common properties\n"
         "planner_id = alpha\n"
         "planner_version = 1.0\n"
         "config_id = " +
         mrpb::configId(kAlpha) +
         "\n"
         "gain = 2\n"
         "13 properties for each run\n"
         "time REAL\nsolved BOOLEAN\nstatus ENUM\nd_o REAL\np_o REAL\nC REAL\nf_ps REAL\nf_vs "
         "REAL\nS REAL\n"
         "seed INTEGER\ntest INTEGER\ntime_limit REAL\nwall_time REAL\n"
         "3 runs\n"
         "0; 0; 1; 0.1; 100; 4; 0; ; 0; 1; 1; 30; 0.25; \n"
         "0.2; 1; 0; 0.4; 0; 1; 0; 2.5; 0.1; 2; 1; 30; 0.125; \n"
         "0.2; 1; 0; 0.5; 0; 1.5; 0; 1.25; 0.05; 1; 2; 40; 0.5; \n"
         "4 progress properties for each run\n"
         "time REAL\nd REAL\nc REAL\nv REAL\n"
         "3 runs\n"
         "0,0.1,0.004,0,;\n"
         "0,0.4,0.001,0,;0.2,,0.001,0.5,;\n"
         "0,0.5,0.001,0,;0.2,0.75,0.002,0.25,;\n"
         ".\n";
}

TEST(OmplExport, WritesTheExactLogOfAHandMadeDatabase) {
  const auto dir = mrpb::testing::freshDir("ompl");
  const auto files = mrpb::exportOmpl(handMadeDb(dir), dir / "out", {"unit"});
  ASSERT_EQ(files,
            (std::vector<std::filesystem::path>{dir / "out/hall.log", dir / "out/lane.log"}));
  EXPECT_EQ(readText(files[1]), expectedLane());
}

TEST(OmplExport, NamesAPlannerByItsConfigOnlyWhenItHasSeveral) {
  const auto dir = mrpb::testing::freshDir("ompl");
  const auto files = mrpb::exportOmpl(handMadeDb(dir), dir / "out");
  const std::string hall = readText(files[0]);
  EXPECT_NE(hall.find("\n2 planners\nbeta@" + mrpb::configId({{"k", "1"}}) + "\n"),
            std::string::npos);
  EXPECT_NE(hall.find("\n.\nbeta@" + mrpb::configId({{"k", "2"}}) + "\n"), std::string::npos);
  EXPECT_NE(hall.find("\nk = 2\n"), std::string::npos);
  const std::string lane = readText(files[1]);  // no suite filter: the "other" episode too
  EXPECT_NE(lane.find("\nsuite TEXT = other,unit\n"), std::string::npos);
  EXPECT_NE(lane.find("\n1,2,3 is the random seed\n"), std::string::npos);
  EXPECT_NE(lane.find("\n4 runs\n"), std::string::npos);
}

TEST(OmplExport, RefusesAMissingDatabaseAndAnEmptySelection) {
  const auto dir = mrpb::testing::freshDir("ompl");
  EXPECT_THROW(mrpb::exportOmpl(dir / "none.db", dir / "out"), mrpb::Error);
  try {
    mrpb::exportOmpl(handMadeDb(dir), dir / "out", {"nosuch"});
    FAIL() << "expected mrpb::Error";
  } catch (const mrpb::Error& e) {
    EXPECT_NE(std::string(e.what()).find("r.db: no episodes of suite 'nosuch'"), std::string::npos)
        << e.what();
  }
}

using Rows = std::vector<std::string>;
using mrpb::testing::queryRows;

TEST(OmplExport, OmplsOwnParserReadsEveryRunAndProgressSample) {
  const char* parser = "/usr/bin/ompl_benchmark_statistics";
  if (!std::filesystem::exists(parser))
    GTEST_SKIP() << parser << " not found (Debian package ompl-demos)";
  const auto dir = mrpb::testing::freshDir("ompl");
  const auto files = mrpb::exportOmpl(handMadeDb(dir), dir / "out", {"unit"});
  const auto sql = dir / "ompl.db";
  const std::string cmd = std::string(parser) + " " + files[0].string() + " " + files[1].string() +
                          " -d " + sql.string() + " > " + (dir / "parser.txt").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << readText(dir / "parser.txt");
  EXPECT_EQ(readText(dir / "parser.txt").find("Ignoring duplicate progress"), std::string::npos);
  EXPECT_EQ(
      queryRows(
          sql,
          "SELECT name, hostname, seed, timelimit, memorylimit, runcount, totaltime, family, suite,"
          " version FROM experiments ORDER BY id"),
      (Rows{"hall|hostA|1|0.0|-1.0|1|0.0|static|unit|mrpb " + std::string(mrpb::version()),
            "lane|hostA,hostB|1,2|40.0|-1.0|3|0.875|static|unit|mrpb " +
                std::string(mrpb::version())}));
  EXPECT_EQ(queryRows(sql, "SELECT name FROM plannerConfigs ORDER BY id"),
            (Rows{"beta@" + mrpb::configId({{"k", "1"}}), "beta@" + mrpb::configId({{"k", "2"}}),
                  "alpha"}));
  EXPECT_EQ(
      queryRows(sql,
                "SELECT time, solved, status, d_o, p_o, C, f_ps, f_vs, S, seed, test, time_limit, "
                "wall_time"
                " FROM runs WHERE experimentid = 2 ORDER BY id"),
      (Rows{"0.0|0|1|0.1|100.0|4.0|0.0|NULL|0.0|1|1|30.0|0.25",
            "0.2|1|0|0.4|0.0|1.0|0.0|2.5|0.1|2|1|30.0|0.125",
            "0.2|1|0|0.5|0.0|1.5|0.0|1.25|0.05|1|2|40.0|0.5"}));
  EXPECT_EQ(queryRows(sql, "SELECT COUNT(*) FROM runs"), Rows{"5"});
  EXPECT_EQ(
      queryRows(sql,
                "SELECT r.id, COUNT(*), MIN(p.time), MAX(p.time), COUNT(p.d) FROM progress p"
                " JOIN runs r ON r.id = p.runid GROUP BY r.id ORDER BY r.id"),
      (Rows{"1|1|0.0|0.0|1", "2|1|0.0|0.0|1", "3|1|0.0|0.0|1", "4|2|0.0|0.2|1", "5|2|0.0|0.2|2"}));
  EXPECT_EQ(
      queryRows(sql, "SELECT value, description FROM enums WHERE name = 'status' ORDER BY value"),
      (Rows{"0|success", "1|collision", "2|timeout", "3|no progress", "4|planner error",
            "5|invalid command", "6|crash", "7|hang"}));
  EXPECT_EQ(queryRows(sql, "SELECT COUNT(*) FROM bestPlannerConfigs"),
            Rows{"3"});  // its views work on our columns
}

}  // namespace

// Reading a results database written by ResultsDb: metric_info, episodes, presets, nulls, and
// analysis.json.
#include <gtest/gtest.h>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "mrpb/analysis.hpp"
#include "mrpb/error.hpp"
#include "mrpb/machine_info.hpp"
#include "mrpb/results_db.hpp"
#include "mrpb/sqlite_db.hpp"
#include "test_scenes.hpp"

namespace {

namespace fs = std::filesystem;

mrpb::EpisodeRecord record(const std::string& planner, const std::string& test,
                           mrpb::Outcome outcome) {
  mrpb::EpisodeRecord r;
  r.key = {planner, mrpb::configId({{"p", planner}}), "a1b2c3d4e5f6", "corridor", test, 1};
  r.suite = "unit";
  r.planner_version = "1";
  r.family = "static";
  r.started = r.finished = "2026-01-01T00:00:00+0000";
  r.result.outcome = outcome;
  for (int i = 0; i <= 10; ++i)
    r.result.log.push_back({0.5 * i, 0.1 * i, 0.0, 0.0, 0.2, 0.0, 0.5, 0.001});
  r.result.metrics = mrpb::computeMetrics(r.result.log, {}, outcome == mrpb::Outcome::kSuccess);
  return r;
}

fs::path twoPlannerDb(const fs::path& dir) {
  const fs::path file = dir / "r.db";
  mrpb::ResultsDb db(file);
  db.insert(record("dwa", "test1", mrpb::Outcome::kSuccess), mrpb::currentMachine());
  db.insert(record("teb", "test1", mrpb::Outcome::kSuccess), mrpb::currentMachine());
  db.insert(record("teb", "test2", mrpb::Outcome::kCollision), mrpb::currentMachine());
  return file;
}

void exec(const fs::path& file, const std::string& sql) {
  mrpb::SqliteDb(file, mrpb::SqliteDb::Mode::kReadWriteCreate).exec(sql);
}

TEST(ReadResults, ReadsTheRegistryAndEveryEpisode) {
  const auto dir = mrpb::testing::freshDir("analysis");
  const mrpb::Results r = mrpb::readResults(twoPlannerDb(dir));
  const auto registry = mrpb::metricRegistry();
  ASSERT_EQ(r.metrics.size(), registry.size());
  for (std::size_t i = 0; i < registry.size(); ++i) {
    EXPECT_EQ(r.metrics[i].name, registry[i].name);
    EXPECT_EQ(r.metrics[i].unit, registry[i].unit);
    EXPECT_EQ(r.metrics[i].better, registry[i].better);
    EXPECT_EQ(r.metrics[i].paper, registry[i].paper);
  }
  ASSERT_EQ(r.episodes.size(), 3u);
  const mrpb::EpisodeRow& e = r.episodes[0];
  EXPECT_EQ(e.label, "dwa");
  EXPECT_EQ(e.preset, "");
  EXPECT_EQ(e.setup_id, "a1b2c3d4e5f6");
  EXPECT_EQ(e.scenario, "corridor");
  EXPECT_EQ(e.test, "test1");
  EXPECT_EQ(e.family, "static");
  EXPECT_EQ(e.seed, 1u);
  EXPECT_TRUE(e.succeeded());
  EXPECT_DOUBLE_EQ(e.metric("T"), 5.0);
  EXPECT_DOUBLE_EQ(e.metric("C"), 1.0);      // ms, as metric_info says
  EXPECT_TRUE(std::isnan(e.metric("spl")));  // no shortest path: stored as null
  EXPECT_TRUE(std::isnan(e.metric("no_such_metric")));
  EXPECT_EQ(r.episodes[2].outcome, "collision");
}

TEST(ReadResults, LabelsByPresetAndSetupWhereTheDatabaseHoldsSeveral) {
  const auto dir = mrpb::testing::freshDir("analysis");
  const fs::path file = twoPlannerDb(dir);
  exec(file,
       "UPDATE episodes SET preset = CASE planner_id WHEN 'dwa' THEN 'paper' ELSE 'none' END");
  EXPECT_EQ(mrpb::labelsOf(mrpb::readResults(file).episodes),
            (std::vector<std::string>{"dwa[paper]", "teb[none]"}));
  // teb's two tests under two setups (say, with and without noise) are two experiments.
  exec(file, "UPDATE episodes SET setup_id = 'ffffff000000' WHERE test = 'test2'");
  EXPECT_EQ(mrpb::labelsOf(mrpb::readResults(file).episodes),
            (std::vector<std::string>{"dwa[paper]", "teb[none]#a1b2c3", "teb[none]#ffffff"}));
}

TEST(ReadResults, ReadsADatabaseFromBeforePresetsAsOnePresetAndOneSetup) {
  const auto dir = mrpb::testing::freshDir("analysis");
  const fs::path file = twoPlannerDb(dir);
  exec(file, "ALTER TABLE episodes DROP COLUMN preset; ALTER TABLE episodes DROP COLUMN setup_id");
  const mrpb::Results r = mrpb::readResults(file);
  ASSERT_EQ(r.episodes.size(), 3u);
  EXPECT_EQ(r.episodes[1].preset, "");
  EXPECT_EQ(r.episodes[1].setup_id, "");
  EXPECT_EQ(mrpb::labelsOf(r.episodes), (std::vector<std::string>{"dwa", "teb"}));
}

TEST(ReadResults, RefusesWhatIsNotAResultsDatabase) {
  const auto dir = mrpb::testing::freshDir("analysis");
  EXPECT_THROW(mrpb::readResults(dir / "missing.db"), mrpb::Error);
  exec(dir / "other.db", "CREATE TABLE t (x)");
  EXPECT_THROW(mrpb::readResults(dir / "other.db"), mrpb::Error);
}

TEST(AnalysisJson, HoldsRegistryLabelsFamiliesAndEveryOrderedPair) {
  const auto dir = mrpb::testing::freshDir("analysis");
  const fs::path db = twoPlannerDb(dir);
  mrpb::writeAnalysisJson(db, dir / "out" / "analysis.json");
  std::ifstream in(dir / "out" / "analysis.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("format"), 1);
  EXPECT_EQ(j.at("definitions").at("bootstrap").at("seed"), mrpb::kReportSeed);
  EXPECT_EQ(j.at("metrics").size(), mrpb::metricRegistry().size());
  EXPECT_EQ(j.at("metrics")[0].at("name"), "d_o");
  EXPECT_EQ(j.at("metrics")[0].at("better"), "higher");
  ASSERT_EQ(j.at("labels").size(), 2u);
  EXPECT_EQ(j.at("labels")[1].at("label"), "teb");
  EXPECT_EQ(j.at("labels")[1].at("episodes"), 2);
  EXPECT_EQ(j.at("episode_labels").size(), 3u);
  ASSERT_EQ(j.at("families").size(), 2u);  // static, all
  const auto& teb = j.at("families")[0].at("labels")[1];
  EXPECT_EQ(teb.at("successes"), 1);
  EXPECT_DOUBLE_EQ(teb.at("success_rate").get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(teb.at("metrics").at("T").at("median").get<double>(), 5.0);
  EXPECT_TRUE(teb.at("metrics").at("spl").at("median").is_null());
  ASSERT_EQ(j.at("paired").size(), 2u);
  const auto& p = j.at("paired")[0];
  EXPECT_EQ(p.at("a"), "dwa");
  EXPECT_EQ(p.at("common"), 1);
  EXPECT_EQ(p.at("metrics").at("T").at("ties"), 1);  // the same log: equal T
  EXPECT_DOUBLE_EQ(p.at("metrics").at("T").at("median").get<double>(), 0.0);
}

}  // namespace

// Suites: isolation of misbehaving plugins, resume after a kill, and shards that merge back.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <map>
#include <thread>

#include "mrpb/preset.hpp"
#include "mrpb/results_db.hpp"
#include "mrpb/suite.hpp"
#include "test_scenes.hpp"

namespace {

const std::filesystem::path kTestPlugins = MRPB_TEST_PLUGIN_DIR;

std::map<std::string, std::string> outcomesByPlanner(const std::filesystem::path& db) {
  std::map<std::string, std::string> out;
  mrpb::SqliteDb h(db, mrpb::SqliteDb::Mode::kReadOnly);
  mrpb::SqliteStatement s = h.prepare("SELECT planner_id, outcome FROM episodes");
  while (s.step()) out[s.text(0)] = s.text(1);
  return out;
}

int count(const std::filesystem::path& db, const char* sql) {
  try {  // 0 until the suite has created the file and its tables
    mrpb::SqliteDb h(db, mrpb::SqliteDb::Mode::kReadOnly, 2000);
    mrpb::SqliteStatement s = h.prepare(sql);
    return s.step() ? s.integer(0) : 0;
  } catch (const mrpb::SqliteError&) {
    return 0;
  }
}

mrpb::SuiteDef corridorSuite(const std::filesystem::path& dir, int tests) {
  mrpb::SuiteDef def;
  def.scenarios = {mrpb::testing::writeCorridorScenario(dir, tests)};
  def.db = dir / "results.db";
  def.progress = false;
  return def;
}

TEST(Suite, CrashHangAndNanFailOnlyTheirOwnEpisodes) {
  auto dir = mrpb::testing::freshDir("suite");
  mrpb::SuiteDef def = corridorSuite(dir, 1);
  def.planners = {{"pure_pursuit_c", {}}, {"test_crash", {}}, {"test_hang", {}}, {"test_nan", {}}};
  def.plugin_files = {kTestPlugins / "libtest_crash.so", kTestPlugins / "libtest_hang.so",
                      kTestPlugins / "libtest_nan.so"};
  def.jobs = 2;
  def.limits.wall_limit = 3.0;
  const mrpb::SuiteSummary s = mrpb::runSuite(def);
  EXPECT_EQ(s.ran, 4);
  EXPECT_EQ(s.succeeded, 1);
  const auto outcomes = outcomesByPlanner(def.db);
  EXPECT_EQ(outcomes.at("pure_pursuit_c"), "success");
  EXPECT_EQ(outcomes.at("test_crash"), "crash");
  EXPECT_EQ(outcomes.at("test_hang"), "hang");
  EXPECT_EQ(outcomes.at("test_nan"), "invalid_command");
}

// Every episode records its preset and setup; another setup is another episode, never a rerun
// skipped as done, and the preset's parameters are in the recorded parameter set.
TEST(Suite, EpisodesRecordTheirPresetAndAnotherSetupIsAnotherEpisode) {
  auto dir = mrpb::testing::freshDir("suite");
  mrpb::SuiteDef def = corridorSuite(dir, 1);
  def.planners = {{"dwa", {}}};
  def.setup.preset = mrpb::loadPreset("paper");
  EXPECT_EQ(mrpb::runSuite(def).ran, 1);
  EXPECT_EQ(mrpb::runSuite(def).skipped, 1);
  def.setup.supervision = false;
  EXPECT_EQ(mrpb::runSuite(def).ran, 1);
  def.setup.preset = mrpb::loadPreset("mrpb-files");
  EXPECT_EQ(mrpb::runSuite(def).ran, 1);
  EXPECT_EQ(count(def.db, "SELECT COUNT(DISTINCT setup_id) FROM episodes"), 3);
  EXPECT_EQ(count(def.db,
                  "SELECT COUNT(*) FROM episodes WHERE preset = 'paper' AND "
                  "json_extract(params_json, '$.min_vel_x') = '-0.2' AND "
                  "json_extract(setup_json, '$.costmaps.local_resolution') = 0.1"),
            2);
  EXPECT_EQ(count(def.db,
                  "SELECT COUNT(*) FROM episodes WHERE preset = 'mrpb-files' AND "
                  "json_extract(params_json, '$.min_vel_x') = '0.0'"),
            1);
  EXPECT_EQ(count(def.db, "SELECT COUNT(*) FROM episodes WHERE key LIKE '%/' || setup_id || '/%'"),
            3);
}

TEST(Suite, ShardsPartitionTheEpisodesAndMergeBack) {
  auto dir = mrpb::testing::freshDir("suite");
  mrpb::SuiteDef def = corridorSuite(dir, 5);
  def.planners = {{"pure_pursuit_c", {}}};
  int total = 0;
  for (int k = 1; k <= 2; ++k) {
    def.shard_index = k;
    def.shard_count = 2;
    def.db = dir / ("shard" + std::to_string(k) + ".db");
    total += mrpb::runSuite(def).ran;
  }
  EXPECT_EQ(total, 5);
  mrpb::ResultsDb merged(dir / "merged.db");
  EXPECT_EQ(merged.mergeFrom(dir / "shard1.db") + merged.mergeFrom(dir / "shard2.db"), 5);
  EXPECT_EQ(count(dir / "merged.db", "SELECT COUNT(DISTINCT test) FROM episodes"), 5);
}

// Runs `mrpb suite` in its own process group, so the test can kill it with its workers.
pid_t startSuite(const std::filesystem::path& scenario, const std::filesystem::path& db) {
  pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    execl(MRPB_CLI, MRPB_CLI, "suite", "--planners", "pure_pursuit_c", "--scenarios",
          scenario.c_str(), "--db", db.c_str(), "--jobs", "1", "--quiet",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  setpgid(pid, pid);
  return pid;
}

TEST(Suite, AKilledSuiteResumesWithNothingLostOrRepeated) {
  auto dir = mrpb::testing::freshDir("suite");
  const auto scenario = mrpb::testing::writeCorridorScenario(dir, 8);
  const auto db = dir / "results.db";
  pid_t pid = startSuite(scenario, db);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  int status = 0;
  bool exited = false;
  while (!exited && count(db, "SELECT COUNT(*) FROM episodes") < 2 &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    exited = waitpid(pid, &status, WNOHANG) == pid;
  }
  ASSERT_FALSE(exited) << "the suite stopped on its own";
  kill(-pid, SIGKILL);
  waitpid(pid, &status, 0);
  const int before = count(db, "SELECT COUNT(*) FROM episodes");
  ASSERT_GE(before, 2);
  ASSERT_LT(before, 8) << "the suite finished before it could be killed";
  const int first_calls = count(db, "SELECT COUNT(*) FROM calls WHERE episode_id = 1");

  pid = startSuite(scenario, db);
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_EQ(count(db, "SELECT COUNT(*) FROM episodes"), 8);
  EXPECT_EQ(count(db, "SELECT COUNT(DISTINCT key) FROM episodes"), 8);
  EXPECT_EQ(count(db, "SELECT COUNT(*) FROM calls WHERE episode_id = 1"), first_calls);
  EXPECT_EQ(count(db, "SELECT COUNT(*) FROM episodes WHERE outcome = 'success'"), 8);
}

}  // namespace

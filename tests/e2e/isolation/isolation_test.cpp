// A suite of each hostile plugin beside DWA: the hostile planner's episodes fail with a clear
// outcome and message, DWA's succeed, the database stays sound, no process is left behind, and
// the suite ends within its limits.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>

#include "isolation_support.hpp"
#include "mrpb/error.hpp"
#include "mrpb/record_codec.hpp"
#include "mrpb/suite.hpp"
#include "test_scenes.hpp"

namespace mrpb::testing {
namespace {

using ::testing::HasSubstr;

struct HostileCase {
  const char* behaviour;  // the plugin: libhostile_<behaviour>.so, id hostile_<behaviour>
  const char* outcome;
  const char* detail;  // a part of the episode's detail
};

std::ostream& operator<<(std::ostream& os, const HostileCase& c) { return os << c.behaviour; }

// A finished report of a successful DWA episode, as a plugin that knows the protocol would forge.
void writeForgedRecord(const std::filesystem::path& file) {
  EpisodeRecord r;
  r.key = {"dwa", "000000000000", "x", "corridor", "test1", 1};
  r.result.outcome = Outcome::kSuccess;
  r.result.detail = "forged";
  for (int i = 0; i < 5; ++i) r.result.log.push_back({99.0 * i / 4, 1.0, 1.0, 0.0, 0.3, 0.0, 1.0});
  r.result.call_status.assign(5, 0);
  std::ofstream(file) << encodeRecord(r);
}

class HostileSuite : public ::testing::TestWithParam<HostileCase> {};

TEST_P(HostileSuite, FailsOnlyItsOwnEpisodes) {
  const HostileCase& c = GetParam();
  const std::string id = std::string("hostile_") + c.behaviour;
#if defined(__SANITIZE_ADDRESS__)
  if (id == "hostile_memory_hog") GTEST_SKIP() << "ASan builds cannot limit address space";
#endif
  const auto dir = freshDir("isolation");
  const auto pid_file = dir / "pids.txt";
  setenv("MRPB_TEST_PID_FILE", pid_file.c_str(), 1);
  setenv("MRPB_TEST_FORGED_RECORD", (dir / "forged.record").c_str(), 1);
  writeForgedRecord(dir / "forged.record");

  SuiteDef def =
      corridorSuite(dir, {{"dwa", {}}, {id, {}}}, {kHostilePlugins / ("lib" + id + ".so")});
  def.jobs = 2;
  def.limits.wall_limit = 12.0;
  def.limits.cpu_limit = 6.0;
  def.limits.memory_limit = 512ull << 20;  // page faults are slow here: 1 GiB took 2 s of CPU
  const auto t0 = std::chrono::steady_clock::now();
  const SuiteSummary s = runSuite(def);
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  EXPECT_EQ(s.ran, 2);
  EXPECT_LT(took, 40.0) << "the suite ran past its limits";
  const auto rows = episodeRows(def.db);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows.at("dwa").outcome, "success") << rows.at("dwa").detail;
  EXPECT_NE(rows.at("dwa").detail, "forged");
  EXPECT_EQ(rows.at(id).outcome, c.outcome) << rows.at(id).detail;
  EXPECT_THAT(rows.at(id).detail, HasSubstr(c.detail));
  EXPECT_EQ(integrityCheck(def.db), "ok");
  EXPECT_THAT(childrenOf(getpid()), ::testing::IsEmpty()) << "a process of the suite is left";
  for (pid_t pid : pidsIn(pid_file)) EXPECT_FALSE(alive(pid)) << "a forked sleeper survived";
}

INSTANTIATE_TEST_SUITE_P(
    Attacks, HostileSuite,
    ::testing::Values(
        HostileCase{"create_crash", "crash",
                    "while creating the planner, the worker died of signal SIGSEGV"},
        HostileCase{"create_hang", "hang", "while creating the planner, the worker exceeded the"},
        HostileCase{"create_null", "planner_error", "create() returned NULL"},
        HostileCase{"stats_null", "success", "goal reached"},
        HostileCase{"stats_huge", "success", "goal reached"},
        HostileCase{"fork", "success", "goal reached"},
        HostileCase{"fd_scribble", "crash", "before reporting"},
        HostileCase{"forge", "success", "forged"},  // a plugin can lie about its own episode
        HostileCase{"memory_hog", "oom", "ran out of its memory limit of 512.0 MiB"},
        HostileCase{"huge_error", "planner_error", "[cut at 4096 bytes]"},
        HostileCase{"exit_in_plan", "crash", "the worker exited with status 0 before reporting"},
        HostileCase{"thread", "success", "goal reached"},
        HostileCase{"logging", "success", "goal reached"}),
    [](const auto& test) { return std::string(test.param.behaviour); });

TEST(HostileSuite, TextAndTablesAPluginHandsBackAreCapped) {
  const auto dir = freshDir("isolation");
  SuiteDef def = corridorSuite(
      dir,
      {{"hostile_huge_error", {}},
       {"hostile_stats_huge", {}},
       {"hostile_stats_null", {}},
       {"hostile_logging", {}}},
      {kHostilePlugins / "libhostile_huge_error.so", kHostilePlugins / "libhostile_stats_huge.so",
       kHostilePlugins / "libhostile_stats_null.so", kHostilePlugins / "libhostile_logging.so"});
  def.jobs = 2;
  runSuite(def);
  const auto rows = episodeRows(def.db);
  EXPECT_LT(rows.at("hostile_huge_error").detail.size(), 5000u);
  EXPECT_LT(std::filesystem::file_size(def.db), 4u << 20);
  EXPECT_EQ(rows.at("hostile_stats_huge").stat_count, 256);
  EXPECT_THAT(rows.at("hostile_stats_huge").log,
              HasSubstr("declares 1073741824 statistics; the first 256 are kept"));
  EXPECT_THAT(rows.at("hostile_stats_null").log, HasSubstr("has a NULL function: ignored"));
  // Log lines name their episode, and the episode keeps them.
  EXPECT_THAT(rows.at("hostile_logging").log,
              HasSubstr("[hostile_logging corridor/test1 seed 1] warning: a warning from the "
                        "hostile planner"));
}

// The same library path with other bytes is another build: resume reruns its episodes, unless
// told to keep them.
TEST(HostileSuite, ResumeRerunsTheEpisodesOfARebuiltPlanner) {
  const auto dir = freshDir("isolation");
  const auto library = dir / "librebuilt.so";
  const auto build = [&](const char* which) {
    std::filesystem::copy_file(kHostilePlugins / which, library,
                               std::filesystem::copy_options::overwrite_existing);
  };
  SuiteDef def = corridorSuite(dir, {{"rebuilt", {}}}, {library});

  build("libhostile_rebuilt_v1.so");
  EXPECT_EQ(runSuite(def).ran, 1);
  EXPECT_EQ(episodeRows(def.db).at("rebuilt").outcome, "success");
  EXPECT_EQ(runSuite(def).skipped, 1);  // same build: done

  build("libhostile_nan_later.so");
  const SuiteSummary again = runSuite(def);
  EXPECT_EQ(again.ran, 1);
  EXPECT_EQ(again.rerun_for_build, 1);
  EXPECT_THAT(describe(again), HasSubstr("1 again, as their planner's library changed"));
  EXPECT_EQ(episodeRows(def.db).at("rebuilt").outcome, "invalid_command");
  EXPECT_EQ(episodeRows(def.db).size(), 1u);

  build("libhostile_rebuilt_v1.so");
  def.keep_old_builds = true;
  EXPECT_EQ(runSuite(def).skipped, 1);
  EXPECT_EQ(episodeRows(def.db).at("rebuilt").outcome, "invalid_command");
}

TEST(HostileSuite, ABadParameterStopsTheSuiteBeforeAnythingRuns) {
  const auto dir = freshDir("isolation");
  SuiteDef def = corridorSuite(dir, {{"dwa", {{"max_vel_x", "fast"}}}});
  try {
    runSuite(def);
    FAIL() << "a bad parameter was accepted";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("max_vel_x"));
  }
  EXPECT_FALSE(std::filesystem::exists(def.db));
}

}  // namespace
}  // namespace mrpb::testing

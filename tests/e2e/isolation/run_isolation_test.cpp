// `mrpb run` runs its episode in a worker: a planner that crashes, exits or hangs still leaves
// an output folder that says what happened and when, with the log up to its last call.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <nlohmann/json.hpp>

#include "isolation_support.hpp"
#include "process.hpp"
#include "test_scenes.hpp"

namespace mrpb::testing {
namespace {

using ::testing::HasSubstr;

struct RunOutput {
  ProcessResult process;
  nlohmann::json summary;
  std::size_t log_rows = 0;
  double seconds = 0.0;
};

RunOutput runPlanner(const std::filesystem::path& dir, const std::string& planner,
                     const std::filesystem::path& plugin, std::vector<std::string> extra = {}) {
  writeCorridorScenario(dir, 1);
  std::vector<std::string> argv = {MRPB_CLI,     "run",
                                   "--planner",  planner,
                                   "--plugin",   plugin.string(),
                                   "--scenario", (dir / "corridor.yaml").string(),
                                   "--out",      (dir / "out").string()};
  argv.insert(argv.end(), extra.begin(), extra.end());
  RunOutput r;
  const auto t0 = std::chrono::steady_clock::now();
  r.process = runProcess(argv, dir);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (std::filesystem::exists(dir / "out" / "summary.json"))
    r.summary = nlohmann::json::parse(readWholeFile(dir / "out" / "summary.json"));
  const std::string csv = readWholeFile(dir / "out" / "log.csv");
  r.log_rows =
      csv.empty() ? 0 : static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')) - 1;
  return r;
}

TEST(RunIsolation, ASegfaultLeavesTheOutputWithTheLogUpToTheLastCall) {
  const auto dir = freshDir("run-isolation");
  const RunOutput r = runPlanner(dir, "test_crash", kTestPlugins / "libtest_crash.so");
  EXPECT_EQ(r.process.status, 0) << r.process.err;
  EXPECT_THAT(r.process.out, HasSubstr("outcome  crash"));
  EXPECT_EQ(r.summary.at("outcome"), "crash");
  EXPECT_THAT(r.summary.at("detail").get<std::string>(),
              HasSubstr("the worker died of signal SIGSEGV (Segmentation fault) before reporting "
                        "after call 2 (t = 0.2"));
  EXPECT_EQ(r.log_rows, 2u);  // the crash came in the third call
}

TEST(RunIsolation, ExitInPlanIsACrashThatSaysSo) {
  const auto dir = freshDir("run-isolation");
  const RunOutput r =
      runPlanner(dir, "hostile_exit_in_plan", kHostilePlugins / "libhostile_exit_in_plan.so");
  EXPECT_EQ(r.process.status, 0) << r.process.err;
  EXPECT_EQ(r.summary.at("outcome"), "crash");
  EXPECT_THAT(r.summary.at("detail").get<std::string>(),
              HasSubstr("the worker exited with status 0 before reporting"));
}

TEST(RunIsolation, AHangEndsAtTheWallLimit) {
  const auto dir = freshDir("run-isolation");
  const RunOutput r =
      runPlanner(dir, "test_hang", kTestPlugins / "libtest_hang.so", {"--wall-limit", "2"});
  EXPECT_EQ(r.summary.at("outcome"), "hang");
  EXPECT_THAT(r.summary.at("detail").get<std::string>(),
              HasSubstr("exceeded the wall-clock limit of 2 s"));
  EXPECT_LT(r.seconds, 15.0);
}

TEST(RunIsolation, AThreadLeftRunningDoesNotSpoilTheExit) {
  const auto dir = freshDir("run-isolation");
  const RunOutput r = runPlanner(dir, "hostile_thread", kHostilePlugins / "libhostile_thread.so");
  EXPECT_EQ(r.process.status, 0) << r.process.err;
  EXPECT_EQ(r.summary.at("outcome"), "success");
  EXPECT_GT(r.log_rows, 10u);
}

TEST(RunIsolation, PluginLogLinesAreKeptInTheOutputFolder) {
  const auto dir = freshDir("run-isolation");
  const RunOutput r = runPlanner(dir, "hostile_logging", kHostilePlugins / "libhostile_logging.so");
  EXPECT_EQ(r.summary.at("outcome"), "success");
  EXPECT_THAT(readWholeFile(dir / "out" / "worker.log"),
              HasSubstr("[hostile_logging corridor/test1 seed 1] warning: a warning"));
  const auto quiet_dir = freshDir("run-isolation-quiet");
  const RunOutput quiet =
      runPlanner(quiet_dir, "hostile_logging", kHostilePlugins / "libhostile_logging.so",
                 {"--log-level", "error"});
  EXPECT_FALSE(std::filesystem::exists(quiet_dir / "out" / "worker.log"));
  EXPECT_EQ(quiet.summary.at("outcome"), "success");
}

TEST(RunIsolation, InProcessStillWorksForADebugger) {
  const auto dir = freshDir("run-isolation");
  const RunOutput r = runPlanner(dir, "hostile_logging", kHostilePlugins / "libhostile_logging.so",
                                 {"--in-process"});
  EXPECT_EQ(r.summary.at("outcome"), "success");
}

TEST(RunIsolation, ABareFileNameIsAFileInTheCurrentFolder) {
  const auto dir = freshDir("run-isolation");
  std::filesystem::copy_file(kHostilePlugins / "libhostile_thread.so", dir / "libmine.so");
  writeCorridorScenario(dir, 1);
  const ProcessResult p = runProcess({MRPB_CLI, "run", "--planner", "hostile_thread", "--plugin",
                                      "libmine.so", "--scenario", "corridor.yaml", "--out", "out"},
                                     dir, {}, dir);
  EXPECT_EQ(p.status, 0) << p.err;
  EXPECT_THAT(p.out, HasSubstr("outcome  success"));
}

TEST(RunIsolation, PluginsListsWhatLoadsAndSkipsWhatCrashesItsLoader) {
  const auto dir = freshDir("run-isolation");
  const ProcessResult p = runProcess({MRPB_CLI, "plugins", "--brief"}, dir,
                                     {"MRPB_PLUGIN_PATH=" + kHostilePlugins.string()});
  EXPECT_EQ(p.status, 0) << p.err;
  EXPECT_THAT(p.out, HasSubstr("hostile_fork"));
  EXPECT_THAT(p.err, HasSubstr("libhostile_load_crash.so: loading it failed: the loader died of "
                               "signal SIGSEGV"));
}

}  // namespace
}  // namespace mrpb::testing

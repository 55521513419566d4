// Cluster runs without a scheduler: the sbatch scripts are run by bash with a stand-in for
// mrpb that records its arguments; the status is read from hand-made shard databases and locks.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include <fstream>
#include <string>
#include <vector>

#include "mrpb/cluster_run.hpp"
#include "mrpb/error.hpp"
#include "mrpb/sqlite_db.hpp"
#include "mrpb/suite.hpp"
#include "process.hpp"
#include "test_scenes.hpp"

namespace {

using mrpb::ClusterRun;
using mrpb::ShardState;
using mrpb::SlurmOptions;
using mrpb::testing::readWholeFile;
using mrpb::testing::runProcess;

// A stand-in for mrpb: appends its arguments, one per line, then "--", to `calls`; as
// `mrpb merge --into FILE ...` it makes FILE.
std::filesystem::path fakeMrpb(const std::filesystem::path& dir) {
  const auto exe = dir / "fake-mrpb";
  std::ofstream(exe) << "#!/bin/bash\nprintf '%s\\n' \"$@\" -- >> " << (dir / "calls").string()
                     << "\nif [[ $1 == merge ]]; then touch \"$3\"; fi\n";
  std::filesystem::permissions(exe, std::filesystem::perms::owner_all);
  return exe;
}

ClusterRun sampleRun(const std::filesystem::path& dir) {
  ClusterRun run;
  run.command = "sweep";
  run.args = {"--planner=dwa", "--grid=sim_time=1.0,1.7", "--name=it's mine", "--quiet"};
  run.mrpb = fakeMrpb(dir);
  run.workdir = dir;
  run.dir = dir / "run";
  run.db = dir / "run" / "merged.db";
  run.shard_sizes = {3, 3, 2, 2};
  run.jobs = 2;
  return run;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// A shard database holding `episodes` distinct keys (all that the status reads).
void writeShardDb(const std::filesystem::path& file, int episodes) {
  std::string sql = "CREATE TABLE episodes (key TEXT);";
  for (int i = 0; i < episodes; ++i)
    sql += "INSERT INTO episodes VALUES ('k" + std::to_string(i) + "');";
  mrpb::SqliteDb(file, mrpb::SqliteDb::Mode::kReadWriteCreate).exec(sql);
}

TEST(ClusterRun, ShellQuoteSurvivesBash) {
  const auto dir = mrpb::testing::freshDir("cluster");
  const std::string hostile = "it's $HOME `x` \"q\" \\ *";
  const auto r = runProcess({"/bin/bash", "-c", "printf '%s' " + mrpb::shellQuote(hostile)}, dir);
  EXPECT_EQ(r.out, hostile);
}

TEST(ClusterRun, ArrayScriptAsksForARequeueableArrayOfTheShards) {
  const auto dir = mrpb::testing::freshDir("cluster");
  const std::string script = mrpb::slurmArrayScript(sampleRun(dir), SlurmOptions{});
  for (const char* line : {"#SBATCH --array=1-4", "#SBATCH --requeue", "#SBATCH --cpus-per-task=1",
                           "#SBATCH --open-mode=append", "#SBATCH --job-name=mrpb-run"})
    EXPECT_NE(script.find(std::string(line) + "\n"), std::string::npos) << line;
  EXPECT_NE(script.find("#SBATCH --chdir=" + dir.string() + "\n"), std::string::npos);
  EXPECT_EQ(script.find("--partition"), std::string::npos) << "the cluster's default";
  EXPECT_EQ(script.find("--time"), std::string::npos);
  const std::string set =
      mrpb::slurmArrayScript(sampleRun(dir), SlurmOptions{"gpu,cpu", "1-12:00:00", 4});
  for (const char* line :
       {"#SBATCH --partition=gpu,cpu", "#SBATCH --time=1-12:00:00", "#SBATCH --cpus-per-task=4"})
    EXPECT_NE(set.find(std::string(line) + "\n"), std::string::npos) << line;
}

TEST(ClusterRun, ArrayTaskRunsItsShardIntoItsOwnDatabase) {
  const auto dir = mrpb::testing::freshDir("cluster");
  const ClusterRun run = sampleRun(dir);
  mrpb::writeClusterRun(run, {});
  // SLURM_ARRAY_TASK_COUNT is not read: a resubmission of a few shards still runs shard 3 of 4.
  const auto r = runProcess({"/bin/bash", (run.dir / mrpb::kArrayScriptName).string()}, dir,
                            {"SLURM_ARRAY_TASK_ID=3", "SLURM_ARRAY_TASK_COUNT=1"});
  ASSERT_EQ(r.status, 0) << r.err;
  std::vector<std::string> want = {"sweep"};
  want.insert(want.end(), run.args.begin(), run.args.end());
  want.insert(want.end(),
              {"--shard", "3/4", "--db", (run.dir / "shard-3.db").string(), "--jobs", "2", "--"});
  EXPECT_EQ(lines(readWholeFile(dir / "calls")), want);
  EXPECT_TRUE(std::filesystem::exists(mrpb::shardLock(run.dir, 3)));
}

TEST(ClusterRun, MergeJobRebuildsTheMergedDatabaseThenReports) {
  const auto dir = mrpb::testing::freshDir("cluster");
  const ClusterRun run = sampleRun(dir);
  mrpb::writeClusterRun(run, {});
  writeShardDb(mrpb::shardDb(run.dir, 1), 3);
  writeShardDb(mrpb::shardDb(run.dir, 2), 1);
  const auto r = runProcess({"/bin/bash", (run.dir / mrpb::kMergeScriptName).string()}, dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string partial = run.db.string() + ".partial";
  EXPECT_EQ(lines(readWholeFile(dir / "calls")),
            (std::vector<std::string>{
                "merge", "--into", partial, mrpb::shardDb(run.dir, 1).string(),
                mrpb::shardDb(run.dir, 2).string(), "--", "report", run.db.string(), "--out",
                (run.dir / "report").string(), "--", "slurm", "status", run.dir.string(), "--"}));
  EXPECT_TRUE(std::filesystem::exists(run.db));
  EXPECT_FALSE(std::filesystem::exists(partial));
}

TEST(ClusterRun, MergeJobWithoutShardDatabasesFails) {
  const auto dir = mrpb::testing::freshDir("cluster");
  const ClusterRun run = sampleRun(dir);
  mrpb::writeClusterRun(run, {});
  const auto r = runProcess({"/bin/bash", (run.dir / mrpb::kMergeScriptName).string()}, dir);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("no shard database yet"), std::string::npos) << r.out;
}

TEST(ClusterRun, ManifestReadsBackAndGuardsTheFolder) {
  const auto dir = mrpb::testing::freshDir("cluster");
  ClusterRun run = sampleRun(dir);
  mrpb::writeClusterRun(run, {});
  const ClusterRun back = mrpb::readClusterRun(run.dir);
  EXPECT_EQ(back.command, run.command);
  EXPECT_EQ(back.args, run.args);
  EXPECT_EQ(back.db, run.db);
  EXPECT_EQ(back.shard_sizes, run.shard_sizes);
  // The same run with other resources rewrites the scripts; another run is refused.
  run.jobs = 8;
  EXPECT_NO_THROW(mrpb::writeClusterRun(run, SlurmOptions{"long", "90", 8}));
  EXPECT_NE(readWholeFile(run.dir / mrpb::kArrayScriptName).find("--partition=long"),
            std::string::npos);
  run.args.push_back("--seeds=2");
  try {
    mrpb::writeClusterRun(run, {});
    ADD_FAILURE() << "another run was written over the first";
  } catch (const mrpb::Error& e) {
    EXPECT_NE(std::string(e.what()).find("holds another run"), std::string::npos) << e.what();
  }
}

TEST(ClusterRun, ReadingAFolderWithoutManifestNamesTheFile) {
  const auto dir = mrpb::testing::freshDir("cluster");
  try {
    mrpb::readClusterRun(dir);
    ADD_FAILURE() << "no error";
  } catch (const mrpb::Error& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "manifest.json").string()), std::string::npos);
  }
  std::ofstream(dir / "manifest.json") << "{\"mrpb_cluster_run\": 1}";
  EXPECT_THROW(mrpb::readClusterRun(dir), mrpb::Error);
}

TEST(ClusterStatus, StateOfAShard) {
  EXPECT_EQ(mrpb::shardState(3, 3, false), ShardState::kDone);
  EXPECT_EQ(mrpb::shardState(3, 3, true), ShardState::kDone);
  EXPECT_EQ(mrpb::shardState(1, 3, true), ShardState::kRunning);
  EXPECT_EQ(mrpb::shardState(0, 3, true), ShardState::kRunning);
  EXPECT_EQ(mrpb::shardState(1, 3, false), ShardState::kMissing);
  EXPECT_EQ(mrpb::shardState(0, 3, false), ShardState::kMissing);
}

TEST(ClusterStatus, ReadsShardDatabasesAndLocks) {
  const auto dir = mrpb::testing::freshDir("cluster");
  const ClusterRun run = sampleRun(dir);
  mrpb::writeClusterRun(run, {});
  writeShardDb(mrpb::shardDb(run.dir, 1), 3);  // done
  writeShardDb(mrpb::shardDb(run.dir, 2), 1);  // running: its task holds the lock
  writeShardDb(mrpb::shardDb(run.dir, 3), 1);  // missing: killed midway, lock released
  const int fd = open(mrpb::shardLock(run.dir, 2).c_str(), O_WRONLY | O_CREAT, 0644);
  ASSERT_EQ(flock(fd, LOCK_EX), 0);
  std::ofstream(mrpb::shardLock(run.dir, 3));
  const auto status = mrpb::clusterStatus(run);
  close(fd);
  ASSERT_EQ(status.size(), 4u);
  EXPECT_EQ(mrpb::formatStatus(status),
            "shard 1/4: 3/3 episodes, done\n"
            "shard 2/4: 1/3 episodes, running\n"
            "shard 3/4: 1/2 episodes, missing\n"
            "shard 4/4: 0/2 episodes, missing\n"
            "1 done, 1 running, 2 missing: 5/10 episodes\n");
  EXPECT_EQ(mrpb::unfinishedShards(status), "2,3,4");
  EXPECT_EQ(mrpb::clusterStatus(run)[1].state, ShardState::kMissing) << "the lock is released";
}

TEST(ClusterStatus, ShardSizesFollowTheSuitesPartition) {
  const auto dir = mrpb::testing::freshDir("cluster");
  mrpb::SuiteDef def;
  def.planners = {{"forward_cxx", {}}, {"forward_cxx", {{"speed", "0.2"}}}};
  def.scenarios = {mrpb::testing::writeCorridorScenario(dir, 3)};
  def.seeds = {1, 2};
  def.plugin_files = {std::filesystem::path(MRPB_TEST_PLUGIN_DIR) / "libtest_two_planners.so"};
  EXPECT_EQ(mrpb::shardSizes(def, 5), (std::vector<int>{3, 3, 2, 2, 2}));
  EXPECT_EQ(mrpb::shardSizes(def, 1), (std::vector<int>{12}));
  EXPECT_EQ(mrpb::shardSizes(def, 20)[19], 0);
}

}  // namespace

// A suite or sweep run as an array of shard tasks on a cluster (docs/cluster.md): task K of N
// runs `mrpb suite|sweep ... --shard K/N` into its own SQLite database in one folder on shared
// storage, and a last job merges the shard databases and writes the report. The folder's
// manifest records what the run is, so that its shards' progress can be read back and a
// resubmission checked against it.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace mrpb {

struct ClusterRun {
  std::string command;            // "suite" or "sweep"
  std::vector<std::string> args;  // its options as given, without --shard, --db and --jobs
  std::filesystem::path mrpb;     // the executable the tasks run (absolute; not in the manifest)
  std::filesystem::path workdir;  // where the command was given: relative paths resolve there
  std::filesystem::path dir;      // shared storage: scripts, shard databases, logs, report
  std::filesystem::path db;       // the merged database (absolute)
  std::vector<int> shard_sizes;   // episodes of shard K at K-1 (N = its size)
  int jobs = 1;  // episodes in parallel per task; not in the manifest: it changes no result

  int shards() const { return static_cast<int>(shard_sizes.size()); }
};

// What the scheduler is asked for, besides the array itself.
struct SlurmOptions {
  std::string partition;  // empty: the cluster's default
  std::string time;       // empty: the partition's default
  int cpus_per_task = 1;
};

// Shard K's database and lock file in run.dir (K from 1).
std::filesystem::path shardDb(const std::filesystem::path& dir, int shard);
std::filesystem::path shardLock(const std::filesystem::path& dir, int shard);

// `text` as one word of a POSIX shell command line.
std::string shellQuote(const std::string& text);

// The sbatch script of the array, one task per shard; the task takes its shard's lock so that
// two tasks never write the same database, and a requeued task resumes its shard.
std::string slurmArrayScript(const ClusterRun& run, const SlurmOptions& slurm);
// The sbatch script of the job after the array: rebuilds the merged database from the shard
// databases there are, writes the report and prints the status.
std::string slurmMergeScript(const ClusterRun& run, const SlurmOptions& slurm);

inline constexpr const char* kArrayScriptName = "shards.sbatch";
inline constexpr const char* kMergeScriptName = "merge.sbatch";

// Writes the manifest and both scripts into run.dir (made if missing). Throws mrpb::Error when
// run.dir's manifest is of another run: its shard databases would not be this run's.
void writeClusterRun(const ClusterRun& run, const SlurmOptions& slurm);
// The run whose manifest is in `dir` (mrpb empty, jobs 1). Throws mrpb::Error naming the file.
ClusterRun readClusterRun(const std::filesystem::path& dir);

enum class ShardState { kDone, kRunning, kMissing };

struct ShardStatus {
  int shard = 0;  // K, from 1
  int done = 0;   // episodes in its database
  int expected = 0;
  ShardState state = ShardState::kMissing;
};

// Done once every expected episode is stored; otherwise running while a task holds the lock,
// missing when none does (never started, killed, or failed: resubmitting resumes it).
ShardState shardState(int done, int expected, bool locked);
// Every shard's status, from its database and its lock; reads, never writes, the databases.
std::vector<ShardStatus> clusterStatus(const ClusterRun& run);
// One line per shard and a total line.
std::string formatStatus(const std::vector<ShardStatus>& shards);
// The shards not done, as an sbatch --array list ("2,4").
std::string unfinishedShards(const std::vector<ShardStatus>& shards);

}  // namespace mrpb

// The progress of each shard of a cluster run, as `mrpb slurm status` prints it.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cstdio>

#include "mrpb/cluster_run.hpp"
#include "mrpb/sqlite_db.hpp"

namespace mrpb {

namespace {

// The episodes stored in a shard's database; 0 when it does not exist yet. Opened immutable:
// the database may be written in WAL mode by a task on another node, whose -shm index cannot be
// shared over a network file system; so this reads the checkpointed part only, and never
// writes. The count may lag while the task runs; it is whole once the task closed its database.
int storedEpisodes(const std::filesystem::path& db) {
  if (!std::filesystem::exists(db)) return 0;
  try {
    SqliteDb shard(db, SqliteDb::Mode::kImmutable);
    SqliteStatement s = shard.prepare("SELECT COUNT(DISTINCT key) FROM episodes");
    return s.step() ? s.integer(0) : 0;
  } catch (const SqliteError&) {
    return 0;  // not yet a database with episodes: a task that has just created its file
  }
}

// Whether a task holds the shard's lock (the kernel, or the NFS lock manager, drops it when
// the task dies however it dies).
bool lockHeld(const std::filesystem::path& lock) {
  const int fd = open(lock.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool held = flock(fd, LOCK_SH | LOCK_NB) != 0;
  close(fd);  // releases the shared lock when it was taken
  return held;
}

const char* stateName(ShardState s) {
  switch (s) {
    case ShardState::kDone:
      return "done";
    case ShardState::kRunning:
      return "running";
    case ShardState::kMissing:
      return "missing";
  }
  return "missing";
}

}  // namespace

ShardState shardState(int done, int expected, bool locked) {
  if (done >= expected) return ShardState::kDone;
  return locked ? ShardState::kRunning : ShardState::kMissing;
}

std::vector<ShardStatus> clusterStatus(const ClusterRun& run) {
  std::vector<ShardStatus> out;
  for (int k = 1; k <= run.shards(); ++k) {
    ShardStatus s{k, storedEpisodes(shardDb(run.dir, k)), run.shard_sizes[k - 1]};
    s.state = shardState(s.done, s.expected, lockHeld(shardLock(run.dir, k)));
    out.push_back(s);
  }
  return out;
}

std::string formatStatus(const std::vector<ShardStatus>& shards) {
  const std::string n = std::to_string(shards.size());
  int counts[3] = {0, 0, 0};
  int done = 0, expected = 0;
  std::string out;
  char line[128];
  for (const ShardStatus& s : shards) {
    std::snprintf(line, sizeof line, "shard %d/%s: %d/%d episodes, %s\n", s.shard, n.c_str(),
                  s.done, s.expected, stateName(s.state));
    out += line;
    ++counts[static_cast<int>(s.state)];
    done += s.done;
    expected += s.expected;
  }
  std::snprintf(line, sizeof line, "%d done, %d running, %d missing: %d/%d episodes\n", counts[0],
                counts[1], counts[2], done, expected);
  return out + line;
}

std::string unfinishedShards(const std::vector<ShardStatus>& shards) {
  std::string out;
  for (const ShardStatus& s : shards)
    if (s.state != ShardState::kDone) out += (out.empty() ? "" : ",") + std::to_string(s.shard);
  return out;
}

}  // namespace mrpb

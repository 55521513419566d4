#include "mrpb/cluster_run.hpp"

#include <fstream>
#include <nlohmann/json.hpp>

#include "../common/atomic_file.hpp"
#include "mrpb/error.hpp"

namespace mrpb {

namespace {

constexpr const char* kManifestName = "manifest.json";
constexpr int kManifestVersion = 1;

std::string quoted(const std::filesystem::path& p) { return shellQuote(p.string()); }

std::string jobName(const ClusterRun& run) { return "mrpb-" + run.dir.filename().string(); }

// The #SBATCH lines both jobs share: where they run and log, and the user's partition and time.
std::string commonDirectives(const ClusterRun& run, const SlurmOptions& slurm,
                             const std::string& log) {
  std::string out = "#SBATCH --chdir=" + run.workdir.string() + "\n";
  // A requeued task appends to its log rather than losing what it wrote before.
  out += "#SBATCH --output=" + (run.dir / "logs" / log).string() + "\n#SBATCH --open-mode=append\n";
  if (!slurm.partition.empty()) out += "#SBATCH --partition=" + slurm.partition + "\n";
  if (!slurm.time.empty()) out += "#SBATCH --time=" + slurm.time + "\n";
  return out;
}

std::string commandLine(const ClusterRun& run) {
  std::string out = quoted(run.mrpb) + " " + run.command;
  for (const std::string& a : run.args) out += " " + shellQuote(a);
  return out;
}

nlohmann::json manifestJson(const ClusterRun& run) {
  return {{"mrpb_cluster_run", kManifestVersion},
          {"command", run.command},
          {"args", run.args},
          {"workdir", run.workdir.string()},
          {"db", run.db.string()},
          {"shard_sizes", run.shard_sizes}};
}

}  // namespace

std::filesystem::path shardDb(const std::filesystem::path& dir, int shard) {
  return dir / ("shard-" + std::to_string(shard) + ".db");
}

std::filesystem::path shardLock(const std::filesystem::path& dir, int shard) {
  return dir / ("shard-" + std::to_string(shard) + ".lock");
}

std::string shellQuote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string slurmArrayScript(const ClusterRun& run, const SlurmOptions& slurm) {
  const std::string n = std::to_string(run.shards());
  std::string s = "#!/bin/bash\n";
  s += "# Written by `mrpb slurm " + run.command + "`: task K runs shard K/" + n +
       " into shard-K.db beside this script.\n";
  s += "#SBATCH --job-name=" + jobName(run) + "\n#SBATCH --array=1-" + n + "\n";
  s += "#SBATCH --requeue\n#SBATCH --cpus-per-task=" + std::to_string(slurm.cpus_per_task) + "\n";
  s += commonDirectives(run, slurm, "shard-%a.log");
  s += "set -euo pipefail\n";
  // N is fixed by the run, not taken from SLURM_ARRAY_TASK_COUNT: resubmitting a few shards
  // (sbatch --array=2,4) must still run shard 2 of N.
  s += "k=\"$SLURM_ARRAY_TASK_ID\"\n";
  s += "echo \"shard $k/" + n + ": job ${SLURM_JOB_ID:-?} on $(hostname), restart " +
       "${SLURM_RESTART_COUNT:-0}, $(date -u +%FT%TZ)\"\n";
  // Two tasks of one shard (a resubmission while it runs) would write one SQLite file at once:
  // the second waits, then resumes (so a merge after it sees the shard whole). `mrpb slurm
  // status` tests this lock to tell a running shard.
  s += "exec 9>>" + quoted(run.dir) + "/shard-\"$k\".lock\n";
  s += "flock --nonblock 9 || { echo \"shard $k/" + n +
       " runs in another task: waiting\"; flock 9; }\n";
  s += commandLine(run) + " --shard \"$k/" + n + "\" --db " + quoted(run.dir) +
       "/shard-\"$k\".db --jobs " + std::to_string(run.jobs) + "\n";
  return s;
}

std::string slurmMergeScript(const ClusterRun& run, const SlurmOptions& slurm) {
  const std::string mrpb = quoted(run.mrpb), db = quoted(run.db);
  const std::string partial = shellQuote(run.db.string() + ".partial");
  std::string s = "#!/bin/bash\n";
  s += "# Written by `mrpb slurm " + run.command +
       "`: after the array, merges its shard databases and writes the report.\n";
  s += "#SBATCH --job-name=" + jobName(run) + "-merge\n";
  s += commonDirectives(run, slurm, "merge.log");
  s += "set -euo pipefail\nshopt -s nullglob\n";
  s += "shards=(" + quoted(run.dir) + "/shard-*.db)\n";
  s += "if ((${#shards[@]} == 0)); then echo 'no shard database yet'; exit 1; fi\n";
  // Rebuilt from the shards each time, so that it holds exactly what they hold; the -wal of a
  // merge killed midway would otherwise be replayed into the new one.
  s += "rm -f " + partial + "{,-wal,-shm}\n";
  s += mrpb + " merge --into " + partial + " \"${shards[@]}\"\n";
  s += "rm -f " + db + "{-wal,-shm}\nmv -f " + partial + " " + db + "\n";
  s += mrpb + " report " + db + " --out " + quoted(run.dir / "report") + "\n";
  s += mrpb + " slurm status " + quoted(run.dir) + "\n";
  return s;
}

void writeClusterRun(const ClusterRun& run, const SlurmOptions& slurm) {
  const std::filesystem::path manifest = run.dir / kManifestName;
  if (std::filesystem::exists(manifest)) {
    const ClusterRun old = readClusterRun(run.dir);
    if (manifestJson(old) != manifestJson(run))
      throw Error("--dir '" + run.dir.string() + "': holds another run (" + manifest.string() +
                  ": mrpb " + old.command + " in " + std::to_string(old.shards()) +
                  " shards); use another --dir, or remove that folder to start again");
  }
  std::filesystem::create_directories(run.dir / "logs");
  writeFileAtomically(run.dir / kArrayScriptName, slurmArrayScript(run, slurm));
  writeFileAtomically(run.dir / kMergeScriptName, slurmMergeScript(run, slurm));
  writeFileAtomically(manifest, manifestJson(run).dump(2) + "\n");
}

ClusterRun readClusterRun(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / kManifestName;
  std::ifstream in(file);
  if (!in) throw Error(file.string() + ": cannot read (not a folder written by `mrpb slurm`?)");
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    if (j.at("mrpb_cluster_run").get<int>() != kManifestVersion)
      throw Error(file.string() + ": mrpb_cluster_run: expected version " +
                  std::to_string(kManifestVersion));
    ClusterRun run;
    run.command = j.at("command").get<std::string>();
    run.args = j.at("args").get<std::vector<std::string>>();
    run.workdir = j.at("workdir").get<std::string>();
    run.db = j.at("db").get<std::string>();
    run.shard_sizes = j.at("shard_sizes").get<std::vector<int>>();
    run.dir = dir;
    return run;
  } catch (const nlohmann::json::exception& e) {
    throw Error(file.string() + ": not a manifest of `mrpb slurm`: " + e.what());
  }
}

}  // namespace mrpb

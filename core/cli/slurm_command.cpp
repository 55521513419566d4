// `mrpb slurm suite|sweep ... --array N`: the suite or sweep as a Slurm job array, task K
// running shard K/N into its own database in --dir, and a job after the array that merges the
// shards and writes the report (docs/cluster.md). `mrpb slurm status DIR`: each shard's state.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "checked_values.hpp"
#include "commands.hpp"
#include "mrpb/cluster_run.hpp"
#include "mrpb/error.hpp"

namespace mrpb::cli {

namespace {

constexpr int kMaxArray = 100000;  // tasks; the cluster's MaxArraySize (1001 by default) decides
constexpr int kMaxCpus = 256;      // as --jobs

struct SlurmArgs {
  int array = 0;
  SlurmOptions slurm;
  std::string dir = "mrpb-slurm";
  bool submit = false;
};

// What each task sets itself, so that the user may not: its shard, its database and, unless
// given, its --jobs (from --cpus-per-task).
const std::set<std::string> kSetByTasks = {"--shard", "--db", "--jobs"};

CLI::Validator matching(const std::string& pattern, const std::string& expected) {
  const std::regex re(pattern);
  return CLI::Validator(
      [re, expected](std::string& text) -> std::string {
        if (std::regex_match(text, re)) return {};
        return "'" + text + "': expected " + expected;
      },
      "");
}

std::set<std::string> addSlurmOptions(CLI::App& cmd, SlurmArgs& a) {
  cmd.add_option("--array", a.array, "Tasks of the job array: the shards of the suite")
      ->required()
      ->check(countIn(1, kMaxArray));
  cmd.add_option("--partition", a.slurm.partition, "Partition(s) of both jobs")
      ->check(matching("[A-Za-z0-9_.,-]+", "a partition name, or a comma-separated list"));
  cmd.add_option("--time", a.slurm.time, "Time limit of each task")
      ->check(matching("(\\d+(-\\d+)?(:\\d+){0,2})|UNLIMITED|INFINITE",
                       "minutes, MM:SS, HH:MM:SS, D-HH, D-HH:MM or D-HH:MM:SS (as sbatch --time)"));
  cmd.add_option("--cpus-per-task", a.slurm.cpus_per_task, "CPUs of each task (its --jobs)")
      ->check(countIn(1, kMaxCpus))
      ->capture_default_str();
  cmd.add_option("--dir", a.dir, "Folder on shared storage: scripts, shard databases, report")
      ->capture_default_str();
  cmd.add_flag("--submit", a.submit, "Submit the array and the merge job with sbatch");
  return {"--array", "--partition", "--time", "--cpus-per-task", "--dir", "--submit"};
}

// The options given to `cmd`, as arguments that give them again, but those named in `skip`.
// Values go as --name=value, which also holds a value that starts with '-'.
std::vector<std::string> givenArgs(const CLI::App& cmd, const std::set<std::string>& skip) {
  std::vector<std::string> out;
  for (const CLI::Option* opt : cmd.get_options()) {
    const std::string name = opt->get_name();
    if (opt->count() == 0 || skip.count(name) > 0) continue;
    if (opt->get_expected_max() == 0) {  // a flag
      out.insert(out.end(), opt->count(), name);
      continue;
    }
    for (const std::string& v : opt->results()) out.push_back(name + "=" + v);
  }
  return out;
}

// sbatch reads #SBATCH lines word by word, without quotes.
void requirePlainPath(const std::filesystem::path& p, const std::string& what) {
  if (p.string().find_first_of(" \t\n'\"\\") != std::string::npos)
    throw Error(what + " '" + p.string() + "': expected a path without spaces or quotes (" +
                "#SBATCH lines cannot quote)");
}

int total(const std::vector<int>& sizes) {
  int n = 0;
  for (int s : sizes) n += s;
  return n;
}

// Every shard runs each suite of `defs` (one per --latency value) with its own --shard K/N.
std::vector<int> shardSizes(const std::vector<SuiteDef>& defs, int shards) {
  std::vector<int> sizes(static_cast<std::size_t>(shards), 0);
  for (const SuiteDef& def : defs) {
    const std::vector<int> one = shardSizes(def, shards);
    for (std::size_t k = 0; k < sizes.size(); ++k) sizes[k] += one[k];
  }
  return sizes;
}

ClusterRun clusterRun(const CLI::App& cmd, const std::vector<SuiteDef>& defs, const SlurmArgs& a,
                      const std::set<std::string>& own) {
  const SuiteDef& def = defs.front();
  ClusterRun run;
  run.command = cmd.get_name();
  std::set<std::string> skip = own;
  skip.insert(kSetByTasks.begin(), kSetByTasks.end());
  run.args = givenArgs(cmd, skip);
  run.mrpb = std::filesystem::canonical("/proc/self/exe");
  run.workdir = std::filesystem::current_path();
  run.dir = std::filesystem::absolute(a.dir).lexically_normal();
  requirePlainPath(run.workdir, "the current folder");
  requirePlainPath(run.dir, "--dir");
  // Unless named, the merged database is the command's default file name in --dir.
  run.db = cmd.count("--db") > 0 ? std::filesystem::absolute(def.db).lexically_normal()
                                 : run.dir / def.db.filename();
  run.shard_sizes = shardSizes(defs, a.array);
  if (total(run.shard_sizes) < a.array)
    throw Error("--array " + std::to_string(a.array) + ": more tasks than the " +
                std::to_string(total(run.shard_sizes)) + " episodes to run");
  run.jobs = cmd.count("--jobs") > 0 ? def.jobs : a.slurm.cpus_per_task;
  return run;
}

// `sbatch --parsable ARGS`: the job id it prints.
std::string sbatch(const std::vector<std::string>& args) {
  std::string line = "sbatch --parsable";
  for (const std::string& a : args) line += " " + shellQuote(a);
  std::fflush(nullptr);
  FILE* p = popen(line.c_str(), "r");
  if (p == nullptr) throw Error("--submit: cannot run sbatch");
  std::string out;
  char buf[256];
  while (std::fgets(buf, sizeof buf, p) != nullptr) out += buf;
  const int status = pclose(p);
  const std::string id = out.substr(0, out.find_first_of(";\n"));  // "id" or "id;cluster"
  if (status != 0 || id.empty())
    throw Error("--submit: '" + line + "' failed (exit " +
                std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : 128) + ")");
  return id;
}

// The shards not done yet, then the merge after them: resubmitting runs only what is missing.
void submit(const ClusterRun& run) {
  const std::string todo = unfinishedShards(clusterStatus(run));
  std::vector<std::string> merge;
  if (todo.empty()) {
    std::printf("all %d shards are done\n", run.shards());
  } else {
    const std::string array = sbatch({"--array=" + todo, (run.dir / kArrayScriptName).string()});
    std::printf("submitted shards %s as job %s\n", todo.c_str(), array.c_str());
    merge.push_back("--dependency=afterany:" + array);
  }
  merge.push_back((run.dir / kMergeScriptName).string());
  std::printf("submitted the merge as job %s\n", sbatch(merge).c_str());
}

void printWritten(const ClusterRun& run) {
  const std::string dir = shellQuote(run.dir.string());
  std::printf("%s: %d shards of %d episodes in all, merged into %s\n", run.dir.c_str(),
              run.shards(), total(run.shard_sizes), run.db.c_str());
  std::printf("submit: jid=$(sbatch --parsable %s/%s) && sbatch --dependency=afterany:$jid %s/%s\n",
              dir.c_str(), kArrayScriptName, dir.c_str(), kMergeScriptName);
}

// `mrpb slurm suite` or `mrpb slurm sweep`: the command's own options, then the array's.
void addArrayCommand(CLI::App& slurm, const char* name, const char* what,
                     SuiteOfOptions (*addOptions)(CLI::App&)) {
  auto* cmd = slurm.add_subcommand(name, what);
  const SuiteOfOptions suite = addOptions(*cmd);
  auto a = std::make_shared<SlurmArgs>();
  const std::set<std::string> own = addSlurmOptions(*cmd, *a);
  cmd->callback([cmd, suite, a, own] {
    if (cmd->count("--shard") > 0)
      throw Error("--shard: each task of the array sets its own; give --array N instead");
    const ClusterRun run = clusterRun(*cmd, suite(), *a, own);
    writeClusterRun(run, a->slurm);
    printWritten(run);
    if (a->submit) submit(run);
    std::printf("status: %s slurm status %s\n", run.mrpb.c_str(),
                shellQuote(run.dir.string()).c_str());
  });
}

void addStatusCommand(CLI::App& slurm) {
  auto dir = std::make_shared<std::string>();
  auto* cmd = slurm.add_subcommand("status", "Each shard of a run: done, running or missing");
  cmd->add_option("dir", *dir, "The --dir of `mrpb slurm suite|sweep`")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->callback([dir] {
    const ClusterRun run = readClusterRun(*dir);
    std::printf("%s", formatStatus(clusterStatus(run)).c_str());
  });
}

}  // namespace

void addSlurmCommand(CLI::App& app) {
  auto* slurm = app.add_subcommand(
      "slurm", "Run a suite or sweep as a Slurm job array of shards, then merge (docs/cluster.md)");
  slurm->require_subcommand(1);
  addArrayCommand(*slurm, "suite", "Write (--submit: submit) a suite as a Slurm job array",
                  addSuiteOptions);
  addArrayCommand(*slurm, "sweep", "Write (--submit: submit) a sweep as a Slurm job array",
                  addSweepOptions);
  addStatusCommand(*slurm);
}

}  // namespace mrpb::cli

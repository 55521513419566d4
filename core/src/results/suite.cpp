#include "mrpb/suite.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>

#include "mrpb/episode_setup.hpp"
#include "mrpb/error.hpp"
#include "mrpb/machine_info.hpp"
#include "mrpb/progress.hpp"
#include "mrpb/record_codec.hpp"
#include "mrpb/results_db.hpp"
#include "mrpb/scenario.hpp"

namespace mrpb {

namespace {

using Clock = std::chrono::steady_clock;

struct Job {
  std::size_t config = 0;  // index into SuiteDef::planners
  std::filesystem::path scenario_file;
  std::string family;
  std::size_t test = 0;
  EpisodeKey key;
};

struct ResolvedConfig {
  std::shared_ptr<PlannerType> type;
  ParamList params;
  std::map<std::string, std::string> full;  // every parameter's value
};

// Validates each planner and its parameters (the preset's, then the configuration's) by creating
// an instance, before anything runs.
std::vector<ResolvedConfig> resolvePlanners(const SuiteDef& def, PluginRegistry& registry) {
  std::vector<ResolvedConfig> out;
  for (const PlannerConfig& c : def.planners) {
    ParamList params = presetParams(def.setup.preset, c.planner_id);
    params.insert(params.end(), c.params.begin(), c.params.end());
    ResolvedConfig r{registry.get(c.planner_id), std::move(params), {}};
    PlannerInstance probe(r.type, toPluginRobot(EpisodeDef{}));
    for (const auto& [k, v] : r.params) probe.setParam(k, v);
    r.full = probe.paramValues();
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<Job> enumerateJobs(const SuiteDef& def, const std::vector<ResolvedConfig>& configs) {
  std::vector<Job> jobs;
  const std::string setup_id = def.setup.id();
  for (const auto& file : def.scenarios) {
    const Scenario s = loadScenario(file);
    for (std::size_t c = 0; c < configs.size(); ++c)
      for (std::size_t t = 0; t < s.tests.size(); ++t)
        for (std::uint64_t seed : def.seeds)
          jobs.push_back({c,
                          file,
                          std::string(toString(s.family)),
                          t,
                          {configs[c].type->id(), configId(configs[c].full), setup_id, s.name,
                           s.tests[t].name, seed}});
  }
  std::sort(jobs.begin(), jobs.end(),
            [](const Job& a, const Job& b) { return a.key.text() < b.key.text(); });
  return jobs;
}

// What every record of this job carries, whatever the episode's fate.
EpisodeRecord jobRecord(const SuiteDef& def, const ResolvedConfig& config, const Job& job) {
  EpisodeRecord r;
  r.key = job.key;
  r.suite = def.name;
  r.planner_version = config.type->version();
  r.params = config.full;
  r.preset = def.setup.preset.name;
  r.setup_json = def.setup.canonicalJson();
  r.scenario_file = job.scenario_file.string();
  r.family = job.family;
  r.started = timestampNow();
  return r;
}

EpisodeRecord runJob(const SuiteDef& def, const ResolvedConfig& config, const Job& job) {
  EpisodeRecord r = jobRecord(def, config, job);
  const Scenario s = loadScenario(job.scenario_file);
  EpisodeDef ed = episodeFromScenario(s, job.test, def.setup);
  ed.seed = job.key.seed;
  PlannerInstance planner(config.type, toPluginRobot(ed));
  for (const auto& [k, v] : config.params) planner.setParam(k, v);
  r.result = runEpisode(ed, planner);
  r.max_speed = ed.robot.v_max;
  r.finished = timestampNow();
  return r;
}

// A worker: a forked child that runs one job and writes its record to a pipe.
struct Worker {
  pid_t pid = -1;
  int fd = -1;
  std::size_t job = 0;
  Clock::time_point started;
  std::string output;
  bool killed_for_time = false;
};

[[noreturn]] void workerMain(const SuiteDef& def, const ResolvedConfig& config, const Job& job,
                             int fd) {
  std::string text;
  int code = 0;
  try {
    text = encodeRecord(runJob(def, config, job));
  } catch (const std::exception& e) {
    text = std::string("ERROR ") + e.what();
    code = 3;
  }
  for (std::size_t off = 0; off < text.size();) {
    ssize_t n = write(fd, text.data() + off, text.size() - off);
    if (n <= 0) _exit(4);
    off += static_cast<std::size_t>(n);
  }
  close(fd);
  _exit(code);
}

// A record for an episode whose worker did not deliver one (crash, hang, setup error).
EpisodeRecord failedRecord(const SuiteDef& def, const ResolvedConfig& config, const Job& job,
                           Outcome outcome, std::string detail) {
  EpisodeRecord r = jobRecord(def, config, job);
  r.finished = r.started;
  r.result.outcome = outcome;
  r.result.detail = std::move(detail);
  return r;
}

class Pool {
 public:
  Pool(const SuiteDef& def, const std::vector<ResolvedConfig>& configs,
       const std::vector<Job>& jobs, ResultsDb& db, SuiteSummary& summary)
      : def_(def),
        configs_(configs),
        jobs_(jobs),
        db_(db),
        summary_(summary),
        machine_(currentMachine()),
        progress_(jobs.size(), def.progress) {}

  void run() {
    std::size_t next = 0;
    while (next < jobs_.size() || !workers_.empty()) {
      while (next < jobs_.size() && static_cast<int>(workers_.size()) < std::max(1, def_.jobs))
        start(next++);
      waitForOutput();
      reapFinished();
    }
    progress_.finish();
  }

 private:
  void start(std::size_t j) {
    int fds[2];
    if (pipe(fds) != 0) throw Error("suite: pipe() failed: " + std::string(std::strerror(errno)));
    std::fflush(nullptr);  // the child must not flush the parent's buffers again
    pid_t pid = fork();
    if (pid < 0) throw Error("suite: fork() failed: " + std::string(std::strerror(errno)));
    if (pid == 0) {
      close(fds[0]);
      workerMain(def_, configs_[jobs_[j].config], jobs_[j], fds[1]);
    }
    close(fds[1]);
    workers_.push_back({pid, fds[0], j, Clock::now(), {}, false});
  }

  void waitForOutput() {
    std::vector<pollfd> fds;
    for (const Worker& w : workers_) fds.push_back({w.fd, POLLIN, 0});
    if (poll(fds.data(), fds.size(), 200) < 0 && errno != EINTR)
      throw Error("suite: poll() failed: " + std::string(std::strerror(errno)));
    for (std::size_t i = 0; i < fds.size(); ++i) {
      if (fds[i].revents == 0) continue;
      char buf[65536];
      ssize_t n = read(workers_[i].fd, buf, sizeof(buf));
      if (n > 0) workers_[i].output.append(buf, static_cast<std::size_t>(n));
    }
    const double limit = def_.episode_wall_limit;
    for (Worker& w : workers_) {
      if (!w.killed_for_time &&
          std::chrono::duration<double>(Clock::now() - w.started).count() > limit) {
        kill(w.pid, SIGKILL);
        w.killed_for_time = true;
      }
    }
  }

  void reapFinished() {
    for (std::size_t i = 0; i < workers_.size();) {
      int status = 0;
      if (waitpid(workers_[i].pid, &status, WNOHANG) != workers_[i].pid) {
        ++i;
        continue;
      }
      drain(workers_[i]);
      close(workers_[i].fd);
      record(workers_[i], status);
      workers_.erase(workers_.begin() + static_cast<std::ptrdiff_t>(i));
    }
  }

  static void drain(Worker& w) {
    char buf[65536];
    for (ssize_t n; (n = read(w.fd, buf, sizeof(buf))) > 0;)
      w.output.append(buf, static_cast<std::size_t>(n));
  }

  void record(const Worker& w, int status) {
    const Job& job = jobs_[w.job];
    const ResolvedConfig& config = configs_[job.config];
    EpisodeRecord r;
    if (w.killed_for_time) {
      r = failedRecord(def_, config, job, Outcome::kHang,
                       "worker exceeded the wall-clock limit of " +
                           std::to_string(def_.episode_wall_limit) + " s");
    } else if (WIFSIGNALED(status)) {
      r = failedRecord(def_, config, job, Outcome::kCrash,
                       std::string("worker died of signal ") + strsignal(WTERMSIG(status)));
    } else if (w.output.rfind("ERROR ", 0) == 0) {
      r = failedRecord(def_, config, job, Outcome::kPlannerError, w.output.substr(6));
    } else {
      try {
        r = decodeRecord(w.output, MetricsDef{});
      } catch (const Error& e) {
        r = failedRecord(def_, config, job, Outcome::kCrash, e.what());
      }
    }
    db_.insert(r, machine_);
    ++summary_.ran;
    const bool ok = r.result.outcome == Outcome::kSuccess;
    ok ? ++summary_.succeeded : ++summary_.failed;
    progress_.advance(!ok, job.key.planner_id + " " + job.key.scenario + "/" + job.key.test + ": " +
                               std::string(outcomeName(r.result.outcome)));
  }

  const SuiteDef& def_;
  const std::vector<ResolvedConfig>& configs_;
  const std::vector<Job>& jobs_;
  ResultsDb& db_;
  SuiteSummary& summary_;
  MachineInfo machine_;
  Progress progress_;
  std::vector<Worker> workers_;
};

}  // namespace

SuiteSummary runSuite(const SuiteDef& def) {
  if (def.shard_count < 1 || def.shard_index < 1 || def.shard_index > def.shard_count)
    throw Error("--shard " + std::to_string(def.shard_index) + "/" +
                std::to_string(def.shard_count) + ": expected K/N with 1 <= K <= N");
  PluginRegistry registry;
  for (const auto& f : def.plugin_files) registry.loadFile(f);
  registry.loadDirectories(PluginRegistry::defaultSearchPath());
  const std::vector<ResolvedConfig> configs = resolvePlanners(def, registry);
  const std::vector<Job> all = enumerateJobs(def, configs);

  ResultsDb db(def.db);
  const std::set<std::string> done = db.doneKeys();
  SuiteSummary summary;
  std::vector<Job> todo;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (static_cast<int>(i % static_cast<std::size_t>(def.shard_count)) != def.shard_index - 1)
      continue;
    ++summary.total;
    if (done.count(all[i].key.text()) != 0) {
      ++summary.skipped;
      continue;
    }
    todo.push_back(all[i]);
  }
  Pool(def, configs, todo, db, summary).run();
  return summary;
}

}  // namespace mrpb

#include "mrpb/suite.hpp"

#include <algorithm>
#include <cstdio>
#include <list>
#include <map>
#include <memory>
#include <sstream>

#include "mrpb/episode_frames.hpp"
#include "mrpb/episode_setup.hpp"
#include "mrpb/error.hpp"
#include "mrpb/machine_info.hpp"
#include "mrpb/planner_instance.hpp"
#include "mrpb/plugin_catalog.hpp"
#include "mrpb/progress.hpp"
#include "mrpb/record_codec.hpp"
#include "mrpb/results_db.hpp"
#include "mrpb/sandbox.hpp"
#include "mrpb/scenario.hpp"

namespace mrpb {

namespace {

struct Job {
  std::size_t config = 0;  // index into SuiteDef::planners
  std::filesystem::path scenario_file;
  std::string family;
  std::size_t test = 0;
  EpisodeKey key;
  std::optional<Difficulty> difficulty;  // the test's, stored with its episodes
};

struct ResolvedConfig {
  PlannerInfo info;
  EpisodeSetup setup;  // the suite's, with a scaled latency resolved for this configuration
  ParamList params;    // the preset's, then the configuration's
  std::map<std::string, std::string> full;  // every parameter's value
  // Set when creating the planner failed in its probe: every episode of it fails so.
  Outcome failure = Outcome::kSuccess;
  std::string failure_detail;
  // Made once from the above, as every job of the configuration records them.
  std::string config_id;   // configId(full)
  std::string setup_json;  // setup.canonicalJson()
  std::string setup_id;    // setup.id()
};

// L = K x the median plan() time `mrpb bench` measured for this build and configuration,
// read from the suite's own database.
void scaleLatency(const SuiteDef& def, ResolvedConfig& r) {
  const std::string config = configId(r.full);
  const auto median = ResultsDb(def.db).benchMedianMs(r.info.library_sha256, r.info.id, config);
  std::ostringstream factor;
  factor << r.setup.latency.factor;
  if (!median)
    throw Error("--latency scaled=" + factor.str() + ": " + def.db.string() +
                " holds no `mrpb bench` result of planner '" + r.info.id + "' (config " + config +
                ", this build of " + r.info.library.filename().string() +
                "): run `mrpb bench --planners " + r.info.id + " ... --db " + def.db.string() +
                "` with the same parameters and preset first");
  r.setup.latency.median_ms = *median;
  r.setup.latency.seconds = r.setup.latency.factor * *median / 1e3;
}

// Each planner's parameters are checked against what it declares here; creating it, which
// runs its code, happens in a probe sandbox (see probeConfigs).
std::vector<ResolvedConfig> resolvePlanners(const SuiteDef& def, const PluginCatalog& catalog) {
  std::vector<ResolvedConfig> out;
  for (const PlannerConfig& c : def.planners) {
    std::string note;
    ResolvedConfig r;
    r.info = catalog.get(c.planner_id, &note);
    r.setup = def.setup;
    if (!note.empty()) std::fprintf(stderr, "note: %s\n", note.c_str());
    r.params = presetParams(def.setup.preset, c.planner_id);
    r.params.insert(r.params.end(), c.params.begin(), c.params.end());
    r.full = resolveParamValues(r.info, r.params);
    if (r.setup.latency.kind == LatencyDef::Kind::kScaled) scaleLatency(def, r);
    r.config_id = configId(r.full);
    r.setup_json = r.setup.canonicalJson();
    r.setup_id = r.setup.id();
    out.push_back(std::move(r));
  }
  return out;
}

// Creates every configuration's planner once, each in a sandbox with an episode's limits. A
// parameter the planner rejects stops the suite before anything runs (the user's input is
// wrong); a planner that crashes, hangs or fails in create() fails its own episodes only.
void probeConfigs(const SuiteDef& def, std::vector<ResolvedConfig>& configs) {
  const SandboxDef& limits = def.limits;
  const mrpb_robot robot = toPluginRobot(EpisodeDef{});
  SandboxSet set;
  std::map<int, std::size_t> config_of;
  std::size_t next = 0;
  while (next < configs.size() || set.running() > 0) {
    while (next < configs.size() &&
           set.running() < static_cast<std::size_t>(std::max(1, def.jobs))) {
      const ResolvedConfig& c = configs[next];
      config_of[set.start(limits, [&c, &robot](SandboxChannel&) -> std::string {
        std::unique_ptr<PlannerInstance> p;
        try {
          p = createPlanner(c.info, {}, robot);
        } catch (const Error& e) {
          return std::string("create ") + e.what();
        }
        for (const auto& [k, v] : c.params) p->setParam(k, v);  // throws: a user error
        return "ok";
      })] = next++;
    }
    for (auto& [id, out] : set.wait(100)) {
      ResolvedConfig& c = configs[config_of.at(id)];
      if (out.end == SandboxEnd::kError) throw Error(out.message);
      if (out.end == SandboxEnd::kReported && out.report == "ok") continue;
      c.failure =
          out.end == SandboxEnd::kReported ? Outcome::kPlannerError : outcomeOfSandbox(out.end);
      c.failure_detail = out.end == SandboxEnd::kReported
                             ? out.report.substr(7)
                             : "while creating the planner, " + out.describe(limits);
    }
  }
}

// Episode i of the sorted list belongs to shard i mod N (0-based), so every shard gets every
// N-th episode of every planner and scenario.
int shardOf(std::size_t i, int shard_count) {
  return static_cast<int>(i % static_cast<std::size_t>(shard_count));
}

std::string jobLabel(const Job& job) {
  return job.key.planner_id + " " + job.key.scenario + "/" + job.key.test + " seed " +
         std::to_string(job.key.seed);
}

// What every record of this job carries, whatever the episode's fate: the identity comes from
// the parent's own bookkeeping, never from the worker.
EpisodeRecord jobRecord(const SuiteDef& def, const ResolvedConfig& config, const Job& job) {
  EpisodeRecord r;
  r.key = job.key;
  r.suite = def.name;
  r.planner_version = config.info.version;
  r.planner_features = config.info.features;
  r.params = config.full;
  r.preset = config.setup.preset.name;
  r.setup_json = config.setup_json;
  r.scenario_file = job.scenario_file.string();
  r.family = job.family;
  r.library_sha256 = config.info.library_sha256;
  r.difficulty = job.difficulty;
  r.started = timestampNow();
  return r;
}

// The scenarios of the latest jobs, loaded and with their scenes built, in the parent: the
// workers it forks find them in memory, so an episode neither reloads its maps nor rebuilds what
// every episode on its truth map shares. 16 are kept: jobs come grouped by scenario within each
// planner configuration, and the 12 MRPB scenarios then stay for the next configuration too.
class SceneCache {
 public:
  struct Entry {
    std::shared_ptr<const Scenario> scenario;  // null where loading failed: the worker retries
    std::shared_ptr<const EpisodeScene> scene;
  };

  // A scenario the suite loaded already (to enumerate its jobs), used instead of loading it
  // again; at most as many are held as the cache keeps.
  void adopt(const std::filesystem::path& file, std::shared_ptr<const Scenario> scenario) {
    if (adopted_.size() < kKept) adopted_.emplace(file, std::move(scenario));
  }

  Entry get(const std::filesystem::path& file) {
    const auto it = std::find_if(kept_.begin(), kept_.end(),
                                 [&file](const auto& k) { return k.first == file; });
    if (it != kept_.end()) {
      kept_.splice(kept_.begin(), kept_, it);
      return it->second;
    }
    Entry e;
    try {
      const auto adopted = adopted_.find(file);
      if (adopted != adopted_.end()) {
        e.scenario = std::move(adopted->second);
        adopted_.erase(adopted);
      } else {
        e.scenario = std::make_shared<const Scenario>(loadScenario(file));
      }
      e.scene = std::make_shared<const EpisodeScene>(e.scenario->truth);
    } catch (const Error&) {
      return {};  // the worker loads it again and reports the error as its episode's
    }
    kept_.emplace_front(file, e);
    if (kept_.size() > kKept) kept_.pop_back();
    return e;
  }

 private:
  static constexpr std::size_t kKept = 16;
  std::list<std::pair<std::filesystem::path, Entry>> kept_;  // most recent first
  std::map<std::filesystem::path, std::shared_ptr<const Scenario>> adopted_;
};

// Loads every scenario, so that a bad one stops the suite before anything runs; `scenes`, when
// given, adopts them.
std::vector<Job> enumerateJobs(const SuiteDef& def, const std::vector<ResolvedConfig>& configs,
                               SceneCache* scenes = nullptr) {
  std::vector<Job> jobs;
  for (const auto& file : def.scenarios) {
    const auto loaded = std::make_shared<const Scenario>(loadScenario(file));
    const Scenario& s = *loaded;
    if (scenes != nullptr) scenes->adopt(file, loaded);
    for (std::size_t c = 0; c < configs.size(); ++c)
      for (std::size_t t = 0; t < s.tests.size(); ++t)
        for (std::uint64_t seed : def.seeds)
          jobs.push_back({c,
                          file,
                          std::string(toString(s.family)),
                          t,
                          {configs[c].info.id, configs[c].config_id, configs[c].setup_id, s.name,
                           s.tests[t].name, seed},
                          s.tests[t].difficulty});
  }
  std::sort(jobs.begin(), jobs.end(),
            [](const Job& a, const Job& b) { return a.key.text() < b.key.text(); });
  return jobs;
}

// Runs in the worker: the episode, with the planner's library loaded only here (and its frames
// when kept). The report leaves before the planner's destroy() runs, so that a crash there
// loses nothing.
std::string runJob(const ResolvedConfig& config, const Job& job, const SceneCache::Entry& scene,
                   bool keep_frames, std::size_t max_report, SandboxChannel& channel) {
  const std::shared_ptr<const Scenario> loaded =
      scene.scenario ? scene.scenario
                     : std::make_shared<const Scenario>(loadScenario(job.scenario_file));
  const Scenario& s = *loaded;
  EpisodeDef ed = episodeFromScenario(s, job.test, config.setup, scene.scene);
  ed.seed = job.key.seed;
  auto planner = createPlanner(config.info, config.params, toPluginRobot(ed),
                               {jobLabel(job), job.key.scenario, job.key.test});
  EpisodeRecord r;
  const std::string frames = runEpisodeWithFrames(ed, *planner, {}, keep_frames, r.result,
                                                  config.info.id, s.name, job.key.test);
  r.max_speed = ed.robot.v_max;
  sendFrames(channel, frames, max_report);
  channel.sendReport(encodeRecord(r));
  return {};
}

class Pool {
 public:
  Pool(const SuiteDef& def, const std::vector<ResolvedConfig>& configs,
       const std::vector<Job>& jobs, SceneCache& scenes, ResultsDb& db, SuiteSummary& summary)
      : def_(def),
        configs_(configs),
        jobs_(jobs),
        db_(db),
        summary_(summary),
        limits_(def.limits),
        metrics_(metricsOf(def.setup)),
        machine_(currentMachine()),
        progress_(jobs.size(), def.progress),
        scenes_(scenes) {}

  void run() {
    std::size_t next = 0;
    while (next < jobs_.size() || set_.running() > 0) {
      while (next < jobs_.size() &&
             set_.running() < static_cast<std::size_t>(std::max(1, def_.jobs)))
        start(next++);
      for (auto& [id, out] : set_.wait(100)) record(job_of_.at(id), out);
    }
    progress_.finish();
  }

 private:
  static MetricsDef metricsOf(const EpisodeSetup& setup) {
    EpisodeDef probe;
    applySetup(setup, probe);
    return probe.metrics;
  }

  void start(std::size_t j) {
    const Job& job = jobs_[j];
    const ResolvedConfig& config = configs_[job.config];
    if (config.failure != Outcome::kSuccess) {  // its planner cannot even be created
      EpisodeRecord r = jobRecord(def_, config, job);
      r.finished = r.started;
      r.result.outcome = config.failure;
      r.result.detail = config.failure_detail;
      store(job, r);
      return;
    }
    const SceneCache::Entry scene = scenes_.get(job.scenario_file);
    job_of_[set_.start(limits_, [this, &job, &config, scene](SandboxChannel& channel) {
      return runJob(config, job, scene, def_.frames, limits_.max_report, channel);
    })] = j;
  }

  void record(std::size_t j, const SandboxOutcome& out) {
    const Job& job = jobs_[j];
    EpisodeRecord r = jobRecord(def_, configs_[job.config], job);
    if (out.end == SandboxEnd::kReported) {
      try {
        const EpisodeRecord sent = decodeRecord(out.report, metrics_);
        r.result = sent.result;
        r.max_speed = sent.max_speed;
      } catch (const Error& e) {
        r.result = {};
        r.result.outcome = Outcome::kCrash;
        r.result.detail = std::string("the worker's report is invalid: ") + e.what();
      }
    } else {
      r.result.outcome = outcomeOfSandbox(out.end);
      r.result.detail = out.describe(limits_);
    }
    r.finished = timestampNow();
    r.log = out.log;
    if (out.log_dropped > 0)
      r.log += "\n[" + std::to_string(out.log_dropped) + " more bytes of log were dropped]\n";
    forwardLog(job, out.log);
    // Frames only with the result they belong to: a report that did not decode keeps none.
    store(job, r,
          out.end == SandboxEnd::kReported && r.result.outcome != Outcome::kCrash ? framesSent(out)
                                                                                  : std::string());
  }

  // The worker's log lines reach the terminal too, at most a few per episode.
  void forwardLog(const Job& job, const std::string& log) {
    constexpr int kMaxLines = 5;
    int lines = 0, more = 0;
    for (std::size_t a = 0; a < log.size();) {
      std::size_t b = log.find('\n', a);
      if (b == std::string::npos) b = log.size();
      if (b > a && lines < kMaxLines) {
        progress_.note(log.substr(a, b - a));
        ++lines;
      } else if (b > a) {
        ++more;
      }
      a = b + 1;
    }
    if (more > 0)
      progress_.note(std::string(1, '[').append(jobLabel(job)).append("] ") + std::to_string(more) +
                     " more log lines in the database (episodes.log)");
  }

  void store(const Job& job, const EpisodeRecord& r, const std::string& frames = {}) {
    db_.insert(r, machine_, frames);
    ++summary_.ran;
    const bool ok = r.result.outcome == Outcome::kSuccess;
    ok ? ++summary_.succeeded : ++summary_.failed;
    progress_.advance(!ok, jobLabel(job) + ": " + std::string(outcomeName(r.result.outcome)));
  }

  const SuiteDef& def_;
  const std::vector<ResolvedConfig>& configs_;
  const std::vector<Job>& jobs_;
  ResultsDb& db_;
  SuiteSummary& summary_;
  SandboxDef limits_;
  MetricsDef metrics_;
  MachineInfo machine_;
  Progress progress_;
  SandboxSet set_;
  SceneCache& scenes_;
  std::map<int, std::size_t> job_of_;
};

}  // namespace

SuiteSummary runSuite(const SuiteDef& def) {
  if (def.shard_count < 1 || def.shard_index < 1 || def.shard_index > def.shard_count)
    throw Error("--shard " + std::to_string(def.shard_index) + "/" +
                std::to_string(def.shard_count) + ": expected K/N with 1 <= K <= N");
  const PluginCatalog catalog =
      PluginCatalog::discover(def.plugin_files, PluginRegistry::defaultSearchPath());
  std::vector<ResolvedConfig> configs = resolvePlanners(def, catalog);
  SceneCache scenes;
  const std::vector<Job> all = enumerateJobs(def, configs, &scenes);

  ResultsDb db(def.db);
  const std::map<std::string, std::string> done = db.doneKeys();
  SuiteSummary summary;
  std::vector<Job> todo;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (shardOf(i, def.shard_count) != def.shard_index - 1) continue;
    ++summary.total;
    const auto it = done.find(all[i].key.text());
    if (it != done.end()) {
      const bool same_build = it->second == configs[all[i].config].info.library_sha256;
      if (same_build || def.keep_old_builds) {
        ++summary.skipped;
        continue;
      }
      ++summary.rerun_for_build;
    }
    todo.push_back(all[i]);
  }
  if (!todo.empty()) probeConfigs(def, configs);
  Pool(def, configs, todo, scenes, db, summary).run();
  return summary;
}

std::vector<int> shardSizes(const SuiteDef& def, int shards) {
  if (shards < 1) throw Error("shards: expected at least 1, got " + std::to_string(shards));
  const PluginCatalog catalog =
      PluginCatalog::discover(def.plugin_files, PluginRegistry::defaultSearchPath());
  const std::vector<Job> all = enumerateJobs(def, resolvePlanners(def, catalog));
  std::vector<int> sizes(static_cast<std::size_t>(shards), 0);
  for (std::size_t i = 0; i < all.size(); ++i)
    ++sizes[static_cast<std::size_t>(shardOf(i, shards))];
  return sizes;
}

Outcome outcomeOfSandbox(SandboxEnd end) {
  switch (end) {
    case SandboxEnd::kReported:
      return Outcome::kSuccess;
    case SandboxEnd::kError:
      return Outcome::kPlannerError;
    case SandboxEnd::kOutOfMemory:
      return Outcome::kOom;
    case SandboxEnd::kWallLimit:
    case SandboxEnd::kCpuLimit:
      return Outcome::kHang;
    case SandboxEnd::kSignaled:
    case SandboxEnd::kExitedWithoutReport:
    case SandboxEnd::kReportTooLarge:
      return Outcome::kCrash;
  }
  return Outcome::kCrash;
}

std::string describe(const SuiteSummary& s) {
  std::string out = std::to_string(s.total) + " episodes in this shard, " +
                    std::to_string(s.skipped) + " already done, " + std::to_string(s.ran) + " run";
  if (s.rerun_for_build > 0)
    out += " (" + std::to_string(s.rerun_for_build) +
           " again, as their planner's library changed; --keep-old-builds keeps them)";
  return out + ": " + std::to_string(s.succeeded) + " succeeded, " + std::to_string(s.failed) +
         " failed";
}

}  // namespace mrpb

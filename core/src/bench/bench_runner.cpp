#include "mrpb/bench_runner.hpp"

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "../common/atomic_file.hpp"
#include "mrpb/error.hpp"
#include "mrpb/machine_info.hpp"
#include "mrpb/results_db.hpp"

namespace mrpb {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The console table for the user, sent to the parent a row at a time (so that the rows done
// survive a crash), and the JSON for the parent's report. The machine context goes to stderr,
// with the worker's notes; only the first configuration shows it, so the output reads as one
// table.
class TeeReporter : public benchmark::BenchmarkReporter {
 public:
  TeeReporter(SandboxChannel& channel, bool show_context, bool color)
      : console_(color ? benchmark::ConsoleReporter::OO_ColorTabular
                       : benchmark::ConsoleReporter::OO_Tabular),
        channel_(channel) {
    console_.SetOutputStream(&table_);
    console_.SetErrorStream(show_context ? &std::cerr : &discarded_);
    json_.SetOutputStream(&json_text_);
    json_.SetErrorStream(&std::cerr);
  }
  bool ReportContext(const Context& context) override {
    json_.ReportContext(context);
    return console_.ReportContext(context);
  }
  void ReportRuns(const std::vector<Run>& runs) override {
    console_.ReportRuns(runs);
    json_.ReportRuns(runs);
    channel_.send(table_.str());
    table_.str("");
  }
  void Finalize() override {
    console_.Finalize();
    json_.Finalize();
  }
  std::string jsonText() const { return json_text_.str(); }

 private:
  benchmark::ConsoleReporter console_;
  benchmark::JSONReporter json_;
  std::ostringstream table_, json_text_, discarded_;
  SandboxChannel& channel_;
};

struct Group {
  std::size_t first = 0, end = 0;  // cases [first, end) share one configuration
};

std::vector<Group> configurationGroups(const std::vector<BenchCase>& cases) {
  std::vector<Group> groups;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const bool same = !groups.empty() && cases[i].planner.id == cases[i - 1].planner.id &&
                      cases[i].full == cases[i - 1].full;
    if (same)
      groups.back().end = i + 1;
    else
      groups.push_back({i, i + 1});
  }
  return groups;
}

json summaryJson(const CallSummary& s, std::size_t passes) {
  return {{"calls", s.calls},         {"passes", passes},           {"mean_ms", s.mean_ms},
          {"median_ms", s.median_ms}, {"p95_ms", s.p95_ms},         {"p99_ms", s.p99_ms},
          {"max_ms", s.max_ms},       {"no_command", s.no_command}, {"errors", s.errors},
          {"stats", s.stats}};
}

// The sandbox's body: record what is missing, replay every case, report JSON.
std::string benchGroup(const BenchDef& def, const Group& g, SandboxChannel& channel,
                       bool show_context, bool color) {
  benchmark::ClearRegisteredBenchmarks();  // only this configuration's cases run here
  std::vector<CaseRecording> recordings;
  std::vector<CallTimes> times(g.end - g.first);
  for (std::size_t i = g.first; i < g.end; ++i) {
    const BenchCase& c = def.cases[i];
    recordings.push_back(loadOrRecord(c, def.cache_dir));
    std::fprintf(stderr, "%s: %zu calls, %s (%s)\n", benchName(c).c_str(),
                 recordings.back().log->size(),
                 recordings.back().cached ? "recording from the cache" : "recorded now",
                 recordings.back().outcome.c_str());
    const EpisodeLabel label{c.planner.id + " " + c.scenario + "/" + c.test, c.scenario, c.test};
    PlannerFactory make = [&c, label](const mrpb_robot& robot) {
      return createPlanner(c.planner, c.params, robot, label);
    };
    registerReplay(benchName(c), std::move(make), recordings.back().log, c.seed,
                   &times[i - g.first]);
  }
  TeeReporter reporter(channel, show_context, color);
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::cerr.flush();
  json cases = json::array();
  for (std::size_t k = 0; k < times.size(); ++k)
    cases.push_back(
        {{"recording", recordings[k].key},
         {"outcome", recordings[k].outcome},
         {"cached", recordings[k].cached},
         {"summary", summaryJson(summarize(times[k]),
                                 times[k].seconds.size() /
                                     std::max<std::size_t>(1, recordings[k].log->size()))}});
  return json{{"gb", json::parse(reporter.jsonText())}, {"cases", cases}}.dump();
}

BenchRecord benchRecord(const BenchCase& c, const json& report, const std::string& started) {
  BenchRecord r;
  r.name = benchName(c);
  r.planner_id = c.planner.id;
  r.planner_version = c.planner.version;
  r.config_id = configId(c.full);
  r.params = c.full;
  r.preset = c.setup.preset.name;
  r.setup_id = c.setup.id();
  r.scenario = c.scenario;
  r.test = c.test;
  r.seed = c.seed;
  r.library_sha256 = c.planner.library_sha256;
  r.recording = report.at("recording").get<std::string>();
  r.recorded_outcome = report.at("outcome").get<std::string>();
  const json& s = report.at("summary");
  r.passes = s.at("passes").get<int>();
  r.calls = s.at("calls").get<std::size_t>();
  r.mean_ms = s.at("mean_ms").get<double>();
  r.median_ms = s.at("median_ms").get<double>();
  r.p95_ms = s.at("p95_ms").get<double>();
  r.p99_ms = s.at("p99_ms").get<double>();
  r.max_ms = s.at("max_ms").get<double>();
  r.no_command = s.at("no_command").get<int>();
  r.errors = s.at("errors").get<int>();
  r.stats = s.at("stats").get<std::map<std::string, double>>();
  r.started = started;
  return r;
}

// Appends the report's Google Benchmark runs to `merged` and its rows to the database. The
// report comes from a process that ran plugin code: any field may be missing or mistyped.
void store(const BenchDef& def, const Group& g, const json& report, ResultsDb* db, json& merged,
           BenchSummary& summary, const std::string& started) {
  const json& gb = report.at("gb");
  if (!merged.contains("context")) merged["context"] = gb.at("context");
  for (const json& run : gb.at("benchmarks")) merged["benchmarks"].push_back(run);
  const MachineInfo machine = currentMachine();
  for (std::size_t k = 0; k < g.end - g.first; ++k) {
    const json& c = report.at("cases").at(k);
    if (!c.at("cached").get<bool>()) ++summary.recorded;
    if (c.at("summary").at("calls").get<std::size_t>() == 0) {
      summary.failures.push_back(benchName(def.cases[g.first + k]) + ": no call was timed");
      continue;
    }
    ++summary.benchmarks;
    if (db != nullptr) db->insertBench(benchRecord(def.cases[g.first + k], c, started), machine);
  }
}

// What one configuration's sandbox left: its notes and plugin log lines on stderr, its table
// rows on `out`, then its results stored.
void collect(const BenchDef& def, const Group& g, const SandboxOutcome& o, std::FILE* out,
             ResultsDb* db, json& merged, BenchSummary& summary, const std::string& started) {
  std::fputs(o.log.c_str(), stderr);
  for (const std::string& rows : o.frames) std::fputs(rows.c_str(), out);
  std::fflush(out);
  const std::string who = def.cases[g.first].planner.id;
  if (o.end != SandboxEnd::kReported) {
    summary.failures.push_back(who + ": " + o.describe(def.limits, "its benchmark worker"));
    return;
  }
  try {
    store(def, g, json::parse(o.report), db, merged, summary, started);
  } catch (const json::exception& e) {
    summary.failures.push_back(who + ": its benchmark worker sent an unreadable report (" +
                               e.what() + ")");
  }
}

}  // namespace

BenchSummary runBench(const BenchDef& def, std::FILE* out) {
  std::unique_ptr<ResultsDb> db;
  if (!def.db.empty()) db = std::make_unique<ResultsDb>(def.db);
  const bool color = ::isatty(::fileno(out)) == 1;
  json merged = {{"benchmarks", json::array()}};
  BenchSummary summary;
  bool first = true;
  for (const Group& g : configurationGroups(def.cases)) {
    const std::string started = timestampNow();
    const SandboxOutcome o = runSandboxed(def.limits, [&](SandboxChannel& channel) {
      return benchGroup(def, g, channel, first, color);
    });
    collect(def, g, o, out, db.get(), merged, summary, started);
    first = false;
  }
  if (!def.json_out.empty()) writeFileAtomically(def.json_out, merged.dump(2) + "\n");
  return summary;
}

bool selectedByFilter(const std::string& name) {
  std::string filter = benchmark::GetBenchmarkFilter();
  if (filter.empty() || filter == "all") return true;
  const bool negated = filter.front() == '-';
  if (negated) filter.erase(0, 1);
  const bool found = std::regex_search(name, std::regex(filter, std::regex::extended));
  return found != negated;
}

fs::path defaultBenchCache() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg == '/')
    return fs::path(xdg) / "mrpb/bench";
  if (const char* home = std::getenv("HOME"); home != nullptr && *home == '/')
    return fs::path(home) / ".cache/mrpb/bench";
  return fs::path(".mrpb-cache/bench");
}

}  // namespace mrpb

#include "mrpb/run_output.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "mrpb/error.hpp"
#include "mrpb/machine_info.hpp"
#include "mrpb/metric_fields.hpp"
#include "mrpb/version.hpp"

namespace mrpb {

namespace {

using nlohmann::ordered_json;

ordered_json number(double v) { return std::isfinite(v) ? ordered_json(v) : ordered_json(nullptr); }

void writeAtomically(const std::filesystem::path& file, const std::string& text) {
  std::filesystem::path tmp = file;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out) throw Error(tmp.string() + ": cannot write");
  }
  std::filesystem::rename(tmp, file);
}

std::string csvWithStats(const EpisodeResult& r) {
  std::string out;
  for (const LogField& f : kLogFields) out.append(f.name).append(",");
  out += "status";
  for (const auto& n : r.stat_names) out.append(",").append(n);
  out += '\n';
  char buf[64];
  auto num = [&](double v) {
    std::snprintf(buf, sizeof(buf), "%.17g", v);
    return std::string(buf);
  };
  for (std::size_t i = 0; i < r.log.size(); ++i) {
    const LogRow& w = r.log[i];
    for (const LogField& f : kLogFields) out.append(num(w.*f.member)).append(",");
    out += std::to_string(i < r.call_status.size() ? r.call_status[i] : 0);
    if (i < r.stats.size())
      for (double v : r.stats[i]) out.append(",").append(num(v));
    out += "\n";
  }
  return out;
}

}  // namespace

std::string summaryJson(const EpisodeResult& r, const RunInfo& info) {
  ordered_json metrics, units, extras;
  for (const MetricField& f : metricFields(r.metrics)) {
    (f.paper ? metrics : extras)[f.name] = number(f.value);
    units[f.name] = f.unit;
  }
  const MachineInfo m = currentMachine();
  ordered_json j;
  j["outcome"] = std::string(outcomeName(r.outcome));
  j["detail"] = r.detail;
  j["metrics"] = metrics;
  j["extras"] = extras;
  j["units"] = units;
  j["planner"] = {{"id", info.planner_id},
                  {"version", info.planner_version},
                  {"library_sha256", info.library_sha256},
                  {"params", info.params}};
  j["scenario"] = {{"name", info.scenario},
                   {"test", info.test},
                   {"map", info.map},
                   {"start", {info.start.x, info.start.y, info.start.theta}},
                   {"goal", {info.goal.x, info.goal.y, info.goal.theta}}};
  j["seed"] = info.seed;
  j["preset"] = info.preset;
  j["setup"] = ordered_json::parse(info.setup_json.empty() ? "null" : info.setup_json);
  ordered_json recoveries = ordered_json::array();
  for (const auto& e : r.recoveries)
    recoveries.push_back({{"time", e.time}, {"recovery", std::string(recoveryName(e.recovery))}});
  j["recoveries"] = recoveries;
  j["calls"] = r.log.size();
  j["no_command_calls"] = r.no_command_calls;
  j["limit_violations"] = r.limit_violations;
  j["skipped_periods"] = r.skipped_periods;
  j["shortest_path_length"] = number(r.shortest_path_length);
  j["reference"] = {{"length_to_goal", number(r.reference.length_to_goal)},
                    {"failure", r.reference.failure}};
  j["time_limit"] = number(r.time_limit);
  j["wall_time"] = number(r.wall_time);
  j["mrpb"] = {{"version", std::string(version())}, {"git_revision", std::string(gitRevision())}};
  j["machine"] = {
      {"hostname", m.hostname}, {"cpu_model", m.cpu_model}, {"cores", m.cores}, {"os", m.os}};
  j["finished"] = timestampNow();
  return j.dump(2) + "\n";
}

void writeRunOutput(const std::filesystem::path& dir, const EpisodeResult& r, const RunInfo& info,
                    const std::string& worker_log) {
  std::filesystem::create_directories(dir);
  writeEpisodeLog(dir / "log.txt", r.log, LogFormat::kMrpb);
  writeAtomically(dir / "log.csv", csvWithStats(r));
  writeAtomically(dir / "summary.json", summaryJson(r, info));
  if (!worker_log.empty()) writeAtomically(dir / "worker.log", worker_log);
}

std::string metricsTable(const EpisodeResult& r) {
  std::string out = "outcome  " + std::string(outcomeName(r.outcome)) + " (" + r.detail + ")\n";
  char buf[128];
  for (const MetricField& f : metricFields(r.metrics)) {
    std::snprintf(buf, sizeof(buf), "%-24s %14.4f  %s\n", f.name, f.value, f.unit);
    out += buf;
  }
  return out;
}

}  // namespace mrpb

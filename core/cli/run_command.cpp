// `mrpb run`: one episode of one planner, printed as a metrics table and written to a folder.
// The episode runs in a sandboxed worker (as in a suite) unless --in-process is given, so that a
// crash or hang of the plugin still leaves its output folder with what happened and when.
#include <cctype>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>

#include "commands.hpp"
#include "episode_options.hpp"
#include "limit_options.hpp"
#include "mrpb/error.hpp"
#include "mrpb/machine_info.hpp"
#include "mrpb/metric_fields.hpp"
#include "mrpb/record_codec.hpp"
#include "mrpb/sandbox.hpp"
#include "mrpb/suite.hpp"

namespace mrpb::cli {

namespace {

// The planner id comes from a plugin: only its plain characters go into the folder name.
std::string fileNamePart(std::string text) {
  for (char& c : text)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') c = '_';
  return text.substr(0, 64);
}

std::filesystem::path defaultOutDir(const std::string& planner) {
  std::string stamp = timestampNow().substr(0, 19);
  for (char& c : stamp)
    if (c == ':') c = '-';
  for (int i = 1;; ++i) {
    std::filesystem::path dir = std::filesystem::path("runs") /
                                (stamp + "-" + fileNamePart(planner) + "-" + std::to_string(i));
    if (!std::filesystem::exists(dir)) return dir;
  }
}

// A finished log row on the report pipe: its fields in kLogFields order, then the status.
std::string rowFrame(const LogRow& row, int status) {
  std::string frame;
  for (const LogField& f : kLogFields)
    frame.append(reinterpret_cast<const char*>(&(row.*f.member)), sizeof(double));
  frame.append(reinterpret_cast<const char*>(&status), sizeof(int));
  return frame;
}

bool rowOfFrame(const std::string& frame, LogRow& row, int& status) {
  if (frame.size() != kLogFields.size() * sizeof(double) + sizeof(int)) return false;
  std::size_t off = 0;
  for (const LogField& f : kLogFields) {
    std::memcpy(&(row.*f.member), frame.data() + off, sizeof(double));
    off += sizeof(double);
  }
  std::memcpy(&status, frame.data() + off, sizeof(int));
  return true;
}

struct RunResult {
  EpisodeResult result;
  std::string worker_log;
};

RunResult runIsolated(const PreparedEpisode& e, const SandboxDef& limits) {
  const SandboxOutcome out = runSandboxed(limits, [&e](SandboxChannel& channel) {
    auto planner = createPlanner(e);
    EpisodeHooks hooks;
    hooks.on_row = [&](const LogRow& row, int status) { channel.send(rowFrame(row, status)); };
    EpisodeRecord r;
    r.result = runEpisode(e.def, *planner, hooks);
    r.max_speed = e.def.robot.v_max;
    channel.sendReport(encodeRecord(r));  // before the planner's destroy()
    return std::string();
  });
  RunResult run;
  run.worker_log = out.log;
  if (out.end == SandboxEnd::kReported) {
    MetricsDef md = e.def.metrics;
    try {
      run.result = decodeRecord(out.report, md).result;
      return run;
    } catch (const Error& err) {
      run.result.detail = std::string("the worker's report is invalid: ") + err.what();
    }
  }
  EpisodeResult& r = run.result;
  for (const std::string& frame : out.frames) {
    LogRow row;
    int status = 0;
    if (!rowOfFrame(frame, row, status)) break;
    r.log.push_back(row);
    r.call_status.push_back(status);
  }
  // A report that does not decode is a crash, as in a suite.
  r.outcome = out.end == SandboxEnd::kReported ? Outcome::kCrash : outcomeOfSandbox(out.end);
  if (r.detail.empty()) r.detail = out.describe(limits);
  r.detail += r.log.empty() ? ", before its first call"
                            : " after call " + std::to_string(r.log.size()) +
                                  " (t = " + std::to_string(r.log.back().t) + " s)";
  r.metrics.n = r.log.size();
  r.wall_time = out.wall_time;
  return run;
}

}  // namespace

void addRunCommand(CLI::App& app) {
  auto o = std::make_shared<EpisodeOptions>();
  auto limits = std::make_shared<LimitOptions>();
  auto out = std::make_shared<std::string>();
  auto in_process = std::make_shared<bool>(false);
  auto* cmd = app.add_subcommand("run", "Run one closed-loop episode and report the MRPB metrics");
  addEpisodeOptions(*cmd, *o);
  addLimitOptions(*cmd, *limits);
  cmd->add_flag("--in-process", *in_process,
                "Run the planner in this process, not in a worker (for a debugger)");
  cmd->add_option("--out", *out, "Output folder (default: a new folder under ./runs)");
  cmd->callback([o, limits, out, in_process] {
    auto e = prepareEpisode(*o);
    const std::filesystem::path dir =
        out->empty() ? defaultOutDir(e->info.planner_id) : std::filesystem::path(*out);
    std::filesystem::create_directories(dir);  // an unusable --out fails before the episode runs
    const SandboxDef sandbox = applyLimitOptions(*limits, 1);
    RunResult run;
    if (*in_process)
      run.result = runEpisode(e->def, *createPlanner(*e));
    else
      run = runIsolated(*e, sandbox);
    writeRunOutput(dir, run.result, e->info, run.worker_log);
    std::printf("%s", metricsTable(run.result).c_str());
    std::printf("output: %s\n", dir.c_str());
  });
}

}  // namespace mrpb::cli

// What `mrpb run` leaves in its output folder: the log in MRPB's 8-column format (log.txt), a
// CSV of every logged field and per-call statistic (log.csv), summary.json, and worker.log.
// An episode whose worker crashed, hung or ran out of memory keeps the log up to its last
// completed call.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

#include "mrpb/episode_result.hpp"

namespace mrpb {

struct RunInfo {
  std::string planner_id;
  std::string planner_version;
  std::string library_sha256;                 // of the planner's library
  std::map<std::string, std::string> params;  // full set
  std::string scenario;                       // empty when run on a map
  std::string test;
  std::string map;
  Pose2 start;
  Pose2 goal;
  std::uint64_t seed = 1;
  std::string preset;      // its name
  std::string setup_json;  // EpisodeSetup::canonicalJson()
};

// summary.json's text: outcome, every metric under its paper name and unit, the extras, the
// planner (id, version, params), scenario, seed, mrpb's version and git revision, the machine.
std::string summaryJson(const EpisodeResult& result, const RunInfo& info);

// Writes the three files into `dir` (created), each atomically, and worker.log (what the
// episode's worker printed: the plugin's log lines) when `worker_log` is not empty.
void writeRunOutput(const std::filesystem::path& dir, const EpisodeResult& result,
                    const RunInfo& info, const std::string& worker_log = {});

// The metrics as an aligned text table with the outcome on top.
std::string metricsTable(const EpisodeResult& result);

}  // namespace mrpb

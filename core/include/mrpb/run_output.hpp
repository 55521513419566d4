// What `mrpb run` leaves in its output folder: the log in MRPB's 8-column format (log.txt), a
// CSV of every logged field and per-call statistic (log.csv), and summary.json.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

#include "mrpb/episode.hpp"

namespace mrpb {

struct RunInfo {
  std::string planner_id;
  std::string planner_version;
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

// Writes the three files into `dir` (created), each atomically.
void writeRunOutput(const std::filesystem::path& dir, const EpisodeResult& result,
                    const RunInfo& info);

// The metrics as an aligned text table with the outcome on top.
std::string metricsTable(const EpisodeResult& result);

}  // namespace mrpb

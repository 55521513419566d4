// The host's side of one planner instance: creation, typed parameters, timed plan() calls and
// the per-call statistics a plugin offers. Every value that comes back is the caller's to check.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mrpb/planner.h"
#include "mrpb/planner_geometry.hpp"
#include "mrpb/plugin_loader.hpp"

namespace mrpb {

// "debug", "info", "warning" or "error"; throws mrpb::Error naming the accepted ones.
mrpb_log_level parseLogLevel(std::string_view name);
// The lowest level of plugin log lines that reach stderr, for every instance of this process.
// Default: MRPB_PLUGIN_LOG, else warning.
void setPluginLogLevel(mrpb_log_level level);

// Which episodes an instance runs, for its log lines and MRPB_HOST_EXT_EPISODE.
struct EpisodeLabel {
  std::string key;  // tags the instance's log lines; empty: the planner's id
  std::string scenario;
  std::string test;
};

class PlannerHost;

class PlannerInstance {
 public:
  // Creates an instance (all parameters at their defaults). Throws mrpb::Error if create fails.
  // The host extensions it offers the planner describe `label`'s episodes.
  PlannerInstance(std::shared_ptr<PlannerType> type, const mrpb_robot& robot,
                  EpisodeLabel label = {});
  ~PlannerInstance();
  PlannerInstance(const PlannerInstance&) = delete;
  PlannerInstance& operator=(const PlannerInstance&) = delete;

  const PlannerType& type() const { return *type_; }

  // Parses, checks and sets one parameter; throws mrpb::Error naming it on any failure.
  void setParam(std::string_view key, std::string_view text);
  // Every declared parameter with its current value as text (defaults included).
  const std::map<std::string, std::string>& paramValues() const { return values_; }

  // Starts an episode: MRPB_HOST_EXT_EPISODE reports `seed` from here on.
  mrpb_status reset(std::uint64_t seed);
  mrpb_status setGlobalPath(std::span<const mrpb_pose2> path);
  // Calls plan() and returns its status; `seconds` receives the call's wall-clock time.
  mrpb_status plan(const mrpb_observation& obs, mrpb_command& cmd, double& seconds);
  // The plugin's last_error(), cut at kMaxPluginText bytes.
  std::string lastError();

  // Per-call statistics (MRPB_EXT_STATS), empty when the plugin offers none; at most 256.
  const std::vector<std::string>& statNames() const { return stat_names_; }
  void readStats(std::vector<double>& values);

  // Asks the plugin to collect its geometry (MRPB_EXT_DEBUG_GEOMETRY); false when it offers none.
  bool enableGeometry();
  // The last plan()'s geometry, copied within the caps of planner_geometry.hpp (empty when the
  // plugin offers none); a cut is logged once per instance.
  void readGeometry(std::vector<GeometryItem>& items);

 private:
  void readStatNames();
  std::shared_ptr<PlannerType> type_;
  std::unique_ptr<PlannerHost> host_;  // mrpb_host points into it: stable address
  mrpb_planner* planner_ = nullptr;
  std::map<std::string, std::string> values_;
  const mrpb_stats_extension* stats_ = nullptr;
  std::vector<std::string> stat_names_;
  const mrpb_debug_geometry_extension* geometry_ = nullptr;
  bool geometry_cut_logged_ = false;
};

// Loads the planner's library into this process (what a worker does, never the suite's parent)
// and creates an instance with `params` set in order. Throws mrpb::Error.
std::unique_ptr<PlannerInstance> createPlanner(
    const PlannerInfo& planner, const std::vector<std::pair<std::string, std::string>>& params,
    const mrpb_robot& robot, EpisodeLabel label = {});

}  // namespace mrpb

// How an episode ended and what it measured: what results, reports and viewers read of an
// episode, without the closed loop, costmaps or the plugin host that produce it.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "mrpb/episode_log.hpp"
#include "mrpb/metrics.hpp"
#include "mrpb/reference_path.hpp"
#include "mrpb/world.hpp"

namespace mrpb {

enum class Outcome {
  kSuccess,         // goal within the tolerances
  kCollision,       // the robot touched static geometry or a pedestrian
  kTimeout,         // simulated time ran past the limit
  kNoProgress,      // the remaining global path did not shrink for no_progress_timeout
  kPlannerError,    // plan() or set_global_path() returned MRPB_STATUS_ERROR
  kInvalidCommand,  // a NaN or infinite command; the robot was stopped
  kCrash,           // the worker died, exited or sent an invalid report (set by the host's
                    // sandbox, never by runEpisode)
  kHang,            // the worker exceeded its wall-clock or CPU-time limit (sandbox)
  kAborted,         // supervision ran out of recovery behaviours (move_base aborted the goal)
  kOom,             // the worker ran out of its memory limit (sandbox)
};

// "success", "collision", "timeout", "no_progress", "planner_error", "invalid_command", "crash",
// "hang", "aborted", "oom": the names results and reports use.
std::string_view outcomeName(Outcome outcome);
// The inverse; throws mrpb::Error for an unknown name.
Outcome outcomeFromName(std::string_view name);

// move_base's recovery behaviours, in the order supervision (SupervisionDef) may run them.
enum class Recovery { kConservativeReset, kRotate, kAggressiveReset };

// "conservative_reset", "rotate", "aggressive_reset".
std::string_view recoveryName(Recovery recovery);
Recovery recoveryFromName(std::string_view name);  // throws mrpb::Error

struct EpisodeResult {
  Outcome outcome = Outcome::kTimeout;
  std::string detail;  // why it ended, in words
  std::vector<LogRow> log;
  std::vector<std::string> stat_names;     // the planner's per-call statistics
  std::vector<std::vector<double>> stats;  // one vector per log row
  std::vector<int> call_status;            // mrpb_status of each plan() call
  Metrics metrics;
  // m, the reference path's length to the goal region (NaN when there is none); the yardstick
  // of the path-length ratio, SPL and the BARN score.
  double shortest_path_length = 0.0;
  ReferencePath reference;   // shortestDiscPath on the truth, start to goal
  double time_limit = 0.0;   // s, as applied
  int no_command_calls = 0;  // plan() returned NO_COMMAND
  int limit_violations = 0;  // commands beyond velocity or acceleration limits
  int skipped_periods = 0;   // control periods without a call, spanned by a command's latency
  struct RecoveryEvent {
    double time;  // s, when it began
    Recovery recovery;
  };
  std::vector<RecoveryEvent> recoveries;  // supervision's recovery behaviours, in order
  std::vector<CollisionEvent> collisions;
  double wall_time = 0.0;  // s spent in runEpisode
};

}  // namespace mrpb

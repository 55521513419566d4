// The host's side of planner.h's mrpb_host for one planner instance: the MRPB_HOST_EXT_LOG,
// MRPB_HOST_EXT_EPISODE and MRPB_HOST_EXT_CLOCK extensions, all answering through host_data.
#pragma once

#include <cstdint>

#include "mrpb/planner.h"
#include "mrpb/planner_instance.hpp"

namespace mrpb {

class PlannerHost {
 public:
  explicit PlannerHost(EpisodeLabel label);
  // host_data points at this object: it never moves.
  PlannerHost(const PlannerHost&) = delete;
  PlannerHost& operator=(const PlannerHost&) = delete;

  const mrpb_host* host() const { return &host_; }
  // What MRPB_HOST_EXT_EPISODE reports from now on; called before the planner's reset().
  void startEpisode(std::uint64_t seed) { info_.seed = seed; }
  // A line at or above the process's threshold goes to stderr, tagged with the label's key.
  void log(mrpb_log_level level, const char* message) const;
  const mrpb_episode_info* episode() const { return &info_; }

 private:
  EpisodeLabel label_;
  mrpb_episode_info info_;
  mrpb_host host_;
};

}  // namespace mrpb

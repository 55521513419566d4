// What each OMPL planner keeps of its episode between calls: the global path last handed in, and
// the episode seed with the count of OMPL queries so far, from which each query's seed derives.
#pragma once

#include <cstdint>
#include <vector>

#include "mrpb/ompl_local/seed.hpp"
#include "mrpb/planner.h"

namespace mrpb::ompl_local {

class PlannerEpisode {
 public:
  void reset(std::uint64_t seed) {
    seed_ = seed;
    queries_ = 0;
    global_path_.clear();
  }
  void setGlobalPath(const mrpb_path_view& path) {
    global_path_.assign(path.poses, path.poses + path.count);
  }
  const std::vector<mrpb_pose2>& globalPath() const { return global_path_; }
  // The seed of the episode's next OMPL query: repeatable per query, whatever came before.
  std::uint32_t nextQuerySeed() { return mixSeed(seed_, queries_++); }

 private:
  std::uint64_t seed_ = 0;
  std::uint64_t queries_ = 0;
  std::vector<mrpb_pose2> global_path_;
};

}  // namespace mrpb::ompl_local

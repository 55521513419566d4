// The critics of one configuration, created by name from a comma-separated list and run in its
// order; a critic that sets the fail flag (every rollout collides) stops the ones after it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "mrpb/mppi/critic.hpp"
#include "mrpb/mppi/params.hpp"

namespace mrpb::mppi {

class CriticManager {
 public:
  // Throws std::invalid_argument for an unknown name.
  CriticManager(const std::string& names, const Params& params);

  void score(CriticData& data) const;
  std::size_t size() const { return critics_.size(); }

 private:
  std::vector<std::unique_ptr<Critic>> critics_;
};

// One critic by its name ("constraint", "cost", "obstacles", "goal", "goal_angle",
// "path_align", "path_follow", "path_angle", "prefer_forward", "twirling"). Throws
// std::invalid_argument for another.
std::unique_ptr<Critic> makeCritic(const std::string& name, const Params& params);

}  // namespace mrpb::mppi

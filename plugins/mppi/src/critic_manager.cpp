#include "mrpb/mppi/critic_manager.hpp"

#include <functional>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace mrpb::mppi {

namespace {

using Factory = std::function<std::unique_ptr<Critic>(const Params&)>;

// Each critic takes its own slice of the parameters.
template <class C, class CriticParams>
std::pair<const char*, Factory> entry(const char* name) {
  return {name,
          [](const Params& p) { return std::make_unique<C>(static_cast<const CriticParams&>(p)); }};
}

const std::vector<std::pair<const char*, Factory>>& factories() {
  static const std::vector<std::pair<const char*, Factory>> table = {
      entry<ConstraintCritic, ConstraintCriticParams>("constraint"),
      entry<CostCritic, CostCriticParams>("cost"),
      entry<ObstaclesCritic, ObstaclesCriticParams>("obstacles"),
      entry<GoalCritic, GoalCriticParams>("goal"),
      entry<GoalAngleCritic, GoalAngleCriticParams>("goal_angle"),
      entry<PathAlignCritic, PathAlignCriticParams>("path_align"),
      entry<PathFollowCritic, PathFollowCriticParams>("path_follow"),
      entry<PathAngleCritic, PathAngleCriticParams>("path_angle"),
      entry<PreferForwardCritic, PreferForwardCriticParams>("prefer_forward"),
      entry<TwirlingCritic, TwirlingCriticParams>("twirling")};
  return table;
}

}  // namespace

std::unique_ptr<Critic> makeCritic(const std::string& name, const Params& params) {
  for (const auto& [known, make] : factories())
    if (name == known) return make(params);
  throw std::invalid_argument("unknown MPPI critic '" + name + "'");
}

CriticManager::CriticManager(const std::string& names, const Params& params) {
  std::istringstream list(names);
  for (std::string name; std::getline(list, name, ',');)
    critics_.push_back(makeCritic(name, params));
}

void CriticManager::score(CriticData& data) const {
  for (const auto& critic : critics_) {
    critic->score(data);
    if (data.fail) return;
  }
}

}  // namespace mrpb::mppi

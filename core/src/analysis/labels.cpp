// The planner label of an episode: what tables, plots and comparisons call a configuration.
#include <set>

#include "mrpb/analysis.hpp"

namespace mrpb {

namespace {

// 6 hex digits tell a sweep's configurations apart at a glance; where two share them, all 12.
std::size_t configDigits(const std::set<std::string>& configs) {
  std::set<std::string> prefixes;
  for (const std::string& c : configs) prefixes.insert(c.substr(0, 6));
  return prefixes.size() == configs.size() ? 6 : std::string::npos;
}

}  // namespace

void assignLabels(std::vector<EpisodeRow>& episodes) {
  std::map<std::string, std::set<std::string>> configs;
  std::set<std::string> presets;
  for (const EpisodeRow& e : episodes) {
    configs[e.planner_id].insert(e.config_id);
    presets.insert(e.preset);
  }
  std::map<std::string, std::size_t> digits;
  for (const auto& [planner, ids] : configs) digits[planner] = configDigits(ids);
  for (EpisodeRow& e : episodes) {
    e.label = e.planner_id;
    if (configs[e.planner_id].size() > 1)
      e.label.append("@").append(e.config_id, 0, digits[e.planner_id]);
    if (presets.size() > 1) e.label.append("[").append(e.preset).append("]");
  }
}

std::vector<std::string> labelsOf(const std::vector<EpisodeRow>& episodes) {
  std::set<std::string> labels;
  for (const EpisodeRow& e : episodes) labels.insert(e.label);
  return {labels.begin(), labels.end()};
}

}  // namespace mrpb

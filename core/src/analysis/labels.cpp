// The planner label of an episode: what tables, plots and comparisons call a configuration.
#include <set>

#include "mrpb/analysis.hpp"

namespace mrpb {

namespace {

using Ids = std::map<std::string, std::set<std::string>>;  // what a label so far stands for

// 6 hex digits tell ids apart at a glance; where two share them, all 12.
std::size_t digitsFor(const std::set<std::string>& ids) {
  std::set<std::string> prefixes;
  for (const std::string& c : ids) prefixes.insert(c.substr(0, 6));
  return prefixes.size() == ids.size() ? 6 : std::string::npos;
}

// Appends `mark` and the id to each label that stands for several ids.
template <class Id>
void tellApart(std::vector<EpisodeRow>& episodes, const char* mark, Id id) {
  Ids ids;
  for (const EpisodeRow& e : episodes) ids[e.label].insert(id(e));
  std::map<std::string, std::size_t> digits;
  for (const auto& [label, of_label] : ids) digits[label] = digitsFor(of_label);
  for (EpisodeRow& e : episodes) {
    const std::string label = e.label;
    if (ids[label].size() > 1) e.label.append(mark).append(id(e), 0, digits[label]);
  }
}

}  // namespace

void assignLabels(std::vector<EpisodeRow>& episodes) {
  std::set<std::string> presets;
  for (EpisodeRow& e : episodes) e.label = e.planner_id, presets.insert(e.preset);
  tellApart(episodes, "@", [](const EpisodeRow& e) { return e.config_id; });
  if (presets.size() > 1)
    for (EpisodeRow& e : episodes) e.label.append("[").append(e.preset).append("]");
  // Episodes of one planner, configuration and preset whose host settings (supervision, noise,
  // tracking) differ are different experiments: never paired as one label.
  tellApart(episodes, "#", [](const EpisodeRow& e) { return e.setup_id; });
}

std::vector<std::string> labelsOf(const std::vector<EpisodeRow>& episodes) {
  std::set<std::string> labels;
  for (const EpisodeRow& e : episodes) labels.insert(e.label);
  return {labels.begin(), labels.end()};
}

}  // namespace mrpb

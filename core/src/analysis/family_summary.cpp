// Per family of scenarios, per label: how often it succeeded (with a Wilson interval) and the
// median and quartiles of each metric over its successful episodes.
#include <algorithm>
#include <set>
#include <string>
#include <tuple>

#include "mrpb/analysis.hpp"

namespace mrpb {

namespace {

constexpr const char* kAll = "all";

// The paper's order (Tables II, III, IV), then any other family, then "all".
std::vector<std::string> familiesOf(const std::vector<EpisodeRow>& episodes) {
  std::vector<std::string> out = {"static", "partially_unknown", "dynamic"};
  std::set<std::string> present;
  for (const EpisodeRow& e : episodes) present.insert(e.family);
  std::erase_if(out, [&](const std::string& f) { return present.erase(f) == 0; });
  out.insert(out.end(), present.begin(), present.end());
  out.emplace_back(kAll);
  return out;
}

LabelSummary summarise(const std::vector<const EpisodeRow*>& episodes,
                       const std::vector<MetricSpec>& metrics) {
  LabelSummary s;
  s.label = episodes.front()->label;
  s.episodes = episodes.size();
  for (const EpisodeRow* e : episodes) ++s.outcomes[e->outcome];
  std::vector<const EpisodeRow*> ok;
  std::copy_if(episodes.begin(), episodes.end(), std::back_inserter(ok),
               [](const EpisodeRow* e) { return e->succeeded(); });
  s.successes = ok.size();
  s.success_ci = wilsonInterval(s.successes, s.episodes);
  for (const MetricSpec& m : metrics) {
    std::vector<double> values;
    for (const EpisodeRow* e : ok) values.push_back(e->metric(m.name));
    s.metrics.push_back(spreadOf(std::move(values)));
  }
  return s;
}

// "test2" before "test10".
bool naturalLess(const std::string& a, const std::string& b) {
  const auto split = [](const std::string& s) {
    const std::size_t digits = s.find_first_of("0123456789");
    const std::string head = s.substr(0, digits);
    return std::pair{head, digits == std::string::npos ? -1L : std::stol(s.substr(digits))};
  };
  return split(a) < split(b);
}

}  // namespace

std::vector<TestSpread> seedSpreads(const Results& results) {
  using Test = std::pair<std::string, std::string>;
  const auto before = [](const Test& a, const Test& b) {
    return a.first != b.first ? a.first < b.first : naturalLess(a.second, b.second);
  };
  std::map<Test, std::map<std::string, std::vector<const EpisodeRow*>>, decltype(before)> tests(
      before);
  for (const EpisodeRow& e : results.episodes) tests[{e.scenario, e.test}][e.label].push_back(&e);
  std::vector<TestSpread> out;
  for (const auto& [test, by_label] : tests) {
    const bool repeated = std::any_of(by_label.begin(), by_label.end(),
                                      [](const auto& kv) { return kv.second.size() > 1; });
    if (!repeated) continue;
    TestSpread& t = out.emplace_back();
    t.family = by_label.begin()->second.front()->family;
    std::tie(t.scenario, t.test) = test;
    for (const auto& [label, episodes] : by_label)
      t.labels.push_back(summarise(episodes, results.metrics));
  }
  return out;
}

std::vector<FamilySummary> familySummaries(const Results& results) {
  std::vector<FamilySummary> out;
  for (const std::string& family : familiesOf(results.episodes)) {
    std::map<std::string, std::vector<const EpisodeRow*>> by_label;
    for (const EpisodeRow& e : results.episodes)
      if (family == kAll || e.family == family) by_label[e.label].push_back(&e);
    FamilySummary& f = out.emplace_back();
    f.family = family;
    for (const auto& [label, episodes] : by_label)
      f.labels.push_back(summarise(episodes, results.metrics));
  }
  return out;
}

}  // namespace mrpb

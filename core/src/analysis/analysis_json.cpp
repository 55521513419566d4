// analysis.json: what scripts/report.py renders. Its format is documented in docs/report.md;
// not-a-number (no value) is written as null.
#include <cmath>
#include <nlohmann/json.hpp>

#include "../common/atomic_file.hpp"
#include "mrpb/analysis.hpp"

namespace mrpb {

namespace {

using Json = nlohmann::ordered_json;

// Format of the file, raised when a field changes meaning.
constexpr int kFormat = 1;

Json number(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }
Json interval(const Interval& i) { return Json::array({number(i.lo), number(i.hi)}); }

Json definitions(std::uint64_t seed) {
  return {{"pairing", "same (scenario, test, seed), both succeeded, both values finite"},
          {"difference", "a - b, in the metric's unit"},
          {"bootstrap",
           {{"statistic", "median"},
            {"method", "percentile"},
            {"resamples", kReportResamples},
            {"level", 0.95},
            {"seed", seed},
            {"generator", "splitmix64"}}},
          {"tie_tolerance", kTieTolerance},
          {"success_interval", {{"method", "wilson"}, {"z", kZ95}}},
          {"quantiles", "Hyndman-Fan type 7 (numpy's default)"}};
}

Json metricsJson(const std::vector<MetricSpec>& metrics) {
  Json out = Json::array();
  for (const MetricSpec& m : metrics)
    out.push_back({{"name", m.name},
                   {"unit", m.unit},
                   {"group", m.group},
                   {"paper", m.paper},
                   {"better", m.better == Better::kHigher ? "higher" : "lower"},
                   {"description", m.description}});
  return out;
}

// Each label once, with what it stands for and its number of episodes; and each episode's label.
std::pair<Json, Json> labelsJson(const std::vector<EpisodeRow>& episodes) {
  std::map<std::string, Json> labels;
  Json of_episode = Json::object();
  for (const EpisodeRow& e : episodes) {
    Json& l = labels[e.label];
    if (l.is_null())
      l = {{"label", e.label},
           {"planner_id", e.planner_id},
           {"config_id", e.config_id},
           {"preset", e.preset},
           {"setup_id", e.setup_id},
           {"episodes", 0},
           {"planner_features", e.planner_features}};
    l["episodes"] = l["episodes"].get<int>() + 1;
    of_episode[std::to_string(e.id)] = e.label;
  }
  Json list = Json::array();
  for (auto& [_, l] : labels) list.push_back(std::move(l));
  return {list, of_episode};
}

Json labelSummariesJson(const std::vector<LabelSummary>& summaries,
                        const std::vector<MetricSpec>& metrics) {
  Json labels = Json::array();
  for (const LabelSummary& s : summaries) {
    Json spreads = Json::object();
    for (std::size_t i = 0; i < metrics.size(); ++i) {
      const Spread& m = s.metrics[i];
      spreads[metrics[i].name] = {
          {"n", m.n}, {"median", number(m.median)}, {"q1", number(m.q1)}, {"q3", number(m.q3)}};
    }
    labels.push_back({{"label", s.label},
                      {"episodes", s.episodes},
                      {"successes", s.successes},
                      {"outcomes", s.outcomes},
                      {"success_rate",
                       number(static_cast<double>(s.successes) / static_cast<double>(s.episodes))},
                      {"success_ci", interval(s.success_ci)},
                      {"metrics", spreads}});
  }
  return labels;
}

Json familiesJson(const std::vector<FamilySummary>& families,
                  const std::vector<MetricSpec>& metrics) {
  Json out = Json::array();
  for (const FamilySummary& f : families)
    out.push_back({{"family", f.family}, {"labels", labelSummariesJson(f.labels, metrics)}});
  return out;
}

Json seedSpreadsJson(const std::vector<TestSpread>& tests, const std::vector<MetricSpec>& metrics) {
  Json out = Json::array();
  for (const TestSpread& t : tests)
    out.push_back({{"family", t.family},
                   {"scenario", t.scenario},
                   {"test", t.test},
                   {"labels", labelSummariesJson(t.labels, metrics)}});
  return out;
}

Json pairedJson(const std::vector<PairedComparison>& pairs) {
  Json out = Json::array();
  for (const PairedComparison& p : pairs) {
    Json stats = Json::object();
    for (const PairedStat& s : p.stats)
      stats[s.metric] = {
          {"n", s.n},       {"median", number(s.median)}, {"ci", interval(s.ci)}, {"wins", s.wins},
          {"ties", s.ties}, {"losses", s.losses}};
    out.push_back({{"a", p.a}, {"b", p.b}, {"common", p.common}, {"metrics", stats}});
  }
  return out;
}

}  // namespace

void writeAnalysisJson(const std::filesystem::path& db, const std::filesystem::path& file) {
  const Results r = readResults(db);
  auto [labels, episode_labels] = labelsJson(r.episodes);
  const Json doc = {{"format", kFormat},
                    {"database", db.string()},
                    {"definitions", definitions(kReportSeed)},
                    {"metrics", metricsJson(r.metrics)},
                    {"labels", labels},
                    {"episode_labels", episode_labels},
                    {"families", familiesJson(familySummaries(r), r.metrics)},
                    {"paired", pairedJson(pairedComparisons(r, kReportSeed))},
                    {"seed_spreads", seedSpreadsJson(seedSpreads(r), r.metrics)}};
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  writeFileAtomically(file, doc.dump(1) + "\n");
}

}  // namespace mrpb

// The statistics of a report, computed from a results database: each episode under its planner
// label, paired comparisons of two labels on the episodes both succeeded in, and per-family
// success rates and metric spreads. `mrpb report` writes them as analysis.json for
// scripts/report.py to render; docs/report.md defines every number.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "mrpb/metric_fields.hpp"
#include "mrpb/statistics.hpp"

namespace mrpb {

// One metric as the database's metric_info table describes it (the registry that wrote it).
struct MetricSpec {
  std::string name, unit, group, description;
  bool paper = false;
  Better better = Better::kLower;

  MetricSpec() = default;
  MetricSpec(const MetricInfo& m);  // NOLINT: implicit, so *findMetric("T") can be passed
};

struct EpisodeRow {
  std::int64_t id = 0;  // the database's row id
  std::string planner_id, config_id, preset, setup_id, scenario, test, family, outcome;
  std::uint64_t seed = 0;
  std::vector<std::string> planner_features;  // planner_features_json; empty before schema 4
  std::string label;                          // see assignLabels
  std::map<std::string, double> metrics;      // metrics_json; null (not finite) as NaN

  bool succeeded() const { return outcome == "success"; }
  double metric(const std::string& name) const;  // NaN when absent
};

struct Results {
  std::vector<MetricSpec> metrics;   // metric_info, in its order
  std::vector<EpisodeRow> episodes;  // in id order, labelled
};

// Reads metric_info and every episode. A database without `preset` and `setup_id` columns (from
// before presets) has one preset and one setup, both "". Throws mrpb::Error naming the file when
// it is not a results database.
Results readResults(const std::filesystem::path& db);

// What an episode of a results database needs to be run again (`mrpb view DB --episode`).
struct StoredEpisode {
  std::string key, planner_id, config_id, setup_id, preset, setup_json, scenario_file, test;
  std::uint64_t seed = 1;
  std::map<std::string, std::string> params;         // params_json: the full set
  std::vector<std::pair<double, double>> positions;  // each call's x, y, in order
  std::string frames;  // encodeFrames() as `mrpb suite --frames` kept them; "" when it did not
};

// The episode of `key` (EpisodeKey::text()). Throws mrpb::Error naming the file when there is no
// such episode or the file is not a results database.
StoredEpisode readStoredEpisode(const std::filesystem::path& db, const std::string& key);

// The one labelling rule: planner_id, then "@" and the first 6 hex digits of config_id when that
// planner has several configurations (all 12 when 6 would not tell them apart), then "[preset]"
// when the episodes hold several presets, then "#" and 6 hex digits of setup_id when what is
// labelled so far still spans several setups (supervision, noise or tracking changed).
void assignLabels(std::vector<EpisodeRow>& episodes);
std::vector<std::string> labelsOf(const std::vector<EpisodeRow>& episodes);  // sorted, unique

// The fixed seed of every bootstrap in a report, so that a report is reproducible.
inline constexpr std::uint64_t kReportSeed = 0x6d727062;  // "mrpb" in ASCII
inline constexpr int kReportResamples = 2000;
// Two values are tied when |a - b| <= kTieTolerance * max(|a|, |b|).
inline constexpr double kTieTolerance = 1e-9;

// The episodes of `a` and `b` with the same (scenario, test, seed) where both succeeded, in
// that key's order; of several episodes of one label with one key, the first by id.
std::vector<std::pair<const EpisodeRow*, const EpisodeRow*>> commonSuccesses(
    const std::vector<EpisodeRow>& episodes, const std::string& a, const std::string& b);

struct PairedStat {
  std::string a, b, metric;
  std::size_t n = 0;                   // common successes where both values are finite
  double median = kNotANumber;         // of a - b, in the metric's unit
  Interval ci;                         // percentile bootstrap of that median
  int wins = 0, ties = 0, losses = 0;  // for a, by the metric's direction
};

// Label `a` against label `b` on one metric, over their common successes.
PairedStat pairedStat(const std::vector<EpisodeRow>& episodes, const std::string& a,
                      const std::string& b, const MetricSpec& metric,
                      std::uint64_t seed = kReportSeed);

struct PairedComparison {
  std::string a, b;
  std::size_t common = 0;         // (scenario, test, seed) keys both succeeded in
  std::vector<PairedStat> stats;  // one per metric, in Results::metrics order
};

// Every ordered pair of distinct labels.
std::vector<PairedComparison> pairedComparisons(const Results& results,
                                                std::uint64_t seed = kReportSeed);

struct LabelSummary {
  std::string label;
  std::size_t episodes = 0, successes = 0;
  std::map<std::string, std::size_t> outcomes;  // episodes per outcome name
  Interval success_ci;                          // Wilson, 95 %
  std::vector<Spread> metrics;  // over the successful episodes, in Results::metrics order
};

struct FamilySummary {
  std::string family;  // static, partially_unknown, dynamic (then any other), and "all" last
  std::vector<LabelSummary> labels;  // the labels with episodes in the family
};

std::vector<FamilySummary> familySummaries(const Results& results);

// One test's spread over its seeds (noise, or a planner's own randomness), per label.
struct TestSpread {
  std::string family, scenario, test;
  std::vector<LabelSummary> labels;  // over that label's seeds of this test
};

// Every test that some label ran with more than one seed, in scenario and test order; empty for a
// database of one seed per test.
std::vector<TestSpread> seedSpreads(const Results& results);

// analysis.json (format in docs/report.md): the registry, labels, families and paired
// comparisons of the database `db`.
void writeAnalysisJson(const std::filesystem::path& db, const std::filesystem::path& file);

}  // namespace mrpb

// Paired comparisons: two labels on the same (scenario, test, seed), where both succeeded, so a
// planner that fails the hard tests is not rewarded for the easy ones it is left with.
#include <cmath>
#include <tuple>

#include "mrpb/analysis.hpp"

namespace mrpb {

namespace {

using Key = std::tuple<std::string, std::string, std::uint64_t>;

// The successes of one label by key, the first by id where a key repeats.
std::map<Key, const EpisodeRow*> successesOf(const std::vector<EpisodeRow>& episodes,
                                             const std::string& label) {
  std::map<Key, const EpisodeRow*> out;
  for (const EpisodeRow& e : episodes) {
    if (e.label != label || !e.succeeded()) continue;
    const EpisodeRow*& slot = out[{e.scenario, e.test, e.seed}];
    if (slot == nullptr || e.id < slot->id) slot = &e;
  }
  return out;
}

// +1 when `a` is better than `b` by `better`, -1 when worse, 0 when tied.
int compare(double a, double b, Better better) {
  if (std::abs(a - b) <= kTieTolerance * std::max(std::abs(a), std::abs(b))) return 0;
  return (a > b) == (better == Better::kHigher) ? 1 : -1;
}

}  // namespace

std::vector<std::pair<const EpisodeRow*, const EpisodeRow*>> commonSuccesses(
    const std::vector<EpisodeRow>& episodes, const std::string& a, const std::string& b) {
  const auto of_a = successesOf(episodes, a), of_b = successesOf(episodes, b);
  std::vector<std::pair<const EpisodeRow*, const EpisodeRow*>> out;
  for (const auto& [key, e] : of_a)
    if (const auto it = of_b.find(key); it != of_b.end()) out.emplace_back(e, it->second);
  return out;
}

PairedStat pairedStat(const std::vector<EpisodeRow>& episodes, const std::string& a,
                      const std::string& b, const MetricSpec& metric, std::uint64_t seed) {
  PairedStat s;
  s.a = a, s.b = b, s.metric = metric.name;
  std::vector<double> differences;
  for (const auto& [ea, eb] : commonSuccesses(episodes, a, b)) {
    const double va = ea->metric(metric.name), vb = eb->metric(metric.name);
    if (!std::isfinite(va) || !std::isfinite(vb)) continue;
    differences.push_back(va - vb);
    const int c = compare(va, vb, metric.better);
    (c > 0 ? s.wins : c < 0 ? s.losses : s.ties) += 1;
  }
  s.n = differences.size();
  s.median = spreadOf(differences).median;
  s.ci = bootstrapMedianInterval(differences, {seed, kReportResamples, 0.95});
  return s;
}

std::vector<PairedComparison> pairedComparisons(const Results& results, std::uint64_t seed) {
  const std::vector<std::string> labels = labelsOf(results.episodes);
  std::vector<PairedComparison> out;
  for (const std::string& a : labels)
    for (const std::string& b : labels) {
      if (a == b) continue;
      PairedComparison& p = out.emplace_back();
      p.a = a, p.b = b;
      p.common = commonSuccesses(results.episodes, a, b).size();
      for (const MetricSpec& m : results.metrics)
        p.stats.push_back(pairedStat(results.episodes, a, b, m, seed));
    }
  return out;
}

}  // namespace mrpb

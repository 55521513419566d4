// The report's statistics tables against the database: success with Wilson intervals, medians
// and quartiles per family, and paired comparisons on common successes. The pairing and the
// spreads are recomputed here from the episodes; the quantile and Wilson formulas are those of
// mrpb/statistics.hpp (checked against hand values in tests/unit/analysis), and the bootstrap
// intervals are read from analysis.json, whose determinism the unit tests check.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <set>
#include <tuple>

#include "mrpb/statistics.hpp"
#include "report_check_internal.hpp"

namespace mrpb::testing::report {

namespace fs = std::filesystem;

namespace {

// "[lo, hi]" (appended, not added: GCC 12 warns falsely on "[" + std::string).
std::string bracket(const std::string& lo, const std::string& hi) {
  return std::string("[").append(lo).append(", ").append(hi).append("]");
}

std::string percentInterval(const Interval& i) {
  return bracket(fixed(100 * i.lo, 1), fixed(100 * i.hi, 1));
}

std::vector<const Episode*> ofLabel(const Db& db, const std::string& label,
                                    const std::string& family) {
  std::vector<const Episode*> out;
  for (const Episode& e : db.episodes)
    if (e.label == label && (family == "all" || e.family == family)) out.push_back(&e);
  return out;
}

std::size_t successes(const std::vector<const Episode*>& eps) {
  return static_cast<std::size_t>(
      std::count_if(eps.begin(), eps.end(), [](auto* e) { return e->success(); }));
}

std::vector<std::string> successRow(const std::string& label,
                                    const std::vector<const Episode*>& eps) {
  const std::size_t ok = successes(eps);
  return {label, std::to_string(eps.size()), std::to_string(ok),
          fixed(100.0 * (static_cast<double>(ok) / static_cast<double>(eps.size())), 1),
          percentInterval(wilsonInterval(ok, eps.size()))};
}

// "median [q1, q3]", " n=K" added where fewer than the successes had a finite value.
std::string spreadCell(const std::vector<const Episode*>& eps, const MetricRow& m) {
  std::vector<double> v;
  for (const Episode* e : eps)
    if (e->success() && std::isfinite(e->metric(m.name))) v.push_back(e->metric(m.name));
  if (v.empty()) return "-";
  std::sort(v.begin(), v.end());
  const std::size_t ok = successes(eps);
  return fixed(quantileSorted(v, 0.5), m.digits) + " " +
         bracket(fixed(quantileSorted(v, 0.25), m.digits),
                 fixed(quantileSorted(v, 0.75), m.digits)) +
         (v.size() == ok ? "" : " n=" + std::to_string(v.size()));
}

std::vector<std::string> familiesOf(const Db& db) {
  std::set<std::string> present;
  for (const Episode& e : db.episodes) present.insert(e.family);
  std::vector<std::string> out;
  for (const char* f : {"static", "partially_unknown", "dynamic"})
    if (present.erase(f) > 0) out.emplace_back(f);
  out.insert(out.end(), present.begin(), present.end());
  out.emplace_back("all");
  return out;
}

void expectColumnsNotEmpty(const fs::path& file, const Table& shown,
                           const std::vector<std::vector<std::string>>& db_body) {
  for (std::size_t c = 0; c < shown.header.size(); ++c) {
    const bool db_has =
        std::any_of(db_body.begin(), db_body.end(), [&](auto& r) { return r[c] != "-"; });
    const bool shows = std::any_of(shown.body.begin(), shown.body.end(),
                                   [&](auto& r) { return c < r.size() && r[c] != "-"; });
    EXPECT_TRUE(shows || !db_has) << file << ": column " << shown.header[c]
                                  << " is empty though the database holds values for it";
  }
}

void expectGroupTable(const fs::path& report, const Db& db, const std::string& family,
                      const std::vector<std::string>& labels, const std::string& group) {
  std::vector<const MetricRow*> ms;
  for (const MetricRow& m : db.metrics)
    if (m.group == group) ms.push_back(&m);
  std::vector<std::string> header = {"label", "successes"};
  std::vector<std::vector<std::string>> body;
  bool any = false;
  for (const std::string& l : labels) {
    const auto eps = ofLabel(db, l, family);
    auto& row = body.emplace_back(std::vector<std::string>{l, std::to_string(successes(eps))});
    for (const MetricRow* m : ms)
      row.push_back(spreadCell(eps, *m)), any = any || row.back() != "-";
  }
  for (const MetricRow* m : ms) header.push_back(heading(*m));
  const fs::path file = report / "tables" / ("family_" + family + "_" + group + ".md");
  if (!any) {
    EXPECT_FALSE(fs::exists(file)) << file << ": a table with no value";
    return;
  }
  const Table t = readMarkdownTable(file);
  EXPECT_EQ(t.header, header) << file;
  expectColumnsNotEmpty(file, t, body);
  EXPECT_EQ(t.body, body) << file;
}

using Key = std::tuple<std::string, std::string, long>;

// Keys a label succeeded in, the first episode by id where a key repeats.
std::map<Key, const Episode*> successesByKey(const Db& db, const std::string& label) {
  std::map<Key, const Episode*> out;
  for (const Episode& e : db.episodes) {
    if (e.label != label || !e.success()) continue;
    const Episode*& slot = out[{e.scenario, e.test, e.seed}];
    if (slot == nullptr || e.id < slot->id) slot = &e;
  }
  return out;
}

struct Paired {
  std::vector<double> d;  // a - b
  int wins = 0, ties = 0, losses = 0;
};

Paired paired(const Db& db, const std::string& a, const std::string& b, const MetricRow& m) {
  const auto of_a = successesByKey(db, a), of_b = successesByKey(db, b);
  Paired p;
  for (const auto& [key, ea] : of_a) {
    if (!of_b.count(key)) continue;
    const double va = ea->metric(m.name), vb = of_b.at(key)->metric(m.name);
    if (!std::isfinite(va) || !std::isfinite(vb)) continue;
    p.d.push_back(va - vb);
    if (std::abs(va - vb) <= 1e-9 * std::max(std::abs(va), std::abs(vb)))
      ++p.ties;
    else
      ++((va > vb) == m.higher ? p.wins : p.losses);
  }
  std::sort(p.d.begin(), p.d.end());
  return p;
}

std::vector<std::string> pairedRow(const Db& db, const nlohmann::json& stat, const std::string& a,
                                   const std::string& b, const MetricRow& m) {
  const Paired p = paired(db, a, b, m);
  EXPECT_EQ(stat.at("n").get<std::size_t>(), p.d.size()) << a << " vs " << b << " " << m.name;
  const auto& ci = stat.at("ci");
  std::string favours, ci_text = "-";
  if (!ci[0].is_null()) {
    const double lo = ci[0], hi = ci[1];
    ci_text = bracket(fixed(lo, m.digits), fixed(hi, m.digits));
    if (lo > 0 || hi < 0) favours = (lo > 0) == m.higher ? a : b;
  }
  EXPECT_EQ(p.d.empty(), ci[0].is_null()) << a << " vs " << b << " " << m.name;
  return {m.name,
          m.unit.empty() ? "-" : m.unit,
          m.higher ? "higher" : "lower",
          std::to_string(p.d.size()),
          p.d.empty() ? "-" : fixed(quantileSorted(p.d, 0.5), m.digits),
          ci_text,
          std::to_string(p.wins) + "/" + std::to_string(p.ties) + "/" + std::to_string(p.losses),
          favours};
}

const nlohmann::json& pairOf(const nlohmann::json& analysis, const std::string& a,
                             const std::string& b) {
  for (const auto& p : analysis.at("paired"))
    if (p.at("a") == a && p.at("b") == b) return p;
  ADD_FAILURE() << "analysis.json has no pair " << a << ", " << b;
  static const nlohmann::json none = {{"metrics", nlohmann::json::object()}};
  return none;
}

}  // namespace

void expectSuccessTable(const fs::path& report, const Db& db) {
  std::set<std::string> outcomes;
  for (const Episode& e : db.episodes) outcomes.insert(e.outcome);
  const Table t = readMarkdownTable(report / "tables/success.md");
  std::vector<std::string> header = {"label", "planner",  "features",  "config",         "preset",
                                     "setup", "episodes", "success %", "95 % Wilson (%)"};
  header.insert(header.end(), outcomes.begin(), outcomes.end());
  EXPECT_EQ(t.header, header);
  ASSERT_EQ(t.body.size(), db.labels.size());
  for (std::size_t r = 0; r < db.labels.size(); ++r) {
    const auto eps = ofLabel(db, db.labels[r], "all");
    const auto s = successRow(db.labels[r], eps);
    std::vector<std::string> row = {s[0],
                                    eps[0]->planner_id,
                                    eps[0]->features,
                                    eps[0]->config_id,
                                    eps[0]->preset.empty() ? "-" : eps[0]->preset,
                                    eps[0]->setup_id.empty() ? "-" : eps[0]->setup_id,
                                    s[1],
                                    s[3],
                                    s[4]};
    for (const std::string& o : outcomes)
      row.push_back(std::to_string(
          std::count_if(eps.begin(), eps.end(), [&](auto* e) { return e->outcome == o; })));
    EXPECT_EQ(t.body[r], row) << "success.md row " << r + 1;
  }
}

void expectFamilyTables(const fs::path& report, const Db& db) {
  std::vector<std::string> groups;
  for (const MetricRow& m : db.metrics)
    if (std::find(groups.begin(), groups.end(), m.group) == groups.end()) groups.push_back(m.group);
  for (const std::string& family : familiesOf(db)) {
    std::set<std::string> present;
    for (const Episode& e : db.episodes)
      if (family == "all" || e.family == family) present.insert(e.label);
    const std::vector<std::string> labels(present.begin(), present.end());
    const Table t = readMarkdownTable(report / "tables" / ("family_" + family + "_success.md"));
    ASSERT_EQ(t.body.size(), labels.size()) << family;
    for (std::size_t r = 0; r < labels.size(); ++r)
      EXPECT_EQ(t.body[r], successRow(labels[r], ofLabel(db, labels[r], family)))
          << family << " row " << r + 1;
    for (const std::string& g : groups) expectGroupTable(report, db, family, labels, g);
  }
}

void expectPairedTables(const fs::path& report, const Db& db) {
  const auto analysis = nlohmann::json::parse(readText(report / "analysis.json"));
  std::vector<std::vector<std::string>> overview;  // pair, common, favoured label per paper metric
  for (std::size_t i = 0; i < db.labels.size(); ++i)
    for (std::size_t j = i + 1; j < db.labels.size(); ++j) {
      const std::string &a = db.labels[i], &b = db.labels[j];
      const auto& stats = pairOf(analysis, a, b).at("metrics");
      const auto of_a = successesByKey(db, a), of_b = successesByKey(db, b);
      const auto common =
          std::count_if(of_a.begin(), of_a.end(), [&](auto& k) { return of_b.count(k.first) > 0; });
      auto& glance =
          overview.emplace_back(std::vector<std::string>{a + " vs " + b, std::to_string(common)});
      for (const bool paper : {true, false}) {
        std::vector<std::vector<std::string>> body;
        for (const MetricRow& m : db.metrics)
          if (m.paper == paper && stats.contains(m.name))
            body.push_back(pairedRow(db, stats.at(m.name), a, b, m));
        if (paper)
          for (const auto& r : body)
            glance.push_back(r[3] == "0" ? "-" : r[7].empty() ? "neither" : r[7]);
        const fs::path file =
            report / "tables" /
            ("paired_" + slug(a) + "_vs_" + slug(b) + (paper ? "" : "_extras") + ".md");
        const Table t = readMarkdownTable(file);
        ASSERT_EQ(t.header.size(), 8u) << file;
        expectColumnsNotEmpty(file, t, body);
        EXPECT_EQ(t.body, body) << file;
      }
    }
  if (overview.size() > 1) {
    EXPECT_EQ(readMarkdownTable(report / "tables/paired_overview.md").body, overview);
  }
}

}  // namespace mrpb::testing::report

#include "report_check.hpp"

#include <gtest/gtest.h>
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string_view>
#include <tuple>

#include "mrpb/analysis.hpp"
#include "mrpb/sqlite_db.hpp"
#include "report_check_internal.hpp"

namespace mrpb::testing {

namespace report {

namespace fs = std::filesystem;

namespace {

// The paper's precision (Tables II-IV), which the report keeps for its seven metrics.
const std::map<std::string, int> kPaperDigits = {{"d_o", 3},  {"p_o", 2},  {"T", 2}, {"C", 2},
                                                 {"f_ps", 3}, {"f_vs", 3}, {"S", 2}};
constexpr std::size_t kMaxValueColumns = 8;

// Runs `sql` and calls `row` for each result row.
template <class Row>
void query(SqliteDb& h, const std::string& sql, Row row) {
  SqliteStatement s = h.prepare(sql);
  while (s.step()) row(s);
}

std::vector<MetricRow> readMetricInfo(SqliteDb& h) {
  std::vector<MetricRow> out;
  query(h, "SELECT name, unit, metric_group, paper, better FROM metric_info ORDER BY position",
        [&](const SqliteStatement& s) {
          MetricRow m{s.text(0), s.text(1), s.text(2), s.integer(3) != 0, s.text(4) == "higher"};
          if (m.paper) m.digits = kPaperDigits.at(m.name);
          out.push_back(m);
        });
  return out;
}

std::vector<Episode> readEpisodes(SqliteDb& h) {
  std::set<std::string> columns;  // preset and setup_id came with presets
  query(h, "SELECT name FROM pragma_table_info('episodes')",
        [&](const SqliteStatement& s) { columns.insert(s.text(0)); });
  auto orEmpty = [&](const char* c) { return columns.count(c) ? std::string(c) : "''"; };
  std::vector<Episode> out;
  query(h,
        "SELECT id, seed, key, planner_id, config_id, " + orEmpty("preset") + ", " +
            orEmpty("setup_id") +
            ", scenario, test, family, outcome, metrics_json, reference_json,"
            " (SELECT COUNT(*) FROM calls WHERE episode_id = episodes.id), " +
            orEmpty("planner_features_json") + " FROM episodes",
        [&](const SqliteStatement& s) {
          Episode e;
          e.id = s.int64(0);
          e.seed = s.int64(1);
          std::string* texts[] = {&e.key,      &e.planner_id, &e.config_id, &e.preset, &e.setup_id,
                                  &e.scenario, &e.test,       &e.family,    &e.outcome};
          for (int i = 0; i < 9; ++i) *texts[i] = s.text(i + 2);
          const auto metrics = nlohmann::json::parse(s.text(11));
          for (const auto& [k, v] : metrics.items())
            e.metrics[k] = v.is_number() ? v.get<double>() : NAN;
          e.reference = s.text(12);
          e.calls = s.integer(13);
          const std::string features = s.text(14);
          for (const auto& f : nlohmann::json::parse(features.empty() ? "[]" : features))
            e.features += (e.features.empty() ? "" : ", ") + f.get<std::string>();
          if (e.features.empty()) e.features = "-";
          out.push_back(e);
        });
  return out;
}

// The labelling rule is mrpb::assignLabels, checked on its own in tests/unit/analysis.
void label(std::vector<Episode>& episodes) {
  std::vector<EpisodeRow> rows(episodes.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Episode& e = episodes[i];
    rows[i].planner_id = e.planner_id, rows[i].config_id = e.config_id;
    rows[i].preset = e.preset, rows[i].setup_id = e.setup_id;
  }
  assignLabels(rows);
  for (std::size_t i = 0; i < rows.size(); ++i) episodes[i].label = rows[i].label;
}

std::vector<std::string> naturalParts(const std::string& s) {
  std::vector<std::string> parts;
  for (char c : s) {
    const bool digit = std::isdigit(static_cast<unsigned char>(c)) != 0;
    if (parts.empty() || digit != (std::isdigit(static_cast<unsigned char>(parts.back()[0])) != 0))
      parts.emplace_back();
    parts.back() += c;
  }
  return parts;
}

using Cell = std::map<std::string, const Episode*>;  // label -> its lowest seed's episode

std::string paperCell(const Episode* e, const MetricRow& m) {
  if (e == nullptr || !e->success()) return "-";
  return fixed(e->metric(m.name), m.digits);
}

// The text of (label, metric) in a row: bold where it is the best shown among all labels.
std::string expectedPaperCell(const Cell& cell, const std::string& label, const MetricRow& m,
                              const std::vector<std::string>& labels) {
  auto of = [&](const std::string& l) { return cell.count(l) ? cell.at(l) : nullptr; };
  const std::string text = paperCell(of(label), m);
  bool best = text != "-" && labels.size() > 1;
  for (const auto& other : labels) {
    const std::string o = paperCell(of(other), m);
    if (best && o != "-")
      best = m.higher ? std::stod(o) <= std::stod(text) : std::stod(o) >= std::stod(text);
  }
  return best ? "**" + text + "**" : text;
}

void expectPaperTables(const fs::path& report, const std::string& family, const Db& db) {
  std::vector<std::pair<std::string, std::string>> order;
  std::map<std::pair<std::string, std::string>, Cell> rows;
  for (const Episode& e : db.episodes) {
    if (e.family != family) continue;
    auto& cell = rows[{e.scenario, e.test}];
    if (cell.empty()) order.emplace_back(e.scenario, e.test);
    if (!cell.count(e.label) || cell[e.label]->seed > e.seed) cell[e.label] = &e;
  }
  if (order.empty()) return;
  std::map<std::string, std::pair<std::string, const MetricRow*>> column_of;  // header -> cell
  for (const auto& l : db.labels)
    for (const MetricRow& m : db.metrics)
      if (m.paper) column_of[l + " " + heading(m)] = {l, &m};
  std::set<std::string> seen;
  for (int k = 1;
       fs::exists(report / "tables" / ("table_" + family + "_" + std::to_string(k) + ".md")); ++k) {
    const fs::path file = report / "tables" / ("table_" + family + "_" + std::to_string(k) + ".md");
    const Table t = readMarkdownTable(file);
    ASSERT_GE(t.header.size(), 3u) << file;
    EXPECT_LE(t.header.size() - 2, kMaxValueColumns) << file << " is wider than the page";
    EXPECT_EQ(t.header[0], "scenario");
    EXPECT_EQ(t.header[1], "test");
    ASSERT_EQ(t.body.size(), order.size()) << file;
    for (std::size_t c = 2; c < t.header.size(); ++c) {
      ASSERT_TRUE(column_of.count(t.header[c])) << file << ": unknown column " << t.header[c];
      EXPECT_TRUE(seen.insert(t.header[c]).second) << file << ": column twice: " << t.header[c];
      const auto& [lab, metric] = column_of[t.header[c]];
      for (std::size_t r = 0; r < order.size(); ++r) {
        ASSERT_EQ(t.body[r].size(), t.header.size()) << file << " row " << r + 1;
        EXPECT_EQ(t.body[r][0] + "/" + t.body[r][1], order[r].first + "/" + order[r].second);
        EXPECT_EQ(t.body[r][c], expectedPaperCell(rows[order[r]], lab, *metric, db.labels))
            << file << " row " << r + 1 << " column " << t.header[c];
      }
    }
  }
  EXPECT_EQ(seen.size(), column_of.size())
      << family << ": some label or paper metric has no column";
}

// The first field of every record of a CSV file (quoted fields may hold commas and quotes).
std::vector<std::string> csvFirstFields(const fs::path& file) {
  std::vector<std::string> firsts;
  std::string field;
  bool quoted = false;
  int index = 0;  // of the field in its record
  for (char c : readText(file)) {
    if (c == '"') {
      quoted = !quoted;  // a doubled quote toggles twice
    } else if (!quoted && (c == ',' || c == '\n')) {
      if (index == 0) firsts.push_back(field);
      field.clear();
      index = c == '\n' ? 0 : index + 1;
    } else if (c != '\r') {
      field += c;
    }
  }
  if (!field.empty() || index != 0) ADD_FAILURE() << file << " does not end in a newline";
  return firsts;
}

void expectCsvs(const fs::path& report, const Db& db) {
  for (const char* name : {"episodes.csv", "metrics.csv"}) {
    auto rows = csvFirstFields(report / "csv" / name);
    ASSERT_FALSE(rows.empty()) << name;
    EXPECT_EQ(rows.front(), "id") << name;
    EXPECT_EQ(rows.size(), db.episodes.size() + 1) << name << ": one row per episode";
  }
  const std::string metrics_header = readText(report / "csv/metrics.csv").substr(0, 4096);
  for (const MetricRow& m : db.metrics)
    EXPECT_NE(metrics_header.find("," + m.name), std::string::npos)
        << "metrics.csv lacks " << m.name;
  std::map<std::string, int> calls;
  const auto call_rows = csvFirstFields(report / "csv/calls.csv");
  ASSERT_FALSE(call_rows.empty());
  EXPECT_EQ(call_rows.front(), "key");
  for (std::size_t i = 1; i < call_rows.size(); ++i) ++calls[call_rows[i]];
  std::map<std::string, int> expected;
  for (const Episode& e : db.episodes)
    if (e.calls > 0) expected[e.key] = e.calls;
  EXPECT_EQ(calls, expected) << "calls.csv: one row per call of each episode";
}

void expectPlots(const fs::path& report, const Db& db) {
  std::set<std::string> expected = {"metrics.png", "compute_time.png"};
  for (const Episode& e : db.episodes)
    for (const char* kind : {"_trajectories.png", "_velocities.png"})
      expected.insert(e.scenario + "__" + e.test + kind);
  std::set<std::string> found;
  for (const auto& f : fs::directory_iterator(report / "plots")) {
    const std::string name = f.path().filename().string();
    if (!name.starts_with("sweep_")) found.insert(name);  // a planner with several configurations
  }
  EXPECT_EQ(found, expected);
  const std::string index = readText(report / "index.html");
  for (const auto& name : found) {
    EXPECT_EQ(readText(report / "plots" / name).substr(0, 8), "\x89PNG\r\n\x1a\n")
        << name << " is not a PNG";
    EXPECT_NE(index.find("src='plots/" + name + "'"), std::string::npos)
        << "index.html does not show " << name;
  }
}

// The parts in the order a reader meets them.
void expectTopDownOrder(const fs::path& report) {
  const std::string index = readText(report / "index.html");
  std::size_t at = 0;
  for (const char* part : {"1. Headline", "2. Per family", "3. Per test", "4. Plots"}) {
    const std::size_t next = index.find(std::string("'>") + part + "</h2>", at);
    ASSERT_NE(next, std::string::npos) << "index.html: no part '" << part << "' after the last";
    at = next;
  }
}

// `text` as Python's shlex.quote writes it for a shell.
std::string shellQuoted(const std::string& text) {
  const bool plain = !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 ||
           std::string_view("@%+=:,./-_").find(c) != std::string_view::npos;
  });
  if (plain) return text;
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\"'\"'") : std::string(1, c);
  return out + "'";
}

// The Episodes part: one row per episode in the report's order, every cell from the database, the
// viewer cell a page that exists, a reason, or the `mrpb view` command naming the episode's key.
void expectEpisodesTable(const fs::path& report, const Db& db) {
  const Table t = readMarkdownTable(report / "tables/episodes.md");
  std::vector<std::string> header = {"id", "label", "scenario", "test", "seed", "outcome"};
  std::vector<const MetricRow*> paper;
  for (const MetricRow& m : db.metrics)
    if (m.paper) {
      header.push_back(heading(m));
      paper.push_back(&m);
    }
  header.push_back("viewer");
  EXPECT_EQ(t.header, header);
  ASSERT_EQ(t.body.size(), db.episodes.size()) << "tables/episodes.md: not one row per episode";
  for (std::size_t i = 0; i < db.episodes.size(); ++i) {
    const Episode& e = db.episodes[i];
    const auto& row = t.body[i];
    ASSERT_EQ(row.size(), header.size());
    std::vector<std::string> expected = {std::to_string(e.id),   e.label,  e.scenario, e.test,
                                         std::to_string(e.seed), e.outcome};
    for (const MetricRow* m : paper) expected.push_back(fixed(e.metric(m->name), m->digits));
    EXPECT_EQ(std::vector<std::string>(row.begin(), row.end() - 1), expected) << e.key;
    const std::string& viewer = row.back();
    if (viewer.starts_with("episodes/")) {
      EXPECT_EQ(viewer, "episodes/" + std::to_string(e.id) + ".html") << e.key;
      EXPECT_TRUE(fs::is_regular_file(report / viewer)) << viewer;
    } else if (!viewer.starts_with("no page: ")) {
      EXPECT_TRUE(viewer.starts_with("mrpb view ") &&
                  viewer.ends_with(" --episode " + shellQuoted(e.key)))
          << e.key << ": " << viewer;
    }
  }
}

}  // namespace

Db readDb(const fs::path& file) {
  Db db;
  SqliteDb h(file, SqliteDb::Mode::kReadOnly);
  db.metrics = readMetricInfo(h);
  db.episodes = readEpisodes(h);
  label(db.episodes);
  std::sort(db.episodes.begin(), db.episodes.end(), [](const Episode& a, const Episode& b) {
    if (a.scenario != b.scenario) return a.scenario < b.scenario;
    if (a.test != b.test) return naturalLess(a.test, b.test);
    return std::tie(a.planner_id, a.config_id, a.seed) <
           std::tie(b.planner_id, b.config_id, b.seed);
  });
  std::set<std::string> labels;
  for (const Episode& e : db.episodes) labels.insert(e.label);
  db.labels.assign(labels.begin(), labels.end());
  return db;
}

std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  EXPECT_TRUE(in.good()) << file << " is missing";
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Table readMarkdownTable(const fs::path& file) {
  Table t;
  std::stringstream in(readText(file));
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("|", 0) != 0 || line.rfind("|---", 0) == 0) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line.substr(1));
    for (std::string cell; std::getline(ss, cell, '|');) {
      const auto b = cell.find_first_not_of(' '), e = cell.find_last_not_of(' ');
      cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
    }
    (line_no++ == 0 ? t.header : t.body.emplace_back()) = cells;
  }
  return t;
}

std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  return buf;
}

std::string slug(const std::string& text) {
  return std::regex_replace(text, std::regex("[^A-Za-z0-9_.-]+"), "_");
}

std::string heading(const MetricRow& m) {
  return m.unit.empty() ? m.name : m.name + " (" + m.unit + ")";
}

bool naturalLess(const std::string& a, const std::string& b) {
  const auto pa = naturalParts(a), pb = naturalParts(b);
  return std::lexicographical_compare(pa.begin(), pa.end(), pb.begin(), pb.end(),
                                      [](const auto& x, const auto& y) {
                                        if (std::isdigit(static_cast<unsigned char>(x[0])) &&
                                            std::isdigit(static_cast<unsigned char>(y[0])))
                                          return std::stoll(x) < std::stoll(y);
                                        return x < y;
                                      });
}

}  // namespace report

void expectReportMatchesDb(const std::filesystem::path& file, const std::filesystem::path& out) {
  const report::Db db = report::readDb(file);
  ASSERT_FALSE(db.episodes.empty()) << file;
  ASSERT_FALSE(db.metrics.empty()) << file << ": no metric_info";
  for (const char* family : {"static", "partially_unknown", "dynamic"})
    report::expectPaperTables(out, family, db);
  report::expectSuccessTable(out, db);
  report::expectFamilyTables(out, db);
  report::expectPairedTables(out, db);
  report::expectCsvs(out, db);
  report::expectPlots(out, db);
  report::expectTopDownOrder(out);
  report::expectEpisodesTable(out, db);
}

}  // namespace mrpb::testing

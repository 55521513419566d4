#include "report_check.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <tuple>

namespace mrpb::testing {

namespace {

namespace fs = std::filesystem;

struct Metric {
  const char* column;  // in the database
  const char* header;  // in the tables
  bool higher_is_better;
  int digits;
  double scale;  // database unit to table unit
};
constexpr Metric kPaper[] = {
    {"d_o", "d_o (m)", true, 3, 1.0},      {"p_o", "p_o (%)", false, 2, 1.0},
    {"T", "T (s)", false, 2, 1.0},         {"C", "C (ms)", false, 2, 1000.0},
    {"f_ps", "f_ps (m^2)", false, 3, 1.0}, {"f_vs", "f_vs (m/s^2)", false, 3, 1.0},
    {"S", "S (m)", false, 2, 1.0}};

struct Episode {
  std::string key, planner_id, config_id, scenario, test, family, outcome, label;
  long seed = 0;
  std::vector<std::optional<double>> paper;  // in table units, kPaper order
  int calls = 0;
};

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  return buf;
}

// "test2" < "test10", as the report orders tests.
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

// Doubles read as doubles: SQLite's text of a REAL has only 15 digits.
std::vector<Episode> readEpisodes(const fs::path& db) {
  std::string sql =
      "SELECT key, planner_id, config_id, scenario, test, family, outcome, seed, "
      "(SELECT COUNT(*) FROM calls WHERE episode_id = episodes.id)";
  for (const Metric& m : kPaper) sql += std::string(", ") + m.column;
  sqlite3* h = nullptr;
  EXPECT_EQ(sqlite3_open_v2(db.c_str(), &h, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK) << db;
  sqlite3_stmt* s = nullptr;
  EXPECT_EQ(sqlite3_prepare_v2(h, (sql + " FROM episodes").c_str(), -1, &s, nullptr), SQLITE_OK)
      << sqlite3_errmsg(h);
  std::vector<Episode> out;
  while (s != nullptr && sqlite3_step(s) == SQLITE_ROW) {
    Episode e;
    std::string* texts[] = {&e.key,  &e.planner_id, &e.config_id, &e.scenario,
                            &e.test, &e.family,     &e.outcome};
    for (int i = 0; i < 7; ++i)
      *texts[i] = reinterpret_cast<const char*>(sqlite3_column_text(s, i));
    e.seed = sqlite3_column_int64(s, 7);
    e.calls = sqlite3_column_int(s, 8);
    for (std::size_t i = 0; i < std::size(kPaper); ++i) {
      const int col = 9 + static_cast<int>(i);
      e.paper.push_back(sqlite3_column_type(s, col) == SQLITE_NULL
                            ? std::nullopt
                            : std::optional(sqlite3_column_double(s, col) * kPaper[i].scale));
    }
    out.push_back(e);
  }
  sqlite3_finalize(s);
  sqlite3_close(h);
  // The report's order, so that its sums add up in the same order as ours.
  std::sort(out.begin(), out.end(), [](const Episode& a, const Episode& b) {
    if (a.scenario != b.scenario) return a.scenario < b.scenario;
    if (a.test != b.test) return naturalLess(a.test, b.test);
    return std::tie(a.planner_id, a.config_id, a.seed) <
           std::tie(b.planner_id, b.config_id, b.seed);
  });
  std::map<std::string, std::set<std::string>> configs;
  for (const Episode& e : out) configs[e.planner_id].insert(e.config_id);
  for (Episode& e : out)
    e.label = configs[e.planner_id].size() > 1 ? e.planner_id + "@" + e.config_id.substr(0, 6)
                                               : e.planner_id;
  return out;
}

std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  EXPECT_TRUE(in.good()) << file << " is missing";
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> body;
};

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

std::vector<std::string> labelsOf(const std::vector<Episode>& eps) {
  std::set<std::string> s;
  for (const Episode& e : eps) s.insert(e.label);
  return {s.begin(), s.end()};
}

std::string paperCell(const Episode* e, std::size_t metric) {
  if (e == nullptr || e->outcome != "success" || !e->paper[metric]) return "-";
  return fixed(*e->paper[metric], kPaper[metric].digits);
}

void expectPaperTable(const fs::path& file, const std::string& family,
                      const std::vector<Episode>& all) {
  const auto labels = labelsOf(all);
  // (scenario, test) in report order -> label -> the episode with the lowest seed.
  std::vector<std::pair<std::string, std::string>> order;
  std::map<std::pair<std::string, std::string>, std::map<std::string, const Episode*>> rows;
  for (const Episode& e : all) {
    if (e.family != family) continue;
    auto& cell = rows[{e.scenario, e.test}];
    if (cell.empty()) order.emplace_back(e.scenario, e.test);
    if (!cell.count(e.label) || cell[e.label]->seed > e.seed) cell[e.label] = &e;
  }
  std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first < b.first : naturalLess(a.second, b.second);
  });
  const Table t = readMarkdownTable(file);
  std::vector<std::string> header = {"scenario", "test"};
  for (const auto& l : labels)
    for (const Metric& m : kPaper) header.push_back(l + " " + m.header);
  EXPECT_EQ(t.header, header) << file;
  ASSERT_EQ(t.body.size(), order.size()) << file;
  for (std::size_t r = 0; r < order.size(); ++r) {
    const auto& cell = rows[order[r]];
    std::vector<std::string> expected = {order[r].first, order[r].second};
    for (const auto& l : labels)
      for (std::size_t m = 0; m < std::size(kPaper); ++m) {
        const Episode* e = cell.count(l) ? cell.at(l) : nullptr;
        std::string text = paperCell(e, m);
        bool best = text != "-" && labels.size() > 1;
        for (const auto& other : labels) {
          const std::string o = paperCell(cell.count(other) ? cell.at(other) : nullptr, m);
          if (best && o != "-")
            best = kPaper[m].higher_is_better ? std::stod(o) <= std::stod(text)
                                              : std::stod(o) >= std::stod(text);
        }
        expected.push_back(best ? "**" + text + "**" : text);
      }
    EXPECT_EQ(t.body[r], expected) << file << " row " << r + 1;
  }
}

void expectSummary(const fs::path& file, const std::vector<Episode>& all) {
  const Table t = readMarkdownTable(file);
  const auto labels = labelsOf(all);
  ASSERT_EQ(t.body.size(), labels.size()) << file;
  for (std::size_t r = 0; r < labels.size(); ++r) {
    std::vector<const Episode*> eps, ok;
    for (const Episode& e : all)
      if (e.label == labels[r]) {
        eps.push_back(&e);
        if (e.outcome == "success") ok.push_back(&e);
      }
    std::vector<std::string> expected = {labels[r], std::to_string(eps.size()),
                                         fixed(100.0 * ok.size() / eps.size(), 1)};
    for (std::size_t m = 0; m < std::size(kPaper); ++m) {
      double sum = 0.0;
      int n = 0;
      for (const Episode* e : ok)
        if (e->paper[m]) sum += *e->paper[m], ++n;
      expected.push_back(n > 0 ? fixed(sum / n, 3) : "-");
    }
    EXPECT_EQ(t.body[r], expected) << file << " row " << r + 1;
  }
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

void expectCsvs(const fs::path& report, const std::vector<Episode>& all) {
  auto episodes = csvFirstFields(report / "csv/episodes.csv");
  ASSERT_FALSE(episodes.empty());
  EXPECT_EQ(episodes.front(), "id");
  EXPECT_EQ(episodes.size(), all.size() + 1) << "episodes.csv: one row per episode";
  std::map<std::string, int> calls;
  const auto call_rows = csvFirstFields(report / "csv/calls.csv");
  ASSERT_FALSE(call_rows.empty());
  EXPECT_EQ(call_rows.front(), "key");
  for (std::size_t i = 1; i < call_rows.size(); ++i) ++calls[call_rows[i]];
  std::map<std::string, int> expected;
  for (const Episode& e : all)
    if (e.calls > 0) expected[e.key] = e.calls;
  EXPECT_EQ(calls, expected) << "calls.csv: one row per call of each episode";
}

void expectPlots(const fs::path& report, const std::vector<Episode>& all) {
  std::set<std::string> expected = {"metrics.png", "compute_time.png"};
  for (const Episode& e : all)
    for (const char* kind : {"_trajectories.png", "_velocities.png"})
      expected.insert(e.scenario + "__" + e.test + kind);
  std::set<std::string> found;
  for (const auto& f : fs::directory_iterator(report / "plots")) {
    const std::string name = f.path().filename().string();
    if (!name.starts_with("sweep_")) found.insert(name);  // a planner with several configurations
  }
  for (const std::string& name : expected)
    EXPECT_TRUE(found.count(name)) << "missing plot " << name;
  EXPECT_EQ(found, expected);
  const std::string index = readText(report / "index.html");
  for (const auto& name : found) {
    EXPECT_EQ(readText(report / "plots" / name).substr(0, 8), "\x89PNG\r\n\x1a\n")
        << name << " is not a PNG";
    EXPECT_NE(index.find("src='plots/" + name + "'"), std::string::npos)
        << "index.html does not show " << name;
  }
}

}  // namespace

void expectReportMatchesDb(const fs::path& db, const fs::path& report) {
  const std::vector<Episode> all = readEpisodes(db);
  ASSERT_FALSE(all.empty()) << db;
  std::set<std::string> families;
  for (const Episode& e : all) families.insert(e.family);
  for (const auto& family : families)
    expectPaperTable(report / "tables" / ("table_" + family + ".md"), family, all);
  expectSummary(report / "tables/summary.md", all);
  expectCsvs(report, all);
  expectPlots(report, all);
}

}  // namespace mrpb::testing

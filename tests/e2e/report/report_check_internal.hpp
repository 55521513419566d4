// What the report checks share: the database read independently of mrpb's analysis, and the
// markdown tables read back.
#pragma once

#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace mrpb::testing::report {

struct MetricRow {  // one row of metric_info
  std::string name, unit, group;
  bool paper = false, higher = false;
  int digits = 3;  // the report's: the paper's precision for its seven, else 3
};

struct Episode {
  long id = 0, seed = 0;
  std::string key, planner_id, config_id, preset, setup_id, scenario, test, family, outcome, label;
  std::string features;  // planner_features_json as the report joins it, "-" for none
  std::map<std::string, double> metrics;  // metrics_json, null as NaN
  std::string reference;                  // reference_json
  int calls = 0;
  bool success() const { return outcome == "success"; }
  double metric(const std::string& name) const {
    const auto it = metrics.find(name);
    return it == metrics.end() ? NAN : it->second;
  }
};

struct Db {
  std::vector<MetricRow> metrics;
  std::vector<Episode> episodes;    // in the report's order, labelled
  std::vector<std::string> labels;  // sorted
};

Db readDb(const std::filesystem::path& db);

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> body;
};

std::string readText(const std::filesystem::path& file);
Table readMarkdownTable(const std::filesystem::path& file);
std::string fixed(double v, int digits);    // printf's %.*f, "-" when not finite
std::string slug(const std::string& text);  // as report.py names files
std::string heading(const MetricRow& m);    // "d_o (m)", or the name alone without a unit
bool naturalLess(const std::string& a, const std::string& b);

// Success, per-family and paired tables.
void expectSuccessTable(const std::filesystem::path& report, const Db& db);
void expectFamilyTables(const std::filesystem::path& report, const Db& db);
void expectPairedTables(const std::filesystem::path& report, const Db& db);

}  // namespace mrpb::testing::report

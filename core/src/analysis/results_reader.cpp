// Reads a results database for the analysis: metric_info and one row per episode.
#include <memory>
#include <nlohmann/json.hpp>

#include "mrpb/analysis.hpp"
#include "mrpb/error.hpp"
#include "mrpb/results_db.hpp"
#include "mrpb/sqlite_db.hpp"

namespace mrpb {

namespace {

bool hasColumn(SqliteDb& db, const char* table, const char* column) {
  SqliteStatement q = db.prepare("SELECT name FROM pragma_table_info(?)");
  q.bind(1, table);
  while (q.step())
    if (q.text(0) == column) return true;
  return false;
}

// One `Row` per result row of `sql`, filled by fill(statement, row).
template <class Row, class Fill>
std::vector<Row> readRows(SqliteDb& db, const std::string& sql, Fill fill) {
  SqliteStatement q = db.prepare(sql);
  std::vector<Row> out;
  while (q.step()) fill(q, out.emplace_back());
  return out;
}

std::vector<MetricSpec> readMetricInfo(SqliteDb& db) {
  const char* sql =
      "SELECT name, unit, metric_group, description, paper, better FROM metric_info"
      " ORDER BY position";
  return readRows<MetricSpec>(db, sql, [](const SqliteStatement& s, MetricSpec& m) {
    m.name = s.text(0), m.unit = s.text(1), m.group = s.text(2), m.description = s.text(3);
    m.paper = s.integer(4) != 0;
    m.better = s.text(5) == "higher" ? Better::kHigher : Better::kLower;
  });
}

// An episode's metrics_json; anything but an object of numbers is a damaged file, named.
std::map<std::string, double> parseMetrics(const std::string& json,
                                           const std::filesystem::path& file, std::int64_t id) {
  // Without exceptions: a damaged cell must become mrpb::Error, not nlohmann's parse_error.
  const auto parsed = nlohmann::json::parse(json, nullptr, false);
  if (!parsed.is_object())
    throw Error(file.string() + ": episode " + std::to_string(id) +
                ": metrics_json is not a JSON object of metrics");
  std::map<std::string, double> out;
  for (const auto& [name, value] : parsed.items())
    out[name] = value.is_number() ? value.get<double>() : kNotANumber;
  return out;
}

// An episode's planner_features_json ('' in a file from before it: none).
std::vector<std::string> parseFeatures(const std::string& json, const std::filesystem::path& file,
                                       std::int64_t id) {
  if (json.empty()) return {};
  const auto parsed = nlohmann::json::parse(json, nullptr, false);
  std::vector<std::string> out;
  for (const auto& f : parsed.is_array() ? parsed : nlohmann::json::array()) {
    if (!f.is_string()) break;
    out.push_back(f.get<std::string>());
  }
  if (!parsed.is_array() || out.size() != parsed.size())
    throw Error(file.string() + ": episode " + std::to_string(id) +
                ": planner_features_json is not a JSON array of strings");
  return out;
}

// A column, or '' where a database from before it lacks it.
std::string columnOrEmpty(SqliteDb& db, const char* column) {
  return hasColumn(db, "episodes", column) ? column : "''";
}

std::vector<EpisodeRow> readEpisodes(SqliteDb& db) {
  const std::string sql = "SELECT id, planner_id, config_id, " + columnOrEmpty(db, "preset") +
                          ", " + columnOrEmpty(db, "setup_id") +
                          ", scenario, test, family, outcome, seed, metrics_json, " +
                          columnOrEmpty(db, "planner_features_json") + " FROM episodes ORDER BY id";
  return readRows<EpisodeRow>(db, sql, [&db](const SqliteStatement& s, EpisodeRow& e) {
    e.id = s.int64(0);
    std::string* texts[] = {&e.planner_id, &e.config_id, &e.preset, &e.setup_id,
                            &e.scenario,   &e.test,      &e.family, &e.outcome};
    for (int i = 0; i < 8; ++i) *texts[i] = s.text(i + 1);
    e.seed = static_cast<std::uint64_t>(s.int64(9));
    e.metrics = parseMetrics(s.text(10), db.file(), e.id);
    e.planner_features = parseFeatures(s.text(11), db.file(), e.id);
  });
}

}  // namespace

MetricSpec::MetricSpec(const MetricInfo& m)
    : name(m.name),
      unit(m.unit),
      group(m.group),
      description(m.description),
      paper(m.paper),
      better(m.better) {}

double EpisodeRow::metric(const std::string& name) const {
  const auto it = metrics.find(name);
  return it != metrics.end() ? it->second : kNotANumber;
}

Results readResults(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) throw Error(file.string() + ": no such results database");
  Results r = readingResults(file, [](SqliteDb& db) {
    return Results{readMetricInfo(db), readEpisodes(db)};
  });
  assignLabels(r.episodes);
  return r;
}

namespace {

std::map<std::string, std::string> parseParams(const std::string& json,
                                               const std::filesystem::path& file) {
  const auto parsed = nlohmann::json::parse(json, nullptr, false);
  if (!parsed.is_object()) throw Error(file.string() + ": params_json is not a JSON object");
  std::map<std::string, std::string> out;
  for (const auto& [k, v] : parsed.items())
    out[k] = v.is_string() ? v.get<std::string>() : v.dump();
  return out;
}

}  // namespace

StoredEpisode readStoredEpisode(const std::filesystem::path& file, const std::string& key) {
  if (!std::filesystem::exists(file)) throw Error(file.string() + ": no such results database");
  return readingResults(file, [&key](SqliteDb& db) {
    SqliteStatement q = db.prepare(
        "SELECT key, planner_id, config_id, setup_id, preset, setup_json, scenario_file, test,"
        " seed, params_json, id FROM episodes WHERE key = ?");
    q.bind(1, key);
    if (!q.step()) throw Error(db.file().string() + ": no episode with key '" + key + "'");
    StoredEpisode e;
    std::string* texts[] = {&e.key,    &e.planner_id, &e.config_id,     &e.setup_id,
                            &e.preset, &e.setup_json, &e.scenario_file, &e.test};
    for (int i = 0; i < 8; ++i) *texts[i] = q.text(i);
    e.seed = static_cast<std::uint64_t>(q.int64(8));
    e.params = parseParams(q.text(9), db.file());
    const std::string id = std::to_string(q.int64(10));
    using Position = std::pair<double, double>;
    e.positions =
        readRows<Position>(db, "SELECT x, y FROM calls WHERE episode_id = " + id + " ORDER BY i",
                           [](const SqliteStatement& s, Position& p) {
                             p = {s.real(0), s.real(1)};
                           });
    if (hasColumn(db, "frames", "bytes")) {  // a database from before frames has none
      const auto blobs =
          readRows<std::string>(db, "SELECT bytes FROM frames WHERE episode_id = " + id,
                                [](const SqliteStatement& s, std::string& b) { b = s.blob(0); });
      if (!blobs.empty()) e.frames = blobs.front();
    }
    return e;
  });
}

}  // namespace mrpb

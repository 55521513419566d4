// Reads a results database for the analysis: metric_info and one row per episode.
#include <sqlite3.h>

#include <memory>
#include <nlohmann/json.hpp>

#include "mrpb/analysis.hpp"
#include "mrpb/error.hpp"
#include "mrpb/results_db.hpp"

namespace mrpb {

namespace {

using Db = std::unique_ptr<sqlite3, decltype(&sqlite3_close)>;
using Query = std::unique_ptr<sqlite3_stmt, decltype(&sqlite3_finalize)>;

Db openReadOnly(const std::filesystem::path& file) {
  sqlite3* h = nullptr;
  const int rc = sqlite3_open_v2(file.c_str(), &h, SQLITE_OPEN_READONLY, nullptr);
  Db db(h, &sqlite3_close);
  if (rc != SQLITE_OK) throw Error(file.string() + ": cannot open results database");
  return db;
}

Query prepare(sqlite3* db, const std::string& sql, const std::filesystem::path& file) {
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr) != SQLITE_OK) {
    sqlite3_finalize(s);
    throwReadError(db, file);
  }
  return Query(s, &sqlite3_finalize);
}

std::string text(sqlite3_stmt* s, int column) {
  const auto* t = sqlite3_column_text(s, column);
  return t != nullptr ? reinterpret_cast<const char*>(t) : "";
}

bool hasColumn(sqlite3* db, const char* table, const char* column,
               const std::filesystem::path& file) {
  Query q = prepare(db, std::string("SELECT name FROM pragma_table_info('") + table + "')", file);
  while (sqlite3_step(q.get()) == SQLITE_ROW)
    if (text(q.get(), 0) == column) return true;
  return false;
}

// One `Row` per result row of `sql`, filled by fill(statement, row).
template <class Row, class Fill>
std::vector<Row> readRows(sqlite3* db, const std::string& sql, const std::filesystem::path& file,
                          Fill fill) {
  Query q = prepare(db, sql, file);
  std::vector<Row> out;
  int rc = 0;
  while ((rc = sqlite3_step(q.get())) == SQLITE_ROW) fill(q.get(), out.emplace_back());
  if (rc != SQLITE_DONE) throwReadError(db, file);
  return out;
}

std::vector<MetricSpec> readMetricInfo(sqlite3* db, const std::filesystem::path& file) {
  const char* sql =
      "SELECT name, unit, metric_group, description, paper, better FROM metric_info"
      " ORDER BY position";
  return readRows<MetricSpec>(db, sql, file, [](sqlite3_stmt* s, MetricSpec& m) {
    m.name = text(s, 0), m.unit = text(s, 1), m.group = text(s, 2), m.description = text(s, 3);
    m.paper = sqlite3_column_int(s, 4) != 0;
    m.better = text(s, 5) == "higher" ? Better::kHigher : Better::kLower;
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
std::string columnOrEmpty(sqlite3* db, const char* column, const std::filesystem::path& file) {
  return hasColumn(db, "episodes", column, file) ? column : "''";
}

std::vector<EpisodeRow> readEpisodes(sqlite3* db, const std::filesystem::path& file) {
  const std::string sql = "SELECT id, planner_id, config_id, " + columnOrEmpty(db, "preset", file) +
                          ", " + columnOrEmpty(db, "setup_id", file) +
                          ", scenario, test, family, outcome, seed, metrics_json, " +
                          columnOrEmpty(db, "planner_features_json", file) +
                          " FROM episodes ORDER BY id";
  return readRows<EpisodeRow>(db, sql, file, [&file](sqlite3_stmt* s, EpisodeRow& e) {
    e.id = sqlite3_column_int64(s, 0);
    std::string* texts[] = {&e.planner_id, &e.config_id, &e.preset, &e.setup_id,
                            &e.scenario,   &e.test,      &e.family, &e.outcome};
    for (int i = 0; i < 8; ++i) *texts[i] = text(s, i + 1);
    e.seed = static_cast<std::uint64_t>(sqlite3_column_int64(s, 9));
    e.metrics = parseMetrics(text(s, 10), file, e.id);
    e.planner_features = parseFeatures(text(s, 11), file, e.id);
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
  Db db = openReadOnly(file);
  Results r{readMetricInfo(db.get(), file), readEpisodes(db.get(), file)};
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
  Db db = openReadOnly(file);
  const std::string sql =
      "SELECT key, planner_id, config_id, setup_id, preset, setup_json, scenario_file, test, seed,"
      " params_json, id FROM episodes WHERE key = ?";
  Query q = prepare(db.get(), sql, file);
  sqlite3_bind_text(q.get(), 1, key.c_str(), -1, SQLITE_TRANSIENT);
  const int rc = sqlite3_step(q.get());
  if (rc == SQLITE_DONE) throw Error(file.string() + ": no episode with key '" + key + "'");
  if (rc != SQLITE_ROW) throwReadError(db.get(), file);
  StoredEpisode e;
  std::string* texts[] = {&e.key,    &e.planner_id, &e.config_id,     &e.setup_id,
                          &e.preset, &e.setup_json, &e.scenario_file, &e.test};
  for (int i = 0; i < 8; ++i) *texts[i] = text(q.get(), i);
  e.seed = static_cast<std::uint64_t>(sqlite3_column_int64(q.get(), 8));
  e.params = parseParams(text(q.get(), 9), file);
  const std::string id = std::to_string(sqlite3_column_int64(q.get(), 10));
  const std::string calls = "SELECT x, y FROM calls WHERE episode_id = " + id + " ORDER BY i";
  using Position = std::pair<double, double>;
  e.positions = readRows<Position>(db.get(), calls, file, [](sqlite3_stmt* s, Position& p) {
    p = {sqlite3_column_double(s, 0), sqlite3_column_double(s, 1)};
  });
  if (hasColumn(db.get(), "frames", "bytes", file)) {  // a database from before frames has none
    const auto blobs =
        readRows<std::string>(db.get(), "SELECT bytes FROM frames WHERE episode_id = " + id, file,
                              [](sqlite3_stmt* s, std::string& b) {
                                b.assign(static_cast<const char*>(sqlite3_column_blob(s, 0)),
                                         static_cast<std::size_t>(sqlite3_column_bytes(s, 0)));
                              });
    if (!blobs.empty()) e.frames = blobs.front();
  }
  return e;
}

}  // namespace mrpb

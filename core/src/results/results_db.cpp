#include "mrpb/results_db.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mrpb/error.hpp"
#include "mrpb/metric_fields.hpp"
#include "mrpb/version.hpp"

namespace mrpb {

namespace {

// Raised whenever a column's meaning changes, so that results of different definitions never
// share a file (docs/results-database.md lists what each version changed).
constexpr int kSchemaVersion = 4;

constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS metric_info (
  position INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE,
  unit TEXT NOT NULL,
  metric_group TEXT NOT NULL,
  paper INTEGER NOT NULL,
  better TEXT NOT NULL,
  description TEXT NOT NULL
);
CREATE TABLE IF NOT EXISTS episodes (
  id INTEGER PRIMARY KEY,
  key TEXT NOT NULL UNIQUE,
  suite TEXT NOT NULL,
  planner_id TEXT NOT NULL,
  planner_version TEXT NOT NULL,
  config_id TEXT NOT NULL,
  params_json TEXT NOT NULL,
  preset TEXT NOT NULL,
  setup_id TEXT NOT NULL,
  setup_json TEXT NOT NULL,
  scenario TEXT NOT NULL,
  scenario_file TEXT NOT NULL,
  family TEXT NOT NULL,
  test TEXT NOT NULL,
  seed INTEGER NOT NULL,
  outcome TEXT NOT NULL,
  detail TEXT NOT NULL,
  d_o REAL, p_o REAL, T REAL, C REAL, f_ps REAL, f_vs REAL, S REAL,
  metrics_json TEXT NOT NULL,
  shortest_path_length REAL,
  reference_json TEXT NOT NULL,
  time_limit REAL,
  no_command_calls INTEGER,
  limit_violations INTEGER,
  recoveries INTEGER,
  stat_names_json TEXT NOT NULL,
  wall_time REAL,
  started TEXT NOT NULL,
  finished TEXT NOT NULL,
  mrpb_version TEXT NOT NULL,
  git_revision TEXT NOT NULL,
  hostname TEXT NOT NULL,
  cpu_model TEXT NOT NULL,
  cores INTEGER NOT NULL,
  library_sha256 TEXT NOT NULL DEFAULT '',
  log TEXT NOT NULL DEFAULT '',
  skipped_periods INTEGER NOT NULL DEFAULT 0,
  planner_features_json TEXT NOT NULL DEFAULT '[]'
);
CREATE TABLE IF NOT EXISTS calls (
  episode_id INTEGER NOT NULL REFERENCES episodes(id) ON DELETE CASCADE,
  i INTEGER NOT NULL,
  t REAL, x REAL, y REAL, theta REAL, v REAL, omega REAL, d REAL, c REAL,
  person_d REAL, ttc REAL, d_min REAL, d_mrpb REAL, travel REAL,
  status INTEGER,
  stats_json TEXT,
  PRIMARY KEY (episode_id, i)
) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS difficulty (
  scenario TEXT NOT NULL,
  test TEXT NOT NULL,
  closest_obstacle REAL, average_visibility REAL, dispersion REAL,
  characteristic_dimension REAL, tortuosity REAL,
  PRIMARY KEY (scenario, test)
);
CREATE INDEX IF NOT EXISTS episodes_by_planner ON episodes(planner_id, scenario, test);
CREATE TABLE IF NOT EXISTS frames (
  episode_id INTEGER PRIMARY KEY REFERENCES episodes(id) ON DELETE CASCADE,
  bytes BLOB NOT NULL
);
CREATE TABLE IF NOT EXISTS bench_runs (
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL,
  planner_id TEXT NOT NULL,
  planner_version TEXT NOT NULL,
  config_id TEXT NOT NULL,
  params_json TEXT NOT NULL,
  preset TEXT NOT NULL,
  setup_id TEXT NOT NULL,
  scenario TEXT NOT NULL,
  test TEXT NOT NULL,
  seed INTEGER NOT NULL,
  library_sha256 TEXT NOT NULL,
  recording TEXT NOT NULL,
  recorded_outcome TEXT NOT NULL,
  passes INTEGER NOT NULL,
  calls INTEGER NOT NULL,
  mean_ms REAL, median_ms REAL, p95_ms REAL, p99_ms REAL, max_ms REAL,
  no_command INTEGER NOT NULL,
  errors INTEGER NOT NULL,
  stats_json TEXT NOT NULL,
  started TEXT NOT NULL,
  mrpb_version TEXT NOT NULL,
  git_revision TEXT NOT NULL,
  hostname TEXT NOT NULL,
  cpu_model TEXT NOT NULL,
  cores INTEGER NOT NULL,
  UNIQUE (name, library_sha256, started)
);
)sql";

// SQLite has no infinity literal in JSON or REAL columns we want to read back portably: store
// non-finite values as NULL.
void bindReal(sqlite3_stmt* s, int i, double v) {
  if (std::isfinite(v))
    sqlite3_bind_double(s, i, v);
  else
    sqlite3_bind_null(s, i);
}

void bindText(sqlite3_stmt* s, int i, const std::string& v) {
  sqlite3_bind_text(s, i, v.c_str(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
}

class Statement {
 public:
  Statement(sqlite3* db, const char* sql, const std::filesystem::path& file) {
    if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK)
      throw Error(file.string() + ": " + sqlite3_errmsg(db));
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  sqlite3_stmt* get() { return stmt_; }

 private:
  sqlite3_stmt* stmt_ = nullptr;
};

// The reference path as [[x, y], ...], thinned to every k-th point so that a long arc-rich path
// stays a few kilobytes (its ends are kept).
std::string referenceJson(const ReferencePath& r) {
  constexpr std::size_t kMaxPoints = 400;
  nlohmann::json a = nlohmann::json::array();
  const std::size_t step = r.points.size() / kMaxPoints + 1;
  for (std::size_t i = 0; i < r.points.size(); i += step)
    a.push_back({r.points[i].x, r.points[i].y});
  if (!r.points.empty() && (r.points.size() - 1) % step != 0)
    a.push_back({r.points.back().x, r.points.back().y});
  return a.dump();
}

nlohmann::json metricsJson(const Metrics& m) {
  nlohmann::json j = nlohmann::json::object();
  for (const MetricField& f : metricFields(m))
    j[f.name] = std::isfinite(f.value) ? nlohmann::json(f.value) : nlohmann::json(nullptr);
  return j;
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// The tables of `schema` ("main", or an attached database's name: ours, never user input);
// throws mrpb::Error for a file that is not an SQLite database at all.
std::vector<std::string> tableNames(sqlite3* db, const std::filesystem::path& file,
                                    const std::string& schema = "main") {
  sqlite3_stmt* s = nullptr;
  const std::string sql =
      "SELECT name FROM " + schema + ".sqlite_master WHERE type = 'table' ORDER BY name";
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr) != SQLITE_OK) {
    const std::string why = sqlite3_errmsg(db);
    sqlite3_finalize(s);
    throw Error(file.string() + ": not an mrpb results database (" + why + ")");
  }
  std::vector<std::string> names;
  int rc = 0;
  while ((rc = sqlite3_step(s)) == SQLITE_ROW) {
    const auto* name = sqlite3_column_text(s, 0);
    names.emplace_back(name != nullptr ? reinterpret_cast<const char*>(name) : "");
  }
  const std::string why = sqlite3_errmsg(db);
  sqlite3_finalize(s);
  if (rc != SQLITE_DONE)
    throw Error(file.string() + ": not an mrpb results database (" + why + ")");
  return names;
}

// An SQL identifier in double quotes, inner quotes doubled: column names are data too.
std::string quoted(const std::string& name) {
  std::string out = "\"";
  for (char c : name) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// "p.a, p.b": the quoted columns, each after `prefix`.
std::string joined(const std::vector<std::string>& columns, const std::string& prefix) {
  std::string out;
  for (const std::string& c : columns) out += (out.empty() ? "" : ", ") + prefix + c;
  return out;
}

}  // namespace

void throwReadError(sqlite3* db, const std::filesystem::path& file) {
  const int code = sqlite3_errcode(db) & 0xff;
  const std::string why = sqlite3_errmsg(db);
  if (code == SQLITE_ERROR || code == SQLITE_NOTADB)
    throw Error(file.string() + ": not an mrpb results database (" + why + ")");
  const bool folder = code == SQLITE_READONLY || code == SQLITE_CANTOPEN;
  throw Error(file.string() + ": cannot read the results database (" + why + ")" +
              (folder ? "; SQLite needs to create its -shm file beside it: check the folder's "
                        "permissions"
                      : ""));
}

std::string EpisodeKey::text() const {
  return planner_id + "/" + config_id + "/" + setup_id + "/" + scenario + "/" + test + "/" +
         std::to_string(seed);
}

ResultsDb::ResultsDb(const std::filesystem::path& file) : file_(file) {
  if (file.empty()) throw Error("results database: expected a file name, found ''");
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  if (sqlite3_open(file.c_str(), &db_) != SQLITE_OK) {
    std::string why = db_ != nullptr ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    throw Error(file.string() + ": cannot open results database: " + why);
  }
  sqlite3_busy_timeout(db_, 10000);
  try {
    // Nothing is written before the file is known to be empty or ours, and writable: a foreign
    // file stays untouched, and a read-only one fails before any episode runs.
    if (sqlite3_db_readonly(db_, "main") == 1)
      throw Error(file.string() + ": the results database is read-only (no write permission)");
    checkSchemaVersion();
    exec("PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL; PRAGMA foreign_keys=ON;");
    requireWritable();
    exec(kSchema);
    exec(("INSERT OR IGNORE INTO meta (key, value) VALUES ('schema_version', '" +
          std::to_string(kSchemaVersion) + "')")
             .c_str());
    writeMetricInfo();
  } catch (...) {
    sqlite3_close(db_);
    throw;
  }
}

// A transaction that takes the write lock: fails now, not after the first episode, when the
// file or its folder (WAL needs its -wal and -shm files beside it) cannot be written.
void ResultsDb::requireWritable() {
  char* err = nullptr;
  if (sqlite3_exec(db_, "BEGIN IMMEDIATE; COMMIT;", nullptr, nullptr, &err) != SQLITE_OK) {
    std::string why = err != nullptr ? err : "unknown error";
    sqlite3_free(err);
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw Error(file_.string() + ": cannot write the results database (" + why +
                "); check the permissions of the file and its folder");
  }
}

// A file of another schema holds numbers of other definitions, and a file of other tables is
// not ours to change: refuse both, naming what was found.
void ResultsDb::checkSchemaVersion() {
  const std::vector<std::string> tables = tableNames(db_, file_);
  if (tables.empty()) return;  // a new file
  const bool has_episodes = contains(tables, "episodes");
  if (!has_episodes) {
    std::string list;
    for (const std::string& t : tables) list += (list.empty() ? "" : ", ") + t;
    throw Error(file_.string() + ": not an mrpb results database (it holds the tables " + list +
                "): use a new --db file");
  }
  int version = 1;
  if (contains(tables, "meta")) {
    Statement v(db_, "SELECT value FROM meta WHERE key = 'schema_version'", file_);
    if (sqlite3_step(v.get()) == SQLITE_ROW) version = sqlite3_column_int(v.get(), 0);
  }
  // Schemas 3 and 4 only added columns: the numbers keep their meaning.
  if (version == 2 || version == 3) {
    const std::string v3 =
        " ALTER TABLE episodes ADD COLUMN library_sha256 TEXT NOT NULL DEFAULT '';"
        " ALTER TABLE episodes ADD COLUMN log TEXT NOT NULL DEFAULT '';"
        " ALTER TABLE episodes ADD COLUMN skipped_periods INTEGER NOT NULL DEFAULT 0;";
    const std::string sql =
        "BEGIN IMMEDIATE;" + (version == 2 ? v3 : std::string()) +
        " ALTER TABLE episodes ADD COLUMN planner_features_json TEXT NOT NULL DEFAULT '[]';"
        " UPDATE meta SET value = '4' WHERE key = 'schema_version'; COMMIT";
    exec(sql.c_str());
    return;
  }
  if (version != kSchemaVersion)
    throw Error(file_.string() + ": results database of schema " + std::to_string(version) +
                ", this mrpb writes schema " + std::to_string(kSchemaVersion) +
                " (metric definitions changed; docs/results-database.md): use a new --db file");
}

void ResultsDb::writeMetricInfo() {
  exec("BEGIN IMMEDIATE; DELETE FROM metric_info;");
  Statement s(db_,
              "INSERT INTO metric_info (position, name, unit, metric_group, paper, better,"
              " description) VALUES (?,?,?,?,?,?,?)",
              file_);
  int position = 0;
  for (const MetricInfo& m : metricRegistry()) {
    sqlite3_stmt* st = s.get();
    sqlite3_bind_int(st, 1, position++);
    for (int k = 0; const char* text : {m.name, m.unit, m.group}) bindText(st, 2 + k++, text);
    sqlite3_bind_int(st, 5, m.paper ? 1 : 0);
    bindText(st, 6, m.better == Better::kLower ? "lower" : "higher");
    bindText(st, 7, m.description);
    if (sqlite3_step(st) != SQLITE_DONE) {
      sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
      throw Error(file_.string() + ": " + sqlite3_errmsg(db_));
    }
    sqlite3_reset(st);
  }
  exec("COMMIT");
}

ResultsDb::~ResultsDb() { sqlite3_close(db_); }

void ResultsDb::exec(const char* sql) {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &err) != SQLITE_OK) {
    std::string why = err != nullptr ? err : "unknown error";
    sqlite3_free(err);
    throw Error(file_.string() + ": " + why);
  }
}

std::map<std::string, std::string> ResultsDb::doneKeys() {
  std::map<std::string, std::string> keys;
  Statement s(db_, "SELECT key, library_sha256 FROM episodes", file_);
  while (sqlite3_step(s.get()) == SQLITE_ROW)
    if (const auto* key = sqlite3_column_text(s.get(), 0)) {  // NULL only in a damaged file
      const auto* sha = sqlite3_column_text(s.get(), 1);
      keys.emplace(reinterpret_cast<const char*>(key),
                   sha != nullptr ? reinterpret_cast<const char*>(sha) : "");
    }
  return keys;
}

int ResultsDb::episodeCount() {
  Statement s(db_, "SELECT COUNT(*) FROM episodes", file_);
  sqlite3_step(s.get());
  return sqlite3_column_int(s.get(), 0);
}

void ResultsDb::insert(const EpisodeRecord& r, const MachineInfo& machine,
                       std::string_view frames) {
  exec("BEGIN IMMEDIATE");
  try {
    {  // a result of another build of the planner's library is superseded
      Statement d(db_, "DELETE FROM episodes WHERE key = ? AND library_sha256 != ?", file_);
      bindText(d.get(), 1, r.key.text());
      bindText(d.get(), 2, r.library_sha256);
      if (sqlite3_step(d.get()) != SQLITE_DONE)
        throw Error(file_.string() + ": " + sqlite3_errmsg(db_));
    }
    Statement e(
        db_,
        "INSERT OR IGNORE INTO episodes (key, suite, planner_id, planner_version, config_id,"
        " params_json, preset, setup_id, setup_json, scenario, scenario_file, family, test, seed, "
        "outcome, detail, d_o, p_o,"
        " T, C, f_ps, f_vs, S, metrics_json, shortest_path_length, reference_json,"
        " time_limit, no_command_calls, limit_violations, recoveries, stat_names_json,"
        " wall_time, started, finished, mrpb_version, git_revision, hostname, cpu_model, cores,"
        " library_sha256, log, skipped_periods, planner_features_json) VALUES "
        "(?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,"
        "?,?,?,?,?,?,?,?,?,?,?,?)",
        file_);
    const EpisodeResult& res = r.result;
    const Metrics& m = res.metrics;
    sqlite3_stmt* s = e.get();
    int i = 1;
    bindText(s, i++, r.key.text());
    bindText(s, i++, r.suite);
    bindText(s, i++, r.key.planner_id);
    bindText(s, i++, r.planner_version);
    bindText(s, i++, r.key.config_id);
    bindText(s, i++, nlohmann::json(r.params).dump());
    bindText(s, i++, r.preset);
    bindText(s, i++, r.key.setup_id);
    bindText(s, i++, r.setup_json);
    bindText(s, i++, r.key.scenario);
    bindText(s, i++, r.scenario_file);
    bindText(s, i++, r.family);
    bindText(s, i++, r.key.test);
    sqlite3_bind_int64(s, i++, static_cast<sqlite3_int64>(r.key.seed));
    bindText(s, i++, std::string(outcomeName(res.outcome)));
    bindText(s, i++, res.detail);
    for (double v : {m.d_o, m.p_o, m.T, m.C, m.f_ps, m.f_vs, m.S}) bindReal(s, i++, v);
    bindText(s, i++, metricsJson(m).dump());
    bindReal(s, i++, res.shortest_path_length);
    bindText(s, i++, referenceJson(res.reference));
    bindReal(s, i++, res.time_limit);
    sqlite3_bind_int(s, i++, res.no_command_calls);
    sqlite3_bind_int(s, i++, res.limit_violations);
    sqlite3_bind_int(s, i++, static_cast<int>(res.recoveries.size()));
    bindText(s, i++, nlohmann::json(res.stat_names).dump());
    bindReal(s, i++, res.wall_time);
    bindText(s, i++, r.started);
    bindText(s, i++, r.finished);
    bindText(s, i++, std::string(version()));
    bindText(s, i++, std::string(gitRevision()));
    bindText(s, i++, machine.hostname);
    bindText(s, i++, machine.cpu_model);
    sqlite3_bind_int(s, i++, machine.cores);
    bindText(s, i++, r.library_sha256);
    bindText(s, i++, r.log);
    sqlite3_bind_int(s, i++, r.result.skipped_periods);
    bindText(s, i++, nlohmann::json(r.planner_features).dump());
    if (sqlite3_step(s) != SQLITE_DONE) throw Error(file_.string() + ": " + sqlite3_errmsg(db_));
    if (sqlite3_changes(db_) == 0) {  // already stored by an earlier run
      exec("COMMIT");
      return;
    }
    const sqlite3_int64 id = sqlite3_last_insert_rowid(db_);
    if (r.difficulty) insertDifficulty(r.key, *r.difficulty);
    std::string columns, marks;
    for (const LogField& f : kLogFields) columns.append(", ").append(f.name), marks += ",?";
    const std::string sql = "INSERT INTO calls (episode_id, i" + columns +
                            ", status, stats_json) VALUES (?,?" + marks + ",?,?)";
    Statement c(db_, sql.c_str(), file_);
    for (std::size_t k = 0; k < res.log.size(); ++k) {
      const LogRow& row = res.log[k];
      sqlite3_stmt* cs = c.get();
      sqlite3_bind_int64(cs, 1, id);
      sqlite3_bind_int64(cs, 2, static_cast<sqlite3_int64>(k));
      int j = 3;
      for (const LogField& f : kLogFields) bindReal(cs, j++, row.*f.member);
      sqlite3_bind_int(cs, j++, k < res.call_status.size() ? res.call_status[k] : 0);
      if (k < res.stats.size())
        bindText(cs, j++, nlohmann::json(res.stats[k]).dump());
      else
        sqlite3_bind_null(cs, j++);
      if (sqlite3_step(cs) != SQLITE_DONE) throw Error(file_.string() + ": " + sqlite3_errmsg(db_));
      sqlite3_reset(cs);
    }
    if (!frames.empty()) insertFrames(id, frames);
    exec("COMMIT");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

void ResultsDb::insertFrames(std::int64_t episode_id, std::string_view frames) {
  Statement f(db_, "INSERT INTO frames (episode_id, bytes) VALUES (?, ?)", file_);
  sqlite3_bind_int64(f.get(), 1, episode_id);
  sqlite3_bind_blob64(f.get(), 2, frames.data(), frames.size(), SQLITE_TRANSIENT);
  if (sqlite3_step(f.get()) != SQLITE_DONE)
    throw Error(file_.string() + ": " + sqlite3_errmsg(db_));
}

void ResultsDb::insertBench(const BenchRecord& r, const MachineInfo& machine) {
  Statement st(
      db_,
      "INSERT OR REPLACE INTO bench_runs (name, planner_id, planner_version, config_id,"
      " params_json, preset, setup_id, scenario, test, seed, library_sha256, recording,"
      " recorded_outcome, passes, calls, mean_ms, median_ms, p95_ms, p99_ms, max_ms,"
      " no_command, errors, stats_json, started, mrpb_version, git_revision, hostname,"
      " cpu_model, cores) VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)",
      file_);
  sqlite3_stmt* s = st.get();
  int i = 1;
  for (const std::string* t : {&r.name, &r.planner_id, &r.planner_version, &r.config_id})
    bindText(s, i++, *t);
  bindText(s, i++, nlohmann::json(r.params).dump());
  for (const std::string* t : {&r.preset, &r.setup_id, &r.scenario, &r.test}) bindText(s, i++, *t);
  sqlite3_bind_int64(s, i++, static_cast<sqlite3_int64>(r.seed));
  for (const std::string* t : {&r.library_sha256, &r.recording, &r.recorded_outcome})
    bindText(s, i++, *t);
  sqlite3_bind_int(s, i++, r.passes);
  sqlite3_bind_int64(s, i++, static_cast<sqlite3_int64>(r.calls));
  for (double v : {r.mean_ms, r.median_ms, r.p95_ms, r.p99_ms, r.max_ms}) bindReal(s, i++, v);
  sqlite3_bind_int(s, i++, r.no_command);
  sqlite3_bind_int(s, i++, r.errors);
  bindText(s, i++, nlohmann::json(r.stats).dump());
  bindText(s, i++, r.started);
  bindText(s, i++, std::string(version()));
  bindText(s, i++, std::string(gitRevision()));
  bindText(s, i++, machine.hostname);
  bindText(s, i++, machine.cpu_model);
  sqlite3_bind_int(s, i++, machine.cores);
  if (sqlite3_step(s) != SQLITE_DONE) throw Error(file_.string() + ": " + sqlite3_errmsg(db_));
}

std::optional<double> ResultsDb::benchMedianMs(const std::string& library_sha256,
                                               const std::string& planner_id,
                                               const std::string& config_id) {
  Statement st(db_,
               "SELECT b.median_ms FROM bench_runs b WHERE b.library_sha256 = ?1"
               " AND b.planner_id = ?2 AND b.config_id = ?3 AND b.median_ms IS NOT NULL"
               " AND b.started = (SELECT max(started) FROM bench_runs o WHERE o.name = b.name"
               " AND o.library_sha256 = ?1) ORDER BY b.median_ms",
               file_);
  for (int k = 0; const std::string* t : {&library_sha256, &planner_id, &config_id})
    bindText(st.get(), ++k, *t);
  std::vector<double> medians;
  while (sqlite3_step(st.get()) == SQLITE_ROW)
    medians.push_back(sqlite3_column_double(st.get(), 0));
  if (medians.empty()) return std::nullopt;
  const std::size_t n = medians.size();
  return n % 2 == 1 ? medians[n / 2] : 0.5 * (medians[n / 2 - 1] + medians[n / 2]);
}

void ResultsDb::insertDifficulty(const EpisodeKey& key, const Difficulty& d) {
  Statement s(db_,
              "INSERT OR REPLACE INTO difficulty (scenario, test, closest_obstacle,"
              " average_visibility, dispersion, characteristic_dimension, tortuosity)"
              " VALUES (?,?,?,?,?,?,?)",
              file_);
  bindText(s.get(), 1, key.scenario);
  bindText(s.get(), 2, key.test);
  int i = 3;
  for (double v : {d.closest_obstacle, d.average_visibility, d.dispersion,
                   d.characteristic_dimension, d.tortuosity})
    bindReal(s.get(), i++, v);
  if (sqlite3_step(s.get()) != SQLITE_DONE)
    throw Error(file_.string() + ": " + sqlite3_errmsg(db_));
}

int ResultsDb::mergeFrom(const std::filesystem::path& other) {
  if (!std::filesystem::exists(other)) throw Error(other.string() + ": no such results database");
  checkMergeSource(other);
  const int before = episodeCount();
  {
    // Bound, never pasted: a file name is data.
    Statement attach(db_, "ATTACH DATABASE ? AS other", file_);
    bindText(attach.get(), 1, other.string());
    if (sqlite3_step(attach.get()) != SQLITE_DONE)
      throw Error(file_.string() + ": cannot attach " + other.string() + ": " +
                  sqlite3_errmsg(db_));
  }
  try {
    exec("BEGIN IMMEDIATE");
    // The episodes new to this file, then exactly their calls (an episode already here keeps
    // its own calls), mapping the other file's ids through the unique key.
    exec(
        "CREATE TEMP TABLE new_keys AS SELECT key FROM other.episodes"
        " WHERE key NOT IN (SELECT key FROM main.episodes)");
    const std::string episode_columns = joined(columnsOf("episodes", "id"), "");
    exec(("INSERT INTO episodes (" + episode_columns + ") SELECT " + episode_columns +
          " FROM other.episodes WHERE key IN (SELECT key FROM new_keys)")
             .c_str());
    const std::vector<std::string> calls = columnsOf("calls", "episode_id");
    const std::string call_columns = joined(calls, "");
    const std::string from_other = joined(calls, "oc.");
    exec(("INSERT INTO calls (episode_id, " + call_columns + ") SELECT me.id, " + from_other +
          " FROM other.calls oc JOIN other.episodes oe ON oe.id = oc.episode_id"
          " JOIN main.episodes me ON me.key = oe.key WHERE oe.key IN (SELECT key FROM new_keys)")
             .c_str());
    if (contains(tableNames(db_, other, "other"), "frames"))
      exec(
          "INSERT INTO frames (episode_id, bytes) SELECT me.id, of.bytes FROM other.frames of"
          " JOIN other.episodes oe ON oe.id = of.episode_id JOIN main.episodes me ON me.key = "
          "oe.key WHERE oe.key IN (SELECT key FROM new_keys)");
    if (contains(tableNames(db_, other, "other"), "bench_runs")) {
      const std::string bench_columns = joined(columnsOf("bench_runs", "id"), "");
      exec(("INSERT OR IGNORE INTO bench_runs (" + bench_columns + ") SELECT " + bench_columns +
            " FROM other.bench_runs")
               .c_str());
    }
    if (contains(tableNames(db_, other, "other"), "difficulty")) {
      const std::string columns = joined(columnsOf("difficulty", ""), "");
      exec(("INSERT OR IGNORE INTO difficulty (" + columns + ") SELECT " + columns +
            " FROM other.difficulty")
               .c_str());
    }
    exec("DROP TABLE new_keys; COMMIT");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    sqlite3_exec(db_, "DROP TABLE IF EXISTS temp.new_keys", nullptr, nullptr, nullptr);
    sqlite3_exec(db_, "DETACH DATABASE other", nullptr, nullptr, nullptr);
    throw;
  }
  exec("DETACH DATABASE other");
  return episodeCount() - before;
}

// The file to merge from is only read: opened read-only, it must be an mrpb results database of
// this schema (a foreign or older file is refused, and left as it was).
void ResultsDb::checkMergeSource(const std::filesystem::path& other) {
  sqlite3* h = nullptr;
  const int rc = sqlite3_open_v2(other.c_str(), &h, SQLITE_OPEN_READONLY, nullptr);
  std::unique_ptr<sqlite3, decltype(&sqlite3_close)> db(h, &sqlite3_close);
  if (rc != SQLITE_OK)
    throw Error(other.string() + ": cannot open results database: " + sqlite3_errmsg(h));
  const std::vector<std::string> tables = tableNames(h, other);
  if (!contains(tables, "episodes") || !contains(tables, "calls") || !contains(tables, "meta"))
    throw Error(other.string() + ": not an mrpb results database (no episodes, calls and meta)");
  Statement v(h, "SELECT value FROM meta WHERE key = 'schema_version'", other);
  const int version = sqlite3_step(v.get()) == SQLITE_ROW ? sqlite3_column_int(v.get(), 0) : 1;
  if (version != kSchemaVersion)
    throw Error(other.string() + ": results database of schema " + std::to_string(version) +
                ", this mrpb writes schema " + std::to_string(kSchemaVersion) +
                " (metric definitions changed; docs/results-database.md)");
}

// The columns of a table of this file's schema, without `skip`, each quoted.
std::vector<std::string> ResultsDb::columnsOf(const char* table, const char* skip) {
  Statement s(db_, "SELECT name FROM pragma_table_info(?)", file_);
  bindText(s.get(), 1, table);
  std::vector<std::string> out;
  while (sqlite3_step(s.get()) == SQLITE_ROW) {
    const auto* text = sqlite3_column_text(s.get(), 0);
    const std::string name = text != nullptr ? reinterpret_cast<const char*>(text) : "";
    if (name != skip) out.push_back(quoted(name));
  }
  return out;
}

}  // namespace mrpb

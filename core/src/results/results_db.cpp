#include "mrpb/results_db.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mrpb/error.hpp"
#include "mrpb/metric_fields.hpp"
#include "mrpb/sqlite_db.hpp"
#include "mrpb/version.hpp"

namespace mrpb {

namespace {

// Raised whenever a column's meaning changes, so that results of different definitions never
// share a file (docs/results-database.md lists what each version changed). Stored twice: in
// meta.schema_version, and as the file's PRAGMA user_version, which SQLite keeps in the file
// header, so that any tool reads it without knowing our tables.
constexpr int kSchemaVersion = 4;

// The file header's schema version; 0 for a new file and for one written before mrpb set it.
int userVersion(SqliteDb& db) {
  SqliteStatement s = db.prepare("PRAGMA user_version");
  return s.step() ? s.integer(0) : 0;
}

// The tables before episodes, whose columns are kEpisodeColumns.
constexpr const char* kSchemaHead = R"sql(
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
)sql";

// The tables after episodes (their order is the file's, as sqlite3's .schema lists them).
constexpr const char* kSchemaTail = R"sql(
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

// What an episode's row is made from.
struct EpisodeFields {
  const EpisodeRecord& r;
  const MachineInfo& machine;
};

// One column of the episodes table: its name, its declaration in CREATE TABLE, and its value.
// The CREATE, the INSERT and the schema-2 migration are all made from kEpisodeColumns, so a
// column is added in one place.
struct EpisodeColumn {
  const char* name;
  const char* declaration;
  void (*bind)(SqliteStatement& s, int index, const EpisodeFields& f);
};

using Row = SqliteStatement&;
using Of = const EpisodeFields&;

// After the row id, in the file's order (the columns schemas 3 and 4 added last).
const EpisodeColumn kEpisodeColumns[] = {
    {"key", "TEXT NOT NULL UNIQUE", [](Row s, int i, Of f) { s.bind(i, f.r.key.text()); }},
    {"suite", "TEXT NOT NULL", [](Row s, int i, Of f) { s.bind(i, f.r.suite); }},
    {"planner_id", "TEXT NOT NULL", [](Row s, int i, Of f) { s.bind(i, f.r.key.planner_id); }},
    {"planner_version", "TEXT NOT NULL",
     [](Row s, int i, Of f) { s.bind(i, f.r.planner_version); }},
    {"config_id", "TEXT NOT NULL", [](Row s, int i, Of f) { s.bind(i, f.r.key.config_id); }},
    {"params_json", "TEXT NOT NULL",
     [](Row s, int i, Of f) { s.bind(i, nlohmann::json(f.r.params).dump()); }},
    {"preset", "TEXT NOT NULL", [](Row s, int i, Of f) { s.bind(i, f.r.preset); }},
    {"setup_id", "TEXT NOT NULL", [](Row s, int i, Of f) { s.bind(i, f.r.key.setup_id); }},
    {"setup_json", "TEXT NOT NULL", [](Row s, int i, Of f) { s.bind(i, f.r.setup_json); }},
    {"scenario", "TEXT NOT NULL", [](Row s, int i, Of f) { s.bind(i, f.r.key.scenario); }},
    {"scenario_file", "TEXT NOT NULL", [](Row s, int i, Of f) { s.bind(i, f.r.scenario_file); }},
    {"family", "TEXT NOT NULL", [](Row s, int i, Of f) { s.bind(i, f.r.family); }},
    {"test", "TEXT NOT NULL", [](Row s, int i, Of f) { s.bind(i, f.r.key.test); }},
    {"seed", "INTEGER NOT NULL",
     [](Row s, int i, Of f) { s.bind(i, static_cast<std::int64_t>(f.r.key.seed)); }},
    {"outcome", "TEXT NOT NULL",
     [](Row s, int i, Of f) { s.bind(i, outcomeName(f.r.result.outcome)); }},
    {"detail", "TEXT NOT NULL", [](Row s, int i, Of f) { s.bind(i, f.r.result.detail); }},
    {"d_o", "REAL", [](Row s, int i, Of f) { s.bind(i, f.r.result.metrics.d_o); }},
    {"p_o", "REAL", [](Row s, int i, Of f) { s.bind(i, f.r.result.metrics.p_o); }},
    {"T", "REAL", [](Row s, int i, Of f) { s.bind(i, f.r.result.metrics.T); }},
    {"C", "REAL", [](Row s, int i, Of f) { s.bind(i, f.r.result.metrics.C); }},
    {"f_ps", "REAL", [](Row s, int i, Of f) { s.bind(i, f.r.result.metrics.f_ps); }},
    {"f_vs", "REAL", [](Row s, int i, Of f) { s.bind(i, f.r.result.metrics.f_vs); }},
    {"S", "REAL", [](Row s, int i, Of f) { s.bind(i, f.r.result.metrics.S); }},
    {"metrics_json", "TEXT NOT NULL",
     [](Row s, int i, Of f) { s.bind(i, metricsJson(f.r.result.metrics).dump()); }},
    {"shortest_path_length", "REAL",
     [](Row s, int i, Of f) { s.bind(i, f.r.result.shortest_path_length); }},
    {"reference_json", "TEXT NOT NULL",
     [](Row s, int i, Of f) { s.bind(i, referenceJson(f.r.result.reference)); }},
    {"time_limit", "REAL", [](Row s, int i, Of f) { s.bind(i, f.r.result.time_limit); }},
    {"no_command_calls", "INTEGER",
     [](Row s, int i, Of f) { s.bind(i, f.r.result.no_command_calls); }},
    {"limit_violations", "INTEGER",
     [](Row s, int i, Of f) { s.bind(i, f.r.result.limit_violations); }},
    {"recoveries", "INTEGER",
     [](Row s, int i, Of f) { s.bind(i, static_cast<int>(f.r.result.recoveries.size())); }},
    {"stat_names_json", "TEXT NOT NULL",
     [](Row s, int i, Of f) { s.bind(i, nlohmann::json(f.r.result.stat_names).dump()); }},
    {"wall_time", "REAL", [](Row s, int i, Of f) { s.bind(i, f.r.result.wall_time); }},
    {"started", "TEXT NOT NULL", [](Row s, int i, Of f) { s.bind(i, f.r.started); }},
    {"finished", "TEXT NOT NULL", [](Row s, int i, Of f) { s.bind(i, f.r.finished); }},
    {"mrpb_version", "TEXT NOT NULL", [](Row s, int i, Of) { s.bind(i, version()); }},
    {"git_revision", "TEXT NOT NULL", [](Row s, int i, Of) { s.bind(i, gitRevision()); }},
    {"hostname", "TEXT NOT NULL", [](Row s, int i, Of f) { s.bind(i, f.machine.hostname); }},
    {"cpu_model", "TEXT NOT NULL", [](Row s, int i, Of f) { s.bind(i, f.machine.cpu_model); }},
    {"cores", "INTEGER NOT NULL", [](Row s, int i, Of f) { s.bind(i, f.machine.cores); }},
    {"library_sha256", "TEXT NOT NULL DEFAULT ''",
     [](Row s, int i, Of f) { s.bind(i, f.r.library_sha256); }},
    {"log", "TEXT NOT NULL DEFAULT ''", [](Row s, int i, Of f) { s.bind(i, f.r.log); }},
    {"skipped_periods", "INTEGER NOT NULL DEFAULT 0",
     [](Row s, int i, Of f) { s.bind(i, f.r.result.skipped_periods); }},
    {"planner_features_json", "TEXT NOT NULL DEFAULT '[]'",
     [](Row s, int i, Of f) { s.bind(i, nlohmann::json(f.r.planner_features).dump()); }},
};

// Schemas 3 and 4 added these, in this order: an older file gains them when opened.
constexpr const char* kAddedInSchema3[] = {"library_sha256", "log", "skipped_periods"};
constexpr const char* kAddedInSchema4[] = {"planner_features_json"};

const EpisodeColumn& episodeColumn(std::string_view name) {
  for (const EpisodeColumn& c : kEpisodeColumns)
    if (name == c.name) return c;
  throw Error("results database: no episodes column '" + std::string(name) + "'");
}

std::string schemaSql() {
  std::string sql = kSchemaHead;
  sql += "CREATE TABLE IF NOT EXISTS episodes (\n  id INTEGER PRIMARY KEY";
  for (const EpisodeColumn& c : kEpisodeColumns)
    sql.append(",\n  ").append(c.name).append(" ").append(c.declaration);
  return sql + "\n);" + kSchemaTail;
}

std::string episodeInsertSql() {
  std::string columns, marks;
  for (const EpisodeColumn& c : kEpisodeColumns) {
    columns.append(columns.empty() ? "" : ", ").append(c.name);
    marks.append(marks.empty() ? "?" : ",?");
  }
  return "INSERT OR IGNORE INTO episodes (" + columns + ") VALUES (" + marks + ")";
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// The tables of `schema` ("main", or an attached database's name: ours, never user input);
// throws mrpb::Error for a file that is not an SQLite database at all.
std::vector<std::string> tableNames(SqliteDb& db, const std::filesystem::path& file,
                                    const std::string& schema = "main") {
  try {
    SqliteStatement s = db.prepare("SELECT name FROM " + schema +
                                   ".sqlite_master WHERE type = 'table' ORDER BY name");
    std::vector<std::string> names;
    while (s.step()) names.push_back(s.text(0));
    return names;
  } catch (const SqliteError& e) {
    throw Error(file.string() + ": not an mrpb results database (" + e.reason() + ")");
  }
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

void refuseNewerSchema(SqliteDb& db) {
  const int version = userVersion(db);
  if (version > kSchemaVersion)
    throw Error(db.file().string() + ": results database of schema " + std::to_string(version) +
                ", written by a newer mrpb; this mrpb reads and writes schema " +
                std::to_string(kSchemaVersion) +
                " (docs/results-database.md): use that mrpb, or a new --db file");
}

void throwReadError(const SqliteError& error, const std::filesystem::path& file) {
  const int code = error.code();
  const std::string& why = error.reason();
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

namespace {

std::unique_ptr<SqliteDb> openForWriting(const std::filesystem::path& file) {
  if (file.empty()) throw Error("results database: expected a file name, found ''");
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  try {
    return std::make_unique<SqliteDb>(file, SqliteDb::Mode::kReadWriteCreate);
  } catch (const SqliteError& e) {
    throw Error(file.string() + ": cannot open results database: " + e.reason());
  }
}

}  // namespace

ResultsDb::ResultsDb(const std::filesystem::path& file) : db_(openForWriting(file)), file_(file) {
  // Nothing is written before the file is known to be empty or ours, and writable: a foreign
  // file stays untouched, and a read-only one fails before any episode runs.
  if (db_->readOnly())
    throw Error(file.string() + ": the results database is read-only (no write permission)");
  checkSchemaVersion();
  db_->exec("PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL; PRAGMA foreign_keys=ON;");
  requireWritable();
  db_->exec(schemaSql());
  db_->exec("INSERT OR IGNORE INTO meta (key, value) VALUES ('schema_version', '" +
            std::to_string(kSchemaVersion) +
            "'); PRAGMA user_version = " + std::to_string(kSchemaVersion));
  writeMetricInfo();
}

// A transaction that takes the write lock: fails now, not after the first episode, when the
// file or its folder (WAL needs its -wal and -shm files beside it) cannot be written.
void ResultsDb::requireWritable() {
  try {
    SqliteTransaction(*db_).commit();
  } catch (const SqliteError& e) {
    throw Error(file_.string() + ": cannot write the results database (" + e.reason() +
                "); check the permissions of the file and its folder");
  }
}

// A file of another schema holds numbers of other definitions, and a file of other tables is
// not ours to change: refuse both, naming what was found.
void ResultsDb::checkSchemaVersion() {
  const std::vector<std::string> tables = tableNames(*db_, file_);
  if (tables.empty()) return;  // a new file
  const bool has_episodes = contains(tables, "episodes");
  if (!has_episodes) {
    std::string list;
    for (const std::string& t : tables) list += (list.empty() ? "" : ", ") + t;
    throw Error(file_.string() + ": not an mrpb results database (it holds the tables " + list +
                "): use a new --db file");
  }
  refuseNewerSchema(*db_);
  int version = 1;
  if (contains(tables, "meta")) {
    SqliteStatement v = db_->prepare("SELECT value FROM meta WHERE key = 'schema_version'");
    if (v.step()) version = v.integer(0);
  }
  // Schemas 3 and 4 only added columns: the numbers keep their meaning.
  if (version == 2 || version == 3) {
    SqliteTransaction t(*db_);
    auto add = [&](const char* name) {
      db_->exec(std::string("ALTER TABLE episodes ADD COLUMN ") + name + " " +
                episodeColumn(name).declaration);
    };
    if (version == 2)
      for (const char* name : kAddedInSchema3) add(name);
    for (const char* name : kAddedInSchema4) add(name);
    db_->exec("UPDATE meta SET value = '" + std::to_string(kSchemaVersion) +
              "' WHERE key = 'schema_version'");
    t.commit();
    return;
  }
  if (version != kSchemaVersion)
    throw Error(file_.string() + ": results database of schema " + std::to_string(version) +
                ", this mrpb writes schema " + std::to_string(kSchemaVersion) +
                " (metric definitions changed; docs/results-database.md): use a new --db file");
}

void ResultsDb::writeMetricInfo() {
  SqliteTransaction t(*db_);
  db_->exec("DELETE FROM metric_info");
  SqliteStatement s = db_->prepare(
      "INSERT INTO metric_info (position, name, unit, metric_group, paper, better,"
      " description) VALUES (?,?,?,?,?,?,?)");
  int position = 0;
  for (const MetricInfo& m : metricRegistry()) {
    s.bind(1, position++).bind(2, m.name).bind(3, m.unit).bind(4, m.group);
    s.bind(5, m.paper ? 1 : 0).bind(6, m.better == Better::kLower ? "lower" : "higher");
    s.bind(7, m.description).run();
  }
  t.commit();
}

ResultsDb::~ResultsDb() = default;

std::map<std::string, std::string> ResultsDb::doneKeys() {
  std::map<std::string, std::string> keys;
  SqliteStatement s = db_->prepare("SELECT key, library_sha256 FROM episodes");
  while (s.step())
    if (!s.isNull(0)) keys.emplace(s.text(0), s.text(1));  // NULL only in a damaged file
  return keys;
}

int ResultsDb::episodeCount() {
  SqliteStatement s = db_->prepare("SELECT COUNT(*) FROM episodes");
  s.step();
  return s.integer(0);
}

void ResultsDb::insert(const EpisodeRecord& r, const MachineInfo& machine,
                       std::string_view frames) {
  SqliteTransaction t(*db_);
  // A result of another build of the planner's library is superseded.
  db_->cached("DELETE FROM episodes WHERE key = ? AND library_sha256 != ?")
      .bind(1, r.key.text())
      .bind(2, r.library_sha256)
      .run();
  static const std::string kInsertEpisode = episodeInsertSql();
  SqliteStatement& e = db_->cached(kInsertEpisode);
  const EpisodeFields fields{r, machine};
  for (int i = 0; i < static_cast<int>(std::size(kEpisodeColumns)); ++i)
    kEpisodeColumns[i].bind(e, i + 1, fields);
  e.run();
  if (db_->changes() == 0) {  // already stored by an earlier run
    t.commit();
    return;
  }
  const std::int64_t id = db_->lastInsertRowid();
  if (r.difficulty) insertDifficulty(r.key, *r.difficulty);
  insertCalls(id, r.result);
  if (!frames.empty()) insertFrames(id, frames);
  t.commit();
}

void ResultsDb::insertCalls(std::int64_t episode_id, const EpisodeResult& res) {
  static const std::string kInsertCall = [] {
    std::string columns, marks;
    for (const LogField& f : kLogFields) columns.append(", ").append(f.name), marks += ",?";
    return "INSERT INTO calls (episode_id, i" + columns + ", status, stats_json) VALUES (?,?" +
           marks + ",?,?)";
  }();
  SqliteStatement& c = db_->cached(kInsertCall);
  for (std::size_t k = 0; k < res.log.size(); ++k) {
    const LogRow& row = res.log[k];
    c.bind(1, episode_id).bind(2, static_cast<std::int64_t>(k));
    int j = 3;
    for (const LogField& f : kLogFields) c.bind(j++, row.*f.member);
    c.bind(j++, k < res.call_status.size() ? res.call_status[k] : 0);
    if (k < res.stats.size())
      c.bind(j++, nlohmann::json(res.stats[k]).dump());
    else
      c.bindNull(j++);
    c.run();
  }
}

void ResultsDb::insertFrames(std::int64_t episode_id, std::string_view frames) {
  db_->cached("INSERT INTO frames (episode_id, bytes) VALUES (?, ?)")
      .bind(1, episode_id)
      .bindBlob(2, frames)
      .run();
}

void ResultsDb::insertBench(const BenchRecord& r, const MachineInfo& machine) {
  SqliteStatement s = db_->prepare(
      "INSERT OR REPLACE INTO bench_runs (name, planner_id, planner_version, config_id,"
      " params_json, preset, setup_id, scenario, test, seed, library_sha256, recording,"
      " recorded_outcome, passes, calls, mean_ms, median_ms, p95_ms, p99_ms, max_ms,"
      " no_command, errors, stats_json, started, mrpb_version, git_revision, hostname,"
      " cpu_model, cores) VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)");
  int i = 1;
  for (const std::string* t : {&r.name, &r.planner_id, &r.planner_version, &r.config_id})
    s.bind(i++, *t);
  s.bind(i++, nlohmann::json(r.params).dump());
  for (const std::string* t : {&r.preset, &r.setup_id, &r.scenario, &r.test}) s.bind(i++, *t);
  s.bind(i++, static_cast<std::int64_t>(r.seed));
  for (const std::string* t : {&r.library_sha256, &r.recording, &r.recorded_outcome})
    s.bind(i++, *t);
  s.bind(i++, r.passes);
  s.bind(i++, static_cast<std::int64_t>(r.calls));
  for (double v : {r.mean_ms, r.median_ms, r.p95_ms, r.p99_ms, r.max_ms}) s.bind(i++, v);
  s.bind(i++, r.no_command);
  s.bind(i++, r.errors);
  s.bind(i++, nlohmann::json(r.stats).dump());
  s.bind(i++, r.started);
  s.bind(i++, version());
  s.bind(i++, gitRevision());
  s.bind(i++, machine.hostname);
  s.bind(i++, machine.cpu_model);
  s.bind(i++, machine.cores);
  s.run();
}

std::optional<double> ResultsDb::benchMedianMs(const std::string& library_sha256,
                                               const std::string& planner_id,
                                               const std::string& config_id) {
  SqliteStatement s = db_->prepare(
      "SELECT b.median_ms FROM bench_runs b WHERE b.library_sha256 = ?1"
      " AND b.planner_id = ?2 AND b.config_id = ?3 AND b.median_ms IS NOT NULL"
      " AND b.started = (SELECT max(started) FROM bench_runs o WHERE o.name = b.name"
      " AND o.library_sha256 = ?1) ORDER BY b.median_ms");
  s.bind(1, library_sha256).bind(2, planner_id).bind(3, config_id);
  std::vector<double> medians;
  while (s.step()) medians.push_back(s.real(0));
  if (medians.empty()) return std::nullopt;
  const std::size_t n = medians.size();
  return n % 2 == 1 ? medians[n / 2] : 0.5 * (medians[n / 2 - 1] + medians[n / 2]);
}

void ResultsDb::insertDifficulty(const EpisodeKey& key, const Difficulty& d) {
  SqliteStatement& s = db_->cached(
      "INSERT OR REPLACE INTO difficulty (scenario, test, closest_obstacle,"
      " average_visibility, dispersion, characteristic_dimension, tortuosity)"
      " VALUES (?,?,?,?,?,?,?)");
  s.bind(1, key.scenario).bind(2, key.test);
  int i = 3;
  for (double v : {d.closest_obstacle, d.average_visibility, d.dispersion,
                   d.characteristic_dimension, d.tortuosity})
    s.bind(i++, v);
  s.run();
}

int ResultsDb::mergeFrom(const std::filesystem::path& other) {
  if (!std::filesystem::exists(other)) throw Error(other.string() + ": no such results database");
  checkMergeSource(other);
  const int before = episodeCount();
  try {
    // Bound, never pasted: a file name is data.
    db_->prepare("ATTACH DATABASE ? AS other").bind(1, other.string()).run();
  } catch (const SqliteError& e) {
    throw Error(file_.string() + ": cannot attach " + other.string() + ": " + e.reason());
  }
  try {
    copyNewEpisodes(other);
  } catch (...) {
    try {
      db_->exec("DROP TABLE IF EXISTS temp.new_keys; DETACH DATABASE other");
    } catch (const SqliteError&) {
      // The copy's own failure is the one to report.
    }
    throw;
  }
  db_->exec("DETACH DATABASE other");
  return episodeCount() - before;
}

// The episodes of the attached `other` new to this file, then exactly their calls (an episode
// already here keeps its own calls), mapping the other file's ids through the unique key.
void ResultsDb::copyNewEpisodes(const std::filesystem::path& other) {
  SqliteTransaction t(*db_);
  db_->exec(
      "CREATE TEMP TABLE new_keys AS SELECT key FROM other.episodes"
      " WHERE key NOT IN (SELECT key FROM main.episodes)");
  const std::string episode_columns = joined(columnsOf("episodes", "id"), "");
  db_->exec("INSERT INTO episodes (" + episode_columns + ") SELECT " + episode_columns +
            " FROM other.episodes WHERE key IN (SELECT key FROM new_keys)");
  const std::vector<std::string> calls = columnsOf("calls", "episode_id");
  const std::string call_columns = joined(calls, "");
  const std::string from_other = joined(calls, "oc.");
  db_->exec("INSERT INTO calls (episode_id, " + call_columns + ") SELECT me.id, " + from_other +
            " FROM other.calls oc JOIN other.episodes oe ON oe.id = oc.episode_id"
            " JOIN main.episodes me ON me.key = oe.key WHERE oe.key IN (SELECT key FROM new_keys)");
  const std::vector<std::string> tables = tableNames(*db_, other, "other");
  if (contains(tables, "frames"))
    db_->exec(
        "INSERT INTO frames (episode_id, bytes) SELECT me.id, of.bytes FROM other.frames of"
        " JOIN other.episodes oe ON oe.id = of.episode_id JOIN main.episodes me ON me.key = "
        "oe.key WHERE oe.key IN (SELECT key FROM new_keys)");
  if (contains(tables, "bench_runs")) {
    const std::string bench_columns = joined(columnsOf("bench_runs", "id"), "");
    db_->exec("INSERT OR IGNORE INTO bench_runs (" + bench_columns + ") SELECT " + bench_columns +
              " FROM other.bench_runs");
  }
  if (contains(tables, "difficulty")) {
    const std::string columns = joined(columnsOf("difficulty", ""), "");
    db_->exec("INSERT OR IGNORE INTO difficulty (" + columns + ") SELECT " + columns +
              " FROM other.difficulty");
  }
  db_->exec("DROP TABLE new_keys");
  t.commit();
}

// The file to merge from is only read: opened read-only, it must be an mrpb results database of
// this schema (a foreign or older file is refused, and left as it was).
void ResultsDb::checkMergeSource(const std::filesystem::path& other) {
  std::unique_ptr<SqliteDb> db;
  try {
    db = std::make_unique<SqliteDb>(other, SqliteDb::Mode::kReadOnly);
  } catch (const SqliteError& e) {
    throw Error(other.string() + ": cannot open results database: " + e.reason());
  }
  const std::vector<std::string> tables = tableNames(*db, other);
  if (!contains(tables, "episodes") || !contains(tables, "calls") || !contains(tables, "meta"))
    throw Error(other.string() + ": not an mrpb results database (no episodes, calls and meta)");
  refuseNewerSchema(*db);
  SqliteStatement v = db->prepare("SELECT value FROM meta WHERE key = 'schema_version'");
  const int version = v.step() ? v.integer(0) : 1;
  if (version != kSchemaVersion)
    throw Error(other.string() + ": results database of schema " + std::to_string(version) +
                ", this mrpb writes schema " + std::to_string(kSchemaVersion) +
                " (metric definitions changed; docs/results-database.md)");
}

// The columns of a table of this file's schema, without `skip`, each quoted.
std::vector<std::string> ResultsDb::columnsOf(const char* table, const char* skip) {
  SqliteStatement s = db_->prepare("SELECT name FROM pragma_table_info(?)");
  s.bind(1, table);
  std::vector<std::string> out;
  while (s.step())
    if (const std::string name = s.text(0); name != skip) out.push_back(quoted(name));
  return out;
}

}  // namespace mrpb

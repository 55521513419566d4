// The results database (SQLite): every episode of every suite, with its planner, full
// parameter set, scenario, seed, the mrpb revision and machine, every metric, and the raw
// per-call log so any metric can be recomputed. Schema: docs/results-database.md.
// Each episode is written in its own transaction, so a killed suite loses only the episodes in
// flight, and an episode's key makes reruns skip what is done.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "mrpb/difficulty.hpp"
#include "mrpb/episode_result.hpp"
#include "mrpb/machine_info.hpp"
#include "mrpb/param_file.hpp"
#include "mrpb/planner.h"
#include "mrpb/sqlite_db.hpp"

namespace mrpb {

// What identifies an episode across runs: same key, same episode (it is skipped on resume).
struct EpisodeKey {
  std::string planner_id;
  std::string config_id;  // stable hash of the full parameter set
  std::string setup_id;   // EpisodeSetup::id(): preset, supervision, noise, tracking
  std::string scenario;
  std::string test;
  std::uint64_t seed = 1;

  std::string text() const;  // "planner/config/setup/scenario/test/seed"
};

struct EpisodeRecord {
  EpisodeKey key;
  std::string suite;
  std::string planner_version;
  std::vector<std::string> planner_features;  // its descriptor's features (planner.h)
  std::map<std::string, std::string> params;  // full parameter set, defaults included
  std::string preset;                         // its name ("none" for no preset)
  std::string setup_json;                     // EpisodeSetup::canonicalJson()
  std::string scenario_file;
  std::string family;             // static | partially_unknown | dynamic
  std::string started, finished;  // ISO 8601
  double max_speed =
      MRPB_PAPER_ROBOT_MAX_VX;  // m/s, the robot's, for SPL and BARN when metrics are recomputed
  std::string library_sha256;   // of the planner's library file when it ran
  std::string log;              // what the worker printed (plugin log lines), cut at 64 KiB
  std::optional<Difficulty> difficulty;  // the test's, from its scenario file (generated worlds)
  EpisodeResult result;
};

// One `mrpb bench` benchmark: a planner configuration's recorded calls on one test, replayed
// through plan(); the times are over every call of every repetition (docs/bench.md).
struct BenchRecord {
  std::string name;  // the benchmark's name, e.g. PlannerCall/dwa/office02/test1
  std::string planner_id, planner_version, config_id;
  std::map<std::string, std::string> params;  // full parameter set, defaults included
  std::string preset, setup_id;
  std::string scenario, test;
  std::uint64_t seed = 1;
  std::string library_sha256;
  std::string recording;         // the recording's cache key
  std::string recorded_outcome;  // how the recorded episode ended
  int passes = 0;         // replays of the recording timed, Google Benchmark's calibration included
  std::size_t calls = 0;  // per pass
  double mean_ms = 0, median_ms = 0, p95_ms = 0, p99_ms = 0, max_ms = 0;
  int no_command = 0, errors = 0;
  std::map<std::string, double> stats;  // the planner's own statistics, mean per call
  std::string started;                  // ISO 8601
};

// After reading a results database failed: throws mrpb::Error saying "not an mrpb results
// database" for a readable file without our tables, and "cannot read the results database" for
// a file SQLite could not read (permissions; a WAL file whose folder is not writable, as SQLite
// must create its -shm file there; a damaged page).
[[noreturn]] void throwReadError(const SqliteError& error, const std::filesystem::path& file);

// Throws mrpb::Error naming the file and both versions when the database's PRAGMA user_version
// says a newer mrpb wrote it (its columns may mean other things than this mrpb thinks).
void refuseNewerSchema(SqliteDb& db);

// read(db) on the results database `file` opened read-only, once refuseNewerSchema passed; an
// SQLite failure, opening it included, becomes throwReadError's message.
template <class Read>
auto readingResults(const std::filesystem::path& file, Read read) {
  try {
    SqliteDb db(file, SqliteDb::Mode::kReadOnly);
    refuseNewerSchema(db);
    return read(db);
  } catch (const SqliteError& e) {
    throwReadError(e, file);
  }
}

class ResultsDb {
 public:
  // Opens or creates the database file and its schema, and writes the metric registry into its
  // metric_info table. Throws mrpb::Error naming the file, also for a file of another schema
  // version, an SQLite file of other tables (left untouched) and a file or folder that cannot
  // be written (before anything runs).
  explicit ResultsDb(const std::filesystem::path& file);
  ~ResultsDb();
  ResultsDb(const ResultsDb&) = delete;
  ResultsDb& operator=(const ResultsDb&) = delete;

  // The keys (EpisodeKey::text) of the episodes already stored, with the SHA-256 of the
  // planner library each ran with ("" when not recorded).
  std::map<std::string, std::string> doneKeys();
  // Stores one episode with its calls, and its encoded frames (encodeFrames) when not empty, in
  // one transaction. A key already present from the same library build is left as is; one from
  // another build is replaced (its frames go with it).
  void insert(const EpisodeRecord& record, const MachineInfo& machine,
              std::string_view frames = {});
  // Copies every episode of `other` (of the same schema) whose key is not here yet, with its
  // calls and frames; returns how many.
  int mergeFrom(const std::filesystem::path& other);
  int episodeCount();
  // Appends one benchmark result (a run of `mrpb bench` adds rows, never replaces them).
  void insertBench(const BenchRecord& record, const MachineInfo& machine);
  // The median plan() time (ms) of this build and configuration of a planner: the median of
  // its newest benchmarks' medians, one per test; nullopt when it was never benchmarked.
  std::optional<double> benchMedianMs(const std::string& library_sha256,
                                      const std::string& planner_id, const std::string& config_id);

 private:
  void insertCalls(std::int64_t episode_id, const EpisodeResult& result);
  void insertFrames(std::int64_t episode_id, std::string_view frames);
  void checkSchemaVersion();
  void requireWritable();
  static void checkMergeSource(const std::filesystem::path& other);
  void writeMetricInfo();
  // The test's difficulty row (generated worlds), inside insert()'s transaction.
  void insertDifficulty(const EpisodeKey& key, const Difficulty& d);
  void copyNewEpisodes(const std::filesystem::path& other);
  std::vector<std::string> columnsOf(const char* table, const char* skip);
  std::unique_ptr<SqliteDb> db_;
  std::filesystem::path file_;
};

}  // namespace mrpb

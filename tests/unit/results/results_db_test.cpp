// The results database keeps every field, skips known keys, and merges shards exactly once.
#include "mrpb/results_db.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include "mrpb/analysis.hpp"
#include "mrpb/error.hpp"
#include "mrpb/machine_info.hpp"
#include "mrpb/metric_fields.hpp"
#include "mrpb/record_codec.hpp"
#include "mrpb/sqlite_db.hpp"
#include "test_scenes.hpp"

namespace {

mrpb::EpisodeRecord record(const std::string& test, double t_end) {
  mrpb::EpisodeRecord r;
  r.key = {"dwa", mrpb::configId({{"a", "1"}}), "setup0", "corridor", test, 7};
  r.suite = "unit";
  r.planner_version = "1.0";
  r.params = {{"a", "1"}};
  r.family = "static";
  r.started = r.finished = "2026-01-01T00:00:00+0000";
  r.result.outcome = mrpb::Outcome::kSuccess;
  r.result.detail = "goal reached";
  for (int i = 0; i <= 10; ++i) {
    mrpb::LogRow row{t_end * i / 10.0, 0.1 * i, 0.0, 0.0, 0.5, 0.0, 1.0, 0.001};
    r.result.log.push_back(row);
  }
  r.result.call_status.assign(11, 0);
  r.result.metrics = mrpb::computeMetrics(r.result.log, {}, true);
  return r;
}

double scalar(const std::filesystem::path& db, const std::string& sql) {
  mrpb::SqliteDb h(db, mrpb::SqliteDb::Mode::kReadOnly);
  mrpb::SqliteStatement s = h.prepare(sql);
  return s.step() ? s.real(0) : -1.0;
}

TEST(ResultsDb, StoresMetricsAndCallsAndSkipsKnownKeys) {
  auto dir = mrpb::testing::freshDir("db");
  {
    mrpb::ResultsDb db(dir / "r.db");
    db.insert(record("test1", 5.0), mrpb::currentMachine());
    db.insert(record("test1", 9.0), mrpb::currentMachine());  // same key: ignored
    EXPECT_EQ(db.episodeCount(), 1);
    EXPECT_EQ(db.doneKeys().count(record("test1", 5.0).key.text()), 1u);
  }
  EXPECT_DOUBLE_EQ(scalar(dir / "r.db", "SELECT T FROM episodes"), 5.0);
  EXPECT_DOUBLE_EQ(scalar(dir / "r.db", "SELECT S FROM episodes"), 1.0);
  EXPECT_DOUBLE_EQ(scalar(dir / "r.db", "SELECT COUNT(*) FROM calls"), 11.0);
  EXPECT_DOUBLE_EQ(scalar(dir / "r.db", "SELECT x FROM calls WHERE i = 10"), 1.0);
}

TEST(ResultsDb, MergeCopiesOnlyNewEpisodesWithTheirCalls) {
  auto dir = mrpb::testing::freshDir("db");
  {
    mrpb::ResultsDb a(dir / "a.db"), b(dir / "b.db");
    a.insert(record("test1", 5.0), mrpb::currentMachine());
    b.insert(record("test1", 5.0), mrpb::currentMachine());
    b.insert(record("test2", 6.0), mrpb::currentMachine());
  }
  mrpb::ResultsDb a(dir / "a.db");
  EXPECT_EQ(a.mergeFrom(dir / "b.db"), 1);
  EXPECT_EQ(a.mergeFrom(dir / "b.db"), 0);
  EXPECT_EQ(a.episodeCount(), 2);
  EXPECT_DOUBLE_EQ(scalar(dir / "a.db", "SELECT COUNT(*) FROM calls"), 22.0);
}

// Calls follow their episode by key: an episode already in the target keeps its own calls, even
// when the source holds the same key with other calls (a hung episode rerun elsewhere).
TEST(ResultsDb, MergeNeverAddsCallsToEpisodesAlreadyThere) {
  auto dir = mrpb::testing::freshDir("db");
  {
    mrpb::ResultsDb a(dir / "a.db"), b(dir / "b.db");
    mrpb::EpisodeRecord hung = record("test1", 5.0);
    hung.result.outcome = mrpb::Outcome::kHang;
    hung.result.log.clear();
    hung.result.call_status.clear();
    a.insert(hung, mrpb::currentMachine());
    b.insert(record("test1", 5.0), mrpb::currentMachine());
    EXPECT_EQ(a.mergeFrom(dir / "b.db"), 0);
  }
  EXPECT_DOUBLE_EQ(scalar(dir / "a.db", "SELECT COUNT(*) FROM calls"), 0.0);
}

// A generated world's difficulty metrics are stored once per test, and merged with its episodes.
TEST(ResultsDb, StoresAndMergesTheTestsDifficulty) {
  auto dir = mrpb::testing::freshDir("db");
  {
    mrpb::ResultsDb a(dir / "a.db"), b(dir / "b.db");
    mrpb::EpisodeRecord measured = record("test2", 6.0);
    measured.difficulty = mrpb::Difficulty{0.3, 1.2, 6.5, 0.9, 1.1};
    b.insert(record("test1", 5.0), mrpb::currentMachine());
    b.insert(measured, mrpb::currentMachine());
    a.insert(record("test1", 5.0), mrpb::currentMachine());
    EXPECT_EQ(a.mergeFrom(dir / "b.db"), 1);
  }
  EXPECT_DOUBLE_EQ(scalar(dir / "b.db", "SELECT COUNT(*) FROM difficulty"), 1.0);
  EXPECT_DOUBLE_EQ(scalar(dir / "a.db", "SELECT dispersion FROM difficulty WHERE test = 'test2'"),
                   6.5);
  EXPECT_DOUBLE_EQ(scalar(dir / "a.db", "SELECT tortuosity FROM difficulty"), 1.1);
}

// A file name is bound as data: quotes and SQL in it do nothing.
TEST(ResultsDb, MergeTakesAnyFileNameAsAName) {
  auto dir = mrpb::testing::freshDir("db");
  const auto odd = dir / "x.db' AS other; DELETE FROM main.episodes; --";
  {
    mrpb::ResultsDb a(dir / "a.db"), b(odd);
    a.insert(record("test1", 5.0), mrpb::currentMachine());
    b.insert(record("test2", 5.0), mrpb::currentMachine());
    EXPECT_EQ(a.mergeFrom(odd), 1);
    EXPECT_EQ(a.episodeCount(), 2);
  }
}

TEST(ResultsDb, CarriesTheMetricRegistryAndRefusesAnotherSchema) {
  auto dir = mrpb::testing::freshDir("db");
  { mrpb::ResultsDb db(dir / "r.db"); }
  EXPECT_DOUBLE_EQ(scalar(dir / "r.db", "SELECT COUNT(*) FROM metric_info"),
                   static_cast<double>(mrpb::metricRegistry().size()));
  EXPECT_DOUBLE_EQ(scalar(dir / "r.db",
                          "SELECT paper FROM metric_info WHERE name = 'd_o' AND better = 'higher'"),
                   1.0);
  // A file of schema 1 (no meta table): refused with both versions named.
  mrpb::SqliteDb(dir / "old.db", mrpb::SqliteDb::Mode::kReadWriteCreate)
      .exec("CREATE TABLE episodes (id INTEGER PRIMARY KEY)");
  try {
    mrpb::ResultsDb old(dir / "old.db");
    FAIL() << "an old schema was opened";
  } catch (const mrpb::Error& e) {
    EXPECT_NE(std::string(e.what()).find("schema 1, this mrpb writes schema 4"), std::string::npos)
        << e.what();
  }
}

TEST(ResultsDb, MigratesSchemaTwoByAddingTheBuildAndLogColumns) {
  auto dir = mrpb::testing::freshDir("db");
  {
    mrpb::ResultsDb db(dir / "r.db");
    db.insert(record("test1", 5.0), mrpb::currentMachine());
  }
  mrpb::SqliteDb(dir / "r.db", mrpb::SqliteDb::Mode::kReadWrite)  // what schema 2 wrote
      .exec(
          "ALTER TABLE episodes DROP COLUMN library_sha256; ALTER TABLE episodes DROP COLUMN log;"
          " ALTER TABLE episodes DROP COLUMN skipped_periods;"
          " ALTER TABLE episodes DROP COLUMN planner_features_json;"
          " UPDATE meta SET value = '2' WHERE key = 'schema_version'; PRAGMA user_version = 0");
  {
    mrpb::ResultsDb db(dir / "r.db");
    EXPECT_EQ(db.doneKeys().at(record("test1", 5.0).key.text()), "");  // build unknown
  }
  EXPECT_DOUBLE_EQ(scalar(dir / "r.db", "SELECT value FROM meta WHERE key = 'schema_version'"), 4);
  EXPECT_DOUBLE_EQ(scalar(dir / "r.db", "PRAGMA user_version"), 4);
  EXPECT_DOUBLE_EQ(scalar(dir / "r.db", "SELECT T FROM episodes"), 5.0);
}

std::string text(const std::filesystem::path& db, const std::string& sql) {
  mrpb::SqliteDb h(db, mrpb::SqliteDb::Mode::kReadOnly);
  mrpb::SqliteStatement s = h.prepare(sql);
  return s.step() ? s.text(0) : "(none)";
}

TEST(ResultsDb, MigratesSchemaThreeByAddingThePlannerFeatures) {
  auto dir = mrpb::testing::freshDir("db");
  mrpb::EpisodeRecord r = record("test1", 5.0);
  r.planner_features = {"uses-costmap", "randomized"};
  {
    mrpb::ResultsDb db(dir / "r.db");
    db.insert(r, mrpb::currentMachine());
  }
  EXPECT_EQ(text(dir / "r.db", "SELECT planner_features_json FROM episodes"),
            R"(["uses-costmap","randomized"])");
  mrpb::SqliteDb(dir / "r.db", mrpb::SqliteDb::Mode::kReadWrite)  // what schema 3 wrote
      .exec(
          "ALTER TABLE episodes DROP COLUMN planner_features_json;"
          " UPDATE meta SET value = '3' WHERE key = 'schema_version'; PRAGMA user_version = 3");
  { mrpb::ResultsDb db(dir / "r.db"); }
  EXPECT_DOUBLE_EQ(scalar(dir / "r.db", "SELECT value FROM meta WHERE key = 'schema_version'"), 4);
  EXPECT_DOUBLE_EQ(scalar(dir / "r.db", "PRAGMA user_version"), 4);
  EXPECT_EQ(text(dir / "r.db", "SELECT planner_features_json FROM episodes"), "[]");
}

TEST(ResultsDb, TheFileHeaderCarriesTheSchemaVersion) {
  auto dir = mrpb::testing::freshDir("db");
  { mrpb::ResultsDb db(dir / "r.db"); }
  EXPECT_DOUBLE_EQ(scalar(dir / "r.db", "PRAGMA user_version"), 4);
  // A file from before mrpb set the header gains it when opened.
  mrpb::SqliteDb(dir / "r.db", mrpb::SqliteDb::Mode::kReadWrite).exec("PRAGMA user_version = 0");
  { mrpb::ResultsDb db(dir / "r.db"); }
  EXPECT_DOUBLE_EQ(scalar(dir / "r.db", "PRAGMA user_version"), 4);
}

// A newer mrpb's file may give its columns other meanings: every way in refuses it, naming the
// file and both versions, and leaves it as it was.
TEST(ResultsDb, AFileOfANewerSchemaIsRefusedEverywhere) {
  auto dir = mrpb::testing::freshDir("db");
  const auto newer = dir / "newer.db";
  {
    mrpb::ResultsDb db(newer);
    db.insert(record("test1", 5.0), mrpb::currentMachine());
  }
  mrpb::SqliteDb(newer, mrpb::SqliteDb::Mode::kReadWrite).exec("PRAGMA user_version = 5");
  const std::string expected =
      newer.string() +
      ": results database of schema 5, written by a newer mrpb; this mrpb reads "
      "and writes schema 4";
  auto expectRefused = [&](auto open, const char* what) {
    try {
      open();
      ADD_FAILURE() << what << " opened a newer schema";
    } catch (const mrpb::Error& e) {
      EXPECT_THAT(e.what(), ::testing::HasSubstr(expected)) << what;
    }
  };
  expectRefused([&] { mrpb::ResultsDb db(newer); }, "ResultsDb");
  expectRefused([&] { mrpb::readResults(newer); }, "readResults");
  expectRefused([&] { mrpb::ResultsDb(dir / "all.db").mergeFrom(newer); }, "mergeFrom");
  EXPECT_DOUBLE_EQ(scalar(newer, "PRAGMA user_version"), 5);
  EXPECT_DOUBLE_EQ(scalar(newer, "SELECT COUNT(*) FROM episodes"), 1);
}

// The same key from another build of the planner's library supersedes the stored one.
TEST(ResultsDb, AResultOfAnotherLibraryBuildReplacesTheStoredOne) {
  auto dir = mrpb::testing::freshDir("db");
  mrpb::ResultsDb db(dir / "r.db");
  mrpb::EpisodeRecord old_build = record("test1", 5.0), new_build = record("test1", 9.0);
  old_build.library_sha256 = "aaaa";
  new_build.library_sha256 = "bbbb";
  db.insert(old_build, mrpb::currentMachine());
  db.insert(new_build, mrpb::currentMachine());
  EXPECT_EQ(db.episodeCount(), 1);
  EXPECT_EQ(db.doneKeys().at(new_build.key.text()), "bbbb");
  EXPECT_DOUBLE_EQ(scalar(dir / "r.db", "SELECT T FROM episodes"), 9.0);
  EXPECT_DOUBLE_EQ(scalar(dir / "r.db", "SELECT COUNT(*) FROM calls"), 11.0);
}

TEST(RecordCodec, RoundTripsEveryFieldExactlyIncludingInfinities) {
  mrpb::EpisodeRecord r = record("test1", 5.0);
  r.result.log[3].ttc = 0.1 + 0.2;  // not representable in few digits
  r.result.stat_names = {"samples"};
  r.result.stats.assign(11, {3.0});
  r.result.collisions.push_back({1.5, mrpb::CollisionEvent::Kind::kPedestrian, 2, {0.25, -1.0}});
  r.result.skipped_periods = 4;
  mrpb::EpisodeRecord back = mrpb::decodeRecord(mrpb::encodeRecord(r), {});
  EXPECT_EQ(back.result.skipped_periods, 4);
  EXPECT_EQ(back.key.text(), r.key.text());
  EXPECT_EQ(back.params, r.params);
  ASSERT_EQ(back.result.log.size(), r.result.log.size());
  EXPECT_EQ(back.result.log[3].ttc, 0.1 + 0.2);
  EXPECT_TRUE(std::isinf(back.result.log[4].ttc));
  EXPECT_EQ(back.result.stats, r.result.stats);
  ASSERT_EQ(back.result.collisions.size(), 1u);
  EXPECT_EQ(back.result.collisions[0].pedestrian, 2);
  EXPECT_EQ(back.result.metrics.T, r.result.metrics.T);
}

TEST(RecordCodec, MalformedTextIsAnError) {
  EXPECT_THROW(mrpb::decodeRecord("{\"key\": 3}", {}), mrpb::Error);
}

}  // namespace

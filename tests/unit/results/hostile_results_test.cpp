// What a hostile plugin can write into the worker's pipe, and results files that are not ours
// or not writable: every one is refused with mrpb::Error (never another exception), and a file
// that is not ours is left exactly as it was.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "as_other_user.hpp"
#include "mrpb/analysis.hpp"
#include "mrpb/error.hpp"
#include "mrpb/machine_info.hpp"
#include "mrpb/param_file.hpp"
#include "mrpb/preset.hpp"
#include "mrpb/record_codec.hpp"
#include "mrpb/results_db.hpp"
#include "mrpb/sqlite_db.hpp"
#include "process.hpp"
#include "test_scenes.hpp"

namespace {

using nlohmann::json;
using ::testing::HasSubstr;

constexpr double kInf = std::numeric_limits<double>::infinity();

// A valid record of 3 calls with one statistic, as a worker would send it.
json validRecord() {
  mrpb::EpisodeRecord r;
  r.key = {"dwa", "c0", "s0", "corridor", "test1", 7};
  r.result.outcome = mrpb::Outcome::kSuccess;
  for (int i = 0; i < 3; ++i) r.result.log.push_back({0.2 * i, 0.1 * i, 0, 0, 0.5, 0, 1, 0.001});
  r.result.call_status.assign(3, 0);
  r.result.stat_names = {"samples"};
  r.result.stats.assign(3, {10.0});
  return json::from_msgpack(mrpb::encodeRecord(r));
}

std::string msgpackOf(const json& j) {
  const std::vector<std::uint8_t> b = json::to_msgpack(j);
  return {b.begin(), b.end()};
}

// The record's bulk arrays are binaries of host-order values: these read and write them.
template <class T>
std::vector<T> valuesIn(const json& binary) {
  std::vector<T> v(binary.get_binary().size() / sizeof(T));
  std::memcpy(v.data(), binary.get_binary().data(), v.size() * sizeof(T));
  return v;
}

template <class T>
void setValues(json& binary, const std::vector<T>& v) {
  std::vector<std::uint8_t> bytes(v.size() * sizeof(T));
  std::memcpy(bytes.data(), v.data(), bytes.size());
  binary = json::binary(std::move(bytes));
}

// Edits value k of a binary array of doubles (or of int32s).
template <class T = double>
void setValue(json& binary, std::size_t k, T value) {
  std::vector<T> v = valuesIn<T>(binary);
  v.at(k) = value;
  setValues(binary, v);
}

constexpr std::size_t kFields = mrpb::kLogFields.size();

// The decoder's answer to `text`: "" when it decoded, else the mrpb::Error's message. Any other
// exception fails the test.
std::string decodeError(const std::string& text) {
  try {
    mrpb::decodeRecord(text, {});
    return "";
  } catch (const mrpb::Error& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not an mrpb::Error: " << e.what();
    return e.what();
  }
}

std::string decodeError(const std::function<void(json&)>& edit) {
  json j = validRecord();
  edit(j);
  return decodeError(msgpackOf(j));
}

TEST(HostileRecord, TheValidRecordDecodes) {
  EXPECT_EQ(decodeError([](json&) {}), "");
}

TEST(HostileRecord, NumbersMustBeFiniteWhereTheyMustBe) {
  EXPECT_THAT(decodeError([](json& j) { setValue(j["log"], kFields + 0, kInf); }),
              HasSubstr("log[1].t: expected a finite number"));
  EXPECT_THAT(decodeError([](json& j) { setValue(j["log"], 1, std::nan("")); }),
              HasSubstr("log[0].x: expected a finite number"));
  EXPECT_THAT(decodeError([](json& j) { j["log"] = "hello"; }),
              HasSubstr("log: expected binary values"));
  EXPECT_THAT(decodeError([](json& j) { j["max_speed"] = std::nan(""); }), HasSubstr("max_speed"));
  EXPECT_THAT(decodeError([](json& j) {
                setValues(j["reference"]["points"], std::vector{1.0, kInf});
              }),
              HasSubstr("reference.points"));
  EXPECT_EQ(decodeError([](json& j) { setValue(j["log"], 9, kInf); }), "");  // ttc: nothing near
}

TEST(HostileRecord, WholeNumbersAreCheckedBeforeConversion) {
  EXPECT_THAT(decodeError([](json& j) { j["key"]["seed"] = -1; }), HasSubstr("key.seed"));
  EXPECT_THAT(decodeError([](json& j) { j["key"]["seed"] = 1.5; }), HasSubstr("key.seed"));
  EXPECT_THAT(decodeError([](json& j) { j["key"]["seed"] = 18446744073709551615ull; }),
              HasSubstr("key.seed"));
  EXPECT_THAT(decodeError([](json& j) { j["no_command_calls"] = 1e300; }),
              HasSubstr("no_command_calls"));
  EXPECT_THAT(decodeError([](json& j) { j["limit_violations"] = -3; }),
              HasSubstr("limit_violations"));
  EXPECT_THAT(decodeError([](json& j) { setValue<std::int32_t>(j["call_status"], 0, 5000); }),
              HasSubstr("call_status[]: expected a whole number from -1000 to 1000"));
}

TEST(HostileRecord, LengthsMustAgree) {
  const auto resize = [](json& binary, std::size_t n) {
    std::vector<double> v = valuesIn<double>(binary);
    v.resize(n, 1.0);
    setValues(binary, v);
  };
  EXPECT_THAT(decodeError([&](json& j) { resize(j["log"], 3 * kFields - 1); }),
              HasSubstr("log: expected a whole number of groups of 13"));
  EXPECT_THAT(decodeError([&](json& j) { resize(j["log"], 3 * kFields + 1); }), HasSubstr("log"));
  // A whole row more: the statistics and statuses no longer match the calls.
  EXPECT_THAT(decodeError([&](json& j) { resize(j["log"], 4 * kFields); }),
              HasSubstr("stats: expected 4"));
  EXPECT_THAT(decodeError([](json& j) {
                setValues(j["call_status"], std::vector<std::int32_t>{0, 0});
              }),
              HasSubstr("call_status"));
  EXPECT_THAT(decodeError([&](json& j) { resize(j["stats"], 2); }), HasSubstr("stats: expected 3"));
  EXPECT_THAT(decodeError([&](json& j) { resize(j["stats"], 4); }), HasSubstr("stats: expected 3"));
  EXPECT_THAT(decodeError([](json& j) {
                j["collisions"] = {{1, 0, -1}};
              }),
              HasSubstr("collisions[]"));
  EXPECT_THAT(decodeError([](json& j) {
                j["collisions"] = {{1, 7, -1, 0, 0}};
              }),
              HasSubstr("collisions[].kind"));
}

TEST(HostileRecord, NamesMustBeKnownAndTypesRight) {
  EXPECT_THAT(decodeError([](json& j) { j["outcome"] = "exploded"; }),
              HasSubstr("unknown outcome 'exploded'"));
  EXPECT_THAT(decodeError([](json& j) {
                j["recoveries"] = {{1, "pray"}};
              }),
              HasSubstr("unknown recovery"));
  EXPECT_THAT(decodeError([](json& j) { j["params"]["a"] = 3; }), HasSubstr("params.a"));
  EXPECT_THAT(decodeError([](json& j) { j["key"] = "dwa"; }), HasSubstr("key"));
  EXPECT_THAT(decodeError([](json& j) { j.erase("detail"); }), HasSubstr("'detail'"));
  for (const char* text : {"", "[]", "3", "null", "{\"key\": 3}", "{", "\xff\xfe"})
    EXPECT_THAT(decodeError(std::string(text)), HasSubstr("malformed record")) << text;
}

TEST(HostileRecord, AnOversizedRecordIsRefusedBeforeParsing) {
  const std::string huge(std::size_t{256} << 20 | 1, ' ');
  EXPECT_THAT(decodeError(huge), HasSubstr("more than the limit"));
}

std::string bytesOf(const std::filesystem::path& file) {
  return mrpb::testing::readWholeFile(file);
}

// The fuzzer starts from these: they must be records of the format decodeRecord reads today.
TEST(HostileRecord, TheFuzzersSeedsDecode) {
  int seeds = 0;
  for (const auto& f : std::filesystem::directory_iterator(MRPB_RECORD_SEEDS)) {
    EXPECT_EQ(decodeError(bytesOf(f.path())), "") << f.path();
    ++seeds;
  }
  EXPECT_GE(seeds, 2);
}

void writeForeignDb(const std::filesystem::path& file) {
  mrpb::SqliteDb(file, mrpb::SqliteDb::Mode::kReadWriteCreate)
      .exec("CREATE TABLE notes (t TEXT); INSERT INTO notes VALUES ('mine')");
}

TEST(HostileResultsDb, AForeignSqliteFileIsRefusedAndLeftUntouched) {
  const auto dir = mrpb::testing::freshDir("hostile");
  const auto foreign = dir / "notes.db";
  writeForeignDb(foreign);
  const std::string before = bytesOf(foreign);
  try {
    mrpb::ResultsDb db(foreign);
    FAIL() << "a foreign file was opened as a results database";
  } catch (const mrpb::Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("not an mrpb results database (it holds the tables notes)"));
  }
  EXPECT_EQ(bytesOf(foreign), before);
  EXPECT_FALSE(std::filesystem::exists(dir / "notes.db-wal"));
  // As the source of a merge it is only read.
  mrpb::ResultsDb into(dir / "into.db");
  EXPECT_THROW(into.mergeFrom(foreign), mrpb::Error);
  EXPECT_EQ(bytesOf(foreign), before);
  // Not an SQLite file at all.
  std::ofstream(dir / "text.db") << "just some text, long enough to be read as a header.....";
  EXPECT_THROW(mrpb::ResultsDb(dir / "text.db"), mrpb::Error);
  EXPECT_THROW(into.mergeFrom(dir / "text.db"), mrpb::Error);
}

TEST(HostileResultsDb, AReadOnlyDatabaseIsRefusedWhenOpened) {
  const auto dir = mrpb::testing::freshDir("hostile");
  const auto file = dir / "r.db";
  { mrpb::ResultsDb db(file); }
  std::filesystem::permissions(file, std::filesystem::perms::owner_read |
                                         std::filesystem::perms::group_read |
                                         std::filesystem::perms::others_read);
  chmod(dir.c_str(), 0755);
  const int status = mrpb::testing::runUnprivileged([&] {
    try {
      mrpb::ResultsDb db(file);
    } catch (const mrpb::Error& e) {
      return std::string(e.what()).find("read-only") != std::string::npos ||
             std::string(e.what()).find("cannot write") != std::string::npos;
    }
    return false;
  });
  if (status == 77) GTEST_SKIP() << "cannot drop to an unprivileged user";
  EXPECT_EQ(status, 0);
}

// A readable database the reader cannot open for its WAL files is said to be unreadable, not
// someone else's.
TEST(HostileResultsDb, AnUnreadableDatabaseIsNotCalledForeign) {
  const auto dir = mrpb::testing::freshDir("hostile");
  const auto file = dir / "r.db";
  {
    mrpb::ResultsDb db(file);
    db.insert(mrpb::EpisodeRecord{}, mrpb::currentMachine());
  }
  chmod(file.c_str(), 0644);
  chmod(dir.c_str(), 0755);  // nobody may read the file but not create r.db-shm beside it
  const int status = mrpb::testing::runUnprivileged([&] {
    try {
      mrpb::readResults(file);
      return true;  // SQLite managed to read it: nothing to report
    } catch (const mrpb::Error& e) {
      return std::string(e.what()).find("not an mrpb results database") == std::string::npos;
    }
  });
  if (status == 77) GTEST_SKIP() << "cannot drop to an unprivileged user";
  EXPECT_EQ(status, 0);
}

TEST(HostileResultsDb, DamagedMetricsAreACleanError) {
  const auto dir = mrpb::testing::freshDir("hostile");
  const auto file = dir / "r.db";
  {
    mrpb::ResultsDb db(file);
    db.insert(mrpb::EpisodeRecord{}, mrpb::currentMachine());
  }
  for (const char* bad : {"'{'", "'[1, 2]'", "x'00ff'"}) {
    mrpb::SqliteDb(file, mrpb::SqliteDb::Mode::kReadWrite)
        .exec(std::string("UPDATE episodes SET metrics_json = ") + bad);
    try {
      mrpb::readResults(file);
      ADD_FAILURE() << bad << " was read";
    } catch (const mrpb::Error& e) {
      EXPECT_THAT(e.what(), HasSubstr("metrics_json")) << bad;
    }
  }
}

// A damaged file may hold NULL where our schema says NOT NULL (found by fuzz_results_db).
TEST(HostileResultsDb, NullKeysAreSkipped) {
  const auto dir = mrpb::testing::freshDir("hostile");
  mrpb::SqliteDb(dir / "r.db", mrpb::SqliteDb::Mode::kReadWriteCreate)
      .exec(
          "CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT);"
          "INSERT INTO meta VALUES ('schema_version', '2');"
          "CREATE TABLE episodes (id INTEGER PRIMARY KEY, key TEXT, planner_id TEXT,"
          " scenario TEXT, test TEXT);"
          "INSERT INTO episodes (key) VALUES (NULL), ('a/b');");
  mrpb::ResultsDb db(dir / "r.db");
  EXPECT_EQ(db.doneKeys(), (std::map<std::string, std::string>{{"a/b", ""}}));
}

// YAML keys may be lists or maps; only text names a parameter or a planner.
TEST(HostileParams, KeysThatAreNotTextAreAnError) {
  const auto dir = mrpb::testing::freshDir("hostile");
  const std::pair<const char*, const char*> cases[] = {
      {"[a, b]: 1\n", ":1: expected a parameter name, found a list"},
      {"? {x: 1}\n: 2\n", ":1: expected a parameter name, found a mapping"},
      {"planner: [dwa]\nparams: {a: 1}\n", "planner: expected a planner id"},
      {"planner: dwa\nparams: {[x]: 1}\n", "expected a parameter name"},
  };
  for (const auto& [text, expected] : cases) {
    std::ofstream(dir / "p.yaml") << text;
    std::string planner;
    try {
      mrpb::loadParamFile(dir / "p.yaml", &planner);
      ADD_FAILURE() << text << " was read";
    } catch (const mrpb::Error& e) {
      EXPECT_THAT(e.what(), HasSubstr(expected)) << text;
    }
  }
  std::ofstream(dir / "preset.yaml") << "name: p\nplanners:\n  [dwa]: {a: 1}\n";
  EXPECT_THROW(mrpb::loadPreset((dir / "preset.yaml").string()), mrpb::Error);
  std::ofstream(dir / "preset.yaml") << "name: p\nplanners:\n  dwa: {[a]: 1}\n";
  EXPECT_THROW(mrpb::loadPreset((dir / "preset.yaml").string()), mrpb::Error);
}

}  // namespace

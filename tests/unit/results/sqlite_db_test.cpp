#include "mrpb/sqlite_db.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

#include "test_scenes.hpp"

namespace {

using mrpb::SqliteDb;
using mrpb::SqliteError;
using mrpb::SqliteStatement;
using mrpb::SqliteTransaction;
using ::testing::HasSubstr;

std::filesystem::path freshDb() { return mrpb::testing::freshDir("sqlite_db") / "t.db"; }

int count(SqliteDb& db, const char* table) {
  SqliteStatement s = db.prepare(std::string("SELECT COUNT(*) FROM ") + table);
  s.step();
  return s.integer(0);
}

TEST(SqliteDb, AFailedStatementNamesTheFileAndItsSql) {
  const auto file = freshDb();
  SqliteDb db(file, SqliteDb::Mode::kReadWriteCreate);
  try {
    db.prepare("SELECT x FROM nowhere");
    FAIL() << "a statement on a missing table was prepared";
  } catch (const SqliteError& e) {
    EXPECT_THAT(e.what(), HasSubstr(file.string() + ": no such table: nowhere"));
    EXPECT_THAT(e.what(), HasSubstr("(SQL: SELECT x FROM nowhere)"));
    EXPECT_EQ(e.code(), SQLITE_ERROR);
    EXPECT_EQ(e.reason(), "no such table: nowhere");
  }
  db.exec("CREATE TABLE t (k TEXT UNIQUE)");
  SqliteStatement insert = db.prepare("INSERT INTO t VALUES (?)");
  insert.bind(1, "a").run();
  try {
    insert.bind(1, "a").run();
    FAIL() << "a duplicate key was inserted";
  } catch (const SqliteError& e) {
    EXPECT_THAT(e.what(), HasSubstr("UNIQUE constraint failed: t.k"));
    EXPECT_THAT(e.what(), HasSubstr("(SQL: INSERT INTO t VALUES (?))"));
    EXPECT_EQ(e.code(), SQLITE_CONSTRAINT);
  }
  EXPECT_THROW(db.exec("CREATE TABLE t (x)"), SqliteError);
}

TEST(SqliteDb, OpeningFailsNamingTheFile) {
  const auto missing = freshDb().parent_path() / "absent.db";
  for (auto mode : {SqliteDb::Mode::kReadOnly, SqliteDb::Mode::kReadWrite}) {
    try {
      SqliteDb db(missing, mode);
      FAIL() << "a missing file was opened";
    } catch (const SqliteError& e) {
      EXPECT_THAT(e.what(), HasSubstr(missing.string() + ": cannot open the database"));
      EXPECT_EQ(e.code(), SQLITE_CANTOPEN);
    }
  }
  EXPECT_FALSE(std::filesystem::exists(missing));
  SqliteDb created(missing, SqliteDb::Mode::kReadWriteCreate);
  EXPECT_FALSE(created.readOnly());
  EXPECT_TRUE(std::filesystem::exists(missing));
}

TEST(SqliteDb, BindsAndReadsEachType) {
  SqliteDb db(freshDb(), SqliteDb::Mode::kReadWriteCreate);
  db.exec("CREATE TABLE t (i INTEGER, r REAL, s TEXT, b BLOB, n)");
  const std::string bytes("a\0b", 3);
  db.prepare("INSERT INTO t VALUES (?, ?, ?, ?, ?)")
      .bind(1, std::int64_t{1} << 40)
      .bind(2, 0.25)
      .bind(3, std::string_view("x\0y", 3))
      .bindBlob(4, bytes)
      .bindNull(5)
      .run();
  EXPECT_EQ(db.lastInsertRowid(), 1);
  EXPECT_EQ(db.changes(), 1);
  SqliteStatement s = db.prepare("SELECT i, r, s, b, n, typeof(s) FROM t");
  ASSERT_TRUE(s.step());
  EXPECT_EQ(s.columnCount(), 6);
  EXPECT_EQ(s.int64(0), std::int64_t{1} << 40);
  EXPECT_EQ(s.real(1), 0.25);
  EXPECT_EQ(s.text(2), std::string("x\0y", 3));  // text with a NUL survives whole
  EXPECT_EQ(s.blob(3), bytes);
  EXPECT_TRUE(s.isNull(4));
  EXPECT_FALSE(s.isNull(0));
  EXPECT_EQ(s.text(4), "");
  EXPECT_EQ(s.int64(4), 0);
  EXPECT_EQ(s.text(5), "text");
  EXPECT_FALSE(s.step());
}

TEST(SqliteDb, NonFiniteRealsBindAsNull) {
  SqliteDb db(freshDb(), SqliteDb::Mode::kReadWriteCreate);
  db.exec("CREATE TABLE t (r REAL)");
  SqliteStatement insert = db.prepare("INSERT INTO t VALUES (?)");
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (double v : {kInf, -kInf, std::nan(""), 1.5}) insert.bind(1, v).run();
  SqliteStatement s = db.prepare("SELECT COUNT(*), COUNT(r), SUM(r) FROM t");
  ASSERT_TRUE(s.step());
  EXPECT_EQ(s.integer(0), 4);
  EXPECT_EQ(s.integer(1), 1);
  EXPECT_EQ(s.real(2), 1.5);
}

TEST(SqliteDb, AStatementIsReusedAfterRun) {
  SqliteDb db(freshDb(), SqliteDb::Mode::kReadWriteCreate);
  db.exec("CREATE TABLE t (k INTEGER)");
  SqliteStatement insert = db.prepare("INSERT INTO t VALUES (?)");
  for (int k = 0; k < 3; ++k) insert.bind(1, k).run();
  SqliteStatement sum = db.prepare("SELECT SUM(k) FROM t WHERE k >= ?");
  sum.bind(1, 1);
  ASSERT_TRUE(sum.step());
  EXPECT_EQ(sum.integer(0), 3);
  sum.reset();
  sum.bind(1, 2);
  ASSERT_TRUE(sum.step());
  EXPECT_EQ(sum.integer(0), 2);
}

// A cached statement is the same object each time, comes back reset with its parameters NULL
// (even one left mid-step), and keeps working across a schema change.
TEST(SqliteDb, ACachedStatementComesBackResetAndUnbound) {
  SqliteDb db(freshDb(), SqliteDb::Mode::kReadWriteCreate);
  db.exec("CREATE TABLE t (k INTEGER, v TEXT)");
  SqliteStatement& insert = db.cached("INSERT INTO t (k, v) VALUES (?, ?)");
  insert.bind(1, 1).bind(2, "one").run();
  EXPECT_EQ(&db.cached("INSERT INTO t (k, v) VALUES (?, ?)"), &insert);
  insert.bind(1, 2).run();  // ?2 was cleared: NULL, not "one"
  SqliteStatement& rows = db.cached("SELECT k, v FROM t ORDER BY k");
  ASSERT_TRUE(rows.step());  // left at its first row
  SqliteStatement& again = db.cached("SELECT k, v FROM t ORDER BY k");
  ASSERT_TRUE(again.step());
  EXPECT_EQ(again.integer(0), 1);
  ASSERT_TRUE(again.step());
  EXPECT_TRUE(again.isNull(1));
  db.exec("ALTER TABLE t ADD COLUMN w REAL");
  db.cached("INSERT INTO t (k, v) VALUES (?, ?)").bind(1, 3).run();
  EXPECT_EQ(count(db, "t"), 3);
}

TEST(SqliteTransaction, RollsBackUnlessCommitted) {
  SqliteDb db(freshDb(), SqliteDb::Mode::kReadWriteCreate);
  db.exec("CREATE TABLE t (k INTEGER)");
  try {
    SqliteTransaction t(db);
    db.exec("INSERT INTO t VALUES (1)");
    db.exec("INSERT INTO missing VALUES (2)");
    t.commit();
  } catch (const SqliteError& e) {
    EXPECT_THAT(e.what(), HasSubstr("no such table: missing"));
  }
  EXPECT_EQ(count(db, "t"), 0);
  {
    SqliteTransaction t(db);
    db.exec("INSERT INTO t VALUES (1)");
    t.commit();
  }
  EXPECT_EQ(count(db, "t"), 1);
  // Nothing open is left behind: a new transaction begins.
  SqliteTransaction again(db);
  again.commit();
}

TEST(SqliteDb, ReadOnlyRefusesWrites) {
  const auto file = freshDb();
  SqliteDb(file, SqliteDb::Mode::kReadWriteCreate).exec("CREATE TABLE t (k INTEGER)");
  SqliteDb db(file, SqliteDb::Mode::kReadOnly);
  EXPECT_TRUE(db.readOnly());
  try {
    db.exec("INSERT INTO t VALUES (1)");
    FAIL() << "a read-only database was written";
  } catch (const SqliteError& e) {
    EXPECT_EQ(e.code(), SQLITE_READONLY);
    EXPECT_THAT(e.what(), HasSubstr("(SQL: INSERT INTO t VALUES (1))"));
  }
  SqliteDb immutable(file, SqliteDb::Mode::kImmutable);
  EXPECT_EQ(count(immutable, "t"), 0);
}

}  // namespace

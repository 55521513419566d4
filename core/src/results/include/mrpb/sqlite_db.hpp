// A small RAII layer over SQLite for every reader and writer of mrpb's databases: a connection,
// prepared statements with typed bind / step / column, and a transaction that rolls back unless
// committed. Every failure throws SqliteError, whose message names the database file, what SQLite
// said and the SQL that failed.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <unordered_map>

#include "mrpb/error.hpp"

struct sqlite3;
struct sqlite3_stmt;

namespace mrpb {

class SqliteError : public Error {
 public:
  // "FILE: REASON (SQL: ...)"; without SQL for a failure that belongs to no statement.
  SqliteError(const std::filesystem::path& file, int code, const std::string& reason,
              std::string_view sql = {});
  // SQLite's primary result code (SQLITE_NOTADB, SQLITE_READONLY, ...), for callers that say
  // what the failure means to their user.
  int code() const { return code_; }
  // SQLite's own words, without the file and the SQL.
  const std::string& reason() const { return reason_; }

 private:
  int code_;
  std::string reason_;
};

class SqliteDb;

class SqliteStatement {
 public:
  ~SqliteStatement();
  SqliteStatement(SqliteStatement&& other) noexcept;
  SqliteStatement(const SqliteStatement&) = delete;
  SqliteStatement& operator=(const SqliteStatement&) = delete;
  SqliteStatement& operator=(SqliteStatement&&) = delete;

  // Parameters count from 1, as in SQL's ?1. A non-finite double binds NULL: SQLite stores no
  // infinity that reads back portably.
  SqliteStatement& bind(int index, double value);
  SqliteStatement& bind(int index, std::int64_t value);
  SqliteStatement& bind(int index, int value) { return bind(index, std::int64_t{value}); }
  SqliteStatement& bind(int index, std::string_view text);
  SqliteStatement& bind(int index, const char* text) { return bind(index, std::string_view(text)); }
  SqliteStatement& bindBlob(int index, std::string_view bytes);
  SqliteStatement& bindNull(int index);

  // True at a row, false when the statement is done; throws on failure.
  bool step();
  // Steps a statement that returns no rows, then resets it for the next bindings.
  void run();
  void reset();

  // Columns count from 0. NULL reads as 0, 0.0 or "".
  int columnCount() const;
  bool isNull(int column) const;
  std::int64_t int64(int column) const;
  int integer(int column) const { return static_cast<int>(int64(column)); }
  double real(int column) const;
  std::string text(int column) const;
  std::string blob(int column) const;

 private:
  friend class SqliteDb;
  SqliteStatement(const SqliteDb& db, sqlite3_stmt* stmt, std::string_view sql);

  const SqliteDb* db_;
  sqlite3_stmt* stmt_;
  std::string sql_;
};

class SqliteDb {
 public:
  enum class Mode {
    kReadOnly,
    // Read-only, trusting that nobody writes the file meanwhile: reads no -wal or -shm file and
    // takes no lock, so it works on a database another node writes over a network file system
    // (what has not been checkpointed yet is not seen).
    kImmutable,
    kReadWrite,        // an existing file
    kReadWriteCreate,  // created when missing
  };
  // Opens `file`; waits up to `busy_timeout_ms` for another process's lock before a statement
  // fails with SQLITE_BUSY.
  SqliteDb(const std::filesystem::path& file, Mode mode, int busy_timeout_ms = 10000);
  ~SqliteDb();
  SqliteDb(const SqliteDb&) = delete;
  SqliteDb& operator=(const SqliteDb&) = delete;

  const std::filesystem::path& file() const { return file_; }
  // Runs one or more statements that return no rows.
  void exec(std::string_view sql);
  SqliteStatement prepare(std::string_view sql);
  // The statement for `sql`, prepared at its first use and kept (owned by this connection) for
  // statements run many times: reset, with every parameter NULL. One use at a time: a caller
  // must finish with it before it asks for the same SQL again.
  SqliteStatement& cached(std::string_view sql);
  bool readOnly() const;
  std::int64_t lastInsertRowid() const;
  // Rows changed by the last INSERT, UPDATE or DELETE.
  int changes() const;
  // Throws SqliteError for the connection's last failure, naming `sql`.
  [[noreturn]] void fail(std::string_view sql) const;

 private:
  sqlite3* db_ = nullptr;
  std::filesystem::path file_;
  std::unordered_map<std::string, SqliteStatement> cached_;  // finalised before db_ closes
};

// BEGIN IMMEDIATE (the write lock now, not at the first write); rolls back in the destructor
// unless commit() ran, so an exception between the two leaves the file as it was.
class SqliteTransaction {
 public:
  explicit SqliteTransaction(SqliteDb& db);
  ~SqliteTransaction();
  SqliteTransaction(const SqliteTransaction&) = delete;
  SqliteTransaction& operator=(const SqliteTransaction&) = delete;
  void commit();

 private:
  SqliteDb& db_;
  bool open_ = true;
};

}  // namespace mrpb

#include "mrpb/sqlite_db.hpp"

#include <sqlite3.h>

#include <cmath>
#include <utility>

namespace mrpb {

namespace {

std::string withSql(const std::filesystem::path& file, const std::string& reason,
                    std::string_view sql) {
  std::string out = file.string() + ": " + reason;
  if (!sql.empty()) out.append(" (SQL: ").append(sql).append(")");
  return out;
}

int openFlags(SqliteDb::Mode mode) {
  switch (mode) {
    case SqliteDb::Mode::kReadWrite:
      return SQLITE_OPEN_READWRITE;
    case SqliteDb::Mode::kReadWriteCreate:
      return SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
    default:
      return SQLITE_OPEN_READONLY;
  }
}

}  // namespace

SqliteError::SqliteError(const std::filesystem::path& file, int code, const std::string& reason,
                         std::string_view sql)
    : Error(withSql(file, reason, sql)), code_(code), reason_(reason) {}

SqliteDb::SqliteDb(const std::filesystem::path& file, Mode mode, int busy_timeout_ms)
    : file_(file) {
  const int rc = mode == Mode::kImmutable
                     ? sqlite3_open_v2(("file:" + file.string() + "?immutable=1").c_str(), &db_,
                                       SQLITE_OPEN_READONLY | SQLITE_OPEN_URI, nullptr)
                     : sqlite3_open_v2(file.c_str(), &db_, openFlags(mode), nullptr);
  if (rc != SQLITE_OK) {
    const std::string why = db_ != nullptr ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    sqlite3_close(db_);
    throw SqliteError(file, rc & 0xff, "cannot open the database: " + why);
  }
  sqlite3_busy_timeout(db_, busy_timeout_ms);
}

SqliteDb::~SqliteDb() {
  cached_.clear();
  sqlite3_close(db_);
}

void SqliteDb::fail(std::string_view sql) const {
  throw SqliteError(file_, sqlite3_errcode(db_) & 0xff, sqlite3_errmsg(db_), sql);
}

void SqliteDb::exec(std::string_view sql) {
  const std::string text(sql);
  char* err = nullptr;
  if (sqlite3_exec(db_, text.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string why = err != nullptr ? err : sqlite3_errmsg(db_);
    sqlite3_free(err);
    throw SqliteError(file_, sqlite3_errcode(db_) & 0xff, why, sql);
  }
}

SqliteStatement SqliteDb::prepare(std::string_view sql) {
  sqlite3_stmt* stmt = nullptr;
  if (sqlite3_prepare_v2(db_, sql.data(), static_cast<int>(sql.size()), &stmt, nullptr) !=
      SQLITE_OK) {
    sqlite3_finalize(stmt);
    fail(sql);
  }
  return SqliteStatement(*this, stmt, sql);
}

SqliteStatement& SqliteDb::cached(std::string_view sql) {
  std::string key(sql);
  auto it = cached_.find(key);
  if (it == cached_.end()) return cached_.try_emplace(std::move(key), prepare(sql)).first->second;
  it->second.reset();
  sqlite3_clear_bindings(it->second.stmt_);
  return it->second;
}

bool SqliteDb::readOnly() const { return sqlite3_db_readonly(db_, "main") == 1; }

std::int64_t SqliteDb::lastInsertRowid() const { return sqlite3_last_insert_rowid(db_); }

int SqliteDb::changes() const { return sqlite3_changes(db_); }

SqliteStatement::SqliteStatement(const SqliteDb& db, sqlite3_stmt* stmt, std::string_view sql)
    : db_(&db), stmt_(stmt), sql_(sql) {}

SqliteStatement::SqliteStatement(SqliteStatement&& other) noexcept
    : db_(other.db_), stmt_(std::exchange(other.stmt_, nullptr)), sql_(std::move(other.sql_)) {}

SqliteStatement::~SqliteStatement() { sqlite3_finalize(stmt_); }

SqliteStatement& SqliteStatement::bind(int index, double value) {
  if (!std::isfinite(value)) return bindNull(index);
  if (sqlite3_bind_double(stmt_, index, value) != SQLITE_OK) db_->fail(sql_);
  return *this;
}

SqliteStatement& SqliteStatement::bind(int index, std::int64_t value) {
  if (sqlite3_bind_int64(stmt_, index, value) != SQLITE_OK) db_->fail(sql_);
  return *this;
}

SqliteStatement& SqliteStatement::bind(int index, std::string_view text) {
  if (sqlite3_bind_text64(stmt_, index, text.data(), text.size(), SQLITE_TRANSIENT, SQLITE_UTF8) !=
      SQLITE_OK)
    db_->fail(sql_);
  return *this;
}

SqliteStatement& SqliteStatement::bindBlob(int index, std::string_view bytes) {
  if (sqlite3_bind_blob64(stmt_, index, bytes.data(), bytes.size(), SQLITE_TRANSIENT) != SQLITE_OK)
    db_->fail(sql_);
  return *this;
}

SqliteStatement& SqliteStatement::bindNull(int index) {
  if (sqlite3_bind_null(stmt_, index) != SQLITE_OK) db_->fail(sql_);
  return *this;
}

bool SqliteStatement::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  db_->fail(sql_);
}

void SqliteStatement::run() {
  while (step()) {
  }
  reset();
}

void SqliteStatement::reset() { sqlite3_reset(stmt_); }

int SqliteStatement::columnCount() const { return sqlite3_column_count(stmt_); }

bool SqliteStatement::isNull(int column) const {
  return sqlite3_column_type(stmt_, column) == SQLITE_NULL;
}

std::int64_t SqliteStatement::int64(int column) const {
  return sqlite3_column_int64(stmt_, column);
}

double SqliteStatement::real(int column) const { return sqlite3_column_double(stmt_, column); }

std::string SqliteStatement::text(int column) const {
  const auto* t = sqlite3_column_text(stmt_, column);
  return t != nullptr ? std::string(reinterpret_cast<const char*>(t),
                                    static_cast<std::size_t>(sqlite3_column_bytes(stmt_, column)))
                      : std::string();
}

std::string SqliteStatement::blob(int column) const {
  const void* b = sqlite3_column_blob(stmt_, column);
  return b != nullptr ? std::string(static_cast<const char*>(b),
                                    static_cast<std::size_t>(sqlite3_column_bytes(stmt_, column)))
                      : std::string();
}

SqliteTransaction::SqliteTransaction(SqliteDb& db) : db_(db) { db_.exec("BEGIN IMMEDIATE"); }

SqliteTransaction::~SqliteTransaction() {
  if (!open_) return;
  try {
    db_.exec("ROLLBACK");
  } catch (const SqliteError&) {
    // SQLite has already rolled back after some errors (SQLITE_FULL, SQLITE_IOERR): nothing is
    // left to undo, and a destructor must not throw.
  }
}

void SqliteTransaction::commit() {
  db_.exec("COMMIT");
  open_ = false;
}

}  // namespace mrpb

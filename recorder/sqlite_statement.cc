#include "recorder/sqlite_statement.h"

#include <sqlite3.h>

#include <utility>

#include "recorder/run_storage.h"

namespace skyroute {

SqliteStatement::SqliteStatement(sqlite3* db, const std::string& path, const char* sql)
    : SqliteStatement(tryPrepare(db, sql)) {
  if (!statement_) throw RunStorageError(path + ": cannot prepare: " + sqlite3_errmsg(db));
}

SqliteStatement SqliteStatement::tryPrepare(sqlite3* db, const char* sql) {
  SqliteStatement s;
  if (sqlite3_prepare_v2(db, sql, -1, &s.statement_, nullptr) != SQLITE_OK) {
    sqlite3_finalize(s.statement_);
    s.statement_ = nullptr;
  }
  return s;
}

SqliteStatement::~SqliteStatement() {
  sqlite3_finalize(statement_);
}

SqliteStatement::SqliteStatement(SqliteStatement&& other) noexcept
    : statement_(std::exchange(other.statement_, nullptr)) {}

SqliteStatement& SqliteStatement::operator=(SqliteStatement&& other) noexcept {
  if (this != &other) {
    sqlite3_finalize(statement_);
    statement_ = std::exchange(other.statement_, nullptr);
  }
  return *this;
}

}  // namespace skyroute

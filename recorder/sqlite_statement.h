// One prepared SQLite statement, finalized when it goes out of scope (also when a
// visitor throws half-way through the rows). The run files' storage uses no other.
#pragma once

#include <string>

struct sqlite3;
struct sqlite3_stmt;

namespace skyroute {

class SqliteStatement {
 public:
  SqliteStatement() = default;
  // Throws RunStorageError naming `path` when the statement does not prepare.
  SqliteStatement(sqlite3* db, const std::string& path, const char* sql);
  // Null when the statement does not prepare (sqlite3_errmsg(db) says why).
  static SqliteStatement tryPrepare(sqlite3* db, const char* sql);
  ~SqliteStatement();
  SqliteStatement(SqliteStatement&& other) noexcept;
  SqliteStatement& operator=(SqliteStatement&& other) noexcept;

  operator sqlite3_stmt*() const { return statement_; }
  explicit operator bool() const { return statement_ != nullptr; }

 private:
  sqlite3_stmt* statement_ = nullptr;
};

}  // namespace skyroute

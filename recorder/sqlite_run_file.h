// What the run-file writer and reader share: how they report SQLite's errors and how
// long they wait for each other's locks. Internal to recorder/.
#pragma once

#include <sqlite3.h>

#include <string>

#include "recorder/run_storage.h"

namespace skyroute::run_file {

[[noreturn]] inline void fail(sqlite3* db, const std::string& path, const std::string& what) {
  throw RunStorageError(path + ": " + what + ": " + (db ? sqlite3_errmsg(db) : "out of memory"));
}

// A text column of a row, where NULL (a damaged or hand-edited file) is refused.
inline std::string textColumn(sqlite3_stmt* row, int column, const std::string& path,
                              const std::string& what) {
  const unsigned char* text = sqlite3_column_text(row, column);
  if (!text) throw RunStorageError(path + ": damaged run file: " + what + " is NULL");
  return std::string(reinterpret_cast<const char*>(text),
                     static_cast<std::size_t>(sqlite3_column_bytes(row, column)));
}

// Steps a reading statement: true for a row, false at its end; any other result (a
// damaged page, an I/O error, a lock held too long) is an error naming the file, never
// taken for the end of the data.
inline bool nextRow(sqlite3_stmt* statement, const std::string& path, const std::string& what) {
  const int rc = sqlite3_step(statement);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  fail(sqlite3_db_handle(statement), path, "cannot read " + what);
}

// How long a writer or reader waits for a lock another connection holds.
inline constexpr int kBusyTimeoutMs = 5000;

}  // namespace skyroute::run_file

#pragma once
// RAII for sqlite3 handles (the mission record is read with the SQLite C API).
#include <sqlite3.h>

#include <memory>
#include <string>

namespace heatcover::out {

struct SqliteCloser {
  void operator()(sqlite3* db) const noexcept { sqlite3_close_v2(db); }
};
using SqliteDb = std::unique_ptr<sqlite3, SqliteCloser>;

struct SqliteFinalizer {
  void operator()(sqlite3_stmt* s) const noexcept { sqlite3_finalize(s); }
};
using SqliteStatement = std::unique_ptr<sqlite3_stmt, SqliteFinalizer>;

// Opens read-only; throws Error(Input) naming path.
SqliteDb open_sqlite_readonly(const std::string& path);
// Prepares sql; throws Error(Data) naming the SQLite message and the record's path, which
// the reader opened as a ScopedPath (core/ErrorContext.hpp).
SqliteStatement prepare(sqlite3* db, const std::string& sql);
// Column text ("" for NULL).
std::string column_text(sqlite3_stmt* s, int i);

}  // namespace heatcover::out

// Thin RAII wrappers over the SQLite C API (connection, prepared statement,
// transaction), internal to db/: public headers never mention sqlite3.
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/common/expected.h"

namespace nadir {

class SqliteStatement;

class SqliteConnection {
 public:
  struct Settings {
    bool read_only = false;
    int busy_timeout_ms = 5000;
    // Read-only and nothing can change the file (it sits in a directory
    // nobody may write, so no recorder can): opened with SQLite's
    // immutable=1, which needs no -shm/-wal files next to it.
    bool immutable = false;
  };

  // Opens (or, unless read-only, creates) the database file. Errors name the
  // path. A read-only connection is also `query_only`, so not even a PRAGMA
  // can change the file through it.
  static Expected<SqliteConnection> open(const std::string& path, const Settings& settings);

  SqliteConnection() = default;
  SqliteConnection(SqliteConnection&&) noexcept = default;
  SqliteConnection& operator=(SqliteConnection&&) noexcept = default;

  // Runs SQL without results (DDL, PRAGMAs, BEGIN/COMMIT).
  Status exec(std::string_view sql);
  Expected<SqliteStatement> prepare(std::string_view sql);
  // The single value of a one-row query ("PRAGMA user_version").
  Expected<std::int64_t> query_int(std::string_view sql);
  Expected<std::string> query_text(std::string_view sql);

  // "missions.db: database is locked" — the path, then SQLite's words.
  std::string error_message(std::string_view what = {}) const;
  int last_error_code() const;
  std::int64_t last_insert_rowid() const;
  int changes() const;

  const std::string& path() const { return path_; }
  sqlite3* raw() const { return db_.get(); }

 private:
  struct Closer {
    void operator()(sqlite3* db) const { sqlite3_close_v2(db); }
  };
  std::unique_ptr<sqlite3, Closer> db_;
  std::string path_;
};

class SqliteStatement {
 public:
  SqliteStatement() = default;
  SqliteStatement(sqlite3* db, std::string path, sqlite3_stmt* stmt)
      : db_(db), path_(std::move(path)), stmt_(stmt) {}
  SqliteStatement(SqliteStatement&&) noexcept = default;
  SqliteStatement& operator=(SqliteStatement&&) noexcept = default;

  // Parameters are 1-based, as in SQLite. Bound text and blobs are not
  // copied: they must outlive the step (they do: we bind, step, reset).
  void bind(int index, std::int64_t value);
  void bind(int index, double value);
  void bind(int index, std::string_view text);
  void bind_blob(int index, const std::vector<std::uint8_t>& bytes);
  void bind_null(int index);

  // true: a row is ready; false: done. Errors name the file.
  Expected<bool> step();
  // Steps a statement that returns no rows, then resets it.
  Status run();
  // Ready for the next use: resets and clears the bindings.
  void reset();

  std::int64_t column_int64(int column) const;
  double column_double(int column) const;
  std::string column_text(int column) const;
  std::vector<std::uint8_t> column_blob(int column) const;
  bool column_is_null(int column) const;
  sqlite3_stmt* raw() const { return stmt_.get(); }

 private:
  struct Finalizer {
    void operator()(sqlite3_stmt* stmt) const { sqlite3_finalize(stmt); }
  };
  std::string error_message() const;

  sqlite3* db_ = nullptr;  // owned by the connection, which outlives its statements
  std::string path_;
  std::unique_ptr<sqlite3_stmt, Finalizer> stmt_;
};

// BEGIN IMMEDIATE (takes the write lock at once, so a busy database fails at
// the start instead of half-way) or a deferred read transaction; rolls back
// in the destructor unless commit() succeeded.
class SqliteTransaction {
 public:
  enum class Kind { Write, Read };
  explicit SqliteTransaction(SqliteConnection& connection) : connection_(connection) {}
  ~SqliteTransaction();
  SqliteTransaction(const SqliteTransaction&) = delete;
  SqliteTransaction& operator=(const SqliteTransaction&) = delete;

  Status begin(Kind kind = Kind::Write);
  Status commit();

 private:
  SqliteConnection& connection_;
  bool active_ = false;
};

}  // namespace nadir

// RAII wrappers over the SQLite C API; every error names the database file.
#include "db/sqlite_connection.h"

#include <cctype>

namespace nadir {

namespace {

// "file:" URI of a path, every byte but the unreserved ones percent-encoded
// (a file name may hold '?', '#' or '%').
std::string immutable_uri(const std::string& path) {
  static const char* hex = "0123456789ABCDEF";
  std::string uri = "file:";
  for (const unsigned char c : path) {
    if (std::isalnum(c) || c == '/' || c == '.' || c == '-' || c == '_' || c == '~') {
      uri.push_back(static_cast<char>(c));
    } else {
      uri.push_back('%');
      uri.push_back(hex[c >> 4]);
      uri.push_back(hex[c & 0xf]);
    }
  }
  return uri + "?immutable=1";
}

}  // namespace

Expected<SqliteConnection> SqliteConnection::open(const std::string& path,
                                                  const Settings& settings) {
  int flags =
      settings.read_only ? SQLITE_OPEN_READONLY : (SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  const bool immutable = settings.read_only && settings.immutable;
  if (immutable) flags |= SQLITE_OPEN_URI;
  sqlite3* raw = nullptr;
  // FULLMUTEX: the store's connection is used by its writer thread and by
  // begin/end_mission on the caller's thread (serialised by the store too).
  const std::string name = immutable ? immutable_uri(path) : path;
  const int rc = sqlite3_open_v2(name.c_str(), &raw, flags | SQLITE_OPEN_FULLMUTEX, nullptr);
  SqliteConnection connection;
  connection.db_.reset(raw);
  connection.path_ = path;
  if (rc != SQLITE_OK) {
    const std::string why = raw ? sqlite3_errmsg(raw) : sqlite3_errstr(rc);
    return Error{path + ": cannot open: " + why};
  }
  sqlite3_extended_result_codes(raw, 1);
  sqlite3_busy_timeout(raw, settings.busy_timeout_ms);
  if (settings.read_only) {
    if (auto st = connection.exec("PRAGMA query_only = ON"); !st) return st.error();
  }
  return connection;
}

Status SqliteConnection::exec(std::string_view sql) {
  const std::string text(sql);
  char* message = nullptr;
  const int rc = sqlite3_exec(db_.get(), text.c_str(), nullptr, nullptr, &message);
  if (rc != SQLITE_OK) {
    std::string why = message ? message : sqlite3_errstr(rc);
    sqlite3_free(message);
    return Error{path_ + ": " + why};
  }
  return Ok{};
}

Expected<SqliteStatement> SqliteConnection::prepare(std::string_view sql) {
  sqlite3_stmt* stmt = nullptr;
  const int rc = sqlite3_prepare_v3(db_.get(), sql.data(), static_cast<int>(sql.size()),
                                    SQLITE_PREPARE_PERSISTENT, &stmt, nullptr);
  if (rc != SQLITE_OK) {
    sqlite3_finalize(stmt);
    return Error{error_message()};
  }
  return SqliteStatement(db_.get(), path_, stmt);
}

Expected<std::int64_t> SqliteConnection::query_int(std::string_view sql) {
  auto stmt = prepare(sql);
  if (!stmt) return stmt.error();
  auto row = stmt->step();
  if (!row) return row.error();
  if (!*row) return Error{path_ + ": no result for " + std::string(sql)};
  return stmt->column_int64(0);
}

Expected<std::string> SqliteConnection::query_text(std::string_view sql) {
  auto stmt = prepare(sql);
  if (!stmt) return stmt.error();
  auto row = stmt->step();
  if (!row) return row.error();
  if (!*row) return Error{path_ + ": no result for " + std::string(sql)};
  return stmt->column_text(0);
}

std::string SqliteConnection::error_message(std::string_view what) const {
  std::string message = path_ + ": ";
  if (!what.empty()) message += std::string(what) + ": ";
  return message + sqlite3_errmsg(db_.get());
}

int SqliteConnection::last_error_code() const { return sqlite3_extended_errcode(db_.get()); }
std::int64_t SqliteConnection::last_insert_rowid() const {
  return sqlite3_last_insert_rowid(db_.get());
}
int SqliteConnection::changes() const { return sqlite3_changes(db_.get()); }

void SqliteStatement::bind(int index, std::int64_t value) {
  sqlite3_bind_int64(stmt_.get(), index, value);
}
void SqliteStatement::bind(int index, double value) {
  sqlite3_bind_double(stmt_.get(), index, value);
}
void SqliteStatement::bind(int index, std::string_view text) {
  sqlite3_bind_text(stmt_.get(), index, text.data(), static_cast<int>(text.size()), SQLITE_STATIC);
}
void SqliteStatement::bind_blob(int index, const std::vector<std::uint8_t>& bytes) {
  // A null pointer would bind SQL NULL, not an empty blob.
  if (bytes.empty()) {
    sqlite3_bind_zeroblob(stmt_.get(), index, 0);
  } else {
    sqlite3_bind_blob64(stmt_.get(), index, bytes.data(), bytes.size(), SQLITE_STATIC);
  }
}
void SqliteStatement::bind_null(int index) { sqlite3_bind_null(stmt_.get(), index); }

Expected<bool> SqliteStatement::step() {
  const int rc = sqlite3_step(stmt_.get());
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  Error error{error_message()};
  sqlite3_reset(stmt_.get());
  return error;
}

Status SqliteStatement::run() {
  auto row = step();
  reset();
  if (!row) return row.error();
  return Ok{};
}

void SqliteStatement::reset() {
  sqlite3_reset(stmt_.get());
  sqlite3_clear_bindings(stmt_.get());
}

std::int64_t SqliteStatement::column_int64(int column) const {
  return sqlite3_column_int64(stmt_.get(), column);
}
double SqliteStatement::column_double(int column) const {
  return sqlite3_column_double(stmt_.get(), column);
}
std::string SqliteStatement::column_text(int column) const {
  const auto* text = sqlite3_column_text(stmt_.get(), column);
  const int size = sqlite3_column_bytes(stmt_.get(), column);
  if (!text) return {};
  return std::string(reinterpret_cast<const char*>(text), static_cast<std::size_t>(size));
}
std::vector<std::uint8_t> SqliteStatement::column_blob(int column) const {
  const auto* data = static_cast<const std::uint8_t*>(sqlite3_column_blob(stmt_.get(), column));
  const int size = sqlite3_column_bytes(stmt_.get(), column);
  if (!data || size <= 0) return {};
  return std::vector<std::uint8_t>(data, data + size);
}
bool SqliteStatement::column_is_null(int column) const {
  return sqlite3_column_type(stmt_.get(), column) == SQLITE_NULL;
}

std::string SqliteStatement::error_message() const { return path_ + ": " + sqlite3_errmsg(db_); }

SqliteTransaction::~SqliteTransaction() {
  if (active_) connection_.exec("ROLLBACK");
}

Status SqliteTransaction::begin(Kind kind) {
  auto st = connection_.exec(kind == Kind::Write ? "BEGIN IMMEDIATE" : "BEGIN DEFERRED");
  if (st) active_ = true;
  return st;
}

Status SqliteTransaction::commit() {
  auto st = connection_.exec("COMMIT");
  // A failed COMMIT (SQLITE_BUSY) leaves the transaction open; the
  // destructor rolls it back so the caller can retry from the start.
  if (st) active_ = false;
  return st;
}

}  // namespace nadir

#include "Sqlite.hpp"

#include "knowteam/core/Error.hpp"

namespace knowteam::commonsense::sqlite {

void fail(sqlite3* db, int code, std::string_view what) {
  std::string message = std::string(what) + ": " + (db ? sqlite3_errmsg(db) : sqlite3_errstr(code));
  const char* file = db ? sqlite3_db_filename(db, "main") : nullptr;
  Location where(file ? file : "");
  const int primary = code & 0xFF;
  if (primary == SQLITE_NOTADB || primary == SQLITE_CORRUPT || primary == SQLITE_CONSTRAINT ||
      primary == SQLITE_MISMATCH || primary == SQLITE_ERROR) {
    throw InputError(message, where);
  }
  throw SystemError(message, where);
}

Statement::Statement(sqlite3* db, std::string_view sql) : db_(db) {
  sqlite3_stmt* raw = nullptr;
  const int rc = sqlite3_prepare_v3(db, sql.data(), static_cast<int>(sql.size()),
                                    SQLITE_PREPARE_PERSISTENT, &raw, nullptr);
  if (rc != SQLITE_OK) {
    fail(db, rc, "cannot prepare a query");
  }
  stmt_.reset(raw);
}

Statement& Statement::bind(int index, std::string_view text) {
  const int rc = sqlite3_bind_text(stmt_.get(), index, text.data(), static_cast<int>(text.size()),
                                   SQLITE_TRANSIENT);
  if (rc != SQLITE_OK) {
    fail(db_, rc, "cannot bind a value");
  }
  return *this;
}

Statement& Statement::bindStatic(int index, std::string_view text) {
  const int rc = sqlite3_bind_text(stmt_.get(), index, text.data(), static_cast<int>(text.size()),
                                   SQLITE_STATIC);
  if (rc != SQLITE_OK) {
    fail(db_, rc, "cannot bind a value");
  }
  return *this;
}

Statement& Statement::bind(int index, double value) {
  sqlite3_bind_double(stmt_.get(), index, value);
  return *this;
}

Statement& Statement::bind(int index, std::int64_t value) {
  sqlite3_bind_int64(stmt_.get(), index, value);
  return *this;
}

Statement& Statement::bindNull(int index) {
  sqlite3_bind_null(stmt_.get(), index);
  return *this;
}

bool Statement::step() {
  const int rc = sqlite3_step(stmt_.get());
  if (rc == SQLITE_ROW) {
    return true;
  }
  if (rc == SQLITE_DONE) {
    return false;
  }
  sqlite3_reset(stmt_.get());
  fail(db_, rc, "query failed");
}

void Statement::reset() {
  sqlite3_reset(stmt_.get());
  sqlite3_clear_bindings(stmt_.get());
}

std::string Statement::text(int column) const {
  const auto* p = sqlite3_column_text(stmt_.get(), column);
  if (p == nullptr) {
    return {};
  }
  return std::string(reinterpret_cast<const char*>(p),
                     static_cast<std::size_t>(sqlite3_column_bytes(stmt_.get(), column)));
}

void Statement::text(int column, std::string& out) const {
  const auto* p = sqlite3_column_text(stmt_.get(), column);
  if (p == nullptr) {
    out.clear();
    return;
  }
  out.assign(reinterpret_cast<const char*>(p),
             static_cast<std::size_t>(sqlite3_column_bytes(stmt_.get(), column)));
}

Database::Database(const std::filesystem::path& file, bool readOnly) {
  sqlite3* raw = nullptr;
  const int flags = readOnly ? SQLITE_OPEN_READONLY : (SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  const int rc = sqlite3_open_v2(file.c_str(), &raw, flags | SQLITE_OPEN_NOMUTEX, nullptr);
  db_.reset(raw);
  if (rc != SQLITE_OK) {
    const std::string message =
        std::string("cannot open the store: ") + (raw ? sqlite3_errmsg(raw) : sqlite3_errstr(rc));
    throw SystemError(message, Location(file.string()));
  }
  sqlite3_extended_result_codes(raw, 1);
  // Another connection's lock (a reader's shared lock, a writer's commit) is waited for instead
  // of failing at once.
  sqlite3_busy_timeout(raw, kBusyTimeoutMs);
}

void Database::exec(std::string_view sql) {
  char* error = nullptr;
  const std::string text(sql);
  const int rc = sqlite3_exec(db_.get(), text.c_str(), nullptr, nullptr, &error);
  if (rc != SQLITE_OK) {
    const std::string message = error ? error : sqlite3_errstr(rc);
    sqlite3_free(error);
    fail(db_.get(), rc, message.empty() ? "statement failed" : text.substr(0, 40));
  }
}

}  // namespace knowteam::commonsense::sqlite

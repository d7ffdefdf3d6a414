#pragma once

// Thin RAII over SQLite's C API for the store; errors become knowteam errors naming the file.
#include <sqlite3.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

namespace knowteam::commonsense::sqlite {

class Statement {
 public:
  Statement() = default;
  Statement(sqlite3* db, std::string_view sql);

  Statement& bind(int index, std::string_view text);
  // Without a copy: the text must stay unchanged until the statement is reset.
  Statement& bindStatic(int index, std::string_view text);
  Statement& bind(int index, double value);
  Statement& bind(int index, std::int64_t value);
  Statement& bindNull(int index);
  // True while there is a row; false when done. Throws on errors.
  bool step();
  void reset();
  // Like reset() but keeps the bindings: for statements whose every parameter is bound each use.
  void rewind() { sqlite3_reset(stmt_.get()); }

  std::int64_t integer(int column) const { return sqlite3_column_int64(stmt_.get(), column); }
  double real(int column) const { return sqlite3_column_double(stmt_.get(), column); }
  std::string text(int column) const;
  // The column's text into `out` (reusing its memory); NULL gives "".
  void text(int column, std::string& out) const;
  bool isNull(int column) const { return sqlite3_column_type(stmt_.get(), column) == SQLITE_NULL; }

 private:
  struct Finalize {
    void operator()(sqlite3_stmt* s) const { sqlite3_finalize(s); }
  };
  sqlite3* db_ = nullptr;
  std::unique_ptr<sqlite3_stmt, Finalize> stmt_;
};

// How long a statement waits for another connection's lock before it fails.
constexpr int kBusyTimeoutMs = 10000;

class Database {
 public:
  Database(const std::filesystem::path& file, bool readOnly);
  sqlite3* get() const { return db_.get(); }
  void exec(std::string_view sql);
  std::int64_t changes() const { return sqlite3_changes64(db_.get()); }

 private:
  struct Close {
    void operator()(sqlite3* db) const { sqlite3_close_v2(db); }
  };
  std::unique_ptr<sqlite3, Close> db_;
};

// Throws knowteam::InputError for data problems (not a database, corrupt) and SystemError
// otherwise, with SQLite's message.
[[noreturn]] void fail(sqlite3* db, int code, std::string_view what);

}  // namespace knowteam::commonsense::sqlite

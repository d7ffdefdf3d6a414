#pragma once

// The store's SQLite schema (docs/formats/conceptnet.md): creating it, recognising the versions
// this code reads, and upgrading older ones.
#include <filesystem>

#include "Sqlite.hpp"

namespace knowteam::commonsense::schema {

struct Layout {
  int version = 0;
  // edges.uri is NOT NULL (version 2 stores, also after an upgrade): every URI is stored.
  bool everyUri = false;
  // edges.start_root / end_root and their indexes exist (version 4 and later; version 5 has no
  // per-id indexes edges_start_rel / edges_end_rel).
  bool roots = false;
};

// Creates the schema in an empty file when `writable`, else checks it; throws InputError naming
// `file` for files that are not a store or have a version this code does not read.
Layout open(sqlite::Database& db, const std::filesystem::path& file, bool writable);

// True for a store of the version this code writes.
bool current(Layout layout);

// Makes an older store one of the version this code writes, in the caller's write transaction:
// adds the root columns and indexes to a version 2 or 3 store, drops the per-id indexes of
// version 4.
Layout upgrade(sqlite::Database& db, Layout from);

// The indexes a writer into an empty store drops, and builds again when it settles.
extern const char* const kDropIndexes;
extern const char* const kCreateKey;
// Builds a non-unique key, then deletes the later copies of edges added more than once.
extern const char* const kDeleteLaterCopies;
extern const char* const kCreateSecondary;

}  // namespace knowteam::commonsense::schema

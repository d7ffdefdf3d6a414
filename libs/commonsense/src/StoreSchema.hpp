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
  // edges.start_root / end_root and their indexes exist (version 4).
  bool roots = false;
};

// Creates the schema in an empty file when `writable`, else checks it; throws InputError naming
// `file` for files that are not a store or have a version this code does not read.
Layout open(sqlite::Database& db, const std::filesystem::path& file, bool writable);

// Adds the root columns and indexes of version 4 to a version 2 or 3 store, in the caller's
// write transaction.
Layout upgrade(sqlite::Database& db, Layout from);

// The indexes a writer into an empty store drops, and builds again when it settles.
extern const char* const kDropIndexes;
extern const char* const kCreateKey;
// Builds a non-unique key, then deletes the later copies of edges added more than once.
extern const char* const kDeleteLaterCopies;
extern const char* const kCreateSecondary;

}  // namespace knowteam::commonsense::schema

#include "StoreSchema.hpp"

#include <string>

#include "knowteam/core/Error.hpp"

namespace knowteam::commonsense::schema {

namespace {

constexpr const char* kName = "knowteam-conceptnet";
constexpr int kVersion = 5;

// docs/formats/conceptnet.md describes every table and index.
constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS relations (id INTEGER PRIMARY KEY, uri TEXT NOT NULL UNIQUE);
CREATE TABLE IF NOT EXISTS datasets (id INTEGER PRIMARY KEY, uri TEXT NOT NULL UNIQUE);
CREATE TABLE IF NOT EXISTS concepts (
  id INTEGER PRIMARY KEY,
  uri TEXT NOT NULL,
  term TEXT NOT NULL,
  language TEXT NOT NULL,
  norm TEXT NOT NULL);
CREATE UNIQUE INDEX IF NOT EXISTS concepts_uri ON concepts(uri);
CREATE INDEX IF NOT EXISTS concepts_norm ON concepts(norm);
CREATE TABLE IF NOT EXISTS edges (
  id INTEGER PRIMARY KEY,
  uri TEXT,
  rel_id INTEGER NOT NULL REFERENCES relations(id),
  start_id INTEGER NOT NULL REFERENCES concepts(id),
  end_id INTEGER NOT NULL REFERENCES concepts(id),
  weight REAL NOT NULL,
  dataset_id INTEGER REFERENCES datasets(id),
  license TEXT,
  sources TEXT,
  surface_text TEXT,
  surface_start TEXT,
  surface_end TEXT,
  start_root INTEGER NOT NULL,
  end_root INTEGER NOT NULL);
CREATE UNIQUE INDEX IF NOT EXISTS edges_key ON edges(start_id, rel_id, end_id);
CREATE INDEX IF NOT EXISTS edges_start_root ON edges(start_root, rel_id, weight DESC);
CREATE INDEX IF NOT EXISTS edges_end_root ON edges(end_root, rel_id, weight DESC);
CREATE TABLE IF NOT EXISTS imports (
  id INTEGER PRIMARY KEY,
  source TEXT NOT NULL,
  format TEXT NOT NULL,
  finished_at TEXT NOT NULL,
  lines INTEGER NOT NULL,
  added INTEGER NOT NULL,
  duplicates INTEGER NOT NULL,
  filtered INTEGER NOT NULL,
  malformed INTEGER NOT NULL);
)sql";

// Version 3 to 4: every edge gets the roots of its concepts. A concept's root is the smallest
// concept id of its term (its sense-less URI), so the senses of one term share it.
constexpr const char* kAddRoots = R"sql(
ALTER TABLE edges ADD COLUMN start_root INTEGER NOT NULL DEFAULT 0;
ALTER TABLE edges ADD COLUMN end_root INTEGER NOT NULL DEFAULT 0;
CREATE TEMP TABLE knowteam_roots (id INTEGER PRIMARY KEY, root INTEGER NOT NULL);
INSERT INTO knowteam_roots
  SELECT c.id, (SELECT min(d.id) FROM concepts d WHERE d.term = c.term) FROM concepts c;
UPDATE edges SET start_root = (SELECT root FROM knowteam_roots WHERE id = start_id),
                 end_root = (SELECT root FROM knowteam_roots WHERE id = end_id);
DROP TABLE knowteam_roots;
CREATE INDEX edges_start_root ON edges(start_root, rel_id, weight DESC);
CREATE INDEX edges_end_root ON edges(end_root, rel_id, weight DESC);
)sql";

// Version 4 to 5: the per-id edge indexes go (a query of a concept reads its root's range or
// edges_key), and so does concepts_term (a term's concepts are a range of concepts_uri).
constexpr const char* kDropVersion4Indexes =
    "DROP INDEX IF EXISTS edges_start_rel; DROP INDEX IF EXISTS edges_end_rel; "
    "DROP INDEX IF EXISTS concepts_term";

bool uriNotNull(sqlite::Database& db) {
  sqlite::Statement info(db.get(),
                         "SELECT \"notnull\" FROM pragma_table_info('edges') "
                         "WHERE name = 'uri'");
  return info.step() && info.integer(0) != 0;
}

}  // namespace

const char* const kDropIndexes =
    "DROP INDEX edges_key; DROP INDEX edges_start_root; DROP INDEX edges_end_root; "
    "DROP INDEX concepts_uri; DROP INDEX concepts_norm";
const char* const kCreateKey = "CREATE UNIQUE INDEX edges_key ON edges(start_id, rel_id, end_id)";
const char* const kDeleteLaterCopies =
    "CREATE INDEX edges_key ON edges(start_id, rel_id, end_id); "
    "DELETE FROM edges WHERE EXISTS (SELECT 1 FROM edges d WHERE d.start_id = edges.start_id "
    "AND d.rel_id = edges.rel_id AND d.end_id = edges.end_id AND d.id < edges.id)";
const char* const kCreateSecondary =
    "CREATE INDEX edges_start_root ON edges(start_root, rel_id, weight DESC); "
    "CREATE INDEX edges_end_root ON edges(end_root, rel_id, weight DESC); "
    "CREATE UNIQUE INDEX concepts_uri ON concepts(uri); "
    "CREATE INDEX concepts_norm ON concepts(norm)";

Layout open(sqlite::Database& db, const std::filesystem::path& file, bool writable) {
  sqlite::Statement tables(db.get(), "SELECT count(*) FROM sqlite_master WHERE type = 'table'");
  tables.step();
  const bool empty = tables.integer(0) == 0;
  tables.reset();  // ends its read transaction before the schema is written
  if (empty && writable) {
    db.exec(kSchema);
    db.exec(std::string("INSERT INTO meta VALUES ('schema', '") + kName + "'), ('version', '" +
            std::to_string(kVersion) + "')");
    return Layout{kVersion, false, true};
  }
  std::string name, version;
  try {
    sqlite::Statement meta(db.get(), "SELECT key, value FROM meta");
    while (meta.step()) {
      const auto key = meta.text(0);
      if (key == "schema") {
        name = meta.text(1);
      } else if (key == "version") {
        version = meta.text(1);
      }
    }
  } catch (const Error&) {
    name.clear();
  }
  if (name != kName) {
    throw InputError(
        "not a KnowTeam ConceptNet store (no 'meta' table naming " + std::string(kName) + ")",
        Location(file.string()));
  }
  if (version != "2" && version != "3" && version != "4" && version != "5") {
    throw InputError("store schema version " + version +
                         " is not a supported version (2, 3, 4, 5); import the dumps again into "
                         "a new store",
                     Location(file.string()));
  }
  Layout layout;
  layout.version = std::stoi(version);
  layout.roots = layout.version >= 4;
  layout.everyUri = layout.version == 2 || (layout.roots && uriNotNull(db));
  return layout;
}

bool current(Layout layout) {
  return layout.version == kVersion;
}

Layout upgrade(sqlite::Database& db, Layout from) {
  if (!from.roots) {
    db.exec(kAddRoots);
    from.roots = true;
  }
  if (from.version < kVersion) {
    db.exec(kDropVersion4Indexes);
    db.exec("UPDATE meta SET value = '" + std::to_string(kVersion) + "' WHERE key = 'version'");
    from.version = kVersion;
  }
  return from;
}

}  // namespace knowteam::commonsense::schema

#pragma once

// The state of an open ConceptStore, shared by ConceptStore.cpp (opening, sessions),
// StoreQueries.cpp (reading) and StoreWriting.cpp (writing).
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "ConceptUriMemory.hpp"
#include "LingeringRead.hpp"
#include "Sqlite.hpp"
#include "StoreSchema.hpp"
#include "knowteam/commonsense/ConceptNormaliser.hpp"
#include "knowteam/commonsense/ConceptStore.hpp"
#include "knowteam/core/Error.hpp"

namespace knowteam::commonsense {

namespace store {
// 512 MiB of page cache: an import of the English part of the full dump stays in memory.
inline constexpr const char* kCacheSize = "PRAGMA cache_size = -524288";
inline constexpr const char* kBulkCacheSize = "PRAGMA cache_size = -32768";
// Concept URIs by id kept from earlier queries (a concept's row never changes once committed),
// at most this many: some 16 MiB.
inline constexpr std::size_t kMaxRememberedUris = 1 << 18;
// The concepts a term or sense URI names: those whose URI is `base` (the URI without a trailing
// '/') or begins with `base/`, one range of concepts_uri ('0' follows '/' in byte order). A term
// URI names its senses, a URI with a sense the senses below it. SQL for the parameter ?n bound to
// base.
inline std::string uriRange(int n) {
  const std::string p = "?" + std::to_string(n);
  return "(uri = " + p + " OR (uri > " + p + " || '/' AND uri < " + p + " || '0'))";
}
inline std::string rangeBase(std::string uri) {
  while (uri.ends_with("/")) {
    uri.pop_back();
  }
  return uri;
}
// A term's root: the smallest id of its concepts (?1: the term).
inline const char* rootOfTermSql() {
  static const std::string sql = "SELECT min(id) FROM concepts WHERE " + uriRange(1);
  return sql.c_str();
}
}  // namespace store

struct Concept {
  std::int64_t id = 0;
  std::int64_t root = 0;  // the smallest concept id of the same term
};

struct ConceptStore::Impl {
  Impl(const std::filesystem::path& f, Mode m) : file(f), mode(m), db(f, m == Mode::ReadOnly) {}

  std::filesystem::path file;
  Mode mode;
  sqlite::Database db;
  ConceptNormaliser normaliser;
  std::unordered_map<std::string, sqlite::Statement> statements;  // by SQL text
  // Statements of the import path, keyed by the address of their (static) SQL text, so that the
  // hot path does not hash SQL strings.
  std::unordered_map<const char*, sqlite::Statement> hotStatements;
  bool bulk = false;  // the open writer fills an empty store: secondary indexes come at commit
  bool externalIds = false;  // the bulk writer's importer gives concept ids (addConcept)
  schema::Layout layout;
  // A read-only store keeps the read transaction of a query alone for the next (after db: it
  // ends its transaction before the connection closes).
  std::unique_ptr<LingeringRead> linger;

  // Held by every use of the connection while a LingeringRead's thread may end its transaction.
  std::unique_lock<std::mutex> guard() {
    return linger ? linger->lock() : std::unique_lock<std::mutex>();
  }
  // Ids of rows that are committed or belong to the open writer; cleared on rollback.
  std::unordered_map<std::string, std::int64_t> relationIds, datasetIds;
  std::unordered_map<std::string, Concept> conceptIds;
  std::unordered_map<std::string, std::int64_t> rootByTerm;  // the open writer's
  std::vector<std::int64_t> rootById;  // by concept id, for a bulk writer's addConcept()
  std::unordered_map<std::int64_t, std::string> relationNames, datasetNames;
  // The last relation and dataset looked up: a dump is sorted by relation, so most edges hit.
  std::pair<std::string, std::int64_t> lastRelation{"", 0}, lastDataset{"", 0};
  bool writerOpen = false;
  int sessions = 0;  // open ReadSessions that began the read transaction

  void forgetIds() {
    conceptIds.clear();
    rootByTerm.clear();
    rootById.clear();
    relationIds.clear();
    datasetIds.clear();
    relationNames.clear();
    datasetNames.clear();
    relationByUri.clear();
    uriById.clear();
    rootByTermRead.clear();
    lastRelation = {"", 0};
    lastDataset = {"", 0};
  }

  sqlite::Statement& statement(const std::string& sql) {
    auto it = statements.find(sql);
    if (it == statements.end()) {
      it = statements.emplace(sql, sqlite::Statement(db.get(), sql)).first;
    }
    it->second.reset();
    return it->second;
  }

  // Every parameter of these is bound on each use, so bindings are not cleared.
  sqlite::Statement& hot(const char* sql) {
    auto it = hotStatements.find(sql);
    if (it == hotStatements.end()) {
      it = hotStatements.emplace(sql, sqlite::Statement(db.get(), sql)).first;
    }
    it->second.rewind();
    return it->second;
  }

  void checkSchema() { layout = schema::open(db, file, mode == Mode::ReadWrite); }

  // SQL for "the concept at this side of the edge (prefix "e.start", "end", ...) is one of those
  // that `given` names", binding its values; `byRoot`: also by the terms' roots (version 4+).
  std::string conceptCondition(const std::string& side, const std::string& given, bool normalised,
                               bool byRoot, std::vector<std::string>& binds);

  // The URI of a relation or dataset id; the table is read again when an id is new.
  const std::string& name(std::unordered_map<std::int64_t, std::string>& names, const char* table,
                          std::int64_t id);

  // Reads an edge's URI (NULL: rebuilt from its relation and concepts, which must be set), then
  // its dataset, license, sources and surface texts from consecutive columns.
  void readDetails(sqlite::Statement& row, int uriColumn, int datasetColumn, Edge& e);

  // The id of a relation URI (0: none); the table is read again when a URI is new.
  std::int64_t relationIdOf(const std::string& uri);

  // One range of an index that a page of Rel(c,_) / Rel(_,c) reads: with `root`, the edges of
  // the root `key` in edges_start_root / edges_end_root (all of them, or those of concept `id`);
  // else the edges of concept `key`, by edges_key (start side) or an older store's per-id indexes.
  struct Part {
    std::int64_t key = 0;
    std::int64_t id = 0;
    bool root = false;
  };

  // The parts of the concepts that `given` names at the start (fromStart) or end of an edge, as
  // conceptCondition() matches them; false when no parts read them (a version 4+ store and a
  // URI that is no concept's, such as the prefix /c/en: run()'s general statement does).
  bool partsOf(const std::string& given, bool normalised, bool fromStart, std::vector<Part>& out);

  // Makes the statements of one query one read transaction, unless one is open (a ReadSession
  // or the writer's): each would otherwise take and drop SQLite's lock on its own.
  class OneTransaction {
   public:
    explicit OneTransaction(Impl& impl) : impl_(impl) {
      if (impl.sessions == 0 && !impl.writerOpen) {
        if (impl.linger) {
          impl.linger->begin();
          kept_ = true;
        } else {
          impl.hot("BEGIN").step();
          began_ = true;
        }
      }
    }
    ~OneTransaction() {
      if (kept_) {
        impl_.linger->keep();
      } else if (began_) {
        try {
          impl_.hot("COMMIT").step();
        } catch (const Error&) {
          // Ending a read transaction cannot lose anything; the next BEGIN would say so.
        }
      }
    }
    OneTransaction(const OneTransaction&) = delete;
    OneTransaction& operator=(const OneTransaction&) = delete;

   private:
    Impl& impl_;
    bool began_ = false;
    bool kept_ = false;  // the LingeringRead's transaction
  };

  // Rel(c,_) (fromStart) or Rel(_,c): one page in the order of every query; nullopt when
  // partsOf() leaves it to run()'s general statement.
  std::optional<std::vector<Edge>> runOneSide(const EdgeQuery& q, bool fromStart);

  // The root of a term (0: no concept has it), remembered like concept URIs: a term's root, the
  // smallest id of its concepts, stays once the term has one.
  std::int64_t rootOfTerm(const std::string& term);

  std::unordered_map<std::string, std::int64_t> rootByTermRead;

  // The URI of a concept id into `out`, remembered up to kMaxRememberedUris ids (then the
  // others are read each time: emptying a full memory would stall one query for milliseconds).
  // Ids of rows a writer rolled back are forgotten (forgetIds()).
  void conceptUriOf(std::int64_t id, std::string& out);

  ConceptUriMemory uriById{store::kMaxRememberedUris};

  struct Ranked {
    double weight;
    std::int64_t id;
    std::size_t owner;  // index into parts
  };
  std::unordered_map<std::string, std::int64_t> relationByUri;
  std::vector<Part> parts;
  std::vector<Ranked> ranked;
  std::vector<std::pair<std::int64_t, std::int64_t>> shares;

  std::vector<Edge> run(const EdgeQuery& q);

  std::int64_t idOf(std::unordered_map<std::string, std::int64_t>& cache,
                    std::pair<std::string, std::int64_t>& last, const char* table,
                    const std::string& uri);

  // The id of a concept URI, inserting the concept when it is new, and its root when it is new
  // or was needed before (0 otherwise: a re-import of duplicates never needs it).
  Concept& conceptId(const std::string& uri);

  // Sets the root of a concept found in the store (`uri` is its URI).
  void needRoot(Concept& c, const std::string& uri);

  // The root of concept `id` of `term`: the smallest id of the term, `id` if it is the term's
  // first concept. A bulk writer's map holds every term of the store (concepts_uri is
  // dropped); other writers look up terms they have not seen.
  std::int64_t rootOf(const std::string& term, std::int64_t id);

  bool add(const Edge& e);

  void addConceptWithId(std::int64_t id, std::string_view uri, std::string_view term,
                        std::string_view language, std::string_view norm, std::int64_t root);

  // The concept of an id given to addConcept().
  Concept givenConcept(std::int64_t id) const;

  bool addWithIds(const Edge& e, Concept start, Concept end);

  std::vector<std::pair<std::string, std::uint64_t>> counts(const std::string& sql);
};

}  // namespace knowteam::commonsense

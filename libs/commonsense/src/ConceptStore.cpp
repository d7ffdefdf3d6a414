#include "knowteam/commonsense/ConceptStore.hpp"

#include <algorithm>
#include <unordered_map>

#include "Sqlite.hpp"
#include "knowteam/commonsense/ConceptNormaliser.hpp"
#include "knowteam/commonsense/ConceptUri.hpp"
#include "knowteam/core/Error.hpp"

namespace knowteam::commonsense {

namespace {

constexpr const char* kSchemaName = "knowteam-conceptnet";
constexpr const char* kSchemaVersion = "3";
// 512 MiB of page cache: an import of the English part of the full dump stays in memory.
constexpr const char* kCacheSize = "PRAGMA cache_size = -524288";
constexpr const char* kBulkCacheSize = "PRAGMA cache_size = -32768";
// Version 2 differs only in edges.uri being NOT NULL (this version leaves out URIs that follow
// ConceptNet's rule): such stores are read and written as they are.
constexpr const char* kSchemaVersionWithUris = "2";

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
CREATE INDEX IF NOT EXISTS concepts_term ON concepts(term);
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
  surface_end TEXT);
CREATE UNIQUE INDEX IF NOT EXISTS edges_key ON edges(start_id, rel_id, end_id);
CREATE INDEX IF NOT EXISTS edges_start_rel ON edges(start_id, rel_id, weight DESC);
CREATE INDEX IF NOT EXISTS edges_end_rel ON edges(end_id, rel_id, weight DESC);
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

// A query reads in two steps: the ids of one page of edges from an index alone (the (concept,
// rel, weight) indexes hold the weight and the row id, so a page of 20 stops after 20 index
// entries when one concept id matches), then the full rows and concept URIs of that page only.
// Relations and datasets are a few dozen rows: their URIs come from memory (names()), not joins.
constexpr const char* kSelectPage =
    "SELECT x.uri, x.rel_id, s.uri, t.uri, x.weight, x.dataset_id, x.license, x.sources, "
    "x.surface_text, x.surface_start, x.surface_end FROM (SELECT e.id, e.weight FROM edges e "
    "WHERE ";
constexpr const char* kSelectPageEnd =
    " ORDER BY e.weight DESC, e.id LIMIT ? OFFSET ?) AS p JOIN edges x ON x.id = p.id "
    "JOIN concepts s ON s.id = x.start_id JOIN concepts t ON t.id = x.end_id "
    "ORDER BY p.weight DESC, p.id";

// Rel(c,_) and Rel(_,c), the searches' queries, have statements of their own (prepared once):
// the concept's ids are resolved first (most terms have several senses, most of these no edges
// of the relation), then each id's edges are read in index order, without the temporary B-trees
// that sorting the union of ids needs in one statement.
constexpr const char* kResolveTerm = "SELECT id, uri FROM concepts WHERE term = ?";
constexpr const char* kResolveNorm = "SELECT id, uri FROM concepts WHERE norm = ?";
constexpr const char* kResolveUri =
    "SELECT id, uri FROM concepts WHERE uri = ? OR (uri > ? AND uri < ?)";
// Index only (edges_start_rel / edges_end_rel hold the weight and the row id).
constexpr const char* kRankFromStart =
    "SELECT id, weight FROM edges WHERE start_id = ? AND rel_id = ? ORDER BY weight DESC, id "
    "LIMIT ?";
constexpr const char* kRankFromEnd =
    "SELECT id, weight FROM edges WHERE end_id = ? AND rel_id = ? ORDER BY weight DESC, id "
    "LIMIT ?";
// Full rows with the far concept's id, in the same order; its URI comes from conceptUriOf().
constexpr const char* kRowsFromStart =
    "SELECT id, weight, uri, dataset_id, license, sources, surface_text, surface_start, "
    "surface_end, end_id FROM edges WHERE start_id = ? AND rel_id = ? ORDER BY weight DESC, id "
    "LIMIT ? OFFSET ?";
constexpr const char* kRowsFromEnd =
    "SELECT id, weight, uri, dataset_id, license, sources, surface_text, surface_start, "
    "surface_end, start_id FROM edges WHERE end_id = ? AND rel_id = ? ORDER BY weight DESC, id "
    "LIMIT ? OFFSET ?";
constexpr const char* kConceptUri = "SELECT uri FROM concepts WHERE id = ?";
// Concept URIs by id kept from earlier queries (a concept's row never changes once committed),
// at most this many: some 20 MiB.
constexpr std::size_t kMaxRememberedUris = 1 << 18;

constexpr const char* kFindConcept = "SELECT id FROM concepts WHERE uri = ?";
constexpr const char* kInsertConcept =
    "INSERT INTO concepts(uri, term, language, norm) VALUES (?, ?, ?, ?)";
constexpr const char* kInsertConceptWithId =
    "INSERT INTO concepts(id, uri, term, language, norm) VALUES (?, ?, ?, ?, ?)";
constexpr const char* kInsertEdge =
    "INSERT OR IGNORE INTO edges(uri, rel_id, start_id, end_id, weight, dataset_id, license, "
    "sources, surface_text, surface_start, surface_end) VALUES (?,?,?,?,?,?,?,?,?,?,?)";

// Indexes: dropped while an empty store is filled and built once at the end (settle()), which is
// several times faster than keeping them up to date row by row. While they are dropped the
// writer knows every concept (its id cache holds the whole store), and an edge that occurs twice
// in the input is found when the UNIQUE edge key is built: the later copies are deleted then.
constexpr const char* kDropIndexes =
    "DROP INDEX edges_key; DROP INDEX edges_start_rel; DROP INDEX edges_end_rel; "
    "DROP INDEX concepts_uri; DROP INDEX concepts_term; DROP INDEX concepts_norm";
constexpr const char* kCreateKey =
    "CREATE UNIQUE INDEX edges_key ON edges(start_id, rel_id, end_id)";
constexpr const char* kDeleteLaterCopies =
    "CREATE INDEX edges_key ON edges(start_id, rel_id, end_id); "
    "DELETE FROM edges WHERE EXISTS (SELECT 1 FROM edges d WHERE d.start_id = edges.start_id "
    "AND d.rel_id = edges.rel_id AND d.end_id = edges.end_id AND d.id < edges.id)";
constexpr const char* kCreateSecondary =
    "CREATE INDEX edges_start_rel ON edges(start_id, rel_id, weight DESC); "
    "CREATE INDEX edges_end_rel ON edges(end_id, rel_id, weight DESC); "
    "CREATE UNIQUE INDEX concepts_uri ON concepts(uri); "
    "CREATE INDEX concepts_term ON concepts(term); CREATE INDEX concepts_norm ON concepts(norm)";

std::string optionalText(const sqlite::Statement& s, int column) {
  return s.isNull(column) ? std::string() : s.text(column);
}

// True when `uri` is what ConceptNet's rule makes of the edge: /a/[REL/,START/,END/].
bool derivedUri(std::string_view uri, const Edge& e) {
  auto take = [&uri](std::string_view part) {
    if (!uri.starts_with(part)) {
      return false;
    }
    uri.remove_prefix(part.size());
    return true;
  };
  return take("/a/[") && take(e.rel) && take("/,") && take(e.start) && take("/,") && take(e.end) &&
         take("/]") && uri.empty();
}

void bindOptional(sqlite::Statement& s, int index, const std::string& text) {
  if (text.empty()) {
    s.bindNull(index);
  } else {
    s.bindStatic(index, text);
  }
}

}  // namespace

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
  bool externalIds = false;    // the bulk writer's importer gives concept ids (addConcept)
  bool storeEveryUri = false;  // a version 2 store: edges.uri is NOT NULL
  // Ids of rows that are committed or belong to the open writer; cleared on rollback.
  std::unordered_map<std::string, std::int64_t> conceptIds, relationIds, datasetIds;
  std::unordered_map<std::int64_t, std::string> relationNames, datasetNames;
  // The last relation and dataset looked up: a dump is sorted by relation, so most edges hit.
  std::pair<std::string, std::int64_t> lastRelation{"", 0}, lastDataset{"", 0};
  bool writerOpen = false;
  int sessions = 0;  // open ReadSessions that began the read transaction

  void forgetIds() {
    conceptIds.clear();
    relationIds.clear();
    datasetIds.clear();
    relationNames.clear();
    datasetNames.clear();
    relationByUri.clear();
    uriById.clear();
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

  void checkSchema() {
    sqlite::Statement tables(db.get(), "SELECT count(*) FROM sqlite_master WHERE type = 'table'");
    tables.step();
    const bool empty = tables.integer(0) == 0;
    tables.reset();  // ends its read transaction before the schema is written
    if (empty && mode == Mode::ReadWrite) {
      db.exec(kSchema);
      db.exec(std::string("INSERT INTO meta VALUES ('schema', '") + kSchemaName +
              "'), ('version', '" + kSchemaVersion + "')");
      return;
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
    if (name != kSchemaName) {
      throw InputError("not a KnowTeam ConceptNet store (no 'meta' table naming " +
                           std::string(kSchemaName) + ")",
                       Location(file.string()));
    }
    if (version != kSchemaVersion && version != kSchemaVersionWithUris) {
      throw InputError("store schema version " + version + " is not a supported version (" +
                           kSchemaVersionWithUris + ", " + kSchemaVersion +
                           "); import the dumps again into a new store",
                       Location(file.string()));
    }
    storeEveryUri = version == kSchemaVersionWithUris;
  }

  // SQL for "this column holds one of the concepts that `given` names", binding its values.
  std::string conceptCondition(const std::string& column, const std::string& given, bool normalised,
                               std::vector<std::string>& binds) {
    const std::string uri = conceptUri(given);
    if (normalised) {
      binds.push_back(normaliser.normaliseUri(uri));
      return column + " IN (SELECT id FROM concepts WHERE norm = ?)";
    }
    const auto parsed = ConceptUri::parse(uri);
    if (parsed && parsed->pos.empty() && parsed->sense.empty()) {
      binds.push_back(parsed->term());
      return column + " IN (SELECT id FROM concepts WHERE term = ?)";
    }
    std::string base = uri;
    while (base.ends_with("/")) {
      base.pop_back();
    }
    binds.push_back(base);
    binds.push_back(base + "/");
    binds.push_back(base + "0");  // '0' follows '/': the range holds exactly base/...
    return column + " IN (SELECT id FROM concepts WHERE uri = ? OR (uri > ? AND uri < ?))";
  }

  // The URI of a relation or dataset id; the table is read again when an id is new.
  const std::string& name(std::unordered_map<std::int64_t, std::string>& names, const char* table,
                          std::int64_t id) {
    auto it = names.find(id);
    if (it == names.end()) {
      names.clear();
      auto& all = statement(std::string("SELECT id, uri FROM ") + table);
      while (all.step()) {
        names.emplace(all.integer(0), all.text(1));
      }
      all.reset();
      it = names.find(id);
      if (it == names.end()) {
        throw InputError(
            std::string("the store is damaged: no row ") + std::to_string(id) + " in " + table,
            Location(file.string()));
      }
    }
    return it->second;
  }

  // The id of a relation URI (0: none); the table is read again when a URI is new.
  std::int64_t relationIdOf(const std::string& uri) {
    if (auto it = relationByUri.find(uri); it != relationByUri.end()) {
      return it->second;
    }
    relationByUri.clear();
    auto& all = statement("SELECT id, uri FROM relations");
    while (all.step()) {
      relationByUri.emplace(all.text(1), all.integer(0));
    }
    all.reset();
    const auto it = relationByUri.find(uri);
    return it == relationByUri.end() ? 0 : it->second;
  }

  // The (id, URI) of each concept that `given` names, as conceptCondition() matches them.
  void resolve(const std::string& given, bool normalised,
               std::vector<std::pair<std::int64_t, std::string>>& out) {
    out.clear();
    const std::string uri = conceptUri(given);
    sqlite::Statement* s = nullptr;
    std::string base;
    if (normalised) {
      base = normaliser.normaliseUri(uri);
      s = &hot(kResolveNorm);
      s->bind(1, base);
    } else if (const auto parsed = ConceptUri::parse(uri);
               parsed && parsed->pos.empty() && parsed->sense.empty()) {
      base = parsed->term();
      s = &hot(kResolveTerm);
      s->bind(1, base);
    } else {
      base = uri;
      while (base.ends_with("/")) {
        base.pop_back();
      }
      s = &hot(kResolveUri);
      s->bind(1, base).bind(2, base + "/").bind(3, base + "0");  // '0' follows '/'
    }
    while (s->step()) {
      out.emplace_back(s->integer(0), s->text(1));
    }
    s->rewind();
  }

  // Makes the statements of one query one read transaction, unless one is open (a ReadSession
  // or the writer's): each would otherwise take and drop SQLite's lock on its own.
  class OneTransaction {
   public:
    explicit OneTransaction(Impl& impl) : impl_(impl) {
      if (impl.sessions == 0 && !impl.writerOpen) {
        impl.hot("BEGIN").step();
        began_ = true;
      }
    }
    ~OneTransaction() {
      if (began_) {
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
  };

  // Rel(c,_) (fromStart) or Rel(_,c): one page in the order of every query.
  std::vector<Edge> runOneSide(const EdgeQuery& q, bool fromStart) {
    const OneTransaction transaction(*this);
    std::vector<Edge> edges;
    const std::string relUri = relationUri(q.rel);
    const auto rel = relationIdOf(relUri);
    if (rel == 0) {
      return edges;
    }
    resolve(fromStart ? q.start : q.end, q.normalised, resolved);
    if (resolved.empty()) {
      return edges;
    }
    const bool all = q.limit == EdgeQuery::kNoLimit;
    // Each concept's share of the page: rows [skip, skip + take) of its own ordered edges.
    shares.assign(resolved.size(), {0, all ? -1 : static_cast<std::int64_t>(q.limit)});
    if (resolved.size() == 1) {
      shares[0].first = static_cast<std::int64_t>(q.offset);
    } else {
      ranked.clear();
      auto& rank = hot(fromStart ? kRankFromStart : kRankFromEnd);
      const std::int64_t want = all ? -1 : static_cast<std::int64_t>(q.offset + q.limit);
      for (std::size_t i = 0; i < resolved.size(); ++i) {
        rank.bind(1, resolved[i].first).bind(2, rel).bind(3, want);
        while (rank.step()) {
          ranked.push_back({rank.real(1), rank.integer(0), i});
        }
        rank.rewind();
      }
      std::sort(ranked.begin(), ranked.end(), [](const Ranked& a, const Ranked& b) {
        return a.weight != b.weight ? a.weight > b.weight : a.id < b.id;
      });
      for (auto& share : shares) {
        share = {0, 0};
      }
      const std::size_t stop = all ? ranked.size() : std::min(ranked.size(), q.offset + q.limit);
      for (std::size_t i = 0; i < stop; ++i) {
        auto& share = shares[ranked[i].owner];
        (i < q.offset ? share.first : share.second) += 1;
      }
    }
    edges.reserve(all ? 0 : q.limit);
    auto& rows = hot(fromStart ? kRowsFromStart : kRowsFromEnd);
    std::vector<std::int64_t> ids;  // edge ids, parallel to edges, for the merge
    for (std::size_t i = 0; i < resolved.size(); ++i) {
      if (shares[i].second == 0) {
        continue;
      }
      rows.bind(1, resolved[i].first).bind(2, rel).bind(3, shares[i].second);
      rows.bind(4, shares[i].first);
      while (rows.step()) {
        Edge& e = edges.emplace_back();
        ids.push_back(rows.integer(0));
        e.rel = relUri;
        e.weight = rows.real(1);
        (fromStart ? e.start : e.end) = resolved[i].second;
        conceptUriOf(rows.integer(9), fromStart ? e.end : e.start);
        if (rows.isNull(2)) {
          e.uri = assertionUri(e.rel, e.start, e.end);
        } else {
          rows.text(2, e.uri);
        }
        if (!rows.isNull(3)) {
          e.dataset = name(datasetNames, "datasets", rows.integer(3));
        }
        rows.text(4, e.license);
        rows.text(5, e.sources);
        rows.text(6, e.surfaceText);
        rows.text(7, e.surfaceStart);
        rows.text(8, e.surfaceEnd);
      }
      rows.rewind();
    }
    if (resolved.size() > 1 && edges.size() > 1) {
      std::vector<std::size_t> order(edges.size());
      for (std::size_t i = 0; i < order.size(); ++i) {
        order[i] = i;
      }
      std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return edges[a].weight != edges[b].weight ? edges[a].weight > edges[b].weight
                                                  : ids[a] < ids[b];
      });
      std::vector<Edge> sorted;
      sorted.reserve(edges.size());
      for (const auto i : order) {
        sorted.push_back(std::move(edges[i]));
      }
      edges = std::move(sorted);
    }
    return edges;
  }

  // The URI of a concept id into `out`, remembered up to kMaxRememberedUris ids (then the
  // others are read each time: emptying a full memory would stall one query for milliseconds).
  // Ids of rows a writer rolled back are forgotten (forgetIds()).
  void conceptUriOf(std::int64_t id, std::string& out) {
    if (auto it = uriById.find(id); it != uriById.end()) {
      out = it->second;
      return;
    }
    auto& find = hot(kConceptUri);
    find.bind(1, id);
    if (!find.step()) {
      find.rewind();
      throw InputError("the store is damaged: no concept " + std::to_string(id),
                       Location(file.string()));
    }
    find.text(0, out);
    find.rewind();
    if (uriById.size() < kMaxRememberedUris) {
      uriById.emplace(id, out);
    }
  }

  std::unordered_map<std::int64_t, std::string> uriById;

  struct Ranked {
    double weight;
    std::int64_t id;
    std::size_t owner;  // index into resolved
  };
  std::unordered_map<std::string, std::int64_t> relationByUri;
  std::vector<std::pair<std::int64_t, std::string>> resolved;
  std::vector<Ranked> ranked;
  std::vector<std::pair<std::int64_t, std::int64_t>> shares;

  std::vector<Edge> run(const EdgeQuery& q) {
    if (!q.rel.empty() && q.node.empty() && q.other.empty() && q.start.empty() != q.end.empty() &&
        !bulk) {
      return runOneSide(q, !q.start.empty());
    }
    std::vector<std::string> binds;
    std::vector<std::string> where;
    if (!q.start.empty()) {
      where.push_back(conceptCondition("e.start_id", q.start, q.normalised, binds));
    }
    if (!q.end.empty()) {
      where.push_back(conceptCondition("e.end_id", q.end, q.normalised, binds));
    }
    if (!q.rel.empty()) {
      where.push_back("e.rel_id = (SELECT id FROM relations WHERE uri = ?)");
      binds.push_back(relationUri(q.rel));
    }
    if (!q.node.empty()) {
      // Two indexed halves instead of one OR, so each half uses its (concept, rel) index.
      std::string both = "e.id IN (";
      for (int half = 0; half < 2; ++half) {
        const std::string here = half == 0 ? "start_id" : "end_id";
        const std::string there = half == 0 ? "end_id" : "start_id";
        both += half == 0 ? "SELECT id FROM edges WHERE " : " UNION SELECT id FROM edges WHERE ";
        both += conceptCondition(here, q.node, q.normalised, binds);
        if (!q.other.empty()) {
          both += " AND " + conceptCondition(there, q.other, q.normalised, binds);
        }
        if (!q.rel.empty()) {
          both += " AND rel_id = (SELECT id FROM relations WHERE uri = ?)";
          binds.push_back(relationUri(q.rel));
        }
      }
      where.push_back(both + ")");
    } else if (!q.other.empty()) {
      throw InputError("'other' needs 'node': other names the far end of node's edges");
    }
    std::string sql = kSelectPage;
    if (where.empty()) {
      sql += "1";
    }
    for (std::size_t i = 0; i < where.size(); ++i) {
      sql += (i ? " AND " : "") + where[i];
    }
    sql += kSelectPageEnd;
    auto& s = statement(sql);
    int index = 1;
    for (const auto& b : binds) {
      s.bind(index++, b);
    }
    s.bind(index++,
           q.limit == EdgeQuery::kNoLimit ? std::int64_t{-1} : static_cast<std::int64_t>(q.limit));
    s.bind(index, static_cast<std::int64_t>(q.offset));
    std::vector<Edge> edges;
    if (q.limit != EdgeQuery::kNoLimit) {
      edges.reserve(q.limit);
    }
    while (s.step()) {
      Edge& e = edges.emplace_back();
      e.rel = name(relationNames, "relations", s.integer(1));
      s.text(2, e.start);
      s.text(3, e.end);
      if (s.isNull(0)) {
        e.uri = assertionUri(e.rel, e.start, e.end);
      } else {
        s.text(0, e.uri);
      }
      e.weight = s.real(4);
      if (!s.isNull(5)) {
        e.dataset = name(datasetNames, "datasets", s.integer(5));
      }
      s.text(6, e.license);
      s.text(7, e.sources);
      s.text(8, e.surfaceText);
      s.text(9, e.surfaceStart);
      s.text(10, e.surfaceEnd);
    }
    s.reset();
    return edges;
  }

  std::int64_t idOf(std::unordered_map<std::string, std::int64_t>& cache,
                    std::pair<std::string, std::int64_t>& last, const char* table,
                    const std::string& uri) {
    if (last.second != 0 && last.first == uri) {
      return last.second;
    }
    if (auto it = cache.find(uri); it != cache.end()) {
      last = *it;
      return it->second;
    }
    auto& find = statement(std::string("SELECT id FROM ") + table + " WHERE uri = ?");
    find.bind(1, uri);
    std::int64_t id = 0;
    if (find.step()) {
      id = find.integer(0);
    } else {
      auto& insert = statement(std::string("INSERT INTO ") + table + "(uri) VALUES (?)");
      insert.bind(1, uri);
      insert.step();
      id = sqlite3_last_insert_rowid(db.get());
    }
    find.reset();
    cache.emplace(uri, id);
    last = {uri, id};
    return id;
  }

  std::int64_t conceptId(const std::string& uri) {
    if (auto it = conceptIds.find(uri); it != conceptIds.end()) {
      return it->second;
    }
    std::int64_t id = 0;
    // A bulk writer's cache holds every concept of the store (and concepts_uri is dropped).
    if (!bulk) {
      auto& find = hot(kFindConcept);
      find.bind(1, uri);
      if (find.step()) {
        id = find.integer(0);
      }
      find.rewind();
    }
    if (id == 0) {
      const auto parsed = ConceptUri::parse(uri);
      if (!parsed) {
        throw InputError("not a concept URI: '" + uri + "'");
      }
      const auto term = parsed->term();
      const auto norm = normaliser.normaliseUri(uri);
      auto& insert = hot(kInsertConcept);
      insert.bindStatic(1, uri).bindStatic(2, term).bindStatic(3, parsed->language);
      insert.bindStatic(4, norm);
      insert.step();
      insert.rewind();
      id = sqlite3_last_insert_rowid(db.get());
    }
    conceptIds.emplace(uri, id);
    return id;
  }

  bool add(const Edge& e) {
    if (bulk && externalIds) {
      throw StateError("add() after addConcept() in a writer into an empty store",
                       Location(file.string()));
    }
    return addWithIds(e, conceptId(e.start), conceptId(e.end));
  }

  void addConceptWithId(std::int64_t id, std::string_view uri, std::string_view term,
                        std::string_view language, std::string_view norm) {
    if (!bulk) {
      throw StateError("addConcept() is for writers into an empty store", Location(file.string()));
    }
    externalIds = true;
    auto& insert = hot(kInsertConceptWithId);
    insert.bind(1, id).bindStatic(2, uri).bindStatic(3, term).bindStatic(4, language);
    insert.bindStatic(5, norm);
    insert.step();
    insert.rewind();
  }

  bool addWithIds(const Edge& e, std::int64_t start, std::int64_t end) {
    const auto rel = idOf(relationIds, lastRelation, "relations", e.rel);
    const auto dataset =
        e.dataset.empty() ? 0 : idOf(datasetIds, lastDataset, "datasets", e.dataset);
    auto& insert = hot(kInsertEdge);
    if (!storeEveryUri && derivedUri(e.uri, e)) {
      insert.bindNull(1);  // read back as assertionUri(rel, start, end)
    } else {
      insert.bindStatic(1, e.uri);
    }
    insert.bind(2, rel).bind(3, start).bind(4, end).bind(5, e.weight);
    if (dataset == 0) {
      insert.bindNull(6);
    } else {
      insert.bind(6, dataset);
    }
    bindOptional(insert, 7, e.license);
    bindOptional(insert, 8, e.sources);
    bindOptional(insert, 9, e.surfaceText);
    bindOptional(insert, 10, e.surfaceStart);
    bindOptional(insert, 11, e.surfaceEnd);
    insert.step();
    const bool added = db.changes() == 1;
    insert.rewind();  // the statement refers to e's text until here
    return added;
  }

  std::vector<std::pair<std::string, std::uint64_t>> counts(const std::string& sql) {
    std::vector<std::pair<std::string, std::uint64_t>> out;
    auto& s = statement(sql);
    while (s.step()) {
      out.emplace_back(optionalText(s, 0), static_cast<std::uint64_t>(s.integer(1)));
    }
    return out;
  }
};

ConceptStore::ConceptStore(const std::filesystem::path& file, Mode mode) {
  if (mode == Mode::ReadOnly && !std::filesystem::exists(file)) {
    throw InputError("no ConceptNet store here; create one with 'knowteam cn import'",
                     Location(file.string()));
  }
  impl_ = std::make_unique<Impl>(file, mode);
  impl_->db.exec(kCacheSize);
  impl_->db.exec("PRAGMA temp_store = MEMORY");
  // Reads through a memory map instead of a read() per page: queries on a store that another
  // process just wrote, or that this connection has not touched yet, stay in microseconds.
  impl_->db.exec("PRAGMA mmap_size = 4294967296");
  if (mode == Mode::ReadWrite) {
    impl_->db.exec("PRAGMA journal_mode = DELETE; PRAGMA synchronous = NORMAL");
  }
  impl_->checkSchema();
}

ConceptStore::~ConceptStore() = default;
ConceptStore::ConceptStore(ConceptStore&&) noexcept = default;
ConceptStore& ConceptStore::operator=(ConceptStore&&) noexcept = default;

std::vector<Edge> ConceptStore::query(const EdgeQuery& query) {
  return impl_->run(query);
}

bool ConceptStore::contains(const std::string& rel, const std::string& start,
                            const std::string& end, bool normalised) {
  EdgeQuery q = EdgeQuery::relBetween(rel, start, end);
  q.normalised = normalised;
  q.limit = 1;
  return !impl_->run(q).empty();
}

const std::filesystem::path& ConceptStore::file() const {
  return impl_->file;
}

StoreStats ConceptStore::stats() {
  StoreStats s;
  auto& edges = impl_->statement("SELECT count(*) FROM edges");
  edges.step();
  s.edges = static_cast<std::uint64_t>(edges.integer(0));
  edges.reset();
  auto& concepts = impl_->statement("SELECT count(*) FROM concepts");
  concepts.step();
  s.concepts = static_cast<std::uint64_t>(concepts.integer(0));
  concepts.reset();
  s.relations = impl_->counts(
      "SELECT r.uri, count(*) AS n FROM edges e JOIN relations r ON r.id = e.rel_id "
      "GROUP BY e.rel_id ORDER BY n DESC, r.uri");
  s.datasets = impl_->counts(
      "SELECT d.uri, count(*) AS n FROM edges e LEFT JOIN datasets d ON d.id = e.dataset_id "
      "GROUP BY e.dataset_id ORDER BY n DESC, d.uri");
  s.languages = impl_->counts(
      "SELECT c.language, count(*) AS n FROM edges e JOIN concepts c ON c.id = e.start_id "
      "GROUP BY c.language ORDER BY n DESC, c.language");
  auto& imports = impl_->statement(
      "SELECT source, format, finished_at, lines, added, duplicates, filtered, malformed "
      "FROM imports ORDER BY id");
  while (imports.step()) {
    ImportRecord r;
    r.source = imports.text(0);
    r.format = imports.text(1);
    r.finishedAt = imports.text(2);
    r.lines = static_cast<std::uint64_t>(imports.integer(3));
    r.added = static_cast<std::uint64_t>(imports.integer(4));
    r.duplicates = static_cast<std::uint64_t>(imports.integer(5));
    r.filtered = static_cast<std::uint64_t>(imports.integer(6));
    r.malformed = static_cast<std::uint64_t>(imports.integer(7));
    s.imports.push_back(std::move(r));
  }
  std::error_code ec;
  s.fileBytes = std::filesystem::file_size(impl_->file, ec);
  return s;
}

struct ConceptStore::ReadSession::State {
  Impl* impl = nullptr;  // nullptr: this session began nothing (a writer's transaction was open)
};

ConceptStore::ReadSession ConceptStore::readSession() {
  auto state = std::make_unique<ReadSession::State>();
  if (!impl_->writerOpen) {
    if (impl_->sessions == 0) {
      impl_->db.exec("BEGIN");  // deferred: the shared lock is taken by the first read
    }
    ++impl_->sessions;
    state->impl = impl_.get();
  }
  return ReadSession(std::move(state));
}

ConceptStore::ReadSession::ReadSession(std::unique_ptr<State> state) : state_(std::move(state)) {}
ConceptStore::ReadSession::ReadSession(ReadSession&&) noexcept = default;

ConceptStore::ReadSession::~ReadSession() {
  if (!state_ || state_->impl == nullptr) {
    return;
  }
  auto& impl = *state_->impl;
  if (--impl.sessions > 0) {
    return;
  }
  for (auto& [sql, statement] : impl.statements) {
    statement.reset();  // a statement stopped early would keep the transaction busy
  }
  for (auto& [sql, statement] : impl.hotStatements) {
    statement.reset();
  }
  try {
    impl.db.exec("COMMIT");
  } catch (const Error&) {
    // Ending a read transaction cannot lose anything; SQLite ends it on close as well.
  }
}

struct ConceptStore::Writer::State {
  Impl* impl = nullptr;
  bool done = false;
};

ConceptStore::Writer ConceptStore::writer() {
  if (impl_->mode == Mode::ReadOnly) {
    throw StateError("the store is open read-only", Location(impl_->file.string()));
  }
  if (impl_->writerOpen) {
    throw StateError("another writer is open on this store", Location(impl_->file.string()));
  }
  if (impl_->sessions > 0) {
    throw StateError("a read session is open on this store; end it before writing",
                     Location(impl_->file.string()));
  }
  auto isEmpty = [this] {
    auto& any =
        impl_->statement("SELECT EXISTS (SELECT 1 FROM edges) OR EXISTS (SELECT 1 FROM concepts)");
    any.step();
    const bool empty = any.integer(0) == 0;
    any.reset();
    return empty;
  };
  // Filling an empty store, the commit does not wait for the disk (a power loss right after it
  // may leave a store to import again; a crashed process cannot, the journal rolls it back).
  // SQLite takes this setting outside transactions only: the store is looked at before and again
  // inside the writer's transaction (another process may have filled it in between).
  const bool wasEmpty = isEmpty();
  impl_->db.exec(wasEmpty ? "PRAGMA synchronous = OFF" : "PRAGMA synchronous = NORMAL");
  impl_->db.exec("BEGIN IMMEDIATE");
  impl_->bulk = isEmpty();
  if (wasEmpty && !impl_->bulk) {
    impl_->db.exec("ROLLBACK");
    impl_->db.exec("PRAGMA synchronous = NORMAL");
    impl_->db.exec("BEGIN IMMEDIATE");
    impl_->bulk = isEmpty();  // false: edges or concepts are not deleted by writers
  }
  impl_->writerOpen = true;
  if (impl_->bulk) {
    impl_->hotStatements.clear();  // prepared statements may refer to the dropped indexes
    impl_->statements.clear();
    impl_->db.exec(kDropIndexes);
    impl_->db.exec("PRAGMA threads = 2");  // the index builds of settle() sort on two threads
    // A page cache of 32 MiB instead of the store's 512 MiB while an empty store is filled: new
    // pages go to the file as the cache fills and their buffers are used again, instead of
    // every page of the store being allocated (and page-faulted) once and written at commit.
    // Measured on 500,000 edges: about 15 % less CPU time.
    impl_->db.exec(kBulkCacheSize);
  }
  auto state = std::make_unique<Writer::State>();
  state->impl = impl_.get();
  return Writer(std::move(state));
}

ConceptStore::Writer::Writer(std::unique_ptr<State> state) : state_(std::move(state)) {}
ConceptStore::Writer::Writer(Writer&&) noexcept = default;

ConceptStore::Writer::~Writer() {
  if (!state_ || state_->done) {
    return;
  }
  try {
    state_->impl->db.exec("ROLLBACK");
  } catch (const Error&) {
    // Nothing else can be done in a destructor: SQLite rolls back on close as well.
  }
  state_->impl->forgetIds();
  state_->impl->writerOpen = false;
  state_->impl->bulk = false;
  state_->impl->externalIds = false;
  try {
    state_->impl->db.exec("PRAGMA synchronous = NORMAL; PRAGMA threads = 0");
    state_->impl->db.exec(kCacheSize);
  } catch (const Error&) {
    // The next writer sets them again.
  }
  state_->impl->hotStatements.clear();
  state_->impl->statements.clear();
}

bool ConceptStore::Writer::add(const Edge& edge) {
  return state_->impl->add(edge);
}

bool ConceptStore::Writer::bulk() const {
  return state_->impl->bulk;
}

void ConceptStore::Writer::addConcept(std::int64_t id, std::string_view uri, std::string_view term,
                                      std::string_view language, std::string_view norm) {
  state_->impl->addConceptWithId(id, uri, term, language, norm);
}

void ConceptStore::Writer::addEdge(const Edge& edge, std::int64_t startId, std::int64_t endId) {
  if (!state_->impl->bulk) {
    throw StateError("addEdge() is for writers into an empty store",
                     Location(state_->impl->file.string()));
  }
  state_->impl->addWithIds(edge, startId, endId);
}

void ConceptStore::Writer::record(const ImportRecord& r) {
  auto& s = state_->impl->statement(
      "INSERT INTO imports(source, format, finished_at, lines, added, duplicates, filtered, "
      "malformed) VALUES (?,?,?,?,?,?,?,?)");
  s.bind(1, r.source).bind(2, r.format).bind(3, r.finishedAt);
  s.bind(4, static_cast<std::int64_t>(r.lines)).bind(5, static_cast<std::int64_t>(r.added));
  s.bind(6, static_cast<std::int64_t>(r.duplicates));
  s.bind(7, static_cast<std::int64_t>(r.filtered));
  s.bind(8, static_cast<std::int64_t>(r.malformed));
  s.step();
}

std::uint64_t ConceptStore::Writer::settle() {
  auto& impl = *state_->impl;
  if (!impl.bulk) {
    return 0;
  }
  impl.bulk = false;
  impl.externalIds = false;
  impl.hotStatements.clear();
  impl.statements.clear();
  std::uint64_t copies = 0;
  try {
    impl.db.exec(kCreateKey);
  } catch (const InputError&) {
    // The input held an edge more than once (a failed statement leaves the transaction as it was).
    impl.db.exec(kDeleteLaterCopies);
    copies = static_cast<std::uint64_t>(impl.db.changes());
    impl.db.exec("DROP INDEX edges_key");
    impl.db.exec(kCreateKey);
  }
  impl.db.exec(kCreateSecondary);
  return copies;
}

void ConceptStore::Writer::commit() {
  settle();
  state_->impl->db.exec("COMMIT");
  state_->done = true;
  state_->impl->writerOpen = false;
  state_->impl->db.exec("PRAGMA synchronous = NORMAL; PRAGMA threads = 0");
  state_->impl->db.exec(kCacheSize);
}

}  // namespace knowteam::commonsense

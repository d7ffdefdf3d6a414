#include "knowteam/commonsense/ConceptStore.hpp"

#include <algorithm>
#include <optional>
#include <unordered_map>

#include "LingeringRead.hpp"
#include "Sqlite.hpp"
#include "StoreSchema.hpp"
#include "knowteam/commonsense/ConceptNormaliser.hpp"
#include "knowteam/commonsense/ConceptUri.hpp"
#include "knowteam/core/Error.hpp"

namespace knowteam::commonsense {

namespace {

// 512 MiB of page cache: an import of the English part of the full dump stays in memory.
constexpr const char* kCacheSize = "PRAGMA cache_size = -524288";
constexpr const char* kBulkCacheSize = "PRAGMA cache_size = -32768";
// A read-only store's LingeringRead: kept for 5 ms after the last query, 50 ms at most (its
// thread wakes once per idle period while queries come, so not much more often).
constexpr auto kLingerIdle = std::chrono::milliseconds(5);
constexpr auto kLingerMaxHold = std::chrono::milliseconds(50);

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
// Version 4: the edges of every sense of a term, through edges_start_root / edges_end_root.
constexpr const char* kRootRowsFromStart =
    "SELECT weight, uri, dataset_id, license, sources, surface_text, surface_start, surface_end, "
    "start_id, end_id FROM edges WHERE start_root = ? AND rel_id = ? ORDER BY weight DESC, id "
    "LIMIT ? OFFSET ?";
constexpr const char* kRootRowsFromEnd =
    "SELECT weight, uri, dataset_id, license, sources, surface_text, surface_start, surface_end, "
    "start_id, end_id FROM edges WHERE end_root = ? AND rel_id = ? ORDER BY weight DESC, id "
    "LIMIT ? OFFSET ?";
constexpr const char* kConceptUri = "SELECT uri FROM concepts WHERE id = ?";
// Concept URIs by id kept from earlier queries (a concept's row never changes once committed),
// at most this many: some 20 MiB.
constexpr std::size_t kMaxRememberedUris = 1 << 18;

constexpr const char* kFindConcept = "SELECT id FROM concepts WHERE uri = ?";
// A concept's root: the smallest id of its term (the senses of a term share it).
constexpr const char* kRootOfConcept =
    "SELECT min(c.id) FROM concepts c WHERE c.term = (SELECT term FROM concepts WHERE id = ?)";
constexpr const char* kEdgeExists =
    "SELECT 1 FROM edges WHERE start_id = ? AND rel_id = ? AND end_id = ?";
constexpr const char* kRootOfTerm = "SELECT min(id) FROM concepts WHERE term = ?";
constexpr const char* kInsertConcept =
    "INSERT INTO concepts(uri, term, language, norm) VALUES (?, ?, ?, ?)";
constexpr const char* kInsertConceptWithId =
    "INSERT INTO concepts(id, uri, term, language, norm) VALUES (?, ?, ?, ?, ?)";
constexpr const char* kInsertEdge =
    "INSERT OR IGNORE INTO edges(uri, rel_id, start_id, end_id, weight, dataset_id, license, "
    "sources, surface_text, surface_start, surface_end, start_root, end_root) "
    "VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?)";

// Indexes (schema::kDropIndexes and the others) are dropped while an empty store is filled and
// built once at the end (settle()), which is several times faster than keeping them up to date row
// by row. While they are dropped the writer knows every concept (its id cache holds the whole
// store), and an edge that occurs twice in the input is found when the UNIQUE edge key is built:
// the later copies are deleted then.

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

struct Concept {
  std::int64_t id = 0;
  std::int64_t root = 0;  // the smallest concept id of the same term
};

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

  // Rel(c,_) (fromStart) or Rel(_,c): one page in the order of every query.
  std::vector<Edge> runOneSide(const EdgeQuery& q, bool fromStart) {
    const OneTransaction transaction(*this);
    std::vector<Edge> edges;
    const std::string relUri = relationUri(q.rel);
    const auto rel = relationIdOf(relUri);
    if (rel == 0) {
      return edges;
    }
    const std::string& given = fromStart ? q.start : q.end;
    if (layout.roots && !q.normalised) {
      if (const auto parsed = ConceptUri::parse(conceptUri(given));
          parsed && parsed->pos.empty() && parsed->sense.empty()) {
        return runFromRoot(q, fromStart, rel, relUri, parsed->term());
      }
    }
    resolve(given, q.normalised, resolved);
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

  // Rel(c,_) or Rel(_,c) for a term without a sense: every sense's edges are one range of the
  // root index, in the order of the page, so the page is one statement reading its own rows.
  std::vector<Edge> runFromRoot(const EdgeQuery& q, bool fromStart, std::int64_t rel,
                                const std::string& relUri, const std::string& term) {
    std::vector<Edge> edges;
    const auto rootId = rootOfTerm(term);
    if (rootId == 0) {
      return edges;
    }
    const bool all = q.limit == EdgeQuery::kNoLimit;
    edges.reserve(all ? 0 : q.limit);
    auto& rows = hot(fromStart ? kRootRowsFromStart : kRootRowsFromEnd);
    rows.bind(1, rootId).bind(2, rel).bind(
        3, all ? std::int64_t{-1} : static_cast<std::int64_t>(q.limit));
    rows.bind(4, static_cast<std::int64_t>(q.offset));
    std::int64_t lastNear = 0;  // most pages hold one sense: its URI is the last row's
    while (rows.step()) {
      Edge& e = edges.emplace_back();
      e.rel = relUri;
      e.weight = rows.real(0);
      const auto near = rows.integer(fromStart ? 8 : 9);
      if (near == lastNear) {
        (fromStart ? e.start : e.end) =
            fromStart ? edges[edges.size() - 2].start : edges[edges.size() - 2].end;
      } else {
        conceptUriOf(near, fromStart ? e.start : e.end);
        lastNear = near;
      }
      conceptUriOf(rows.integer(fromStart ? 9 : 8), fromStart ? e.end : e.start);
      if (rows.isNull(1)) {
        e.uri = assertionUri(e.rel, e.start, e.end);
      } else {
        rows.text(1, e.uri);
      }
      if (!rows.isNull(2)) {
        e.dataset = name(datasetNames, "datasets", rows.integer(2));
      }
      rows.text(3, e.license);
      rows.text(4, e.sources);
      rows.text(5, e.surfaceText);
      rows.text(6, e.surfaceStart);
      rows.text(7, e.surfaceEnd);
    }
    rows.rewind();
    return edges;
  }

  // The root of a term (0: no concept has it), remembered like concept URIs: a term's root, the
  // smallest id of its concepts, stays once the term has one.
  std::int64_t rootOfTerm(const std::string& term) {
    if (auto it = rootByTermRead.find(term); it != rootByTermRead.end()) {
      return it->second;
    }
    auto& root = hot(kRootOfTerm);
    root.bind(1, term);
    const bool known = root.step() && !root.isNull(0);
    const auto id = known ? root.integer(0) : 0;
    root.rewind();
    if (known && rootByTermRead.size() < kMaxRememberedUris) {
      rootByTermRead.emplace(term, id);
    }
    return id;
  }

  std::unordered_map<std::string, std::int64_t> rootByTermRead;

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
    std::optional<OneTransaction> kept;  // a read-only store's next query reuses it
    if (linger) {
      kept.emplace(*this);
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

  // The id of a concept URI, inserting the concept when it is new, and its root when it is new
  // or was needed before (0 otherwise: a re-import of duplicates never needs it).
  Concept& conceptId(const std::string& uri) {
    if (auto it = conceptIds.find(uri); it != conceptIds.end()) {
      return it->second;
    }
    Concept c;
    // A bulk writer's cache holds every concept of the store (and concepts_uri is dropped).
    if (!bulk) {
      auto& find = hot(kFindConcept);
      find.bind(1, uri);
      if (find.step()) {
        c.id = find.integer(0);
      }
      find.rewind();
    }
    if (c.id == 0) {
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
      c.id = sqlite3_last_insert_rowid(db.get());
      c.root = rootOf(term, c.id);
    }
    return conceptIds.emplace(uri, c).first->second;
  }

  void needRoot(Concept& c) {
    if (c.root != 0) {
      return;
    }
    auto& find = hot(kRootOfConcept);
    find.bind(1, c.id);
    if (!find.step() || find.isNull(0)) {
      find.rewind();
      throw InputError("the store is damaged: no concept " + std::to_string(c.id),
                       Location(file.string()));
    }
    c.root = find.integer(0);
    find.rewind();
  }

  // The root of a new concept `id` of `term`: the smallest id of the term, `id` if it is the
  // term's first concept. A bulk writer's map holds every term of the store (concepts_term is
  // dropped); other writers look up terms they have not seen.
  std::int64_t rootOf(const std::string& term, std::int64_t id) {
    if (auto it = rootByTerm.find(term); it != rootByTerm.end()) {
      return it->second;
    }
    std::int64_t root = id;
    if (!bulk) {
      auto& find = hot(kRootOfTerm);
      find.bind(1, term);
      if (find.step() && !find.isNull(0)) {
        root = find.integer(0);
      }
      find.rewind();
    }
    rootByTerm.emplace(term, root);
    return root;
  }

  bool add(const Edge& e) {
    if (bulk && externalIds) {
      throw StateError("add() after addConcept() in a writer into an empty store",
                       Location(file.string()));
    }
    auto& start = conceptId(e.start);
    auto& end = conceptId(e.end);
    if (start.root == 0 || end.root == 0) {
      // Both concepts were stored before: the edge may be too, and then needs no roots.
      auto& exists = hot(kEdgeExists);
      exists.bind(1, start.id).bind(2, idOf(relationIds, lastRelation, "relations", e.rel));
      exists.bind(3, end.id);
      const bool stored = exists.step();
      exists.rewind();
      if (stored) {
        return false;
      }
      needRoot(start);
      needRoot(end);
    }
    return addWithIds(e, start, end);
  }

  void addConceptWithId(std::int64_t id, std::string_view uri, std::string_view term,
                        std::string_view language, std::string_view norm, std::int64_t root) {
    if (!bulk) {
      throw StateError("addConcept() is for writers into an empty store", Location(file.string()));
    }
    if (id <= 0 || root <= 0 || root > id) {
      throw StateError("addConcept(): ids are positive and a root is not above its concept's id",
                       Location(file.string()));
    }
    externalIds = true;
    auto& insert = hot(kInsertConceptWithId);
    insert.bind(1, id).bindStatic(2, uri).bindStatic(3, term).bindStatic(4, language);
    insert.bindStatic(5, norm);
    insert.step();
    insert.rewind();
    const auto at = static_cast<std::size_t>(id);
    if (rootById.size() <= at) {
      rootById.resize(std::max(at + 1, rootById.size() * 2), 0);
    }
    rootById[at] = root;
  }

  // The concept of an id given to addConcept().
  Concept givenConcept(std::int64_t id) const {
    const auto at = static_cast<std::size_t>(id);
    if (id <= 0 || at >= rootById.size() || rootById[at] == 0) {
      throw StateError("addEdge(): concept " + std::to_string(id) + " was not added",
                       Location(file.string()));
    }
    return {id, rootById[at]};
  }

  bool addWithIds(const Edge& e, Concept start, Concept end) {
    const auto rel = idOf(relationIds, lastRelation, "relations", e.rel);
    const auto dataset =
        e.dataset.empty() ? 0 : idOf(datasetIds, lastDataset, "datasets", e.dataset);
    auto& insert = hot(kInsertEdge);
    if (!layout.everyUri && derivedUri(e.uri, e)) {
      insert.bindNull(1);  // read back as assertionUri(rel, start, end)
    } else {
      insert.bindStatic(1, e.uri);
    }
    insert.bind(2, rel).bind(3, start.id).bind(4, end.id).bind(5, e.weight);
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
    insert.bind(12, start.root).bind(13, end.root);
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
  if (mode == Mode::ReadOnly) {
    impl_->linger = std::make_unique<LingeringRead>(impl_->db, kLingerIdle, kLingerMaxHold);
  }
}

ConceptStore::~ConceptStore() = default;
ConceptStore::ConceptStore(ConceptStore&&) noexcept = default;
ConceptStore& ConceptStore::operator=(ConceptStore&&) noexcept = default;

std::vector<Edge> ConceptStore::query(const EdgeQuery& query) {
  const auto held = impl_->guard();
  return impl_->run(query);
}

bool ConceptStore::contains(const std::string& rel, const std::string& start,
                            const std::string& end, bool normalised) {
  const auto held = impl_->guard();
  EdgeQuery q = EdgeQuery::relBetween(rel, start, end);
  q.normalised = normalised;
  q.limit = 1;
  return !impl_->run(q).empty();
}

const std::filesystem::path& ConceptStore::file() const {
  return impl_->file;
}

StoreStats ConceptStore::stats() {
  const auto held = impl_->guard();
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
  const auto held = impl_->guard();
  if (impl_->linger && impl_->sessions == 0) {
    impl_->linger->end();  // the session's transaction starts now, as a new one
  }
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
  const auto held = impl.guard();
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
  if (!impl_->layout.roots) {
    // A version 2 or 3 store gets the root columns and indexes before its first write, in a
    // transaction of its own (another process may have upgraded it since it was opened).
    impl_->db.exec("BEGIN IMMEDIATE");
    try {
      auto layout = schema::open(impl_->db, impl_->file, true);
      layout = schema::upgrade(impl_->db, layout);
      impl_->db.exec("COMMIT");
      impl_->layout = layout;
    } catch (const Error&) {
      try {
        impl_->db.exec("ROLLBACK");
      } catch (const Error&) {
        // Nothing else to undo: the upgrade was not committed.
      }
      throw;
    }
  }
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
    impl_->db.exec(schema::kDropIndexes);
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
                                      std::string_view language, std::string_view norm,
                                      std::int64_t root) {
  state_->impl->addConceptWithId(id, uri, term, language, norm, root);
}

void ConceptStore::Writer::addEdge(const Edge& edge, std::int64_t startId, std::int64_t endId) {
  if (!state_->impl->bulk) {
    throw StateError("addEdge() is for writers into an empty store",
                     Location(state_->impl->file.string()));
  }
  const auto& impl = *state_->impl;
  state_->impl->addWithIds(edge, impl.givenConcept(startId), impl.givenConcept(endId));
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
  impl.rootById = {};
  impl.hotStatements.clear();
  impl.statements.clear();
  std::uint64_t copies = 0;
  try {
    impl.db.exec(schema::kCreateKey);
  } catch (const InputError&) {
    // The input held an edge more than once (a failed statement leaves the transaction as it was).
    impl.db.exec(schema::kDeleteLaterCopies);
    copies = static_cast<std::uint64_t>(impl.db.changes());
    impl.db.exec("DROP INDEX edges_key");
    impl.db.exec(schema::kCreateKey);
  }
  impl.db.exec(schema::kCreateSecondary);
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

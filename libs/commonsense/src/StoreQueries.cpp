#include <algorithm>
#include <optional>

#include "ConceptStoreImpl.hpp"
#include "knowteam/commonsense/ConceptUri.hpp"
#include "knowteam/core/Error.hpp"

// Reading: the queries of ConceptStore::Impl.
namespace knowteam::commonsense {

namespace {

// A query reads in two steps: the ids and weights of one page of edges (from edges_key or a root
// index and the rows they lead to), then the full rows and concept URIs of that page only.
// Relations and datasets are a few dozen rows: their URIs come from memory (names()), not joins.
constexpr const char* kSelectPage =
    "SELECT x.uri, x.rel_id, s.uri, t.uri, x.weight, x.dataset_id, x.license, x.sources, "
    "x.surface_text, x.surface_start, x.surface_end FROM (SELECT e.id, e.weight FROM edges e "
    "WHERE ";
constexpr const char* kSelectPageEnd =
    " ORDER BY e.weight DESC, e.id LIMIT ? OFFSET ?) AS p JOIN edges x ON x.id = p.id "
    "JOIN concepts s ON s.id = x.start_id JOIN concepts t ON t.id = x.end_id "
    "ORDER BY p.weight DESC, p.id";

// Rel(c,_) and Rel(_,c), the searches' queries, have statements of their own (prepared once).
// A page is read from one or more *parts* (Part). A version 4+ store reads every edge of a
// term's root (?3 = 0), or of one concept id of it (?3 = the id), in the page's order from
// edges_start_root / edges_end_root; the edges of a sense at the start side by edges_key
// (start_id, rel_id, end_id), sorted (a sense has few edges of a relation). An older store reads
// a concept id's edges from its per-id indexes (edges_start_rel / edges_end_rel). Every
// statement has the same parameters (?1 root or concept id, ?2 relation, ?3 concept id or 0
// (not used by the per-id statements), ?4 limit, ?5 offset) and the same row columns.
constexpr const char* kResolveNorm = "SELECT id FROM concepts WHERE norm = ?";
// The concepts of a URI (?1: its store::rangeBase()).
const char* resolveUriSql() {
  static const std::string sql = "SELECT id FROM concepts WHERE " + store::uriRange(1);
  return sql.c_str();
}
// The roots of the terms of a normal form (all senses of a term share its normal form).
constexpr const char* kRootsOfNorm =
    "SELECT min(id) FROM concepts WHERE norm = ? GROUP BY term ORDER BY 1";
// Index only: the id and weight of a part's first ?4 edges.
constexpr const char* kRankFromStartRoot =
    "SELECT id, weight FROM edges WHERE start_root = ?1 AND rel_id = ?2 AND "
    "(?3 = 0 OR start_id = ?3) ORDER BY weight DESC, id LIMIT ?4";
constexpr const char* kRankFromEndRoot =
    "SELECT id, weight FROM edges WHERE end_root = ?1 AND rel_id = ?2 AND "
    "(?3 = 0 OR end_id = ?3) ORDER BY weight DESC, id LIMIT ?4";
constexpr const char* kRankFromStartId =
    "SELECT id, weight FROM edges WHERE start_id = ?1 AND rel_id = ?2 "
    "ORDER BY weight DESC, id LIMIT ?4";
constexpr const char* kRankFromEndId =
    "SELECT id, weight FROM edges WHERE end_id = ?1 AND rel_id = ?2 "
    "ORDER BY weight DESC, id LIMIT ?4";
// Full rows, in the same order; concept URIs come from conceptUriOf().
#define KNOWTEAM_EDGE_ROW                                                                        \
  "SELECT weight, uri, dataset_id, license, sources, surface_text, surface_start, surface_end, " \
  "start_id, end_id, id FROM edges WHERE "
constexpr const char* kRowsFromStartRoot = KNOWTEAM_EDGE_ROW
    "start_root = ?1 AND rel_id = ?2 AND (?3 = 0 OR start_id = ?3) "
    "ORDER BY weight DESC, id LIMIT ?4 OFFSET ?5";
constexpr const char* kRowsFromEndRoot = KNOWTEAM_EDGE_ROW
    "end_root = ?1 AND rel_id = ?2 AND (?3 = 0 OR end_id = ?3) "
    "ORDER BY weight DESC, id LIMIT ?4 OFFSET ?5";
constexpr const char* kRowsFromStartId =
    KNOWTEAM_EDGE_ROW "start_id = ?1 AND rel_id = ?2 ORDER BY weight DESC, id LIMIT ?4 OFFSET ?5";
constexpr const char* kRowsFromEndId =
    KNOWTEAM_EDGE_ROW "end_id = ?1 AND rel_id = ?2 ORDER BY weight DESC, id LIMIT ?4 OFFSET ?5";
#undef KNOWTEAM_EDGE_ROW
constexpr const char* kConceptUri = "SELECT uri FROM concepts WHERE id = ?";

std::string optionalText(const sqlite::Statement& s, int column) {
  return s.isNull(column) ? std::string() : s.text(column);
}

}  // namespace

// SQL for "the concept at this side of the edge (prefix "e.start", "end", ...) is one of those
// that `given` names", binding its values: by concept id, which edges_key (start_id, rel_id,
// end_id) finds for the start side and for an end whose start is given too. A version 4+ store
// has no index of end ids: `byRoot` adds the roots of the terms (every sense of a term shares
// its root, and its normal form) for edges_end_root.
std::string ConceptStore::Impl::conceptCondition(const std::string& side, const std::string& given,
                                                 bool normalised, bool byRoot,
                                                 std::vector<std::string>& binds) {
  const std::string uri = conceptUri(given);
  const std::string id = side + "_id";
  const std::string root = side + "_root";
  byRoot = byRoot && layout.roots;
  if (normalised) {
    const auto norm = normaliser.normaliseUri(uri);
    std::string out;
    if (byRoot) {
      binds.push_back(norm);
      out = root + " IN (SELECT min(id) FROM concepts WHERE norm = ? GROUP BY term) AND ";
    }
    binds.push_back(norm);
    return out + id + " IN (SELECT id FROM concepts WHERE norm = ?)";
  }
  // Each value is bound to one numbered parameter, ?N for the N-th bind, so that the plain '?'
  // of the other conditions (the next number after the largest so far) stay in step.
  const auto range = [&binds](std::string base) {
    binds.push_back(std::move(base));
    return store::uriRange(static_cast<int>(binds.size()));
  };
  const auto parsed = ConceptUri::parse(uri);
  std::string out;
  if (parsed && byRoot) {
    out = root + " = (SELECT min(id) FROM concepts WHERE " + range(parsed->term()) + ") AND ";
  }
  return out + id + " IN (SELECT id FROM concepts WHERE " + range(store::rangeBase(uri)) + ")";
}

// The URI of a relation or dataset id; the table is read again when an id is new.
const std::string& ConceptStore::Impl::name(std::unordered_map<std::int64_t, std::string>& names,
                                            const char* table, std::int64_t id) {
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
void ConceptStore::Impl::readDetails(sqlite::Statement& row, int uriColumn, int datasetColumn,
                                     Edge& e) {
  if (row.isNull(uriColumn)) {
    e.uri = assertionUri(e.rel, e.start, e.end);
  } else {
    row.text(uriColumn, e.uri);
  }
  if (!row.isNull(datasetColumn)) {
    e.dataset = name(datasetNames, "datasets", row.integer(datasetColumn));
  }
  row.text(datasetColumn + 1, e.license);
  row.text(datasetColumn + 2, e.sources);
  row.text(datasetColumn + 3, e.surfaceText);
  row.text(datasetColumn + 4, e.surfaceStart);
  row.text(datasetColumn + 5, e.surfaceEnd);
}

std::int64_t ConceptStore::Impl::relationIdOf(const std::string& uri) {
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

// The parts of the page of Rel(c,_) / Rel(_,c) for `given` (see kRankFromStartRoot).
bool ConceptStore::Impl::partsOf(const std::string& given, bool normalised, bool fromStart,
                                 std::vector<Part>& out) {
  out.clear();
  const std::string uri = conceptUri(given);
  if (normalised) {
    const auto norm = normaliser.normaliseUri(uri);
    auto& s = hot(layout.roots ? kRootsOfNorm : kResolveNorm);
    s.bind(1, norm);
    while (s.step()) {
      out.push_back({s.integer(0), 0, layout.roots});
    }
    s.rewind();
    return true;
  }
  const auto parsed = ConceptUri::parse(uri);
  if (layout.roots && !parsed) {
    return false;  // no concept's URI (a prefix such as /c/en): the general statement's range
  }
  const bool wholeTerm = parsed && parsed->pos.empty() && parsed->sense.empty();
  // A term, and a sense at the end of edges (no index has end ids), read their term's root range.
  const bool byRoot = layout.roots && (wholeTerm || !fromStart);
  const std::int64_t root = byRoot ? rootOfTerm(parsed->term()) : 0;
  if (byRoot && root == 0) {
    return true;  // no concept has the term
  }
  if (byRoot && wholeTerm) {
    out.push_back({root, 0, true});
    return true;
  }
  auto& s = hot(resolveUriSql());
  s.bind(1, store::rangeBase(uri));
  while (s.step()) {
    out.push_back(byRoot ? Part{root, s.integer(0), true} : Part{s.integer(0), 0, false});
  }
  s.rewind();
  return true;
}

// Rel(c,_) (fromStart) or Rel(_,c): one page in the order of every query. One part (a term's
// root, most queries) is one statement reading the page's rows; several are ranked by their ids
// and weights first, so each reads only its share of the page, and the rows merged.
std::optional<std::vector<Edge>> ConceptStore::Impl::runOneSide(const EdgeQuery& q,
                                                                bool fromStart) {
  const OneTransaction transaction(*this);
  std::vector<Edge> edges;
  const std::string relUri = relationUri(q.rel);
  const auto rel = relationIdOf(relUri);
  if (rel == 0) {
    return edges;
  }
  if (!partsOf(fromStart ? q.start : q.end, q.normalised, fromStart, parts)) {
    return std::nullopt;
  }
  if (parts.empty()) {
    return edges;
  }
  const bool all = q.limit == EdgeQuery::kNoLimit;
  // Each part's share of the page: rows [skip, skip + take) of its own ordered edges.
  shares.assign(parts.size(), {0, all ? -1 : static_cast<std::int64_t>(q.limit)});
  if (parts.size() == 1) {
    shares[0].first = static_cast<std::int64_t>(q.offset);
  } else {
    ranked.clear();
    const std::int64_t want = all ? -1 : static_cast<std::int64_t>(q.offset + q.limit);
    for (std::size_t i = 0; i < parts.size(); ++i) {
      auto& rank = hot(parts[i].root ? (fromStart ? kRankFromStartRoot : kRankFromEndRoot)
                                     : (fromStart ? kRankFromStartId : kRankFromEndId));
      rank.bind(1, parts[i].key).bind(2, rel).bind(3, parts[i].id).bind(4, want);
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
  std::vector<std::int64_t> ids;  // edge ids, parallel to edges, for the merge
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (shares[i].second == 0) {
      continue;
    }
    auto& rows = hot(parts[i].root ? (fromStart ? kRowsFromStartRoot : kRowsFromEndRoot)
                                   : (fromStart ? kRowsFromStartId : kRowsFromEndId));
    rows.bind(1, parts[i].key).bind(2, rel).bind(3, parts[i].id).bind(4, shares[i].second);
    rows.bind(5, shares[i].first);
    while (rows.step()) {
      Edge& e = edges.emplace_back();
      ids.push_back(rows.integer(10));
      e.rel = relUri;
      e.weight = rows.real(0);
      conceptUriOf(rows.integer(8), e.start);
      conceptUriOf(rows.integer(9), e.end);
      readDetails(rows, 1, 2, e);
    }
    rows.rewind();
  }
  if (parts.size() > 1 && edges.size() > 1) {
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

// The root of a term (0: no concept has it), remembered like concept URIs: a term's root, the
// smallest id of its concepts, stays once the term has one.
std::int64_t ConceptStore::Impl::rootOfTerm(const std::string& term) {
  if (auto it = rootByTermRead.find(term); it != rootByTermRead.end()) {
    return it->second;
  }
  auto& root = hot(store::rootOfTermSql());
  root.bind(1, term);
  const bool known = root.step() && !root.isNull(0);
  const auto id = known ? root.integer(0) : 0;
  root.rewind();
  if (known && rootByTermRead.size() < store::kMaxRememberedUris) {
    rootByTermRead.emplace(term, id);
  }
  return id;
}

// The URI of a concept id into `out`, remembered up to kMaxRememberedUris ids (then the
// others are read each time: emptying a full memory would stall one query for milliseconds).
// Ids of rows a writer rolled back are forgotten (forgetIds()).
void ConceptStore::Impl::conceptUriOf(std::int64_t id, std::string& out) {
  if (uriById.find(id, out)) {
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
  uriById.remember(id, out);
}

std::vector<Edge> ConceptStore::Impl::run(const EdgeQuery& q) {
  if (!q.rel.empty() && q.node.empty() && q.other.empty() && q.start.empty() != q.end.empty() &&
      !bulk) {
    if (auto edges = runOneSide(q, !q.start.empty())) {
      return std::move(*edges);
    }
  }
  std::optional<OneTransaction> kept;  // a read-only store's next query reuses it
  if (linger) {
    kept.emplace(*this);
  }
  std::vector<std::string> binds;
  std::vector<std::string> where;
  if (!q.start.empty()) {
    where.push_back(conceptCondition("e.start", q.start, q.normalised, false, binds));
  }
  if (!q.end.empty()) {
    where.push_back(conceptCondition("e.end", q.end, q.normalised, q.start.empty(), binds));
  }
  if (!q.rel.empty()) {
    where.push_back("e.rel_id = (SELECT id FROM relations WHERE uri = ?)");
    binds.push_back(relationUri(q.rel));
  }
  if (!q.node.empty()) {
    // Two indexed halves instead of one OR, so each half uses an index of its side (edges_key,
    // or edges_end_root for an end side alone).
    std::string both = "e.id IN (";
    for (int half = 0; half < 2; ++half) {
      const std::string here = half == 0 ? "start" : "end";
      const std::string there = half == 0 ? "end" : "start";
      both += half == 0 ? "SELECT id FROM edges WHERE " : " UNION SELECT id FROM edges WHERE ";
      both += conceptCondition(here, q.node, q.normalised, half == 1 && q.other.empty(), binds);
      if (!q.other.empty()) {
        both += " AND " + conceptCondition(there, q.other, q.normalised, false, binds);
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
    e.weight = s.real(4);
    readDetails(s, 0, 5, e);
  }
  s.reset();
  return edges;
}

std::vector<std::pair<std::string, std::uint64_t>> ConceptStore::Impl::counts(
    const std::string& sql) {
  std::vector<std::pair<std::string, std::uint64_t>> out;
  auto& s = statement(sql);
  while (s.step()) {
    out.emplace_back(optionalText(s, 0), static_cast<std::uint64_t>(s.integer(1)));
  }
  return out;
}

}  // namespace knowteam::commonsense

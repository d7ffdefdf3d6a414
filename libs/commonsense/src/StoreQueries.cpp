#include <algorithm>
#include <optional>

#include "ConceptStoreImpl.hpp"
#include "knowteam/commonsense/ConceptUri.hpp"
#include "knowteam/core/Error.hpp"

// Reading: the queries of ConceptStore::Impl.
namespace knowteam::commonsense {

namespace {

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

std::string optionalText(const sqlite::Statement& s, int column) {
  return s.isNull(column) ? std::string() : s.text(column);
}

}  // namespace

// SQL for "this column holds one of the concepts that `given` names", binding its values.
std::string ConceptStore::Impl::conceptCondition(const std::string& column,
                                                 const std::string& given, bool normalised,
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

// The (id, URI) of each concept that `given` names, as conceptCondition() matches them.
void ConceptStore::Impl::resolve(const std::string& given, bool normalised,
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

// Rel(c,_) (fromStart) or Rel(_,c): one page in the order of every query.
std::vector<Edge> ConceptStore::Impl::runOneSide(const EdgeQuery& q, bool fromStart) {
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
      readDetails(rows, 2, 3, e);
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
std::vector<Edge> ConceptStore::Impl::runFromRoot(const EdgeQuery& q, bool fromStart,
                                                  std::int64_t rel, const std::string& relUri,
                                                  const std::string& term) {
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
    readDetails(rows, 1, 2, e);
  }
  rows.rewind();
  return edges;
}

// The root of a term (0: no concept has it), remembered like concept URIs: a term's root, the
// smallest id of its concepts, stays once the term has one.
std::int64_t ConceptStore::Impl::rootOfTerm(const std::string& term) {
  if (auto it = rootByTermRead.find(term); it != rootByTermRead.end()) {
    return it->second;
  }
  auto& root = hot(store::kRootOfTerm);
  root.bind(1, term);
  const bool known = root.step() && !root.isNull(0);
  const auto id = known ? root.integer(0) : 0;
  root.rewind();
  if (known && rootByTermRead.size() < kMaxRememberedUris) {
    rootByTermRead.emplace(term, id);
  }
  return id;
}

// The URI of a concept id into `out`, remembered up to kMaxRememberedUris ids (then the
// others are read each time: emptying a full memory would stall one query for milliseconds).
// Ids of rows a writer rolled back are forgotten (forgetIds()).
void ConceptStore::Impl::conceptUriOf(std::int64_t id, std::string& out) {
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

std::vector<Edge> ConceptStore::Impl::run(const EdgeQuery& q) {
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

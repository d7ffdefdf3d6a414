#include "ConceptStoreImpl.hpp"
#include "knowteam/commonsense/ConceptUri.hpp"
#include "knowteam/core/Error.hpp"

// Writing: ConceptStore::Writer and the writing half of ConceptStore::Impl.
namespace knowteam::commonsense {

namespace {

constexpr const char* kFindConcept = "SELECT id FROM concepts WHERE uri = ?";
constexpr const char* kEdgeExists =
    "SELECT 1 FROM edges WHERE start_id = ? AND rel_id = ? AND end_id = ?";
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

std::int64_t ConceptStore::Impl::idOf(std::unordered_map<std::string, std::int64_t>& cache,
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
Concept& ConceptStore::Impl::conceptId(const std::string& uri) {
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

void ConceptStore::Impl::needRoot(Concept& c, const std::string& uri) {
  if (c.root != 0) {
    return;
  }
  const auto parsed = ConceptUri::parse(uri);
  if (!parsed) {
    throw InputError(
        "the store is damaged: concept " + std::to_string(c.id) + " has the URI '" + uri + "'",
        Location(file.string()));
  }
  c.root = rootOf(parsed->term(), c.id);
}

// The root of concept `id` of `term`: the smallest id of the term, `id` if it is the term's
// first concept. A bulk writer's map holds every term of the store (concepts_uri is
// dropped); other writers look up terms they have not seen.
std::int64_t ConceptStore::Impl::rootOf(const std::string& term, std::int64_t id) {
  if (auto it = rootByTerm.find(term); it != rootByTerm.end()) {
    return it->second;
  }
  std::int64_t root = id;
  if (!bulk) {
    auto& find = hot(store::rootOfTermSql());
    find.bind(1, term);
    if (find.step() && !find.isNull(0)) {
      root = find.integer(0);
    }
    find.rewind();
  }
  rootByTerm.emplace(term, root);
  return root;
}

bool ConceptStore::Impl::add(const Edge& e) {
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
    needRoot(start, e.start);
    needRoot(end, e.end);
  }
  return addWithIds(e, start, end);
}

void ConceptStore::Impl::addConceptWithId(std::int64_t id, std::string_view uri,
                                          std::string_view term, std::string_view language,
                                          std::string_view norm, std::int64_t root) {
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
Concept ConceptStore::Impl::givenConcept(std::int64_t id) const {
  const auto at = static_cast<std::size_t>(id);
  if (id <= 0 || at >= rootById.size() || rootById[at] == 0) {
    throw StateError("addEdge(): concept " + std::to_string(id) + " was not added",
                     Location(file.string()));
  }
  return {id, rootById[at]};
}

bool ConceptStore::Impl::addWithIds(const Edge& e, Concept start, Concept end) {
  const auto rel = idOf(relationIds, lastRelation, "relations", e.rel);
  const auto dataset = e.dataset.empty() ? 0 : idOf(datasetIds, lastDataset, "datasets", e.dataset);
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
  if (!schema::current(impl_->layout)) {
    // An older store is upgraded before its first write, in a transaction of its own (another
    // process may have upgraded it since it was opened).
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
    impl_->db.exec(store::kBulkCacheSize);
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
    state_->impl->db.exec(store::kCacheSize);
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
  state_->impl->db.exec(store::kCacheSize);
}

}  // namespace knowteam::commonsense

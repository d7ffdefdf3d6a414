#include "knowteam/commonsense/ConceptStore.hpp"

#include "ConceptStoreImpl.hpp"
#include "knowteam/core/Error.hpp"

namespace knowteam::commonsense {

namespace {

// A read-only store's LingeringRead: kept for 5 ms after the last query, 50 ms at most (its
// thread wakes once per idle period while queries come, so not much more often).
constexpr auto kLingerIdle = std::chrono::milliseconds(5);
constexpr auto kLingerMaxHold = std::chrono::milliseconds(50);

}  // namespace

ConceptStore::ConceptStore(const std::filesystem::path& file, Mode mode) {
  if (mode == Mode::ReadOnly && !std::filesystem::exists(file)) {
    throw InputError("no ConceptNet store here; create one with 'knowteam cn import'",
                     Location(file.string()));
  }
  impl_ = std::make_unique<Impl>(file, mode);
  impl_->db.exec(store::kCacheSize);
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

}  // namespace knowteam::commonsense

#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "knowteam/commonsense/Edge.hpp"
#include "knowteam/commonsense/EdgeQuery.hpp"

namespace knowteam::commonsense {

// One finished import, as the store's `imports` table keeps it.
struct ImportRecord {
  std::string source;      // file path or "wordnet:<dir>"
  std::string format;      // "dump", "triples", "wordnet"
  std::string finishedAt;  // UTC, ISO 8601
  std::uint64_t lines = 0;
  std::uint64_t added = 0;
  std::uint64_t duplicates = 0;
  std::uint64_t filtered = 0;
  std::uint64_t malformed = 0;
};

struct StoreStats {
  std::uint64_t edges = 0;
  std::uint64_t concepts = 0;
  std::vector<std::pair<std::string, std::uint64_t>> relations;  // most edges first
  std::vector<std::pair<std::string, std::uint64_t>> datasets;
  std::vector<std::pair<std::string, std::uint64_t>> languages;  // of start concepts
  std::vector<ImportRecord> imports;
  std::uintmax_t fileBytes = 0;
};

// ConceptNet edges in an SQLite file (schema: docs/formats/conceptnet.md). One store is used by
// one thread at a time; open several stores on the same file for several threads.
class ConceptStore {
 public:
  enum class Mode { ReadOnly, ReadWrite };

  // ReadWrite creates the file and its schema when missing. Throws knowteam::InputError when the
  // file is not a KnowTeam ConceptNet store, SystemError when SQLite cannot open it.
  explicit ConceptStore(const std::filesystem::path& file, Mode mode = Mode::ReadWrite);
  ~ConceptStore();
  ConceptStore(ConceptStore&&) noexcept;
  ConceptStore& operator=(ConceptStore&&) noexcept;

  std::vector<Edge> query(const EdgeQuery& query);
  // True when an edge rel(start, end) exists (same concept matching as EdgeQuery).
  bool contains(const std::string& rel, const std::string& start, const std::string& end,
                bool normalised = false);
  StoreStats stats();
  const std::filesystem::path& file() const;

  // Adds edges inside one transaction: nothing is visible to others, and nothing stays in the
  // file, until commit(). Destroying a writer that was not committed rolls everything back.
  // Queries made while a ReadSession lives read one state of the file in one SQLite read
  // transaction. Without one, every query is a transaction of its own, and starting one costs
  // SQLite six system calls (taking and dropping the shared lock, looking for a hot journal,
  // checking the file size): about 25 us on this project's virtual machines, more than a
  // query's own work. Hold one over a burst of queries (the searches hold one per run), not while
  // idle: while it lives, writers in other processes cannot commit. Sessions nest; a session
  // opened while this store's writer is open adds nothing (the writer's transaction is read).
  class ReadSession {
   public:
    ~ReadSession();
    ReadSession(ReadSession&&) noexcept;
    ReadSession& operator=(ReadSession&&) = delete;

   private:
    friend class ConceptStore;
    struct State;
    explicit ReadSession(std::unique_ptr<State> state);
    std::unique_ptr<State> state_;
  };
  ReadSession readSession();

  class Writer {
   public:
    ~Writer();
    Writer(Writer&&) noexcept;
    Writer& operator=(Writer&&) = delete;
    // False when an edge with this (rel, start, end) is already stored, so re-imports add
    // nothing twice. A writer that fills an empty store finds copies within its own input only in
    // settle(): until then add() returns true for them.
    bool add(const Edge& edge);
    // For importers that fill an empty store (bulk() is true from writer() until settle()) and
    // keep concept ids themselves, off the writing thread: concepts get the ids 1, 2, 3, ... in
    // the order of addConcept(), and edges name their concepts by these ids. Using add() before
    // settle() after addConcept(), or these when bulk() is false, throws StateError.
    bool bulk() const;
    // `root` is the smallest id of a concept of the same term (`id` for a term's first concept).
    void addConcept(std::int64_t id, std::string_view uri, std::string_view term,
                    std::string_view language, std::string_view norm, std::int64_t root);
    void addEdge(const Edge& edge, std::int64_t startId, std::int64_t endId);
    // Builds the indexes a writer into an empty store postponed and deletes the later copies of
    // edges that were added more than once; returns how many it deleted (0 for other writers).
    // commit() settles a writer that was not settled; add() after settle() is allowed.
    std::uint64_t settle();
    void record(const ImportRecord& record);
    void commit();

   private:
    friend class ConceptStore;
    struct State;
    explicit Writer(std::unique_ptr<State> state);
    std::unique_ptr<State> state_;
  };
  Writer writer();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace knowteam::commonsense

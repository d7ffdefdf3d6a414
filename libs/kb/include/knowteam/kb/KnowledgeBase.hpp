#pragma once

#include <clingo.hh>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "knowteam/core/Logger.hpp"
#include "knowteam/kb/Budget.hpp"
#include "knowteam/kb/FilterQuery.hpp"
#include "knowteam/kb/Lesson.hpp"
#include "knowteam/kb/Model.hpp"
#include "knowteam/kb/Query.hpp"
#include "knowteam/kb/Statistics.hpp"

namespace knowteam::kb {

class KnowledgeBaseCore;
class Worker;

struct KnowledgeBaseOptions {
  std::vector<std::string> clingoArgs;  // e.g. {"--configuration=handy"}
  // Append-only journal of every change; replayed when the knowledge base opens. Empty: none.
  std::filesystem::path journal;
  bool syncJournal = true;  // fdatasync after every record, so a power cut loses at most one
  // Once the journal is larger than this and twice its last snapshot, it is replaced by a
  // snapshot of what is live (docs/formats/journal.md). 0: only by compact().
  std::uintmax_t journalCompactionBytes = 1 << 20;
  // Compact automatically once this many sections of removed queries are held by clingo, or
  // earlier once their atoms outnumber the live ones (at least `compactionMinAtoms`): every solve
  // step costs in proportion to all atoms, and a rebuild in proportion to the live ones, so this
  // keeps both bounded. 0: only when compact() is called.
  std::size_t compactionThreshold = 256;
  std::size_t compactionMinAtoms = 1000;
  // How long a caller spins for its result, and the worker for the next call, before blocking:
  // a hand-off then costs no thread wake-up. A wake-up of a thread whose core went idle costs
  // tens of µs on a virtual machine, as much as a small solve, so the spin covers calls of up to
  // 200 µs entirely; a longer call wakes its caller once, which is then a small share of it. The
  // spin yields the core to any other runnable thread; at most this much CPU is spent per call.
  // 0: always block (e.g. more knowledge bases than cores, all busy).
  std::chrono::microseconds handOffSpin{200};
  Logger log;
};

// The latest solve, immutable and shared: filtering it never waits for the worker thread. Its
// models are indexed by signature on first use, so solving stays as fast as plain clingo.
class Snapshot {
 public:
  using ExtensionAtoms = std::map<QueryId, std::vector<std::vector<Clingo::Symbol>>>;

  Snapshot() = default;
  Snapshot(SolveResult result, ExtensionAtoms extensionAtoms)
      : result_(std::move(result)), extensionAtoms_(std::move(extensionAtoms)) {}

  const SolveResult& result() const { return result_; }
  const std::vector<IndexedModel>& models() const;
  FilterAnswer filter(const FilterQuery& query) const { return query.apply(models()); }
  Truth truthValue(Clingo::Symbol literal) const { return kb::truthValue(models(), literal); }
  // An extension query's unwrapped atoms per model; empty if it took no part in this solve.
  std::vector<std::vector<Clingo::Symbol>> extensionAtoms(QueryId id) const;

 private:
  SolveResult result_;
  ExtensionAtoms extensionAtoms_;
  mutable std::once_flag indexed_;
  mutable std::vector<IndexedModel> models_;
};

// A dynamic knowledge base on one clingo Control (thesis ch. 7). The Control lives on the
// knowledge base's own worker thread; every call is handed to it and waited for, so any number of
// threads may call one knowledge base, and several live in one process (one per agent).
//
// Every change is all-or-nothing: input clingo refuses throws knowteam::InputError with clingo's
// message and the line and column in the submitted text, and the knowledge base is exactly as it
// was before the call.
class KnowledgeBase {
 public:
  explicit KnowledgeBase(KnowledgeBaseOptions options);
  explicit KnowledgeBase(std::vector<std::string> clingoArgs = {}, Logger log = {});
  ~KnowledgeBase();
  KnowledgeBase(const KnowledgeBase&) = delete;
  KnowledgeBase& operator=(const KnowledgeBase&) = delete;

  // --- program sections ---------------------------------------------------------------------
  // Adds rules to a section with parameters (`#program section(params...)`). `origin` names the
  // source in errors, e.g. a file name.
  void add(std::string_view section, const std::vector<std::string>& params,
           std::string_view program, std::string_view origin = "<program>");
  // Grounds a section with arguments for its parameters.
  void ground(std::string_view section, const std::vector<Clingo::Symbol>& args = {});
  // True once a grounding step has grounded this section (without parameters).
  bool grounded(std::string_view section) const;
  // Grounds several sections in one step, so rules of each see the atoms of all (thesis §7.1
  // grounds `tasks`, `robots` and `query` together).
  void ground(const std::vector<ProgramPart>& parts);

  // --- externals ----------------------------------------------------------------------------
  // Sets an external's truth value (True, False, or Free: left open to the solver). The atom
  // must be a grounded external; otherwise StateError and nothing changes.
  void assignExternal(Clingo::Symbol atom, Clingo::TruthValue value);
  // Several at once, in one call to the worker thread; all or none (every atom is checked first).
  void assignExternals(const std::vector<std::pair<Clingo::Symbol, Clingo::TruthValue>>& values);
  // Makes the external permanently false and no longer an external.
  void releaseExternal(Clingo::Symbol atom);

  // --- taught knowledge (Lesson.hpp) --------------------------------------------------------
  // Adds a lesson to the live program and keeps it only if the knowledge base stays consistent
  // (an exception may switch off earlier lessons instead); then solves once, so the latest models
  // include it or, refused, are as before. Accepted: one journal record. Refused: nothing changed
  // and no record. Bad text: InputError with clingo's message, nothing changed.
  LessonOutcome teach(const Lesson& lesson);
  // Takes a lesson back for good (one journal record); StateError if it is not in force.
  void forget(Clingo::Symbol guard, const std::string& note = {});
  // The lessons in force, in teaching order (after a restart: as the journal kept them).
  std::vector<TaughtLesson> lessons() const;

  // --- solving ------------------------------------------------------------------------------
  SolveResult solve(const SolveOptions& options);
  SolveResult solve(std::size_t maxModels = 0);
  // An update cycle in one call to the worker thread: assigns the externals as assignExternals()
  // does (all or none: on a bad atom StateError, nothing assigned and nothing solved), then
  // solves. Same result as the two calls, one thread hand-off instead of two.
  SolveResult assignAndSolve(
      const std::vector<std::pair<Clingo::Symbol, Clingo::TruthValue>>& externals,
      const SolveOptions& options);
  SolveResult assignAndSolve(
      const std::vector<std::pair<Clingo::Symbol, Clingo::TruthValue>>& externals,
      std::size_t maxModels = 0);
  // The latest solve (empty before the first).
  std::shared_ptr<const Snapshot> snapshot() const;

  // --- filter queries (on the latest solve) -------------------------------------------------
  FilterAnswer filter(const FilterQuery& query) const;
  Truth truthValue(Clingo::Symbol literal) const;

  // --- extension queries (thesis Algorithm 1) -----------------------------------------------
  // Adds `rules` temporarily in their own section, rewritten on clingo's AST so that the module
  // property holds; `templates` filter its (unwrapped) results, empty: all of them. The query is
  // on after this call and lives until unregistered or its lifetime ends.
  // Over `budget` (its grounding too large or too slow): BudgetExceeded, nothing changed.
  QueryId extend(std::string_view rules, const FilterQuery& templates = {},
                 Lifetime lifetime = Lifetime::untilUnregistered(), QueryCallback callback = {},
                 std::string_view origin = "<query>", const Budget& budget = {});
  // The rewritten program of an extension query, in clingo syntax (Listing 7.9).
  std::string extensionProgram(QueryId id) const;
  // Off: its guard is false and its rules take no part; on again: guard true.
  void setQueryActive(QueryId id, bool active);
  // An extension query's results on the latest solve, unwrapped and filtered by its templates.
  FilterAnswer extensionAnswer(QueryId id) const;

  // --- query registry -----------------------------------------------------------------------
  QueryId registerFilter(FilterQuery query, Lifetime lifetime = Lifetime::untilUnregistered(),
                         QueryCallback callback = {});
  // Adds a subscriber to a registered query (e.g. after a restart replayed the registration).
  void subscribe(QueryId id, QueryCallback callback);
  // Removes a filter or extension query; an extension query's guard is released.
  void unregister(QueryId id);
  std::vector<QueryId> registeredQueries() const;

  // --- configuration, statistics, maintenance ------------------------------------------------
  // Sets a clingo configuration entry, e.g. ("configuration", "handy") or ("solve.parallel_mode",
  // "2"). Unknown keys or values: InputError, nothing changes.
  void configure(std::string_view key, std::string_view value);
  Statistics statistics() const;
  // Counts the calls that may change the models (adding, grounding, externals, lessons, queries,
  // journals); a solve does not. An agent solves again only when it moved.
  std::uint64_t changes() const { return changes_.load(std::memory_order_acquire); }
  // Rebuilds a fresh Control from what is live: removed queries' sections are freed; queries,
  // externals' truth values and models are kept.
  void compact();
  // Writes what is live as a compact journal to `path` (replaces it atomically).
  void saveJournal(const std::filesystem::path& path) const;
  // Replays a journal into this knowledge base, record by record; stops at the first record that
  // fails (InputError naming the file and record line) with the earlier ones applied.
  void loadJournal(const std::filesystem::path& path);
  // What was wrong with the journal when this knowledge base opened (a torn last record, a
  // damaged or missing record: where, and what was kept; the damaged file is kept aside), or
  // nullopt if it was intact.
  std::optional<std::string> journalDamage() const;

 private:
  std::unique_ptr<KnowledgeBaseCore> core_;  // used only on the worker thread
  std::unique_ptr<Worker> worker_;
  std::atomic<std::uint64_t> changes_{0};
  // Counts a change once its call returned (or threw), so that a solve begun after reading
  // changes() sees every change counted in it.
  struct ChangeMark {
    std::atomic<std::uint64_t>& changes;
    ~ChangeMark() { changes.fetch_add(1, std::memory_order_acq_rel); }
  };
  ChangeMark changed() { return ChangeMark{changes_}; }
};

}  // namespace knowteam::kb

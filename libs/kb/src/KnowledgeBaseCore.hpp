#pragma once

#include <clingo.hh>

#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <unordered_map>

#include "GroundBudget.hpp"
#include "Journal.hpp"
#include "LiveProgram.hpp"
#include "Operation.hpp"
#include "knowteam/kb/ClingoText.hpp"
#include "knowteam/kb/ExtensionRewriter.hpp"
#include "knowteam/kb/KnowledgeBase.hpp"

namespace knowteam::kb {

// The knowledge base itself, single-threaded: KnowledgeBase runs every call of it on its worker.
// It keeps the live program as a list of operations, so that a failed change can be undone and
// released sections freed by rebuilding a fresh Control (rebuild()).
class KnowledgeBaseCore {
 public:
  explicit KnowledgeBaseCore(KnowledgeBaseOptions options);
  ~KnowledgeBaseCore();

  void add(const std::string& section, const std::vector<std::string>& params,
           const std::string& text, const std::string& origin);
  void ground(const std::vector<ProgramPart>& parts);
  bool grounded(const std::string& section) const { return live_.everGrounded({section, 0}); }
  void assignExternal(Clingo::Symbol atom, Clingo::TruthValue value);
  void assignExternals(const std::vector<std::pair<Clingo::Symbol, Clingo::TruthValue>>& values);
  void releaseExternal(Clingo::Symbol atom);
  LessonOutcome teach(const Lesson& lesson);
  void forget(Clingo::Symbol guard, const std::string& note);
  std::vector<TaughtLesson> lessons() const { return live_.lessons(); }
  SolveResult solve(const SolveOptions& options);
  QueryId extend(const std::string& rules, const FilterQuery& templates, Lifetime lifetime,
                 QueryCallback callback, const std::string& origin, const Budget& budget);
  std::string extensionProgram(QueryId id) const;
  void setQueryActive(QueryId id, bool active);
  FilterQuery extensionTemplates(QueryId id) const;
  QueryId registerFilter(FilterQuery query, Lifetime lifetime, QueryCallback callback);
  void subscribe(QueryId id, QueryCallback callback);
  void unregister(QueryId id);
  std::vector<QueryId> registeredQueries() const;
  void configure(const std::string& key, const std::string& value);
  Statistics statistics() const;
  void compact();
  void saveJournal(const std::filesystem::path& path) const;
  void loadJournal(const std::filesystem::path& path);
  std::optional<std::string> journalDamage() const { return journalDamage_; }

  // Safe from any thread.
  std::shared_ptr<const Snapshot> snapshot() const;

 private:
  struct RegisteredQuery {
    QueryId id = 0;
    bool extension = false;
    FilterQuery templates;
    std::optional<std::uint64_t> remaining;  // solves left; nullopt: until unregistered
    bool journaled = true;                   // Lifetime::journaled
    bool active = true;
    std::string rules;
    std::string origin;
    std::optional<RewrittenQuery> rewritten;
    std::vector<QueryCallback> callbacks;
    std::vector<Clingo::Symbol> lastMatches;
    std::uint64_t atoms = 0;  // atoms its section brought in
    std::uint64_t slot = 0;   // N of its section query<N> and guard extQuery<N>
  };

  std::unique_ptr<Clingo::Control> makeControl();
  // Replays the live program into a fresh Control, in one grounding step, and swaps it in;
  // indexes it anew unless the caller marks what it grounded (Reindex::No).
  enum class Reindex { Yes, No };
  void rebuild(Reindex reindex = Reindex::Yes);
  // Grounds `parts`, whose operation is the newest in live_: in a step of its own when that gives
  // the models of grounding everything in one step, else by a rebuild. On failure `undo` takes the
  // operation out again, the knowledge base is as before, and InputError says why.
  void groundNewest(const std::vector<ProgramPart>& parts, const std::function<void()>& undo,
                    const Budget& budget = {});
  void groundExtension(Clingo::Control& control, const Operation& op);
  void checkNewSection(const std::string& section) const;
  // Solves for one model (within the time limit): true, false, or nullopt if it ran out of time.
  std::optional<bool> consistent(std::optional<std::chrono::milliseconds> timeLimit = {});
  void setGuard(Clingo::Symbol guard, Clingo::TruthValue value);
  LessonOutcome overrideConflicts(const Lesson& lesson);
  void dropLesson(Clingo::Symbol guard);
  void applyLesson(const Operation& op);
  void addRewritten(Clingo::Control& control, const RewrittenQuery& query);
  // Checks a program on a scratch Control (safety is checked when grounding starts), so that the
  // real one never sees a program it would refuse.
  void check(const std::function<void(Clingo::Control&)>& addTo, const std::string& origin,
             const std::string& section);
  InputError groundError(const std::string& clingoMessage,
                         const std::vector<ProgramPart>& parts) const;
  void record(const Operation& op);
  void compactJournal();
  std::vector<Operation> liveRecords() const;
  void apply(const Operation& op, std::map<QueryId, QueryId>* remap);
  QueryId doExtend(QueryId id, const std::string& rules, const FilterQuery& templates,
                   Lifetime lifetime, bool active, QueryCallback callback,
                   const std::string& origin, const Budget& budget = {});
  void removeQuery(QueryId id);
  RegisteredQuery& query(QueryId id);
  const RegisteredQuery& query(QueryId id) const;
  bool isGuard(Clingo::Symbol atom) const;
  // The solver literal of a grounded external that the user may set; StateError otherwise.
  Clingo::literal_t externalLiteral(Clingo::Symbol atom, const char* use);
  void notify(const Snapshot& snapshot);
  std::vector<Clingo::Symbol> currentMatches(const RegisteredQuery& q, const Snapshot& s) const;

  KnowledgeBaseOptions options_;
  Logger log_;
  MessageLog messages_;
  GroundBudget groundBudget_;  // observes every Control, so it outlives them
  std::chrono::milliseconds lastRebuild_{0};
  std::unique_ptr<Clingo::Control> control_;
  MessageLog scratchLog_;
  std::unique_ptr<Clingo::Control> scratch_;  // see check()
  std::size_t scratchUses_ = 0;

  LiveProgram live_;  // Configure, Add, Ground, Release, Extend, Teach: in order
  // Hashed: ordering clingo symbols costs a call into clingo per comparison.
  std::unordered_map<Clingo::Symbol, Clingo::TruthValue> externals_;
  std::map<QueryId, RegisteredQuery> queries_;
  QueryId nextId_ = 1;
  std::uint64_t releasedSections_ = 0;
  std::uint64_t releasedAtoms_ = 0;  // atoms that removed queries' sections brought in
  // clingo interns every name and symbol for the life of the process, so the N of query<N> is
  // reused: a removed query's N is free again once a rebuild has dropped its section.
  std::set<std::uint64_t> freeSlots_;
  std::vector<std::uint64_t> releasedSlots_;
  std::uint64_t nextSlot_ = 1;
  std::uint64_t compactions_ = 0;
  std::uint64_t solveNumber_ = 0;
  double groundSeconds_ = 0;
  double solveSeconds_ = 0;
  std::uint64_t groundCalls_ = 0;
  std::uint64_t oneStepGroundings_ = 0;  // grounding steps done by a rebuild
  bool lastSolveUnsatisfiable_ = false;

  // What solve() last wrote to clingo's solve configuration; empty after a new Control.
  std::string solveMode_;
  // Solver literals of externals, looked up once: clingo's own lookup costs tens of µs. Cleared
  // whenever grounding may have changed which atoms are externals.
  std::unordered_map<Clingo::Symbol, Clingo::literal_t> externalLiterals_;
  // How many symbols a model is read into at once (grows with the models; see solve()).
  std::size_t modelCapacity_ = 1024;

  std::unique_ptr<Journal> journal_;
  std::uintmax_t snapshotBytes_ = 0;  // the journal's size after its last snapshot
  std::uint64_t journalSnapshots_ = 0;
  bool replaying_ = false;
  std::optional<std::string> journalDamage_;

  mutable std::mutex snapshotMutex_;
  std::shared_ptr<const Snapshot> snapshot_;
};

}  // namespace knowteam::kb

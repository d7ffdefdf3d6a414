#pragma once

#include <clingo.hh>

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace knowteam::kb {

// Identifies a registered filter or extension query; ids are never reused. An extension query
// lives in a program section `query<N>` guarded by the external `extQuery<N>`; N is the smallest
// number no live query uses (the first query gets query1), because clingo keeps every name it
// ever saw for the life of the process (see KnowledgeBase::extensionProgram).
using QueryId = std::uint64_t;

// How long a registered query lives: a number of solves, or until it is unregistered.
struct Lifetime {
  std::optional<std::uint64_t> solves;  // nullopt: until unregistered
  // false: the query lives in this process only and is never journaled, so a restart (after a
  // crash too) does not bring it back. For queries that code registers anew at every start (an
  // agent's ASP conditions, the ASP solver's cache).
  bool journaled = true;

  static Lifetime untilUnregistered() { return {}; }
  static Lifetime forSolves(std::uint64_t n) { return Lifetime{n}; }
  static Lifetime ofThisProcess() { return Lifetime{std::nullopt, false}; }
};

// Sent to a query's subscribers after a solve that changed what it matches. The set a query
// matches is the union of its matches over the models of that solve (see FilterAnswer::inSome).
struct QueryUpdate {
  QueryId id = 0;
  std::uint64_t solveNumber = 0;
  std::vector<Clingo::Symbol> added;    // match now, did not after the previous solve; sorted
  std::vector<Clingo::Symbol> removed;  // matched after the previous solve, do not now; sorted
  std::vector<Clingo::Symbol> current;  // everything it matches now; sorted
  bool expired = false;                 // this was the last solve of its lifetime
};

// Runs on the knowledge base's worker thread; it may call the knowledge base (the call runs at
// once), but should be quick: the next call of every other thread waits for it.
using QueryCallback = std::function<void(const QueryUpdate&)>;

}  // namespace knowteam::kb

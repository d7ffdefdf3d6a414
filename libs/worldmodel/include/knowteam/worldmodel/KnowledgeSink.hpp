#pragma once

#include <clingo.hh>

#include <cstdint>
#include <map>
#include <mutex>
#include <set>
#include <vector>

#include "knowteam/core/Logger.hpp"

namespace knowteam::kb {
class KnowledgeBase;
}

namespace knowteam::worldmodel {

struct KnowledgeStatistics {
  std::uint64_t assignCalls = 0;        // kb.assignExternals calls (one per step with changes)
  std::uint64_t externalsAssigned = 0;  // truth values the knowledge base took
  std::uint64_t externalsRejected = 0;  // assignments refused: the atom is no declared external
  std::uint64_t factsAdded = 0;         // permanent facts (addFact)
  std::uint64_t factsDeclared = 0;      // retractable facts given their guard (setFact)
  std::uint64_t errors = 0;             // other failures of the knowledge base (logged)
};

// What the nodes of one step tell the knowledge base, collected and applied at the end of the
// step: new facts first (one section for the step's permanent facts, one for the guards of its
// new retractable facts), then every external with ONE kb.assignExternals call.
//
// An atom that is not a grounded external makes clingo refuse the whole batch; the sink then
// assigns the step's atoms one by one, logs each refused atom once (not every time it is set
// again) and counts every refusal. Refused atoms are tried on their own afterwards, outside the
// batch, so that one undeclared atom does not cost the others a call each.
class KnowledgeSink {
 public:
  KnowledgeSink(kb::KnowledgeBase& knowledge, Logger log);

  // An external the agent's programs declare (`#external seen(C,Col,X,Y) : ...`).
  void setExternal(Clingo::Symbol atom, bool value);
  // A fact that stays for good, in a section of the world model's own (each atom once).
  void addFact(Clingo::Symbol atom);
  // A fact that holds while `holds` is true: the world model declares it as
  // `#external worldModelFact(A). A :- worldModelFact(A).` (once per atom, in a section of its
  // own) and sets the guard, so the programs need not declare anything.
  void setFact(Clingo::Symbol atom, bool holds);

  // Applies what was collected; never throws (failures are logged and counted).
  void flush();
  bool pending() const;

  KnowledgeStatistics statistics() const;
  // Atoms the knowledge base refused as externals, in symbol order.
  std::vector<Clingo::Symbol> rejectedExternals() const;

  // The guard of a retractable fact: worldModelFact(atom).
  static Clingo::Symbol factGuard(Clingo::Symbol atom);

 private:
  using Assignments = std::vector<std::pair<Clingo::Symbol, Clingo::TruthValue>>;
  void addFactsLocked();
  void declareGuardsLocked();
  void assignLocked();
  void assignOneByOneLocked(const Assignments& values);
  bool assignOneLocked(Clingo::Symbol atom, Clingo::TruthValue value);

  kb::KnowledgeBase& knowledge_;
  Logger log_;
  mutable std::mutex mutex_;
  std::map<Clingo::Symbol, bool> externals_;  // pending, last value wins
  std::vector<Clingo::Symbol> newFacts_;
  std::set<Clingo::Symbol> facts_;         // permanent facts added or pending
  std::vector<Clingo::Symbol> newGuards_;  // retractable facts to declare
  std::set<Clingo::Symbol> declared_;      // retractable facts declared or pending
  std::set<Clingo::Symbol> rejected_;
  KnowledgeStatistics stats_;
};

}  // namespace knowteam::worldmodel

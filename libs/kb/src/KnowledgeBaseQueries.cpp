// The solving and query half of KnowledgeBaseCore: solve, extension queries, the query registry.
#include <algorithm>
#include <chrono>
#include <malloc.h>
#include <unordered_map>

#include "KnowledgeBaseCore.hpp"

namespace knowteam::kb {

namespace {

using Kind = Operation::Kind;
using Clock = std::chrono::steady_clock;

std::vector<Clingo::Symbol> sortedDifference(const std::vector<Clingo::Symbol>& a,
                                             const std::vector<Clingo::Symbol>& b) {
  std::vector<Clingo::Symbol> out;
  std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

// The model's shown symbols. clingo.hh's Model::symbols asks clingo twice, for the number and
// then for the symbols, and clingo computes the shown atoms anew each time (half a millisecond
// for 37,000 atoms): one call into a buffer of ample size halves the cost of reading a model.
// clingo writes the symbols from the start and leaves the rest of the buffer alone, so the
// buffer is filled with a sentinel that program text cannot contain (a name clingo's parser
// refuses; only a script could make it) and the symbols end where the sentinels begin. `capacity`
// learns the models' size; a model that does not fit is read the two-call way.
std::vector<Clingo::Symbol> shownSymbols(const Clingo::Model& model, std::size_t& capacity) {
  static const Clingo::Symbol kUnused = Clingo::Function("<knowteam: not written>", {});
  std::vector<Clingo::Symbol> out(capacity, kUnused);
  if (clingo_model_symbols(model.to_c(), clingo_show_type_shown,
                           reinterpret_cast<clingo_symbol_t*>(out.data()), out.size())) {
    auto end = out.size();
    while (end > 0 && out[end - 1] == kUnused) {
      --end;
    }
    out.resize(end);
  } else {
    out = model.symbols(Clingo::ShowType::Shown);
  }
  capacity = std::max(capacity, out.size() + out.size() / 8 + 256);
  return out;
}

}  // namespace

// ---- solving ---------------------------------------------------------------------------------

SolveResult KnowledgeBaseCore::solve(const SolveOptions& options) {
  const auto start = Clock::now();
  // clingo stops after one model by default; the limit is applied here instead. Writing the
  // configuration makes clasp reconfigure, so it is written only when it changes.
  // Asking clingo for exactly the models wanted lets it stop at once (in optN mode it counts
  // optimal models only).
  const std::string mode =
      std::string(options.optimalOnly ? "optN" : "opt") + "/" + std::to_string(options.models);
  if (solveMode_ != mode) {
    auto configuration = control_->configuration();
    configuration["solve"]["models"] = std::to_string(options.models).c_str();
    configuration["solve"]["opt_mode"] = options.optimalOnly ? "optN" : "opt";
    solveMode_ = mode;
  }

  // Atoms of live extension queries are taken out of the models and handed back unwrapped.
  std::unordered_map<char const*, QueryId> queryNames;
  std::unordered_map<char const*, QueryId> guardNames;
  for (const auto& [id, q] : queries_) {
    if (q.rewritten) {
      queryNames.emplace(Clingo::add_string(q.rewritten->section.c_str()), id);
      guardNames.emplace(q.rewritten->guard.name(), id);
    }
  }
  const auto internal = [&](Clingo::Symbol s) {
    if (s.type() != Clingo::SymbolType::Function) {
      return false;
    }
    const auto arity = s.arguments().size();
    return (arity == 1 && queryNames.contains(s.name())) ||
           (arity == 0 && guardNames.contains(s.name()));
  };

  std::vector<Clingo::SymbolicLiteral> assumptions;
  for (const auto& [atom, positive] : options.assumptions) {
    assumptions.emplace_back(atom, positive);
  }
  SolveResult result;
  Snapshot::ExtensionAtoms extensionAtoms;
  const auto readModel = [&](const Clingo::Model& m) {
    auto costs = m.cost();
    if (options.optimalOnly && !costs.empty() && !m.optimality_proven()) {
      return;  // an intermediate model on the way to the optimum
    }
    Model model;
    model.costs.assign(costs.begin(), costs.end());
    model.optimal = costs.empty() || m.optimality_proven();
    model.number = m.number();
    auto shown = shownSymbols(m, modelCapacity_);
    if (queryNames.empty()) {
      model.symbols = std::move(shown);
    } else {
      for (auto s : shown) {
        if (!internal(s)) {
          model.symbols.push_back(s);
        }
      }
      for (auto& [id, q] : queries_) {
        if (q.rewritten) {
          extensionAtoms[id].emplace_back();
        }
      }
      for (auto s : m.symbols(Clingo::ShowType::Atoms)) {
        if (s.type() == Clingo::SymbolType::Function && s.arguments().size() == 1) {
          const auto it = queryNames.find(s.name());
          if (it != queryNames.end()) {
            extensionAtoms[it->second].back().push_back(s.arguments()[0]);
          }
        }
      }
    }
    result.models.push_back(std::move(model));
  };
  const auto enough = [&] { return options.models != 0 && result.models.size() >= options.models; };
  const Clingo::SymbolicLiteralSpan assumed{assumptions.data(), assumptions.size()};
  messages_.clear();
  try {
    if (options.timeLimit) {
      // Solved on clingo's own thread, so that this one can stop it at the deadline.
      const auto deadline = Clock::now() + *options.timeLimit;
      auto handle = control_->solve(assumed, nullptr, true, true);
      for (;;) {
        handle.resume();  // starts the search, or goes on after the last model
        const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
        if (left <= 0 || !handle.wait(left)) {
          // Not SolveHandle::cancel(): in clingo.hh 5.4.1 it closes the handle, which its
          // destructor then closes again.
          clingo_solve_handle_cancel(handle.to_c());
          result.interrupted = true;
          break;
        }
        const auto& m = handle.model();
        if (!m) {
          break;
        }
        readModel(m);
        if (enough()) {
          break;
        }
      }
      if (result.interrupted) {
        result.satisfiable = !result.models.empty();  // what is known of a cancelled search
        lastSolveUnsatisfiable_ = false;
      } else {
        const auto summary = handle.get();
        result.satisfiable = summary.is_satisfiable();
        result.exhausted = summary.is_exhausted();
        lastSolveUnsatisfiable_ = summary.is_unsatisfiable();
      }
    } else {
      auto handle = control_->solve(assumed);
      for (const auto& m : handle) {
        readModel(m);
        if (enough()) {
          break;
        }
      }
      const auto summary = handle.get();
      result.satisfiable = summary.is_satisfiable();
      lastSolveUnsatisfiable_ = summary.is_unsatisfiable();
      result.exhausted = summary.is_exhausted();
    }
  } catch (const std::exception& e) {
    throw StateError("clingo failed to solve: " + messages_.joined(e.what()));
  }
  result.solveNumber = ++solveNumber_;
  solveSeconds_ += std::chrono::duration<double>(Clock::now() - start).count();

  auto next = std::make_shared<const Snapshot>(result, std::move(extensionAtoms));
  {
    std::lock_guard lock(snapshotMutex_);
    snapshot_ = next;
  }
  notify(*next);
  return result;
}

// ---- extension queries -----------------------------------------------------------------------

QueryId KnowledgeBaseCore::extend(const std::string& rules, const FilterQuery& templates,
                                  Lifetime lifetime, QueryCallback callback,
                                  const std::string& origin, const Budget& budget) {
  return doExtend(nextId_, rules, templates, lifetime, true, std::move(callback), origin, budget);
}

QueryId KnowledgeBaseCore::doExtend(QueryId id, const std::string& rules,
                                    const FilterQuery& templates, Lifetime lifetime, bool active,
                                    QueryCallback callback, const std::string& origin,
                                    const Budget& budget) {
  const bool reused = !freeSlots_.empty();
  const std::uint64_t slot = reused ? *freeSlots_.begin() : nextSlot_;
  auto rewritten = rewriteExtensionQuery(rules, slot, origin);
  if (!replaying_) {
    check([&](Clingo::Control& scratch) { addRewritten(scratch, rewritten); }, origin,
          rewritten.section);
  }

  RegisteredQuery q;
  q.id = id;
  q.extension = true;
  q.templates = templates;
  q.remaining = lifetime.solves;
  q.journaled = lifetime.journaled;
  q.active = active;
  q.rules = rules;
  q.origin = origin;
  q.rewritten = std::move(rewritten);
  q.slot = slot;
  if (callback) {
    q.callbacks.push_back(std::move(callback));
  }
  const auto& added = queries_.emplace(id, std::move(q)).first->second;
  Operation op{.kind = Kind::Extend,
               .text = rules,
               .origin = origin,
               .symbols = templates.templates(),
               .id = id,
               .active = active,
               .lifetime = lifetime.solves};
  live_.push(op);
  if (replaying_) {
    nextId_ = id + 1;
    (reused ? freeSlots_.erase(slot) : ++nextSlot_);
    return id;  // the rebuild after replaying grounds it
  }
  messages_.clear();
  const auto atomsBefore = control_->symbolic_atoms().length();
  groundBudget_.arm(budget, std::chrono::milliseconds(0));
  try {
    groundExtension(*control_, op);
    groundBudget_.disarm();
    control_->assign_external(added.rewritten->guard,
                              active ? Clingo::TruthValue::True : Clingo::TruthValue::False);
  } catch (const std::exception& e) {
    groundBudget_.disarm();
    const auto message = messages_.joined(e.what());
    const auto overBudget = groundBudget_.exceeded();
    live_.popLast();
    queries_.erase(id);
    rebuild();
    if (overBudget) {
      ::malloc_trim(0);  // give what the stopped grounding took back to the system
      throw BudgetExceeded("extension query refused: " + *overBudget, Location::ofElement(origin));
    }
    throw InputError("extension query refused: " + message, Location::ofElement(origin));
  }
  queries_.at(id).atoms = control_->symbolic_atoms().length() - atomsBefore;
  if (reused) {
    freeSlots_.erase(slot);
  } else {
    ++nextSlot_;
  }
  nextId_ = id + 1;
  if (lifetime.journaled) {
    record(op);
  }
  return id;
}

std::string KnowledgeBaseCore::extensionProgram(QueryId id) const {
  const auto& q = query(id);
  if (!q.rewritten) {
    throw StateError("query " + std::to_string(id) + " is a filter query, not an extension query");
  }
  return q.rewritten->text();
}

FilterQuery KnowledgeBaseCore::extensionTemplates(QueryId id) const {
  return query(id).templates;
}

void KnowledgeBaseCore::setQueryActive(QueryId id, bool active) {
  auto& q = query(id);
  if (!q.rewritten) {
    throw StateError("query " + std::to_string(id) +
                     " is a filter query; only extension "
                     "queries are turned on and off");
  }
  if (!replaying_) {
    control_->assign_external(q.rewritten->guard,
                              active ? Clingo::TruthValue::True : Clingo::TruthValue::False);
  }
  q.active = active;
  if (q.journaled) {
    record(Operation{.kind = Kind::SetActive, .id = id, .active = active});
  }
}

// ---- registry --------------------------------------------------------------------------------

KnowledgeBaseCore::RegisteredQuery& KnowledgeBaseCore::query(QueryId id) {
  const auto it = queries_.find(id);
  if (it == queries_.end()) {
    throw StateError("no registered query " + std::to_string(id));
  }
  return it->second;
}

const KnowledgeBaseCore::RegisteredQuery& KnowledgeBaseCore::query(QueryId id) const {
  const auto it = queries_.find(id);
  if (it == queries_.end()) {
    throw StateError("no registered query " + std::to_string(id));
  }
  return it->second;
}

QueryId KnowledgeBaseCore::registerFilter(FilterQuery filter, Lifetime lifetime,
                                          QueryCallback callback) {
  if (filter.templates().empty()) {
    throw InputError("a filter query needs at least one template literal");
  }
  const QueryId id = nextId_++;
  RegisteredQuery q;
  q.id = id;
  q.templates = std::move(filter);
  q.remaining = lifetime.solves;
  q.journaled = lifetime.journaled;
  if (callback) {
    q.callbacks.push_back(std::move(callback));
  }
  if (lifetime.journaled) {
    record(Operation{.kind = Kind::RegisterFilter,
                     .symbols = q.templates.templates(),
                     .id = id,
                     .lifetime = lifetime.solves});
  }
  queries_.emplace(id, std::move(q));
  return id;
}

void KnowledgeBaseCore::subscribe(QueryId id, QueryCallback callback) {
  if (!callback) {
    throw InputError("subscribe needs a callback");
  }
  auto& q = query(id);
  // A new subscriber learns everything the query matches on the next solve.
  if (q.callbacks.empty()) {
    q.lastMatches.clear();
  }
  q.callbacks.push_back(std::move(callback));
}

void KnowledgeBaseCore::removeQuery(QueryId id) {
  auto& q = query(id);
  const bool journaled = q.journaled;
  if (q.rewritten) {
    if (!replaying_) {
      control_->release_external(q.rewritten->guard);
    }
    live_.removeQuery(id);
    ++releasedSections_;
    releasedAtoms_ += q.atoms;
    releasedSlots_.push_back(q.slot);
  }
  queries_.erase(id);
  if (journaled) {
    record(Operation{.kind = Kind::Unregister, .id = id});
  }
  if (replaying_) {
    return;
  }
  const auto atoms = control_->symbolic_atoms().length();
  const bool garbageOutgrewLive =
      releasedAtoms_ >= options_.compactionMinAtoms &&
      releasedAtoms_ >= atoms - std::min<std::uint64_t>(atoms, releasedAtoms_);
  if (options_.compactionThreshold != 0 &&
      (releasedSections_ >= options_.compactionThreshold || garbageOutgrewLive)) {
    compact();
  }
}

void KnowledgeBaseCore::unregister(QueryId id) {
  removeQuery(id);
}

std::vector<QueryId> KnowledgeBaseCore::registeredQueries() const {
  std::vector<QueryId> out;
  for (const auto& [id, q] : queries_) {
    out.push_back(id);
  }
  return out;
}

std::vector<Clingo::Symbol> KnowledgeBaseCore::currentMatches(const RegisteredQuery& q,
                                                              const Snapshot& s) const {
  if (!q.rewritten) {
    return s.filter(q.templates).inSome;
  }
  std::vector<Clingo::Symbol> out;
  for (const auto& atoms : s.extensionAtoms(q.id)) {
    if (q.templates.templates().empty()) {
      out.insert(out.end(), atoms.begin(), atoms.end());
    } else {
      const auto matches = q.templates.apply(IndexedModel(atoms));
      out.insert(out.end(), matches.begin(), matches.end());
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

void KnowledgeBaseCore::notify(const Snapshot& snapshot) {
  std::vector<QueryId> ids = registeredQueries();
  for (const auto id : ids) {
    auto it = queries_.find(id);
    if (it == queries_.end()) {
      continue;  // a callback unregistered it
    }
    auto& q = it->second;
    bool expired = false;
    if (q.remaining) {
      *q.remaining = *q.remaining > 0 ? *q.remaining - 1 : 0;
      expired = *q.remaining == 0;
      if (!expired && q.journaled) {
        record(Operation{.kind = Kind::Lifetime, .id = id, .lifetime = q.remaining});
      }
    }
    if (!q.callbacks.empty()) {
      QueryUpdate update;
      update.id = id;
      update.solveNumber = snapshot.result().solveNumber;
      update.current = currentMatches(q, snapshot);
      update.added = sortedDifference(update.current, q.lastMatches);
      update.removed = sortedDifference(q.lastMatches, update.current);
      update.expired = expired;
      q.lastMatches = update.current;
      if (!update.added.empty() || !update.removed.empty() || expired) {
        const auto callbacks = q.callbacks;  // a callback may change the registry
        for (const auto& callback : callbacks) {
          try {
            callback(update);
          } catch (const std::exception& e) {
            log_.error("subscriber of query {} failed: {}", id, e.what());
          }
        }
      }
    }
    if (expired && queries_.contains(id)) {
      removeQuery(id);
    }
  }
}

// ---- statistics ------------------------------------------------------------------------------

Statistics KnowledgeBaseCore::statistics() const {
  Statistics s;
  s.groundSeconds = groundSeconds_;
  s.solveSeconds = solveSeconds_;
  s.groundCalls = groundCalls_;
  s.oneStepGroundings = oneStepGroundings_;
  s.journalSnapshots = journalSnapshots_;
  s.solveCalls = solveNumber_;
  s.atoms = control_->symbolic_atoms().length();
  try {
    const auto stats = control_->statistics();
    s.rules = static_cast<std::uint64_t>(stats["problem"]["lp"]["rules"].value());
  } catch (const std::exception&) {
    s.rules = 0;  // clingo has statistics only after the first solve
  }
  s.externals = 0;
  for (auto it = control_->symbolic_atoms().begin(); it != control_->symbolic_atoms().end(); ++it) {
    if (it->is_external()) {
      ++s.externals;
    }
  }
  std::set<std::pair<std::string, std::size_t>> live;
  for (const auto& op : live_.operations()) {
    if (op.kind == Kind::Add || op.kind == Kind::Teach) {
      live.emplace(op.section, op.params.size());
    }
  }
  s.sections = live.size();
  s.releasedSections = releasedSections_;
  s.compactions = compactions_;
  for (const auto& [id, q] : queries_) {
    ++(q.rewritten ? s.extensionQueries : s.filterQueries);
  }
  s.sections += s.extensionQueries;
  return s;
}

}  // namespace knowteam::kb

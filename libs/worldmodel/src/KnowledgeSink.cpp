#include "knowteam/worldmodel/KnowledgeSink.hpp"

#include <cstdio>

#include "knowteam/core/Error.hpp"
#include "knowteam/kb/KnowledgeBase.hpp"

namespace knowteam::worldmodel {

namespace {

Clingo::TruthValue truth(bool value) {
  return value ? Clingo::TruthValue::True : Clingo::TruthValue::False;
}

// FNV-1a 64: a section name that depends only on what the section holds, so the same facts
// replayed from a journal after a restart are recognised as grounded already.
std::string sectionName(const char* prefix, const std::string& text) {
  std::uint64_t hash = 14695981039346656037ull;
  for (const unsigned char c : text) {
    hash = (hash ^ c) * 1099511628211ull;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return std::string(prefix) + hex;
}

}  // namespace

KnowledgeSink::KnowledgeSink(kb::KnowledgeBase& knowledge, Logger log)
    : knowledge_(knowledge), log_(std::move(log)) {}

Clingo::Symbol KnowledgeSink::factGuard(Clingo::Symbol atom) {
  return Clingo::Function("worldModelFact", {atom});
}

void KnowledgeSink::setExternal(Clingo::Symbol atom, bool value) {
  std::lock_guard lock(mutex_);
  externals_[atom] = value;
}

void KnowledgeSink::addFact(Clingo::Symbol atom) {
  std::lock_guard lock(mutex_);
  if (facts_.insert(atom).second) {
    newFacts_.push_back(atom);
  }
}

void KnowledgeSink::setFact(Clingo::Symbol atom, bool holds) {
  std::lock_guard lock(mutex_);
  if (declared_.insert(atom).second) {
    newGuards_.push_back(atom);
  }
  externals_[factGuard(atom)] = holds;
}

bool KnowledgeSink::pending() const {
  std::lock_guard lock(mutex_);
  return !externals_.empty() || !newFacts_.empty() || !newGuards_.empty();
}

void KnowledgeSink::flush() {
  std::lock_guard lock(mutex_);
  addFactsLocked();
  declareGuardsLocked();
  assignLocked();
}

void KnowledgeSink::addFactsLocked() {
  if (newFacts_.empty()) {
    return;
  }
  std::string text;
  for (const auto& atom : newFacts_) {
    text += atom.to_string() + ".\n";
  }
  const auto section = sectionName("worldModelFacts_", text);
  try {
    if (!knowledge_.grounded(section)) {
      knowledge_.add(section, {}, text, "<world model facts>");
      knowledge_.ground(section);
    }
    stats_.factsAdded += newFacts_.size();
  } catch (const std::exception& e) {
    ++stats_.errors;
    for (const auto& atom : newFacts_) {
      facts_.erase(atom);  // tried again when a node adds it again
    }
    log_.error("world model: the knowledge base refused facts: {}", e.what());
  }
  newFacts_.clear();
}

void KnowledgeSink::declareGuardsLocked() {
  if (newGuards_.empty()) {
    return;
  }
  std::string text;
  for (const auto& atom : newGuards_) {
    const auto guard = factGuard(atom).to_string();
    text += "#external " + guard + ". " + atom.to_string() + " :- " + guard + ".\n";
  }
  const auto section = sectionName("worldModelGuards_", text);
  try {
    if (!knowledge_.grounded(section)) {
      knowledge_.add(section, {}, text, "<world model facts>");
      knowledge_.ground(section);
    }
    stats_.factsDeclared += newGuards_.size();
  } catch (const std::exception& e) {
    ++stats_.errors;
    for (const auto& atom : newGuards_) {
      declared_.erase(atom);
      externals_.erase(factGuard(atom));
    }
    log_.error("world model: the knowledge base refused retractable facts: {}", e.what());
  }
  newGuards_.clear();
}

void KnowledgeSink::assignLocked() {
  Assignments batch;
  Assignments alone;  // refused before: tried on their own so the batch is not refused again
  for (const auto& [atom, value] : externals_) {
    (rejected_.count(atom) ? alone : batch).emplace_back(atom, truth(value));
  }
  externals_.clear();
  if (!batch.empty()) {
    try {
      ++stats_.assignCalls;
      knowledge_.assignExternals(batch);
      stats_.externalsAssigned += batch.size();
    } catch (const StateError&) {
      assignOneByOneLocked(batch);  // find out which atoms the knowledge base refuses
    } catch (const std::exception& e) {
      ++stats_.errors;
      log_.error("world model: assigning {} externals failed: {}", batch.size(), e.what());
    }
  }
  assignOneByOneLocked(alone);
}

void KnowledgeSink::assignOneByOneLocked(const Assignments& values) {
  for (const auto& [atom, value] : values) {
    if (assignOneLocked(atom, value)) {
      ++stats_.externalsAssigned;
    }
  }
}

bool KnowledgeSink::assignOneLocked(Clingo::Symbol atom, Clingo::TruthValue value) {
  try {
    knowledge_.assignExternal(atom, value);
    if (rejected_.erase(atom)) {
      log_.info("world model: '{}' is an external now and takes its value", atom.to_string());
    }
    return true;
  } catch (const StateError& e) {
    ++stats_.externalsRejected;
    if (rejected_.insert(atom).second) {  // once per atom, not every time a node sets it
      log_.error(
          "world model: cannot set '{}': {}; declare it in the agent's programs "
          "(#external ...) or map it as a fact",
          atom.to_string(), e.message());
    }
  } catch (const std::exception& e) {
    ++stats_.errors;
    log_.error("world model: assigning '{}' failed: {}", atom.to_string(), e.what());
  }
  return false;
}

KnowledgeStatistics KnowledgeSink::statistics() const {
  std::lock_guard lock(mutex_);
  return stats_;
}

std::vector<Clingo::Symbol> KnowledgeSink::rejectedExternals() const {
  std::lock_guard lock(mutex_);
  return {rejected_.begin(), rejected_.end()};
}

}  // namespace knowteam::worldmodel

#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "knowteam/kb/KnowledgeBase.hpp"

namespace knowteam::solvers::asp {

// What an extension query's subscription saw: its matches after each solve that changed them.
class QueryMatches {
 public:
  void record(const kb::QueryUpdate& update);
  // The matches right after solve `number`: the last change at or before it.
  std::vector<Clingo::Symbol> at(std::uint64_t number) const;
  // Forgets every change before the last one (they can no longer be asked for).
  void prune();

 private:
  mutable std::mutex mutex_;
  std::map<std::uint64_t, std::vector<Clingo::Symbol>> bySolve_;
};

// The extension queries of an AspSolver. A query's rules are grounded when it is registered, so
// registering costs far more than solving; a behaviour asks the same composed problem at every
// run. The cache keeps up to `capacity` queries registered but off between uses (guard false:
// they take no part in any model), and turns one on for a use; knowledge grounded later reaches a
// cached query too (the knowledge base grounds anew what it reaches, libs/kb LiveProgram).
// Capacity 0: every use registers a query and unregisters it afterwards. Not thread-safe: the
// solver serialises its uses.
class QueryCache {
 public:
  QueryCache(kb::KnowledgeBase& kb, std::size_t capacity) : kb_(kb), capacity_(capacity) {}
  ~QueryCache();
  QueryCache(const QueryCache&) = delete;
  QueryCache& operator=(const QueryCache&) = delete;

  struct Lease {
    kb::QueryId id = 0;
    std::shared_ptr<QueryMatches> matches;
  };
  // The query for `rules`, on. Throws what KnowledgeBase::extend throws (nothing changed then).
  Lease activate(const std::string& rules, const kb::FilterQuery& templates);
  // Off again (or unregistered without a cache). Never throws.
  void deactivate(const Lease& lease) noexcept;

  std::size_t size() const { return entries_.size(); }
  kb::KnowledgeBase& knowledgeBase() { return kb_; }

 private:
  struct Entry {
    Lease lease;
    std::uint64_t lastUse = 0;
  };
  Lease extend(const std::string& rules, const kb::FilterQuery& templates);
  void unregister(kb::QueryId id) noexcept;

  kb::KnowledgeBase& kb_;
  std::size_t capacity_;
  std::map<std::string, Entry> entries_;
  std::uint64_t uses_ = 0;
};

}  // namespace knowteam::solvers::asp

#include "QueryCache.hpp"

#include <iterator>

#include "knowteam/core/Error.hpp"

namespace knowteam::solvers::asp {

void QueryMatches::record(const kb::QueryUpdate& update) {
  std::lock_guard lock(mutex_);
  bySolve_[update.solveNumber] = update.current;
}

std::vector<Clingo::Symbol> QueryMatches::at(std::uint64_t number) const {
  std::lock_guard lock(mutex_);
  const auto it = bySolve_.upper_bound(number);
  if (it == bySolve_.begin()) {
    return {};
  }
  return std::prev(it)->second;
}

void QueryMatches::prune() {
  std::lock_guard lock(mutex_);
  if (bySolve_.size() > 1) {
    bySolve_.erase(bySolve_.begin(), std::prev(bySolve_.end()));
  }
}

QueryCache::~QueryCache() {
  for (const auto& [rules, entry] : entries_) {
    unregister(entry.lease.id);
  }
}

QueryCache::Lease QueryCache::extend(const std::string& rules, const kb::FilterQuery& templates) {
  Lease lease;
  lease.matches = std::make_shared<QueryMatches>();
  lease.id = kb_.extend(
      rules, templates, kb::Lifetime::ofThisProcess(),  // never journaled: made anew per process
      [matches = lease.matches](const kb::QueryUpdate& update) { matches->record(update); },
      "ASP query");
  return lease;
}

void QueryCache::unregister(kb::QueryId id) noexcept {
  try {
    kb_.unregister(id);
  } catch (const std::exception&) {
    // already gone; nothing left to release
  }
}

QueryCache::Lease QueryCache::activate(const std::string& rules, const kb::FilterQuery& templates) {
  if (capacity_ == 0) {
    return extend(rules, templates);
  }
  if (const auto it = entries_.find(rules); it != entries_.end()) {
    try {
      kb_.setQueryActive(it->second.lease.id, true);
      it->second.lastUse = ++uses_;
      it->second.lease.matches->prune();
      return it->second.lease;
    } catch (const StateError&) {
      // the knowledge base no longer has it: registered anew below
    }
    unregister(it->second.lease.id);
    entries_.erase(it);
  }
  const auto lease = extend(rules, templates);
  entries_[rules] = Entry{lease, ++uses_};
  while (entries_.size() > capacity_) {
    auto oldest = entries_.begin();
    for (auto it = entries_.begin(); it != entries_.end(); ++it) {
      if (it->second.lastUse < oldest->second.lastUse) {
        oldest = it;
      }
    }
    unregister(oldest->second.lease.id);
    entries_.erase(oldest);
  }
  return lease;
}

void QueryCache::deactivate(const Lease& lease) noexcept {
  if (capacity_ == 0) {
    unregister(lease.id);
    return;
  }
  try {
    kb_.setQueryActive(lease.id, false);
  } catch (const std::exception&) {
    // gone or stuck: released, and forgotten so that the next use registers it anew
    unregister(lease.id);
    for (auto it = entries_.begin(); it != entries_.end(); ++it) {
      if (it->second.lease.id == lease.id) {
        entries_.erase(it);
        break;
      }
    }
  }
}

}  // namespace knowteam::solvers::asp

#include "KnowledgeCycle.hpp"

namespace knowteam::agent {

KnowledgeCycle::KnowledgeCycle(kb::KnowledgeBase& kb, Clock& clock, Duration period, Logger log)
    : kb_(kb), clock_(clock), period_(period), log_(std::move(log)) {}

bool KnowledgeCycle::run() {
  const std::uint64_t changes = kb_.changes();
  if (lastSolve_ && changes == seen_) {
    return false;
  }
  const TimePoint now = clock_.now();
  if (lastSolve_ && now - *lastSolve_ < period_) {
    return false;
  }
  const auto result = kb_.solve();
  seen_ = changes;
  lastSolve_ = now;
  ++solves_;
  if (!result.satisfiable) {
    log_.warn("the knowledge base has no model: its conditions are false until it changes");
  }
  return true;
}

}  // namespace knowteam::agent

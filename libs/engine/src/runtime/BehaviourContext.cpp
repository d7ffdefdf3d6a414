#include "../constraints/QueryService.hpp"
#include "knowteam/engine/runtime/Behaviour.hpp"

namespace knowteam::engine {

QueryResult BehaviourContext::solve(const Query& query) {
  if (queries_ == nullptr || node_ == nullptr) {
    QueryResult none;
    none.error = "this behaviour runs outside an engine: nothing to query";
    return none;
  }
  return queries_->solve(*node_, query, false, stopping_);
}

bool BehaviourContext::existsSolution(const Query& query) {
  if (queries_ == nullptr || node_ == nullptr) {
    return false;
  }
  return queries_->solve(*node_, query, true, stopping_).found;
}

void BehaviourContext::requestStop() {
  stopping_.store(true);
  if (queries_ != nullptr) {
    queries_->wake();
  }
}

}  // namespace knowteam::engine

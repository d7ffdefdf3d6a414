#include <set>

#include "../constraints/QueryService.hpp"
#include "RuleBook.hpp"

namespace knowteam::engine {

std::variant<ComposedProblem, std::string> RuleBook::compose(const RunningPlan& behaviour,
                                                             const Query& query,
                                                             Solver& solver) const {
  const CompositionInputs in{behaviour,
                             query,
                             solver,
                             engine_.options_.agent,
                             engine_.clock_.now(),
                             constraints_,
                             [this](const RunningPlan& node, const model::Quantifier& q) {
                               return agentsInScope(node, q);
                             },
                             engine_.queries_->results()};
  return composeProblem(in);
}

// The agents a quantifier ranges over, as this agent sees them: itself when it is in the scope,
// and the teammates whose plan trees put them there.
std::vector<AgentId> RuleBook::agentsInScope(const RunningPlan& node,
                                             const model::Quantifier& q) const {
  const AgentId self = engine_.options_.agent;
  std::set<AgentId> ids;
  const model::Plan* plan = node.plan_;
  switch (q.scopeKind) {
    case model::ElementKind::State: {
      if (node.state_ != nullptr && node.state_->id == q.scopeId) {
        ids.insert(self);
      }
      if (observer_) {
        for (const auto a : observer_->inState(q.scopeId)) {
          ids.insert(a);
        }
      }
      break;
    }
    case model::ElementKind::EntryPoint: {
      if (node.entryPoint_ != nullptr && node.entryPoint_->id == q.scopeId) {
        ids.insert(self);
      }
      if (observer_ && plan != nullptr) {
        for (const auto a : observer_->agents()) {
          const auto* ep = observer_->entryPointIn(a, *plan);
          if (a != self && ep != nullptr && ep->id == q.scopeId) {
            ids.insert(a);
          }
        }
      }
      break;
    }
    default: {  // the plan: every agent working in it
      ids.insert(self);
      if (observer_ && plan != nullptr) {
        for (const auto a : observer_->agents()) {
          if (a != self && observer_->entryPointIn(a, *plan) != nullptr) {
            ids.insert(a);
          }
        }
      }
      break;
    }
  }
  return {ids.begin(), ids.end()};
}

void RuleBook::shareSolverResults() {
  auto& results = engine_.queries_->results();
  const auto& o = engine_.options_;
  results.expire(now_, o.solverResultLifetime);
  auto* channel = engine_.seams_.teamChannel;
  if (channel == nullptr || now_ - lastSolverResult_ < o.solverResultPeriod) {
    return;
  }
  if (auto message = results.ownToShare(now_, o.solverResultLifetime)) {
    lastSolverResult_ = now_;
    channel->send(*message);
  }
}

}  // namespace knowteam::engine

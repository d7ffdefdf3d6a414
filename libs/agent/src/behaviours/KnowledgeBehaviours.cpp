// The generic knowledge behaviours' registration, and the replies still to come.
#include "knowteam/agent/KnowledgeBehaviours.hpp"

#include "KnowledgeBehaviourTypes.hpp"

namespace knowteam::agent {

void registerKnowledgeBehaviours(engine::ImplementationRegistry& registry,
                                 KnowledgeServices services) {
  registry.addBehaviour("AskKnowledge",
                        [kb = services.knowledge] { return std::make_unique<AskKnowledge>(kb); });
  registry.addBehaviour("Tell", [services] { return std::make_unique<Tell>(services); });
  registry.addBehaviour("WaitForAnswer", [] { return std::make_unique<WaitForAnswer>(); });
  registry.addBehaviour("SolveQuery", [] { return std::make_unique<SolveQuery>(); });
  registry.addBehaviour("Publish", [services] { return std::make_unique<Publish>(services); });
}

void PendingReplies::add(std::function<Delivery()> ready) {
  std::lock_guard lock(mutex_);
  pending_.push_back(std::move(ready));
  count_.store(pending_.size(), std::memory_order_release);
}

std::size_t PendingReplies::deliver(engine::Blackboard& world) {
  if (count_.load(std::memory_order_acquire) == 0) {
    return 0;
  }
  std::vector<Delivery> due;
  {
    std::lock_guard lock(mutex_);
    for (auto it = pending_.begin(); it != pending_.end();) {
      if (auto delivery = (*it)()) {
        due.push_back(std::move(delivery));
        it = pending_.erase(it);
      } else {
        ++it;
      }
    }
    count_.store(pending_.size(), std::memory_order_release);
  }
  for (auto& d : due) {
    d(world);
  }
  return due.size();
}

std::size_t PendingReplies::size() const {
  std::lock_guard lock(mutex_);
  return pending_.size();
}

}  // namespace knowteam::agent

#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "knowteam/core/Clock.hpp"
#include "knowteam/engine/runtime/Blackboard.hpp"
#include "knowteam/engine/runtime/ImplementationRegistry.hpp"

namespace knowteam::kb {
class KnowledgeBase;
}
namespace knowteam::dialogue {
class DialogueAgent;
class Directory;
}  // namespace knowteam::dialogue

namespace knowteam::agent {

class PendingReplies;

// What the generic knowledge behaviours use of their agent, and nothing more. Null members: that
// part is not configured; a behaviour that needs it fails with a message saying so.
struct KnowledgeServices {
  kb::KnowledgeBase* knowledge = nullptr;
  dialogue::DialogueAgent* speech = nullptr;
  const dialogue::Directory* peers = nullptr;
  engine::Blackboard* world = nullptr;
  PendingReplies* replies = nullptr;  // replies of Tell with wait: false
  // Publishes JSON text on a topic of the team channel (null: the agent has no team network).
  std::function<void(const std::string& topic, const std::string& payload)> publish;
};

// The behaviours the runtime ships (docs/USER_GUIDE.md, "Build your own team"), registered under
// these names; a model's behaviour uses one by its name or implementationName, or through
// `plans.bindings`. Each reads its inputs from the behaviour configuration's parameters and
// writes its outputs to a blackboard key (the behaviour's own blackboard, or the world blackboard
// with `world: true`):
//   AskKnowledge  query (filter templates), output (default "answer"), onEmpty (wait | fail |
//                 succeed; default wait): writes {inAll: [...], inSome: [...]} of the latest solve
//   Tell          to (peer name or id), act (inform | query | command), content (a program, a
//                 query's templates or a task name), parameters (a command's, a map), exception
//                 (inform), output (default "reply"), wait (default true), timeoutSeconds
//                 (default 5): sends the speech act; with wait, succeeds on the reply (fails on a
//                 refusal or timeout) and writes it; without, succeeds once sent and the reply is
//                 written to the world blackboard when it arrives
//   WaitForAnswer key, timeoutSeconds (default: none), world (default true): succeeds once the key
//                 is on the blackboard
//   Publish       topic, message (any value) or key (a blackboard key whose value is sent; from
//                 the world blackboard with world: true): publishes it as JSON on the team
//                 channel's topic, to the teammates that receive it (network.topics), and succeeds
//   SolveQuery    solver (a registered solver: asp, csp, simple), variables (a list, or names
//                 separated by commas), output
//                 (default "solution"): writes {variable: value} of the engine's query, fails when
//                 there is none
void registerKnowledgeBehaviours(engine::ImplementationRegistry& registry,
                                 KnowledgeServices services);

// Replies still to come for acts sent without waiting; delivered to the world blackboard by
// deliver() (the agent calls it every cycle). Thread-safe.
class PendingReplies {
 public:
  using Delivery = std::function<void(engine::Blackboard& world)>;
  // `ready` returns a delivery once the reply (or its failure) is there, else an empty function.
  void add(std::function<Delivery()> ready);
  std::size_t deliver(engine::Blackboard& world);
  std::size_t size() const;

 private:
  mutable std::mutex mutex_;
  std::vector<std::function<Delivery()>> pending_;
  std::atomic<std::size_t> count_{0};  // pending_.size(): deliver() is one load when idle
};

}  // namespace knowteam::agent

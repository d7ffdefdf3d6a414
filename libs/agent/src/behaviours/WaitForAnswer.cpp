// WaitForAnswer: succeeds once a key is on a blackboard (a reply, a teammate's result).
#include "KnowledgeBehaviourTypes.hpp"
#include "Parameters.hpp"

namespace knowteam::agent {

void WaitForAnswer::initialise(engine::BehaviourContext& context) {
  key_ = textParameter(context, "key", {}, true);
  timeout_ = secondsParameter(context, "timeoutSeconds", 0);
  world_ = flagParameter(context, "world", true);
}

void WaitForAnswer::run(engine::BehaviourContext& context) {
  engine::Blackboard& board = world_ ? context.world() : context.blackboard();
  if (board.has(key_)) {
    context.succeed();
    return;
  }
  const auto waited = context.clock().now() - context.startTime();
  if (timeout_ > 0 && waited >= fromSeconds(timeout_)) {
    context.fail("no '" + key_ + "' within " + std::to_string(timeout_) + " s");
  }
}

}  // namespace knowteam::agent

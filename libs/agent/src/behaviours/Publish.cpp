// Publish: a value as JSON on a topic of the team channel, into teammates' world models.
#include "KnowledgeBehaviourTypes.hpp"
#include "Parameters.hpp"

namespace knowteam::agent {

void Publish::run(engine::BehaviourContext& context) {
  if (!services_.publish) {
    throw parameterError(context, "topic",
                         "needs a team network (network:), and the agent has "
                         "none");
  }
  const std::string topic = textParameter(context, "topic", {}, true);
  nlohmann::json value = context.parameter("message");
  if (const std::string key = textParameter(context, "key"); !key.empty()) {
    const engine::Blackboard& board =
        flagParameter(context, "world", false) ? context.world() : context.blackboard();
    const auto entry = board.get(key);
    if (!entry) {
      context.fail("nothing under '" + key + "' to publish");
      return;
    }
    value = *entry;
  } else if (value.is_null()) {
    throw parameterError(context, "message", "is missing (or give 'key')");
  }
  services_.publish(topic, value.dump());
  context.succeed();
}

}  // namespace knowteam::agent

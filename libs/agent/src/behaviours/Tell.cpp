// Tell: an Inform, Query or Command to a peer over the agent's speech-act channel.
#include <chrono>

#include "KnowledgeBehaviourTypes.hpp"
#include "Parameters.hpp"
#include "knowteam/dialogue/DialogueAgent.hpp"
#include "knowteam/dialogue/Identity.hpp"

namespace knowteam::agent {

namespace {

AgentId peerOf(const engine::BehaviourContext& context, const dialogue::Directory& peers) {
  const std::string to = textParameter(context, "to", {}, true);
  for (const auto& p : peers.peers()) {
    if (p.name == to) {
      return p.id;
    }
  }
  if (const auto id = AgentId::parse(to); id && peers.find(*id) != nullptr) {
    return *id;
  }
  throw parameterError(context, "to", "names no peer of this agent: '" + to + "'");
}

dialogue::Task taskOf(const engine::BehaviourContext& context, std::string name) {
  dialogue::Task task{std::move(name), {}};
  const auto parameters = context.parameter("parameters");
  if (parameters.is_null()) {
    return task;
  }
  if (!parameters.is_object()) {
    throw parameterError(context, "parameters", "must be a map of a command's parameters");
  }
  for (const auto& [k, v] : parameters.items()) {
    task.parameters.emplace_back(k, v.is_string() ? v.get<std::string>() : v.dump());
  }
  return task;
}

std::pair<dialogue::Performative, dialogue::Content> actOf(
    const engine::BehaviourContext& context) {
  const std::string act = textParameter(context, "act", "inform");
  const std::string content = textParameter(context, "content", {}, true);
  if (act == "inform") {
    return {dialogue::Performative::Inform,
            dialogue::Program{content, flagParameter(context, "exception", false)}};
  }
  if (act == "query") {
    return {dialogue::Performative::Query, dialogue::FilterRequest{content}};
  }
  if (act == "command") {
    return {dialogue::Performative::Command, taskOf(context, content)};
  }
  throw parameterError(context, "act", "must be inform, query or command, not '" + act + "'");
}

bool refused(const dialogue::SpeechAct& reply) {
  const auto* status = std::get_if<dialogue::Status>(&reply.content);
  return status != nullptr && !status->accepted;
}

}  // namespace

nlohmann::json replyJson(const dialogue::SpeechAct& reply) {
  if (const auto* status = std::get_if<dialogue::Status>(&reply.content)) {
    return {{"accepted", status->accepted}, {"reason", status->reason}};
  }
  if (const auto* answer = std::get_if<dialogue::Answer>(&reply.content)) {
    return {{"inAll", answer->inAll}, {"inSome", answer->inSome}, {"models", answer->models}};
  }
  return {{"reply", "an act of another kind"}};
}

void Tell::initialise(engine::BehaviourContext& context) {
  if (services_.speech == nullptr || services_.peers == nullptr) {
    throw parameterError(context, "to",
                         "needs a speech-act channel (inbox, outbox), and the "
                         "agent has none");
  }
  const AgentId to = peerOf(context, *services_.peers);
  auto [performative, content] = actOf(context);
  const auto timeout = fromSeconds(secondsParameter(context, "timeoutSeconds", 5));
  output_ = textParameter(context, "output", "reply");
  auto reply = services_.speech->request(to, performative, std::move(content), timeout);
  if (flagParameter(context, "wait", true)) {
    reply_ = std::move(reply);
    return;
  }
  auto shared = std::make_shared<std::future<dialogue::SpeechAct>>(std::move(reply));
  services_.replies->add([shared, key = output_]() -> PendingReplies::Delivery {
    if (shared->wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
      return {};
    }
    try {
      auto json = replyJson(shared->get());
      return [json, key](engine::Blackboard& world) { world.set(key, json); };
    } catch (const std::exception& e) {
      return [error = std::string(e.what()), key](engine::Blackboard& world) {
        world.set(key, {{"error", error}});
      };
    }
  });
  context.succeed();
}

void Tell::run(engine::BehaviourContext& context) {
  if (!reply_ || reply_->wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
    return;
  }
  try {
    const auto reply = reply_->get();
    reply_.reset();
    chosenBoard(context).set(output_, replyJson(reply));
    if (refused(reply)) {
      context.fail("refused: " + std::get<dialogue::Status>(reply.content).reason);
    } else {
      context.succeed();
    }
  } catch (const std::exception& e) {
    reply_.reset();
    context.fail(e.what());
  }
}

}  // namespace knowteam::agent

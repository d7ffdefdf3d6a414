// AskKnowledge: a filter query on the latest solve, its answer on a blackboard.
#include "KnowledgeBehaviourTypes.hpp"
#include "Parameters.hpp"
#include "knowteam/kb/KnowledgeBase.hpp"

namespace knowteam::agent {

nlohmann::json answerJson(const kb::FilterAnswer& answer) {
  nlohmann::json inAll = nlohmann::json::array();
  nlohmann::json inSome = nlohmann::json::array();
  for (const auto& s : answer.inAll) {
    inAll.push_back(s.to_string());
  }
  for (const auto& s : answer.inSome) {
    inSome.push_back(s.to_string());
  }
  return {{"inAll", inAll}, {"inSome", inSome}};
}

void AskKnowledge::initialise(engine::BehaviourContext& context) {
  if (kb_ == nullptr) {
    throw parameterError(context, "query", "needs a knowledge base, and the agent has none");
  }
  query_ = kb::FilterQuery::parse(textParameter(context, "query", {}, true));
  onEmpty_ = textParameter(context, "onEmpty", "wait");
  if (onEmpty_ != "wait" && onEmpty_ != "fail" && onEmpty_ != "succeed") {
    throw parameterError(context, "onEmpty", "must be wait, fail or succeed, not " + onEmpty_);
  }
}

void AskKnowledge::run(engine::BehaviourContext& context) {
  const auto answer = kb_->filter(query_);
  const bool empty = answer.inAll.empty() && answer.inSome.empty();
  if (empty && onEmpty_ == "wait") {
    return;  // asked again at the next run, on the next solve
  }
  chosenBoard(context).set(textParameter(context, "output", "answer"), answerJson(answer));
  if (empty && onEmpty_ == "fail") {
    context.fail("no answer to " + textParameter(context, "query"));
  } else {
    context.succeed();
  }
}

}  // namespace knowteam::agent

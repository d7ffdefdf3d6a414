#pragma once

#include <future>
#include <optional>
#include <string>

#include "knowteam/agent/KnowledgeBehaviours.hpp"
#include "knowteam/dialogue/SpeechAct.hpp"
#include "knowteam/engine/runtime/Behaviour.hpp"
#include "knowteam/kb/FilterQuery.hpp"

namespace knowteam::agent {

nlohmann::json answerJson(const kb::FilterAnswer& answer);
// A reply as JSON: {accepted, reason} for a Status, {inAll, inSome, models} for an Answer.
nlohmann::json replyJson(const dialogue::SpeechAct& reply);

class AskKnowledge : public engine::Behaviour {
 public:
  explicit AskKnowledge(kb::KnowledgeBase* kb) : kb_(kb) {}
  void initialise(engine::BehaviourContext& context) override;
  void run(engine::BehaviourContext& context) override;

 private:
  kb::KnowledgeBase* kb_;
  kb::FilterQuery query_;
  std::string onEmpty_;
};

class Tell : public engine::Behaviour {
 public:
  explicit Tell(KnowledgeServices services) : services_(services) {}
  void initialise(engine::BehaviourContext& context) override;
  void run(engine::BehaviourContext& context) override;

 private:
  KnowledgeServices services_;
  std::optional<std::future<dialogue::SpeechAct>> reply_;
  std::string output_;
};

class WaitForAnswer : public engine::Behaviour {
 public:
  void initialise(engine::BehaviourContext& context) override;
  void run(engine::BehaviourContext& context) override;

 private:
  std::string key_;
  double timeout_ = 0;  // seconds; 0: none
  bool world_ = true;
};

class Publish : public engine::Behaviour {
 public:
  explicit Publish(KnowledgeServices services) : services_(std::move(services)) {}
  void run(engine::BehaviourContext& context) override;

 private:
  KnowledgeServices services_;
};

class SolveQuery : public engine::Behaviour {
 public:
  void run(engine::BehaviourContext& context) override;
};

}  // namespace knowteam::agent

// The good fixture plugin: a behaviour that writes its parameter to the world blackboard and
// succeeds, a condition that sees it, and a behaviour that solves a knowledge base, so that the
// plugin needs symbols of the engine (Blackboard::set, BehaviourContext::parameter) and of the
// knowledge base from the executable that loads it.
#include <memory>

#include "knowteam/agent/Plugin.hpp"
#include "knowteam/engine/runtime/Behaviour.hpp"
#include "knowteam/engine/runtime/Condition.hpp"
#include "knowteam/kb/KnowledgeBase.hpp"

namespace {

class WriteMark final : public knowteam::engine::Behaviour {
 public:
  void run(knowteam::engine::BehaviourContext& context) override {
    context.world().set("mark", context.parameter("value", "no value"));
    context.succeed();
  }
};

class MarkWritten final : public knowteam::engine::Condition {
 public:
  bool evaluate(const knowteam::engine::ConditionContext& context) override {
    return context.world.has("mark");
  }
};

// Writes the number of answer sets of its parameter 'program' to the world's 'models'.
class CountModels final : public knowteam::engine::Behaviour {
 public:
  void run(knowteam::engine::BehaviourContext& context) override {
    knowteam::kb::KnowledgeBase kb;
    kb.add("base", {}, context.parameter("program", "").get<std::string>());
    kb.ground("base");
    context.world().set("models", kb.solve().models.size());
    context.succeed();
  }
};

void registerGood(knowteam::agent::PluginRegistrar& plugin) {
  auto& r = plugin.implementations();
  r.addBehaviour("WriteMark", [] { return std::make_unique<WriteMark>(); });
  r.addBehaviour("CountModels", [] { return std::make_unique<CountModels>(); });
  r.addCondition("MarkWritten", [] { return std::make_unique<MarkWritten>(); });
}

}  // namespace

KNOWTEAM_PLUGIN(registerGood);

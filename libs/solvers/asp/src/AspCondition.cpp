#include "knowteam/solvers/asp/AspCondition.hpp"

#include <algorithm>

#include "AspSyntax.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/solvers/asp/AspText.hpp"

namespace knowteam::solvers::asp {

namespace {

constexpr const char* kHoldsAtom = "knowteam_holds";

// Appended, not joined with +: GCC 12 reports a false array-bounds error on the temporaries.
std::string holdsRule(const std::string& body) {
  std::string rule = kHoldsAtom;
  rule.append(" :- ").append(body).append(".");
  return rule;
}

std::string originOf(const engine::model::Condition& condition) {
  return "condition '" + condition.name + "' (" + std::to_string(condition.id) + ")" +
         (condition.file.empty() ? "" : " of " + condition.file);
}

}  // namespace

AspCondition::AspCondition(kb::KnowledgeBase& kb, std::string body, std::string origin) : kb_(kb) {
  const auto text = AspText::parse(body).body;
  const auto fail = [&](const std::string& what) {
    std::string message = "ASP condition ";
    message.append(origin).append(": ").append(what);
    return InputError(std::move(message), Location::ofElement(origin));
  };
  if (text.empty()) {
    throw fail("it has no body");
  }
  checkRuleBody(text, origin, fail);
  // Registered anew by every process that builds the condition: never journaled, so a crash
  // leaves no stale copy in the knowledge base's journal.
  query_ = kb_.extend(holdsRule(text), {}, kb::Lifetime::ofThisProcess(), {}, origin);
}

AspCondition::~AspCondition() {
  try {
    kb_.unregister(query_);
  } catch (const std::exception&) {
    // the knowledge base no longer has it; nothing left to release
  }
}

bool AspCondition::evaluate(const engine::ConditionContext&) {
  return holds();
}

bool AspCondition::holds() const {
  const auto answer = kb_.extensionAnswer(query_);
  const auto holds = Clingo::Id(kHoldsAtom);
  return !answer.perModel.empty() &&
         std::binary_search(answer.inAll.begin(), answer.inAll.end(), holds);
}

void registerAspConditions(engine::ImplementationRegistry& registry,
                           const engine::model::Model& model, kb::KnowledgeBase& kb) {
  std::vector<const engine::model::Condition*> asp;
  for (const auto* condition : model.conditions()) {
    if (condition->pluginName != "ASP") {
      continue;
    }
    const auto origin = originOf(*condition);
    const auto body = AspText::parse(condition->conditionString).body;
    Location where(condition->file, 0, 0, std::to_string(condition->id));
    if (body.empty()) {
      throw InputError("ASP " + origin + " has no body", where);
    }
    checkRuleBody(body, origin, [&](const std::string& what) {
      std::string message = "ASP ";
      message.append(origin).append(": ").append(what);
      return InputError(std::move(message), where);
    });
    asp.push_back(condition);
  }
  for (const auto* condition : asp) {
    const auto body = condition->conditionString;
    const auto origin = originOf(*condition);
    registry.addCondition(std::to_string(condition->id), [&kb, body, origin] {
      return std::make_unique<AspCondition>(kb, body, origin);
    });
  }
}

}  // namespace knowteam::solvers::asp

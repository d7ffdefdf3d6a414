#pragma once

#include <string>

#include "knowteam/engine/model/Model.hpp"
#include "knowteam/engine/runtime/Condition.hpp"
#include "knowteam/engine/runtime/ImplementationRegistry.hpp"
#include "knowteam/kb/KnowledgeBase.hpp"

namespace knowteam::solvers::asp {

// A condition written as an ASP query: it holds iff its body matches in the knowledge base, i.e.
// `knowteam_holds :- <body>.` is in every model of the latest solve (and there is one).
// The body is the condition string without its optimisation lines (AspText::parse); its
// variables are existential. It lives as an extension query on the knowledge base from
// construction to destruction, so it answers from the next solve on; evaluate() never solves.
class AspCondition : public engine::Condition {
 public:
  // Throws InputError naming `origin` when clingo refuses the body; the knowledge base is then
  // unchanged. The knowledge base must outlive the condition.
  AspCondition(kb::KnowledgeBase& kb, std::string body, std::string origin);
  ~AspCondition() override;
  AspCondition(const AspCondition&) = delete;
  AspCondition& operator=(const AspCondition&) = delete;

  bool evaluate(const engine::ConditionContext& context) override;
  // The same, without a context.
  bool holds() const;

 private:
  kb::KnowledgeBase& kb_;
  kb::QueryId query_ = 0;
};

// Binds every condition of `model` with pluginName "ASP" to an AspCondition on `kb` (registered
// under the condition's id). Checks every body's syntax first and throws InputError naming the
// condition (file, id) on the first bad one, registering nothing then.
void registerAspConditions(engine::ImplementationRegistry& registry,
                           const engine::model::Model& model, kb::KnowledgeBase& kb);

}  // namespace knowteam::solvers::asp

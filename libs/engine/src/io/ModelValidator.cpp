#include "ModelValidator.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <string>

namespace knowteam::engine::io::detail {

namespace {

using model::ElementId;

class Validator {
 public:
  Validator(const model::Model& m, std::vector<Diagnostic>& d) : model_(m), out_(d) {}

  void run() {
    for (const auto& plan : model_.plans()) {
      checkPlan(*plan);
    }
    for (const auto& type : model_.planTypes()) {
      checkPlanType(*type);
    }
    for (const auto& b : model_.behaviours()) {
      for (const auto* c : {b->preCondition, b->runtimeCondition, b->postCondition}) {
        checkConditionScope(c, *b, nullptr);
      }
    }
    checkRoleSets();
    checkHierarchy();
  }

 private:
  void error(const model::Element& where, std::string reason) {
    out_.push_back(
        {Diagnostic::Severity::Error, where.file, where.id, {}, std::move(reason), 0, 0});
  }
  void warning(const model::Element& where, std::string reason) {
    out_.push_back(
        {Diagnostic::Severity::Warning, where.file, where.id, {}, std::move(reason), 0, 0});
  }
  static std::string quoted(const model::Element& e) {
    return "'" + (e.name.empty() ? std::to_string(e.id) : e.name) + "'";
  }

  void checkPlan(const model::Plan& plan) {
    if (plan.entryPoints.empty()) {
      error(plan, "plan " + quoted(plan) + " has no entry point");
    }
    for (const auto& ep : plan.entryPoints) {
      if (ep.task == nullptr) {
        error(ep, "entry point " + quoted(ep) + " of plan " + quoted(plan) + " has no task");
      }
      if (ep.minCardinality < 0) {
        error(ep, "entry point " + quoted(ep) + " has negative minCardinality " +
                      std::to_string(ep.minCardinality));
      }
      if (ep.minCardinality > ep.maxCardinality) {
        error(ep, "entry point " + quoted(ep) + " has minCardinality " +
                      std::to_string(ep.minCardinality) + " > maxCardinality " +
                      std::to_string(ep.maxCardinality));
      }
      if (ep.state == nullptr) {
        error(ep, "entry point " + quoted(ep) + " has no initial state");
      } else if (ep.state->plan != &plan) {
        error(ep, "entry point " + quoted(ep) + " of plan " + quoted(plan) + " starts in state " +
                      quoted(*ep.state) + " of plan " + quoted(*ep.state->plan));
      } else if (ep.state->entryPoint != nullptr && ep.state->entryPoint != &ep) {
        error(ep, "entry point " + quoted(ep) + " starts in state " + quoted(*ep.state) +
                      ", which names entry point " + quoted(*ep.state->entryPoint));
      }
    }
    for (const auto& state : plan.states) {
      checkState(plan, state);
    }
    for (const auto& t : plan.transitions) {
      checkTransition(plan, t);
    }
    for (const auto& sync : plan.synchronisations) {
      for (const auto* t : sync.transitions) {
        if (t == nullptr) {
          continue;
        }
        if (t->from != nullptr && t->from->plan != &plan) {
          error(sync, "synchronisation " + quoted(sync) + " of plan " + quoted(plan) +
                          " names transition " + quoted(*t) + " of another plan");
        } else if (t->synchronisation != &sync) {
          error(sync, "synchronisation " + quoted(sync) + " names transition " + quoted(*t) +
                          ", which does not name the synchronisation");
        }
      }
    }
    checkReachability(plan);
    checkConditionScope(plan.preCondition, plan, &plan);
    checkConditionScope(plan.runtimeCondition, plan, &plan);
    for (const auto& t : plan.transitions) {
      checkConditionScope(t.preCondition, plan, &plan);
    }
  }

  // A condition's variables belong to the plan or behaviour it guards, and its quantifiers range
  // over that plan, one of its entry points or one of its states (the locality principle).
  void checkConditionScope(const model::Condition* c, const model::AbstractPlan& owner,
                           const model::Plan* plan) {
    if (c == nullptr) {
      return;
    }
    for (const auto* v : c->variables) {
      if (v != nullptr && owner.findVariable(v->id) == nullptr) {
        error(*c, std::string(model::toString(c->role)) + " " + quoted(*c) + " uses variable " +
                      quoted(*v) + ", which is not a variable of " + quoted(owner));
      }
    }
    for (const auto& q : c->quantifiers) {
      const bool inScope =
          plan != nullptr && (q.scopeId == plan->id || plan->findEntryPoint(q.scopeId) != nullptr ||
                              plan->findState(q.scopeId) != nullptr);
      if (q.scopeId != 0 && !inScope) {
        error(q, "quantifier of " + quoted(*c) + " ranges over element " +
                     std::to_string(q.scopeId) + ", which is not " + quoted(owner) +
                     " or one of its entry points or states");
      }
    }
  }

  void checkState(const model::Plan& plan, const model::State& state) {
    if (state.entryPoint != nullptr &&
        (state.entryPoint->plan != &plan || state.entryPoint->state != &state)) {
      error(state, "state " + quoted(state) + " names entry point " + quoted(*state.entryPoint) +
                       ", which does not start in it");
    }
    if (state.terminal() && !state.outTransitions.empty()) {
      error(state, std::string(model::toString(state.kind)) + " " + quoted(state) +
                       " has outgoing transitions");
    }
    for (const auto* t : state.outTransitions) {
      if (t != nullptr && t->from != &state) {
        error(state, "state " + quoted(state) + " lists " + quoted(*t) +
                         " as outgoing, but the transition does not start there");
      }
    }
    for (const auto* t : state.inTransitions) {
      if (t != nullptr && t->to != &state) {
        error(state, "state " + quoted(state) + " lists " + quoted(*t) +
                         " as incoming, but the transition does not end there");
      }
    }
    for (const auto& use : state.uses) {
      if (use.abstractPlan != nullptr && use.abstractPlan == &plan) {
        error(state,
              "state " + quoted(state) + " of plan " + quoted(plan) + " contains the plan itself");
      }
    }
    for (const auto& b : state.bindings) {
      checkBinding(b, plan, [&](const model::AbstractPlan* sub) {
        return std::any_of(state.uses.begin(), state.uses.end(),
                           [sub](const auto& u) { return u.abstractPlan == sub; });
      });
    }
  }

  template <typename Contains>
  void checkBinding(const model::VariableBinding& b, const model::AbstractPlan& owner,
                    Contains contains) {
    if (b.variable != nullptr && owner.findVariable(b.variable->id) == nullptr) {
      error(b, "variable binding binds variable " + quoted(*b.variable) + ", which is not a " +
                   "variable of " + quoted(owner));
    }
    if (b.subPlan != nullptr) {
      if (!contains(b.subPlan)) {
        error(b, "variable binding names " + quoted(*b.subPlan) + ", which " + quoted(owner) +
                     " does not contain there");
      }
      if (b.subVariable != nullptr && b.subPlan->findVariable(b.subVariable->id) == nullptr) {
        error(b, "variable binding names variable " + quoted(*b.subVariable) +
                     ", which is not a variable of " + quoted(*b.subPlan));
      }
    }
  }

  void checkTransition(const model::Plan& plan, const model::Transition& t) {
    const auto* from = t.from;
    const auto* to = t.to;
    if ((from != nullptr && from->plan != &plan) || (to != nullptr && to->plan != &plan)) {
      std::string reason =
          "transition " + quoted(t) + " of plan " + quoted(plan) + " crosses plans:";
      if (from != nullptr) {
        reason += " from state " + quoted(*from) + " of plan " + quoted(*from->plan);
      }
      if (to != nullptr) {
        reason += " to state " + quoted(*to) + " of plan " + quoted(*to->plan);
      }
      error(t, reason);
      return;
    }
    if (from != nullptr && std::find(from->outTransitions.begin(), from->outTransitions.end(),
                                     &t) == from->outTransitions.end()) {
      error(t, "transition " + quoted(t) + " starts in state " + quoted(*from) +
                   ", which does not list it as outgoing");
    }
    if (to != nullptr && std::find(to->inTransitions.begin(), to->inTransitions.end(), &t) ==
                             to->inTransitions.end()) {
      error(t, "transition " + quoted(t) + " ends in state " + quoted(*to) +
                   ", which does not list it as incoming");
    }
    if (t.condition == nullptr) {
      warning(t, "transition " + quoted(t) + " has no condition and never fires");
    }
    if (t.synchronisation != nullptr && t.synchronisation->plan != &plan) {
      error(t, "transition " + quoted(t) + " names synchronisation " + quoted(*t.synchronisation) +
                   " of another plan");
    }
  }

  void checkReachability(const model::Plan& plan) {
    std::set<const model::State*> reached;
    std::vector<const model::State*> todo;
    for (const auto& ep : plan.entryPoints) {
      if (ep.state != nullptr && ep.state->plan == &plan && reached.insert(ep.state).second) {
        todo.push_back(ep.state);
      }
    }
    while (!todo.empty()) {
      const auto* s = todo.back();
      todo.pop_back();
      for (const auto& t : plan.transitions) {
        if (t.from == s && t.to != nullptr && t.to->plan == &plan && reached.insert(t.to).second) {
          todo.push_back(t.to);
        }
      }
    }
    for (const auto& s : plan.states) {
      if (reached.count(&s) == 0) {
        error(s, "state " + quoted(s) + " of plan " + quoted(plan) +
                     " is unreachable from every entry point");
      }
    }
  }

  void checkPlanType(const model::PlanType& type) {
    if (type.plans.empty()) {
      warning(type, "plantype " + quoted(type) + " has no plans");
    }
    for (const auto& b : type.bindings) {
      checkBinding(b, type, [&](const model::AbstractPlan* sub) {
        return std::any_of(type.plans.begin(), type.plans.end(),
                           [sub](const auto& a) { return a.plan == sub; });
      });
    }
  }

  void checkRoleSets() {
    const model::RoleSet* firstDefault = nullptr;
    for (const auto& set : model_.roleSets()) {
      if (set->defaultRoleSet) {
        if (firstDefault != nullptr) {
          warning(*set, "role set " + quoted(*set) + " and " + quoted(*firstDefault) +
                            " are both marked default; the first is used");
        } else {
          firstDefault = set.get();
        }
      }
    }
  }

  // Children of an abstract plan in the DAG: what its states contain (plans) or its alternatives
  // (plantypes).
  std::vector<const model::AbstractPlan*> children(const model::AbstractPlan* ap) const {
    std::vector<const model::AbstractPlan*> out;
    if (ap->kind == model::AbstractPlanKind::Plan) {
      for (const auto& s : static_cast<const model::Plan*>(ap)->states) {
        for (const auto& u : s.uses) {
          if (u.abstractPlan != nullptr) {
            out.push_back(u.abstractPlan);
          }
        }
      }
    } else if (ap->kind == model::AbstractPlanKind::PlanType) {
      for (const auto& a : static_cast<const model::PlanType*>(ap)->plans) {
        if (a.plan != nullptr) {
          out.push_back(a.plan);
        }
      }
    }
    return out;
  }

  // A cycle only through states can never be expanded. One that passes a plantype with another
  // activated alternative can: the engine never picks an alternative that already runs above it
  // (the rapyuta test plans contain such a cycle), so that one is a warning.
  void reportCycle(const std::vector<const model::AbstractPlan*>& cycle) {
    std::string text;
    for (std::size_t i = 0; i < cycle.size(); ++i) {
      text += (i == 0 ? "" : " -> ") + quoted(*cycle[i]);
    }
    bool escapable = false;
    for (std::size_t i = 0; i + 1 < cycle.size(); ++i) {
      if (cycle[i]->kind != model::AbstractPlanKind::PlanType) {
        continue;
      }
      for (const auto& a : static_cast<const model::PlanType*>(cycle[i])->plans) {
        escapable = escapable || (a.activated && a.plan != nullptr && a.plan != cycle[i + 1]);
      }
    }
    const auto& first = *cycle.front();
    const std::string what = std::string(model::toString(first.kind)) + " " + quoted(first) +
                             " contains itself: " + text;
    if (escapable) {
      warning(first, what +
                         " (a plantype on the way has other alternatives; the engine never "
                         "chooses one that already runs above it)");
    } else {
      error(first, what + " (plans must form a DAG)");
    }
  }

  void checkHierarchy() {
    enum class Mark { Unvisited, Active, Done };
    std::map<const model::AbstractPlan*, Mark> mark;
    std::vector<const model::AbstractPlan*> stack;
    std::set<const model::AbstractPlan*> reported;
    const std::function<void(const model::AbstractPlan*)> visit = [&](const auto* ap) {
      mark[ap] = Mark::Active;
      stack.push_back(ap);
      for (const auto* child : children(ap)) {
        if (child == ap) {
          continue;  // reported by checkState
        }
        const Mark m = mark.count(child) ? mark[child] : Mark::Unvisited;
        if (m == Mark::Active) {
          const auto begin = std::find(stack.begin(), stack.end(), child);
          if (reported.insert(child).second) {
            std::vector<const model::AbstractPlan*> cycle(begin, stack.end());
            cycle.push_back(child);
            reportCycle(cycle);
          }
        } else if (m == Mark::Unvisited) {
          visit(child);
        }
      }
      stack.pop_back();
      mark[ap] = Mark::Done;
    };
    for (const auto& p : model_.plans()) {
      if (!mark.count(p.get())) {
        visit(p.get());
      }
    }
    for (const auto& t : model_.planTypes()) {
      if (!mark.count(t.get())) {
        visit(t.get());
      }
    }
  }

  const model::Model& model_;
  std::vector<Diagnostic>& out_;
};

}  // namespace

void validateModel(const model::Model& model, std::vector<Diagnostic>& diagnostics) {
  Validator(model, diagnostics).run();
}

}  // namespace knowteam::engine::io::detail

#include "ProblemComposer.hpp"

#include <algorithm>
#include <set>
#include <tuple>

#include "knowteam/core/Error.hpp"
#include "knowteam/engine/model/Plan.hpp"

namespace knowteam::engine {
namespace {

// One level of the path: a plan, plantype or behaviour with the running node it belongs to.
struct Level {
  const model::AbstractPlan* element;
  const RunningPlan* node;
  bool planTypeLevel;
};

// A variable of the problem before the solver creates it: a binding class (by its
// representative) or one agent's copy of a quantifier's sort.
struct VarKey {
  const model::Variable* representative = nullptr;
  model::ElementId scope = 0;
  std::string sort;
  AgentId agent;
  friend bool operator<(const VarKey& a, const VarKey& b) {
    return std::tie(a.representative, a.scope, a.sort, a.agent) <
           std::tie(b.representative, b.scope, b.sort, b.agent);
  }
};

struct PendingQuantified {
  const model::Quantifier* quantifier;
  std::vector<std::pair<AgentId, std::vector<VarKey>>> agents;
};

struct PendingPart {
  const model::Condition* condition;
  std::string origin;
  std::string planPath;
  std::vector<VarKey> variables;
  std::vector<std::pair<std::string, VarKey>> names;
  std::vector<PendingQuantified> quantified;
  std::set<VarKey> keys() const {
    std::set<VarKey> out(variables.begin(), variables.end());
    for (const auto& q : quantified) {
      for (const auto& [agent, sorts] : q.agents) {
        out.insert(sorts.begin(), sorts.end());
      }
    }
    return out;
  }
};

std::string describe(const model::Condition& c, const model::AbstractPlan& owner) {
  std::string out = std::string(model::toString(c.role)) + " condition";
  if (!c.name.empty()) {
    out += " '" + c.name + "'";
  }
  out += " (" + std::to_string(c.id) + ") of " +
         (owner.name.empty() ? std::to_string(owner.id) : owner.name);
  if (!c.file.empty()) {
    out += " (" + c.file + ")";
  }
  return out;
}

// Variables joined by bindings; the representative of a class is its topmost variable.
class BindingClasses {
 public:
  void own(const model::Variable* v, std::size_t level) { level_[v] = level; }
  bool known(const model::Variable* v) const { return level_.count(v) > 0; }
  const model::Variable* find(const model::Variable* v) {
    auto it = parent_.find(v);
    if (it == parent_.end() || it->second == v) {
      return v;
    }
    const auto* root = find(it->second);
    parent_[v] = root;
    return root;
  }
  void unite(const model::Variable* a, const model::Variable* b) {
    const auto* ra = find(a);
    const auto* rb = find(b);
    if (ra == rb) {
      return;
    }
    // The higher level (nearer the top-level plan) names the class.
    if (levelOf(ra) >= levelOf(rb)) {
      parent_[rb] = ra;
    } else {
      parent_[ra] = rb;
    }
  }
  std::vector<const model::Variable*> members(const model::Variable* representative) {
    std::vector<const model::Variable*> out;
    for (const auto& [v, level] : level_) {
      if (find(v) == representative) {
        out.push_back(v);
      }
    }
    std::sort(out.begin(), out.end(), [](const auto* a, const auto* b) { return a->id < b->id; });
    return out;
  }

 private:
  std::size_t levelOf(const model::Variable* v) const {
    const auto it = level_.find(v);
    return it == level_.end() ? 0 : it->second;
  }
  std::map<const model::Variable*, std::size_t> level_;
  std::map<const model::Variable*, const model::Variable*> parent_;
};

std::vector<Level> pathOf(const RunningPlan& behaviour) {
  std::vector<Level> levels;
  for (const RunningPlan* n = &behaviour; n != nullptr; n = n->parent()) {
    levels.push_back({&n->abstractPlan(), n, false});
    if (n->planType() != nullptr) {
      levels.push_back({n->planType(), n, true});
    }
  }
  return levels;
}

void joinBindings(const std::vector<Level>& levels, BindingClasses& classes) {
  const auto unite = [&](const model::VariableBinding& b) {
    if (b.variable != nullptr && b.subVariable != nullptr && classes.known(b.variable) &&
        classes.known(b.subVariable)) {
      classes.unite(b.variable, b.subVariable);
    }
  };
  for (const auto& level : levels) {
    const RunningPlan& n = *level.node;
    if (level.planTypeLevel) {
      for (const auto& b : n.planType()->bindings) {
        if (b.subPlan == n.plan()) {
          unite(b);
        }
      }
      continue;
    }
    const RunningPlan* parent = n.parent();
    if (parent == nullptr || parent->state() == nullptr) {
      continue;
    }
    const model::AbstractPlan* inState = n.planType() != nullptr
                                             ? static_cast<const model::AbstractPlan*>(n.planType())
                                             : &n.abstractPlan();
    const model::AbstractPlan* used = n.use() != nullptr ? n.use()->abstractPlan : nullptr;
    for (const auto& b : parent->state()->bindings) {
      if (b.subPlan == inState || (used != nullptr && b.subPlan == used)) {
        unite(b);
      }
    }
  }
}

std::vector<const model::Condition*> activeConditions(const Level& level) {
  std::vector<const model::Condition*> out;
  const auto add = [&](const model::Condition* c) {
    if (c != nullptr && std::find(out.begin(), out.end(), c) == out.end()) {
      out.push_back(c);
    }
  };
  add(level.element->preCondition);
  add(level.element->runtimeCondition);
  if (!level.planTypeLevel) {
    for (const auto* c : level.node->activatedConditions()) {
      add(c);
    }
  }
  return out;
}

}  // namespace

bool hasConstraint(const model::Condition& condition, const ConstraintCode& code) {
  if (code.count(&condition) > 0) {
    return true;
  }
  const bool text = condition.conditionString.find_first_not_of(" \t\r\n") != std::string::npos;
  return text && !condition.pluginName.empty() && condition.pluginName != "DefaultPlugin";
}

std::variant<ComposedProblem, std::string> composeProblem(const CompositionInputs& in) {
  const auto levels = pathOf(in.behaviour);
  BindingClasses classes;
  for (std::size_t i = 0; i < levels.size(); ++i) {
    for (const auto& v : levels[i].element->variables) {
      classes.own(&v, i);
    }
  }
  joinBindings(levels, classes);
  const auto freeKey = [&](const model::Variable* v) { return VarKey{classes.find(v), 0, {}, {}}; };

  // Every active part on the path, from the behaviour up.
  std::vector<PendingPart> parts;
  std::map<VarKey, const model::Quantifier*> quantifierOf;
  for (const auto& level : levels) {
    for (const auto* c : activeConditions(level)) {
      if (!hasConstraint(*c, in.code)) {
        continue;
      }
      PendingPart part{c, describe(*c, *level.element), level.node->path(), {}, {}, {}};
      for (const auto* v : c->variables) {
        if (v == nullptr) {
          continue;
        }
        if (!classes.known(v)) {
          classes.own(v, 0);  // declared by the condition only
        }
        part.variables.push_back(freeKey(v));
        part.names.emplace_back(v->name, part.variables.back());
      }
      for (const auto& q : c->quantifiers) {
        auto agents = in.agentsInScope(*level.node, q);
        std::sort(agents.begin(), agents.end());
        PendingQuantified pending{&q, {}};
        for (const auto agent : agents) {
          std::vector<VarKey> sorts;
          for (const auto& sort : q.sorts) {
            VarKey key{nullptr, q.scopeId, sort, agent};
            quantifierOf.try_emplace(key, &q);
            sorts.push_back(key);
            if (agent == in.self) {
              part.names.emplace_back(sort, key);
            }
          }
          pending.agents.emplace_back(agent, std::move(sorts));
        }
        part.quantified.push_back(std::move(pending));
      }
      parts.push_back(std::move(part));
    }
  }

  // The queried names: a variable of the behaviour, else of a level above, else a sort.
  std::vector<VarKey> queried;
  std::vector<std::vector<VarKey>> queriedCopies;
  for (const auto& name : in.query.variables) {
    std::optional<VarKey> found;
    std::vector<VarKey> copies;
    for (const auto& level : levels) {
      for (const auto& v : level.element->variables) {
        if (v.name == name) {
          found = freeKey(&v);
          break;
        }
      }
      if (found) {
        break;
      }
    }
    if (!found) {
      for (const auto& [key, q] : quantifierOf) {
        if (key.sort == name) {
          copies.push_back(key);
          if (key.agent == in.self) {
            found = key;
          }
        }
      }
    }
    if (!found) {
      return "no variable '" + name + "' for behaviour " + in.behaviour.path() +
             " (not declared by it, by a plan or plantype above it, nor a quantified sort of an "
             "active condition)";
    }
    queried.push_back(*found);
    queriedCopies.push_back(std::move(copies));
  }

  // Keep the parts connected to the queried variables.
  std::set<VarKey> relevant(queried.begin(), queried.end());
  for (const auto& copies : queriedCopies) {
    relevant.insert(copies.begin(), copies.end());
  }
  std::vector<bool> keep(parts.size(), false);
  for (bool grew = true; grew;) {
    grew = false;
    for (std::size_t i = 0; i < parts.size(); ++i) {
      if (keep[i]) {
        continue;
      }
      const auto keys = parts[i].keys();
      if (std::any_of(keys.begin(), keys.end(), [&](const auto& k) { return relevant.count(k); })) {
        keep[i] = true;
        relevant.insert(keys.begin(), keys.end());
        grew = true;
      }
    }
  }

  // The solver's variables, in a stable order: queried first, then as the parts use them.
  ComposedProblem out;
  auto& problem = out.problem;
  problem.self = in.self;
  problem.now = in.now;
  std::map<VarKey, SolverVariable*> made;
  const auto variable = [&](const VarKey& key) -> SolverVariable* {
    if (const auto it = made.find(key); it != made.end()) {
      return it->second;
    }
    VariableDescription d;
    d.index = problem.variables.size();
    SolverResults::Key shareKey;
    if (key.representative != nullptr) {
      d.name = key.representative->name;
      d.variable = key.representative;
      d.aliases = classes.members(key.representative);
      shareKey = {key.representative->id, 0};
      out.ownKeys[d.index] = shareKey;
      problem.teamValues[d.index] = in.results.shared(shareKey);
    } else {
      const auto* q = quantifierOf.at(key);
      d.name = key.sort + "@" + key.agent.toString();
      d.quantifier = q;
      d.sort = key.sort;
      d.agent = key.agent;
      const auto sortIndex = static_cast<std::uint8_t>(
          std::find(q->sorts.begin(), q->sorts.end(), key.sort) - q->sorts.begin());
      shareKey = {q->id, sortIndex};
      if (key.agent == in.self) {
        out.ownKeys[d.index] = shareKey;
      } else {
        for (const auto& known : in.results.shared(shareKey)) {
          if (known.agent == key.agent) {
            problem.teamValues[d.index].push_back(known);
          }
        }
      }
    }
    if (key.representative != nullptr || key.agent == in.self) {
      if (auto previous = in.results.own(shareKey)) {
        problem.previous.emplace(d.index, *previous);
      }
    }
    auto created = in.solver.createVariable(d);
    if (!created) {
      throw StateError("the solver made no variable for " + d.name);
    }
    auto* raw = created.get();
    problem.variables.push_back(std::move(created));
    made.emplace(key, raw);
    return raw;
  };
  for (std::size_t i = 0; i < queried.size(); ++i) {
    out.named.push_back(variable(queried[i]));
    std::vector<SolverVariable*> copies;
    for (const auto& k : queriedCopies[i]) {
      copies.push_back(variable(k));
    }
    out.copies.push_back(std::move(copies));
  }
  problem.queried = out.named;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (!keep[i]) {
      continue;
    }
    const auto& p = parts[i];
    ConstraintPart part;
    part.condition = p.condition;
    part.origin = p.origin;
    part.planPath = p.planPath;
    if (const auto it = in.code.find(p.condition); it != in.code.end()) {
      part.code = it->second;
    }
    for (const auto& k : p.variables) {
      part.variables.push_back(variable(k));
    }
    for (const auto& [name, k] : p.names) {
      part.names.emplace(name, variable(k));
    }
    for (const auto& q : p.quantified) {
      ConstraintPart::Quantified quantified{q.quantifier, {}};
      for (const auto& [agent, sorts] : q.agents) {
        ConstraintPart::AgentVariables a{agent, {}};
        for (const auto& k : sorts) {
          a.sorts.push_back(variable(k));
        }
        quantified.agents.push_back(std::move(a));
      }
      part.quantified.push_back(std::move(quantified));
    }
    problem.parts.push_back(std::move(part));
  }
  return out;
}

}  // namespace knowteam::engine

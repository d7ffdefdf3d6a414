#include "knowteam/engine/runtime/StandardLibrary.hpp"

#include <algorithm>

#include "knowteam/engine/runtime/RunningPlan.hpp"

namespace knowteam::engine {

namespace {

// Child statuses of the running plan a condition guards (for a transition: its state's
// children). "All" over no children is false: an empty state has nothing that succeeded.
class ChildStatusCondition final : public Condition {
 public:
  ChildStatusCondition(PlanStatus status, bool all) : status_(status), all_(all) {}
  bool evaluate(const ConditionContext& c) override {
    const auto& children = c.plan.children();
    const auto is = [this](const auto& child) { return child->status() == status_; };
    if (all_) {
      return !children.empty() && std::all_of(children.begin(), children.end(), is);
    }
    return std::any_of(children.begin(), children.end(), is);
  }

 private:
  PlanStatus status_;
  bool all_;
};

class ConstantCondition final : public Condition {
 public:
  explicit ConstantCondition(bool value) : value_(value) {}
  bool evaluate(const ConditionContext&) override { return value_; }

 private:
  bool value_;
};

// Looks a key up in the inputs mapped to the condition, then the plan's blackboard, then the
// world blackboard.
std::optional<nlohmann::json> lookup(const ConditionContext& c, const std::string& key) {
  if (const auto it = c.inputs.find(key); it != c.inputs.end()) {
    return it->second;
  }
  if (auto v = c.plan.blackboard().get(key)) {
    return v;
  }
  return c.world.get(key);
}

std::string stringInput(const ConditionContext& c, const std::string& name) {
  const auto it = c.inputs.find(name);
  if (it != c.inputs.end() && it->second.is_string()) {
    return it->second.get<std::string>();
  }
  return c.condition.conditionString;
}

class IsSetCondition final : public Condition {
 public:
  bool evaluate(const ConditionContext& c) override {
    const auto key = stringInput(c, "key");
    return !key.empty() && lookup(c, key).has_value();
  }
};

class IsEqualCondition final : public Condition {
 public:
  bool evaluate(const ConditionContext& c) override {
    const auto key = stringInput(c, "key");
    const auto value = c.inputs.find("value");
    const auto actual = key.empty() ? std::nullopt : lookup(c, key);
    return actual && value != c.inputs.end() && *actual == value->second;
  }
};

class Succeed final : public Behaviour {
 public:
  void run(BehaviourContext& c) override { c.succeed(); }
};

class Fail final : public Behaviour {
 public:
  void run(BehaviourContext& c) override { c.fail(); }
};

class Idle final : public Behaviour {
 public:
  void run(BehaviourContext&) override {}
};

class RunFor final : public Behaviour {
 public:
  void run(BehaviourContext& c) override {
    const auto seconds = c.parameter("seconds", 1.0);
    const double s = seconds.is_number() ? seconds.get<double>() : 1.0;
    if (c.clock().now() - c.startTime() >= fromSeconds(s)) {
      if (c.parameter("outcome", "success") == "fail") {
        c.fail();
      } else {
        c.succeed();
      }
    }
  }
};

class WaitFor final : public Behaviour {
 public:
  void run(BehaviourContext& c) override {
    const auto key = c.parameter("key", "");
    if (!key.is_string() || key.get<std::string>().empty()) {
      c.fail();  // misconfigured: nothing to wait for
      return;
    }
    const auto k = key.get<std::string>();
    auto actual = c.blackboard().get(k);
    if (!actual) {
      actual = c.world().get(k);
    }
    const auto expected = c.parameter("value");
    if (actual && (expected.is_null() || *actual == expected)) {
      c.succeed();
      return;
    }
    const auto timeout = c.parameter("timeout");
    if (timeout.is_number() &&
        c.clock().now() - c.startTime() >= fromSeconds(timeout.get<double>())) {
      c.fail();
    }
  }
};

class SetValue final : public Behaviour {
 public:
  void run(BehaviourContext& c) override {
    const auto key = c.parameter("key", "");
    if (!key.is_string() || key.get<std::string>().empty()) {
      c.fail();
      return;
    }
    c.world().set(key.get<std::string>(), c.parameter("value", true));
    c.succeed();
  }
};

template <typename T, typename... Args>
ImplementationRegistry::BehaviourFactory behaviour(Args... args) {
  return [args...] { return std::make_unique<T>(args...); };
}

}  // namespace

nlohmann::json BehaviourContext::parameter(const std::string& key, nlohmann::json fallback) const {
  if (const auto it = parameters_.find(key); it != parameters_.end()) {
    return it->second;
  }
  if (auto v = blackboard_->get(key)) {
    return *v;
  }
  return fallback;
}

void addStandardConditions(ImplementationRegistry& r) {
  const auto child = [&r](const char* name, PlanStatus status, bool all) {
    r.addCondition(name,
                   [status, all] { return std::make_unique<ChildStatusCondition>(status, all); });
  };
  child("AnyChildSuccess", PlanStatus::Success, false);
  child("AllChildSuccess", PlanStatus::Success, true);
  child("AnyChildFailure", PlanStatus::Failed, false);
  child("AllChildFailure", PlanStatus::Failed, true);
  for (const char* name : {"AlwaysTrue", "AlwaysTrueCondition", "DefaultCondition"}) {
    r.addCondition(name, [] { return std::make_unique<ConstantCondition>(true); });
  }
  for (const char* name : {"AlwaysFalse", "AlwaysFalseCondition"}) {
    r.addCondition(name, [] { return std::make_unique<ConstantCondition>(false); });
  }
  r.addCondition("IsSet", [] { return std::make_unique<IsSetCondition>(); });
  r.addCondition("IsEqual", [] { return std::make_unique<IsEqualCondition>(); });
}

void addGenericBehaviours(ImplementationRegistry& r) {
  r.addBehaviour("Succeed", behaviour<Succeed>());
  r.addBehaviour("Fail", behaviour<Fail>());
  r.addBehaviour("Idle", behaviour<Idle>());
  r.addBehaviour("RunFor", behaviour<RunFor>());
  r.addBehaviour("WaitFor", behaviour<WaitFor>());
  r.addBehaviour("SetValue", behaviour<SetValue>());
}

}  // namespace knowteam::engine

#include "TransportBehaviours.hpp"

#include <functional>
#include <memory>

#include "knowteam/servicerobots/agent/RobotAgent.hpp"

namespace knowteam::servicerobots::agent {

namespace {

using engine::BehaviourContext;

class WaitForTask final : public engine::Behaviour {
 public:
  explicit WaitForTask(RobotAgent& r) : robot_(r) {}
  void run(BehaviourContext&) override { robot_.setActivity("WaitForTask"); }

 private:
  RobotAgent& robot_;
};

class Search final : public engine::Behaviour {
 public:
  explicit Search(RobotAgent& r) : robot_(r) {}
  void initialise(BehaviourContext&) override { robot_.beginSearch(); }
  void run(BehaviourContext&) override {
    robot_.setActivity("Search");
    robot_.searchStep();
  }

 private:
  RobotAgent& robot_;
};

// Move.beh, parameter goal: "cup" (MoveClose) or "destination" (MoveDestination).
class Move final : public engine::Behaviour {
 public:
  explicit Move(RobotAgent& r) : robot_(r) {}
  void initialise(BehaviourContext& c) override {
    toCup_ = c.parameter("goal", "cup").get<std::string>() == "cup";
  }
  void run(BehaviourContext&) override {
    robot_.setActivity(toCup_ ? "Move cup" : "Move destination");
    robot_.moveStep(toCup_);
  }

 private:
  RobotAgent& robot_;
  bool toCup_ = true;
};

// Manipulate.beh, parameter action: "pickup" or "putdown".
class Manipulate final : public engine::Behaviour {
 public:
  explicit Manipulate(RobotAgent& r) : robot_(r) {}
  void initialise(BehaviourContext& c) override {
    pickUp_ = c.parameter("action", "pickup").get<std::string>() == "pickup";
  }
  void run(BehaviourContext&) override {
    robot_.setActivity(pickUp_ ? "Manipulate pickup" : "Manipulate putdown");
    if (pickUp_)
      robot_.pickUpStep();
    else
      robot_.putDownStep();
  }

 private:
  RobotAgent& robot_;
  bool pickUp_ = true;
};

class RobotCondition final : public engine::Condition {
 public:
  explicit RobotCondition(std::function<bool()> test) : test_(std::move(test)) {}
  bool evaluate(const engine::ConditionContext&) override { return test_(); }

 private:
  std::function<bool()> test_;
};

template <typename B>
void behaviour(engine::ImplementationRegistry& registry, const char* name, RobotAgent& robot) {
  registry.addBehaviour(name, [&robot] { return std::make_unique<B>(robot); });
}

void condition(engine::ImplementationRegistry& registry, const char* name, RobotAgent& robot,
               bool (RobotAgent::*test)() const) {
  registry.addCondition(name, [&robot, test] {
    return std::make_unique<RobotCondition>([&robot, test] { return (robot.*test)(); });
  });
}

bool noTask(const RobotAgent& r) {
  return !r.hasTask();
}

}  // namespace

void addTransportImplementations(engine::ImplementationRegistry& registry, RobotAgent& robot) {
  behaviour<WaitForTask>(registry, "WaitForTask", robot);
  behaviour<Search>(registry, "Search", robot);
  behaviour<Move>(registry, "Move", robot);
  behaviour<Manipulate>(registry, "Manipulate", robot);
  condition(registry, "HasTask", robot, &RobotAgent::hasTask);
  registry.addCondition("NoTask", [&robot] {
    return std::make_unique<RobotCondition>([&robot] { return noTask(robot); });
  });
  condition(registry, "CupFound", robot, &RobotAgent::cupFound);
  condition(registry, "CupLost", robot, &RobotAgent::cupLost);
  condition(registry, "CupInReach", robot, &RobotAgent::cupInReach);
  condition(registry, "HoldingCup", robot, &RobotAgent::holdingCup);
  condition(registry, "AtDestination", robot, &RobotAgent::atDestination);
  condition(registry, "AwayFromDestination", robot, &RobotAgent::awayFromDestination);
  condition(registry, "TaskDone", robot, &RobotAgent::taskDone);
  condition(registry, "CupDropped", robot, &RobotAgent::cupDropped);
}

}  // namespace knowteam::servicerobots::agent

// The tidy-up team's plugin: what is truly this team's own. Two behaviours (Patrol, Carry) and
// one world-model node (Watcher: what a robot sees in the room it is in). Everything else the
// team does comes from the runtime: the ASP condition Misplaced, the CSP query of SolveQuery,
// the knowledge base, the speech acts, the team network.
#include <nlohmann/json.hpp>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "knowteam/agent/Agent.hpp"
#include "knowteam/agent/Plugin.hpp"
#include "knowteam/core/ConfigNode.hpp"
#include "knowteam/engine/runtime/Behaviour.hpp"
#include "knowteam/kb/KnowledgeBase.hpp"
#include "knowteam/worldmodel/NodeRegistry.hpp"
#include "knowteam/worldmodel/WorldModel.hpp"

namespace tidyup {

using knowteam::agent::Agent;
using nlohmann::json;

// The names of the first argument of every atom matching `templates` in the latest solve.
std::vector<std::string> firstArguments(Agent& agent, const char* templates) {
  std::vector<std::string> names;
  const auto answer = agent.knowledge().filter(knowteam::kb::FilterQuery::parse(templates));
  for (const auto& atom : answer.inAll) {
    names.push_back(atom.arguments()[0].to_string());
  }
  return names;
}

// Walks the rooms the knowledge base knows, one room per run, and tells the world model where it
// is (buffer `position`): the Watcher node turns that into sightings.
class Patrol : public knowteam::engine::Behaviour {
 public:
  explicit Patrol(Agent& agent) : agent_(agent) {}

  void run(knowteam::engine::BehaviourContext&) override {
    const auto rooms = firstArguments(agent_, "room(wildcard)");
    if (rooms.empty()) {
      return;  // the knowledge base has not been solved yet
    }
    const std::string& room = rooms[next_++ % rooms.size()];
    agent_.log().info("patrols the {}", room);
    agent_.worldModel()
        .buffer<json>("position")
        .add(json{{"robot", agent_.name()}, {"room", room}});
  }

 private:
  Agent& agent_;
  std::size_t next_ = 0;
};

// Carries the misplaced thing to the drop point on the world blackboard (SolveQuery's `dropAt`)
// for `seconds`, then tells the world model it is delivered (buffer `delivered`), which makes
// the external delivered(Thing) true: the thing is no longer misplaced.
class Carry : public knowteam::engine::Behaviour {
 public:
  explicit Carry(Agent& agent) : agent_(agent) {}

  void initialise(knowteam::engine::BehaviourContext& context) override {
    const auto things = firstArguments(agent_, "destination(wildcard, wildcard)");
    thing_ = things.empty() ? "" : things.front();
    const auto drop = context.world().get("dropAt").value_or(json::object());
    agent_.log().info("carries {} to the shelf at ({:.1f}, {:.1f})", thing_, drop.value("X", 0.0),
                      drop.value("Y", 0.0));
  }

  void run(knowteam::engine::BehaviourContext& context) override {
    const double seconds = context.parameter("seconds", 2.0).get<double>();
    if (knowteam::toSeconds(context.clock().now() - context.startTime()) < seconds) {
      return;
    }
    if (!thing_.empty()) {
      agent_.worldModel().buffer<json>("delivered").add(json{{"thing", thing_}});
      agent_.log().info("delivered {}", thing_);
    }
    context.succeed();
  }

 private:
  Agent& agent_;
  std::string thing_;
};

// What the robot sees: the things of the flat (params.things: thing -> room) in the room it
// reports in `position`, as sightings {thing, room}.
class Watcher : public knowteam::worldmodel::Node {
 public:
  explicit Watcher(std::map<std::string, std::string> things) : things_(std::move(things)) {}

  void run(knowteam::worldmodel::NodeContext& context) override {
    const auto position = context.input<json>("position").newestValidValue();
    if (!position) {
      return;
    }
    const std::string room = position->value("room", "");
    for (const auto& [thing, where] : things_) {
      if (where == room) {
        context.output<json>("sightings").add(json{{"thing", thing}, {"room", room}});
      }
    }
  }

 private:
  std::map<std::string, std::string> things_;
};

void registerTidyUp(knowteam::agent::PluginRegistrar& plugin) {
  Agent& agent = plugin.agent();
  plugin.implementations().addBehaviour("Patrol",
                                        [&agent] { return std::make_unique<Patrol>(agent); });
  plugin.implementations().addBehaviour("Carry",
                                        [&agent] { return std::make_unique<Carry>(agent); });
  plugin.nodes().add("watcher", [](const knowteam::ConfigNode& params) {
    return std::make_unique<Watcher>(params["things"].asStringMap());
  });
}

}  // namespace tidyup

KNOWTEAM_PLUGIN(tidyup::registerTidyUp);

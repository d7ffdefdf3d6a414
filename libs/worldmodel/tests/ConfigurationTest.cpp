// The `worldModel:` section of an agent configuration: buffers, mappings and plugin node types
// built from it, and errors that name the file, line and key.
#include <gtest/gtest.h>

#include "knowteam/core/ConfigNode.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/core/SimulatedClock.hpp"
#include "knowteam/engine/runtime/Blackboard.hpp"
#include "knowteam/kb/KnowledgeBase.hpp"
#include "knowteam/worldmodel/NodeRegistry.hpp"
#include "knowteam/worldmodel/WorldModel.hpp"

using namespace knowteam;
using namespace knowteam::worldmodel;
using namespace std::chrono_literals;
using nlohmann::json;

namespace {

// A plugin's node type: the sighting nearest to a point (params x, y) becomes the target.
class NearestCup final : public Node {
 public:
  NearestCup(double x, double y) : x_(x), y_(y) {}
  void run(NodeContext& context) override {
    std::optional<json> best;
    double bestDistance = 0;
    for (const auto& e : context.input<json>("sightings").validEntries(context.now())) {
      const double dx = e.value["x"].get<double>() - x_;
      const double dy = e.value["y"].get<double>() - y_;
      if (!best || dx * dx + dy * dy < bestDistance) {
        best = e.value;
        bestDistance = dx * dx + dy * dy;
      }
    }
    if (best) {
      context.output<json>("target").add((*best)["cup"]);
    }
  }

 private:
  double x_, y_;
};

NodeRegistry registryWithPlugin() {
  auto registry = NodeRegistry::withStandardNodes();
  registry.add("nearestCup", [](const ConfigNode& params) {
    params.allowOnly({"x", "y"});
    return std::make_unique<NearestCup>(params["x"].asNumber(), params["y"].asNumber());
  });
  return registry;
}

constexpr const char* kGood = R"yaml(worldModel:
  buffers:
    - {name: sightings, capacity: 32, maxAgeSeconds: 5}
    - {name: target, capacity: 1}
    - {name: pose, capacity: 4, maxAgeSeconds: 0.5}
  nodes:
    - {name: seen, type: external, buffer: sightings, key: cup, atom: "seen({cup},{colour},{x},{y})"}
    - name: tracker
      type: nearestCup
      inputs: [sightings]
      outputs: [target]
      trigger: {rate: 10}
      params: {x: 0, y: 0}
    - {name: pose, type: blackboard, buffer: pose, key: pose}
)yaml";

struct Configuration : ::testing::Test {
  Configuration() {
    kb.add("base", {},
           "cup(c1;c2). colour(red;blue). "
           "#external seen(C,Col,X,Y) : cup(C), colour(Col), X=0..9, Y=0..9.");
    kb.ground("base");
  }

  void configure(const std::string& text) {
    const auto root = ConfigNode::parse(text, "robot.yaml");
    model.configure(root["worldModel"], registry);
  }

  // The InputError that configuring `text` throws; fails the test when it throws none.
  InputError errorOf(const std::string& text) {
    try {
      WorldModel fresh(clock, {&kb, &board});
      const auto root = ConfigNode::parse(text, "robot.yaml");
      fresh.configure(root["worldModel"], registry);
    } catch (const InputError& e) {
      return e;
    }
    ADD_FAILURE() << "no error for:\n" << text;
    return InputError("none");
  }

  SimulatedClock clock;
  kb::KnowledgeBase kb;
  engine::Blackboard board;
  NodeRegistry registry = registryWithPlugin();
  WorldModel model{clock, {&kb, &board}};
};

std::string worldModel(const std::string& buffers, const std::string& nodes) {
  return "worldModel:\n  buffers:\n" + buffers + "  nodes:\n" + nodes;
}

}  // namespace

TEST_F(Configuration, BuildsBuffersMappingsAndPluginNodes) {
  configure(kGood);
  EXPECT_EQ(model.bufferNames(), (std::vector<std::string>{"pose", "sightings", "target"}));
  auto& sightings = model.buffer<json>("sightings");
  EXPECT_EQ(sightings.capacity(), 32u);
  EXPECT_EQ(sightings.maxAge(), 5s);
  EXPECT_EQ(model.buffer<json>("target").maxAge(), Duration::zero());
  EXPECT_EQ(model.buffer<json>("pose").maxAge(), 500ms);
  EXPECT_EQ(model.statistics("tracker").trigger, Trigger::rate(10));
  EXPECT_EQ(model.statistics("seen").trigger, Trigger::newInput());

  sightings.add({{"cup", "c1"}, {"colour", "red"}, {"x", 5}, {"y", 5}});
  sightings.add({{"cup", "c2"}, {"colour", "blue"}, {"x", 1}, {"y", 2}});
  model.buffer<json>("pose").add({{"x", 0.5}});
  model.step();
  kb.solve();
  EXPECT_EQ(kb.truthValue(Clingo::parse_term("seen(c1,red,5,5)")), kb::Truth::True);
  EXPECT_EQ(kb.truthValue(Clingo::parse_term("seen(c2,blue,1,2)")), kb::Truth::True);
  EXPECT_EQ(model.buffer<json>("target").newest()->value, "c2");
  EXPECT_EQ(board.get("pose"), (json{{"x", 0.5}}));
}

TEST_F(Configuration, TriggersAreNewInputOnDemandOrARate) {
  configure(
      worldModel("    - {name: a, capacity: 1}\n    - {name: b, capacity: 1}\n"
                 "    - {name: c, capacity: 1}\n",
                 "    - {name: n1, type: nearestCup, inputs: a, outputs: b, "
                 "trigger: onDemand, params: {x: 0, y: 0}}\n"
                 "    - {name: n2, type: nearestCup, inputs: [b], outputs: [c], "
                 "trigger: newInput, params: {x: 0, y: 0}}\n"));
  EXPECT_EQ(model.statistics("n1").trigger, Trigger::onDemand());
  EXPECT_EQ(model.statistics("n2").trigger, Trigger::newInput());
  EXPECT_EQ(model.runOrder(), (std::vector<std::string>{"n1", "n2"}));
}

TEST_F(Configuration, AnUnknownKeyIsAnErrorAtItsLine) {
  const auto e =
      errorOf(worldModel("    - name: sightings\n      capacity: 3\n      maxAge: 5\n", ""));
  EXPECT_EQ(e.where().file, "robot.yaml");
  EXPECT_EQ(e.where().line, 5u);
  EXPECT_NE(std::string(e.what()).find("robot.yaml:5:"), std::string::npos) << e.what();
  EXPECT_NE(e.message().find("unknown key 'maxAge'"), std::string::npos) << e.what();

  const auto e2 = errorOf(worldModel("    - {name: s, capacity: 3}\n",
                                     "    - {name: m, type: external, buffer: s, atom: \"p\", "
                                     "atoms: x}\n"));
  EXPECT_EQ(e2.where().line, 5u);
  EXPECT_NE(e2.message().find("unknown key 'atoms'"), std::string::npos) << e2.what();

  const auto e3 = errorOf("worldModel:\n  buffer: []\n");
  EXPECT_EQ(e3.where().line, 2u);
  EXPECT_NE(e3.message().find("did you mean 'buffers'"), std::string::npos) << e3.what();
}

TEST_F(Configuration, AnUnknownNodeTypeIsAnErrorAtItsLineNamingTheKnownTypes) {
  const auto e = errorOf(worldModel("    - {name: s, capacity: 3}\n",
                                    "    - name: tracker\n      type: nearestCupp\n"));
  EXPECT_EQ(e.where().line, 6u);
  EXPECT_EQ(e.where().column, 13u);
  EXPECT_EQ(e.where().element, "worldModel.nodes[0].type");
  EXPECT_NE(e.message().find(
                "unknown node type 'nearestCupp' (known: blackboard, external, facts, nearestCup)"),
            std::string::npos)
      << e.what();
}

TEST_F(Configuration, ABadCapacityIsAnErrorAtItsLine) {
  for (const char* capacity : {"0", "-3", "many", "2.5", "5000000"}) {
    const auto e =
        errorOf(worldModel(std::string("    - name: s\n      capacity: ") + capacity + "\n", ""));
    EXPECT_EQ(e.where().line, 4u) << capacity << ": " << e.what();
    EXPECT_EQ(e.where().element, "worldModel.buffers[0].capacity") << e.what();
  }
  const auto e = errorOf(worldModel("    - {name: s}\n", ""));
  EXPECT_NE(e.message().find("missing key 'capacity'"), std::string::npos) << e.what();
  const auto age = errorOf(worldModel("    - {name: s, capacity: 1, maxAgeSeconds: -1}\n", ""));
  EXPECT_EQ(age.where().element, "worldModel.buffers[0].maxAgeSeconds") << age.what();
}

TEST_F(Configuration, GraphErrorsAreReportedAtTheNodesLine) {
  const auto unknown = errorOf(
      worldModel("    - {name: s, capacity: 3}\n",
                 "    - {name: seen, type: external, buffer: sightings, atom: \"seen({cup})\"}\n"));
  EXPECT_EQ(unknown.where().line, 5u);
  EXPECT_NE(unknown.message().find("reads buffer 'sightings', which no one declared"),
            std::string::npos)
      << unknown.what();

  const auto twice = errorOf(worldModel(
      "    - {name: s, capacity: 3}\n    - {name: t, capacity: 3}\n",
      "    - {name: a, type: nearestCup, inputs: [s], outputs: [t], params: {x: 0, y: 0}}\n"
      "    - {name: b, type: nearestCup, inputs: [s], outputs: [t], params: {x: 0, y: 0}}\n"));
  EXPECT_EQ(twice.where().line, 7u);
  EXPECT_NE(twice.message().find("written by node 'a' already"), std::string::npos) << twice.what();
}

TEST_F(Configuration, MappingErrorsNameTheKey) {
  const auto atom = errorOf(worldModel(
      "    - {name: s, capacity: 3}\n",
      "    - name: seen\n      type: external\n      buffer: s\n      atom: \"seen({cup)\"\n"));
  EXPECT_EQ(atom.where().line, 8u);
  EXPECT_EQ(atom.where().element, "worldModel.nodes[0].atom");

  const auto trigger = errorOf(
      worldModel("    - {name: s, capacity: 3}\n",
                 "    - {name: seen, type: external, buffer: s, atom: p, trigger: {rate: 0}}\n"));
  EXPECT_EQ(trigger.where().element, "worldModel.nodes[0].trigger.rate") << trigger.what();

  const auto word = errorOf(
      worldModel("    - {name: s, capacity: 3}\n",
                 "    - {name: seen, type: external, buffer: s, atom: p, trigger: sometimes}\n"));
  EXPECT_NE(word.message().find("newInput, onDemand or {rate: <hz>}"), std::string::npos)
      << word.what();

  const auto pluginParams = errorOf(worldModel(
      "    - {name: s, capacity: 3}\n    - {name: t, capacity: 3}\n",
      "    - {name: a, type: nearestCup, inputs: [s], outputs: [t], params: {x: 0, z: 0}}\n"));
  EXPECT_EQ(pluginParams.where().element, "worldModel.nodes[0].params.z") << pluginParams.what();
}

TEST_F(Configuration, AMappingThatNeedsAMissingSinkIsAnError) {
  WorldModel withoutSinks(clock, {});
  const auto root = ConfigNode::parse(
      worldModel("    - {name: s, capacity: 3}\n",
                 "    - {name: seen, type: external, buffer: s, atom: \"seen({cup})\"}\n"),
      "robot.yaml");
  try {
    withoutSinks.configure(root["worldModel"], registry);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("needs a knowledge base"), std::string::npos) << e.what();
    EXPECT_EQ(e.where().line, 5u);
  }
}

TEST(NodeRegistry, RefusesATypeRegisteredTwice) {
  auto registry = NodeRegistry::withStandardNodes();
  EXPECT_EQ(registry.types(), (std::vector<std::string>{"blackboard", "external", "facts"}));
  EXPECT_THROW(registry.add("external", [](const ConfigNode&) { return nullptr; }), StateError);
}

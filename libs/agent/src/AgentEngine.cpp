// The agent's engine: plans, implementations (standard library, knowledge behaviours, ASP
// conditions, plugins), solvers, and the team channel.
#include "AgentParts.hpp"
#include "knowteam/engine/io/PlanLoader.hpp"
#include "knowteam/solvers/asp/AspCondition.hpp"
#include "knowteam/solvers/asp/AspSolver.hpp"
#include "knowteam/solvers/csp/CspEngineSolver.hpp"
#include "knowteam/solvers/simple/SimpleSolver.hpp"

namespace knowteam::agent {

namespace {

std::unique_ptr<engine::model::Model> loadPlans(const PlansConfig& plans, const Logger& log) {
  auto loaded = engine::io::PlanLoader().load(plans.folders);
  for (const auto& d : loaded.diagnostics) {
    if (!d.isError()) {
      log.warn("{}", d.toString());
    }
  }
  return loaded.takeModel("the plans in " +
                          (plans.folders.empty() ? std::string() : plans.folders.front().string()));
}

engine::EngineOptions engineOptions(const AgentConfig& config) {
  const PlansConfig& p = *config.plans;
  engine::EngineOptions o;
  o.agent = config.identity.id;
  o.agentName = config.name;
  o.masterPlan = p.master;
  o.role = p.role;
  o.capabilities = p.capabilities;
  o.placeholders = p.placeholders;
  o.threading = p.threading;
  o.poolThreads = p.poolThreads;
  o.defaultBehaviour = p.defaultBehaviour;
  o.defaultCondition = p.defaultCondition;
  if (config.network) {
    o.agentTimeout = config.network->agentTimeout;
    o.announcePeriod = config.network->announcePeriod;
  }
  return o;
}

// `plans.bindings`: the model's element NAME runs the generic behaviour or standard condition.
void addBindings(engine::ImplementationRegistry& registry, const PlansConfig& plans,
                 const std::string& file) {
  for (const auto& [name, generic] : plans.bindings) {
    if (!registry.bind(name, generic)) {
      throw InputError(
          "no generic behaviour or standard condition '" + generic + "' for '" + name + "'",
          Location(file, 0, 0, "plans.bindings." + name));
    }
  }
}

// A condition written for the CSP or the simple solver constrains the values a query finds
// (thesis §6.2); as a condition of its own it holds, unless domain code implements it.
void addConstraintConditions(engine::ImplementationRegistry& registry,
                             const engine::model::Model& model) {
  const auto* holds = registry.findCondition({"AlwaysTrue"});
  for (const auto* c : model.conditions()) {
    if (c->pluginName != "CSP" && c->pluginName != "Simple") {
      continue;
    }
    if (registry.findCondition({c->name, std::to_string(c->id)}) == nullptr) {
      registry.addCondition(std::to_string(c->id), *holds);
    }
  }
}

}  // namespace

std::vector<std::string> AgentParts::registerImplementations(Agent& agent) {
  registry = engine::ImplementationRegistry::withStandardLibrary();
  KnowledgeServices services{
      knowledge.get(), speech.get(), config.dialogue ? &config.dialogue->peers : nullptr,
      nullptr,         &replies,     nullptr};
  if (config.network) {
    services.publish = [this](const std::string& topic, const std::string& payload) {
      publishTopic(topic, payload);
    };
  }
  registerKnowledgeBehaviours(registry, services);
  nodes = std::make_unique<worldmodel::NodeRegistry>(worldmodel::NodeRegistry::withStandardNodes());
  plugins = std::make_unique<PluginLoader>();
  PluginRegistrar registrar(registry, *nodes, agent);
  std::vector<std::string> problems = plugins->load(config.plugins, registrar);
  for (const auto& r : seams.registrations) {
    r(registrar);
  }
  if (config.plans) {
    model = loadPlans(*config.plans, log);
    addBindings(registry, *config.plans, config.file.string());
    solvers::asp::registerAspConditions(registry, *model, *knowledge);
    addConstraintConditions(registry, *model);
  }
  return problems;
}

// The engine binds every implementation when it is built (against the TeamLink: nothing is
// bound yet); what it misses joins the plugins' problems in one PluginError.
void AgentParts::buildEngine(std::vector<std::string> problems) {
  if (config.plans) {
    engine::EngineSeams engineSeams;
    if (config.network || seams.teamChannel != nullptr) {
      engineSeams.teamChannel = &link;
    }
    try {
      engine = std::make_unique<engine::Engine>(*model, registry, *clock, engineOptions(config),
                                                log.child("engine"), engineSeams);
    } catch (const engine::MissingImplementationError& e) {
      for (auto& line : missingLines(e)) {
        problems.push_back(std::move(line));
      }
    }
  }
  if (!problems.empty()) {
    engine.reset();
    throw PluginError(problems, config.plugins);
  }
  if (!engine) {
    return;
  }
  engine->registerSolver("asp", std::make_shared<solvers::asp::AspSolver>(*knowledge));
  engine->registerSolver("csp", std::make_shared<solvers::csp::CspEngineSolver>());
  engine->registerSolver("simple", std::make_shared<solvers::simple::SimpleSolver>());
}

void AgentParts::openTeamChannel() {
  if (seams.teamChannel != nullptr) {
    channel = seams.teamChannel;
  } else if (config.network) {
    net::NetworkTeamChannelOptions o;
    o.name = config.name;
    o.bind = config.network->bind;
    o.peers = config.network->peers;
    o.groups = config.network->groups;
    o.curveTeamKey = config.teamKey;
    o.topics = config.network->topics;
    o.logger = log.child("team");
    ownChannel = std::make_unique<net::NetworkTeamChannel>(*net, o);
    ownChannel->setTopicReceiver(
        [this](const std::string& topic, AgentId sender, const std::string& payload) {
          receiveTopic(topic, sender, payload);
        });
    channel = ownChannel.get();
    for (const auto& a : ownChannel->bound()) {
      bound.push_back(a);
    }
  }
  if (channel != nullptr && engine) {
    link.open(*channel);
  }
}

}  // namespace knowteam::agent

namespace knowteam::agent {

void AgentParts::publishTopic(const std::string& topic, const std::string& payload) {
  if (!ownChannel) {
    throw StateError("the team network is not open yet (start() or step() opens it)",
                     Location::ofElement(config.name));
  }
  ownChannel->publishTopic(topic, config.identity.id, payload);
}

// A teammate's Publish goes into the world-model buffer of the topic's name (checked to exist
// when the agent was built); what is no JSON is dropped with a warning.
void AgentParts::receiveTopic(const std::string& topic, AgentId sender,
                              const std::string& payload) {
  try {
    worldModel->buffer<nlohmann::json>(topic).add(nlohmann::json::parse(payload));
  } catch (const std::exception& e) {
    log.warn("dropped a message on topic {} from {}: {}", topic, sender.toString(), e.what());
  }
}

}  // namespace knowteam::agent

// The Agent facade: builds its parts, starts and stops them, and hands them out.
#include "knowteam/agent/Agent.hpp"

#include "AgentParts.hpp"
#include "knowteam/core/SimulatedClock.hpp"
#include "knowteam/core/SystemClock.hpp"

namespace knowteam::agent {

namespace {

LogLevel levelOf(const std::string& name) {
  if (name == "trace") {
    return LogLevel::Trace;
  }
  if (name == "debug") {
    return LogLevel::Debug;
  }
  if (name == "warn") {
    return LogLevel::Warn;
  }
  if (name == "error") {
    return LogLevel::Error;
  }
  return LogLevel::Info;
}

Logger defaultLog(const AgentConfig& config) {
  return Logger(config.name, std::make_shared<StreamSink>(), levelOf(config.logLevel));
}

}  // namespace

AgentParts::AgentParts(AgentConfig config_, AgentSeams seams_)
    : config(std::move(config_)), seams(std::move(seams_)) {
  if (config.name.empty()) {
    config.name = config.identity.name;
  }
  log = seams.log ? *seams.log : defaultLog(config);
  if (seams.clock != nullptr) {
    clock = seams.clock;
  } else if (config.simulatedClock) {
    ownClock = std::make_unique<SimulatedClock>();
  } else {
    ownClock = std::make_unique<SystemClock>();
  }
  clock = clock != nullptr ? clock : ownClock.get();
  net = std::make_unique<net::Context>(log.child("net"));
  openKnowledge();
  openSpeech();
}

void AgentParts::assemble(Agent& agent) {
  buildEngine(registerImplementations(agent));
  buildWorldModel();
}

AgentParts::~AgentParts() {
  loop = {};
  // The receive thread no longer reaches the engine or the world model (torn down before the
  // channel); once these return, no call of theirs is running.
  if (channel != nullptr) {
    channel->setReceiver({});
  }
  if (ownChannel) {
    ownChannel->setTopicReceiver({});
  }
  if (speech) {
    speech->stop();
  }
  // The engine's behaviours (plugin code on threads of their own) may write to the world model:
  // they stop before it goes.
  engine.reset();
}

Agent::Agent(AgentConfig config, AgentSeams seams)
    : parts_(std::make_unique<AgentParts>(std::move(config), std::move(seams))) {
  parts_->assemble(*this);
}

Agent::~Agent() {
  stop();
}

void Agent::start() {
  if (parts_->loop.joinable()) {
    return;
  }
  parts_->open();
  parts_->loop = std::jthread([this](std::stop_token stop) { parts_->runLoop(stop); });
}

void Agent::stop() {
  if (parts_->loop.joinable()) {
    parts_->loop.request_stop();
    parts_->loop.join();
  }
}

bool Agent::running() const {
  return parts_->loop.joinable();
}

void Agent::step() {
  if (running()) {
    throw StateError("step() while the agent runs on its own thread", Location::ofElement(name()));
  }
  parts_->cycle();
}

std::uint64_t Agent::cycles() const {
  return parts_->cycles.load();
}

const AgentConfig& Agent::config() const {
  return parts_->config;
}
AgentId Agent::id() const {
  return parts_->config.identity.id;
}
const std::string& Agent::name() const {
  return parts_->config.name;
}
Clock& Agent::clock() {
  return *parts_->clock;
}
const Logger& Agent::log() const {
  return parts_->log;
}
kb::KnowledgeBase& Agent::knowledge() {
  return *parts_->knowledge;
}
worldmodel::WorldModel& Agent::worldModel() {
  if (!parts_->worldModel) {
    throw StateError("the world model is built after the plugins have registered",
                     Location::ofElement(name()));
  }
  return *parts_->worldModel;
}
engine::Blackboard& Agent::world() {
  return parts_->world();
}
engine::Engine* Agent::engine() {
  return parts_->engine.get();
}
const engine::model::Model* Agent::plans() const {
  return parts_->model.get();
}
dialogue::DialogueManager* Agent::dialogue() {
  return parts_->manager.get();
}
dialogue::DialogueAgent* Agent::speech() {
  return parts_->speech.get();
}
dialogue::TaskQueue* Agent::tasks() {
  return parts_->tasks.get();
}
commonsense::ConceptStore* Agent::commonsense() {
  return parts_->commonsense.get();
}
engine::TeamChannel* Agent::team() {
  return parts_->channel;
}
std::vector<std::string> Agent::boundAddresses() const {
  return parts_->bound;
}

}  // namespace knowteam::agent

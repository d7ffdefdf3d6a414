// The agent's cycle: commands, world model, knowledge base, engine — and the loop that runs it.
#include "AgentParts.hpp"

namespace knowteam::agent {

void AgentParts::buildWorldModel() {
  worldmodel::WorldModel::Sinks sinks;
  sinks.knowledge = knowledge.get();
  sinks.blackboard = &world();
  worldModel = std::make_unique<worldmodel::WorldModel>(*clock, sinks, log.child("worldmodel"));
  if (tasks) {
    // The Commands people and teammates give, one entry per task (docs/formats/agent-config.md).
    worldModel->addBuffer<nlohmann::json>("commands", 64, Duration::zero());
  }
  if (config.worldModel) {
    worldModel->configure(*config.worldModel, *nodes);
  }
  for (const auto& topic : config.network ? config.network->topics : std::vector<std::string>{}) {
    if (!worldModel->hasBuffer(topic)) {
      throw InputError("topic '" + topic + "' has no world-model buffer of that name to go into",
                       Location(config.file.string(), 0, 0, "network.topics"));
    }
  }
}

void AgentParts::open() {
  if (opened) {
    return;
  }
  opened = true;
  openSpeechSockets();  // first: boundAddresses() starts with the inbox and the outbox
  openTeamChannel();
}

namespace {

// A Command as the world model holds it: {number, from, name, parameters: {..}}, and each
// parameter also at the top level (unless it is called number, from, name or parameters), so
// that a mapping's atom says {thing} rather than {parameters.thing}.
nlohmann::json commandEntry(const dialogue::QueuedTask& task, const std::string& sender) {
  nlohmann::json entry{{"number", task.number}, {"from", sender}, {"name", task.task.name}};
  nlohmann::json parameters = nlohmann::json::object();
  for (const auto& [k, v] : task.task.parameters) {
    parameters[k] = v;
    if (!entry.contains(k) && k != "parameters") {
      entry[k] = v;
    }
  }
  entry["parameters"] = parameters;
  return entry;
}

}  // namespace

// A task leaves the queue only once it is in the world model: a crash in between hands it on
// again, with the same number.
void AgentParts::takeCommands() {
  if (!tasks || tasks->empty()) {
    return;
  }
  auto& commands = worldModel->buffer<nlohmann::json>("commands");
  while (auto task = tasks->next()) {
    const auto* from = config.dialogue->peers.find(task->from);
    const std::string sender = from != nullptr ? from->name : task->from.toString();
    log.info("task {} from {}: {}", task->number, sender, task->task.name);
    commands.add(commandEntry(*task, sender));
    if (seams.onCommand) {
      seams.onCommand(sender, task->number, task->task.name, task->task.parameters);
    }
    tasks->taken(task->number);
  }
}

void AgentParts::cycle() {
  open();
  replies.deliver(world());
  takeCommands();
  worldModel->step();
  knowledgeCycle->run();
  if (engine) {
    engine->step();
  }
  cycles.fetch_add(1, std::memory_order_relaxed);
}

void AgentParts::runLoop(std::stop_token stop) {
  const double frequency = config.plans ? config.plans->frequency : 30.0;
  const auto period = fromSeconds(1.0 / frequency);
  TimePoint next = clock->now();
  while (!stop.stop_requested()) {
    try {
      cycle();
    } catch (const std::exception& e) {
      log.error("cycle {} failed: {}", cycles.load(), e.what());
    }
    next += period;
    if (next < clock->now()) {
      next = clock->now();  // fell behind: no burst of cycles to catch up
    }
    if (!clock->sleepUntil(next, stop)) {
      return;
    }
  }
}

}  // namespace knowteam::agent

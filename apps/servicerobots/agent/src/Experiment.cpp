#include "knowteam/servicerobots/agent/Experiment.hpp"

#include <chrono>
#include <cmath>
#include <deque>
#include <memory>
#include <ostream>

#include "knowteam/core/Error.hpp"
#include "knowteam/core/SimulatedClock.hpp"
#include "knowteam/servicerobots/ObjectsFile.hpp"
#include "knowteam/servicerobots/Simulator.hpp"
#include "knowteam/servicerobots/TmxLoader.hpp"
#include "knowteam/servicerobots/agent/RobotAgent.hpp"
#include "knowteam/servicerobots/agent/RobotSpeechActs.hpp"

namespace knowteam::servicerobots::agent {

namespace {

// The department's speech acts and the robots' among themselves, carried in this process as
// their Cap'n Proto bytes (dialogue::encode, decode at the receiver), in a fixed order: the
// department's first, then each robot's in id order, every reply right after its request. The
// experiment's participants are known, so no sealing: the bus names the sender to the receiver.
class InProcessDialogue {
 public:
  explicit InProcessDialogue(std::vector<std::unique_ptr<RobotAgent>>& robots) : robots_(robots) {}

  // Delivers `act` to each receiver and returns their replies (for the sender).
  std::vector<dialogue::SpeechAct> deliver(const dialogue::SpeechAct& act,
                                           const dialogue::Peer& from) {
    std::vector<dialogue::SpeechAct> replies;
    const std::vector<std::byte> bytes = dialogue::encode(act);
    ++acts_;
    for (const AgentId receiver : act.receivers) {
      RobotAgent* robot = find(receiver);
      if (!robot)
        throw StateError("a speech act for " + receiver.toString() + ", who is not in the team");
      if (auto reply = robot->receive(dialogue::decode(bytes), from))
        replies.push_back(dialogue::decode(dialogue::encode(*reply)));
    }
    return replies;
  }

  // Every robot's outbox, robots in id order; replies go back to the robot that asked.
  void exchange() {
    for (auto& sender : robots_) {
      const dialogue::Peer from = robotPeer(sender->id());
      for (const auto& act : sender->takeOutbox())
        for (const auto& reply : deliver(act, from))
          sender->receive(reply, robotPeer(static_cast<int>(reply.sender.value())));
    }
  }

  std::uint64_t acts() const { return acts_; }

 private:
  RobotAgent* find(AgentId id) {
    for (auto& r : robots_)
      if (robotAgentId(r->id()) == id)
        return r.get();
    return nullptr;
  }

  std::vector<std::unique_ptr<RobotAgent>>& robots_;
  std::uint64_t acts_ = 0;
};

// The department's act: a Command or an Inform from human 0.
dialogue::SpeechAct departmentAct(std::uint64_t id, int robot, dialogue::Performative p,
                                  dialogue::Content content) {
  dialogue::SpeechAct act;
  act.id = id;
  act.sender = humanAgentId(0);
  act.receivers = {robotAgentId(robot)};
  act.performative = p;
  act.content = std::move(content);
  return act;
}

void expectAccepted(const std::vector<dialogue::SpeechAct>& replies, const char* what) {
  for (const auto& r : replies) {
    const auto* status = std::get_if<dialogue::Status>(&r.content);
    if (!status || !status->accepted)
      throw StateError(std::string("robot ") + r.sender.toString() + " refused the department's " +
                       what + (status ? ": " + status->reason : std::string()));
  }
}

}  // namespace

ExperimentResult runExperiment(const ExperimentOptions& options, const engine::model::Model& plans,
                               const std::function<void(std::size_t)>& progress) {
  if (options.robots < 1)
    throw InputError("the experiment needs at least one robot, not " +
                     std::to_string(options.robots));
  const auto wallStart = std::chrono::steady_clock::now();
  const auto objects =
      options.objects.empty() ? options.map.parent_path() / "Objects.conf" : options.objects;
  World world(loadTmxMap(options.map), loadObjects(objects), objects.string());
  SimulatorOptions so;
  so.seed = options.seed;
  so.openTasks = static_cast<std::size_t>(options.robots);
  Simulator sim(std::move(world), so);
  SimulatedClock clock;

  std::vector<std::unique_ptr<RobotAgent>> robots;
  for (int id = 1; id <= options.robots; ++id) {
    RobotAgentOptions ro;
    ro.robotId = id;
    ro.config = options.config;
    ro.commonsense = options.commonsense;
    for (int t = 1; t <= options.robots; ++t)
      if (t != id)
        ro.teammates.push_back(t);
    robots.push_back(std::make_unique<RobotAgent>(sim.world().map(), plans, clock, ro));
    sim.submit({id, 0, SpawnRobot{}});
  }
  InProcessDialogue dialogue(robots);
  const dialogue::Peer department = humanPeer(0);
  std::uint64_t nextAct = 1;
  // The department teaches every robot (thesis §12.2: "look for cups in the offices"); only the
  // configurations with human knowledge let it change where they search.
  if (!options.lesson.empty())
    for (auto& r : robots)
      expectAccepted(
          dialogue.deliver(departmentAct(nextAct++, r->id(), dialogue::Performative::Inform,
                                         dialogue::Program{options.lesson, false}),
                           department),
          "lesson");

  const std::uint64_t maxTicks = options.maxTicks > 0
                                     ? options.maxTicks
                                     : static_cast<std::uint64_t>(options.tasks + 1) * 30 * 60 *
                                           static_cast<std::uint64_t>(so.ticksPerSecond);
  ExperimentResult result;
  std::deque<TransportTask> waiting;
  std::uint64_t nextCommand = 1;
  const Duration period = sim.tickPeriod();
  sim.tick();
  while (result.tasks.size() < options.tasks) {
    if (sim.ticks() >= maxTicks) {
      result.hitTickLimit = true;
      break;
    }
    for (const auto& e : sim.takeEvents()) {
      if (const auto* given = std::get_if<TaskGiven>(&e.body))
        waiting.push_back(given->task);
      if (const auto* done = std::get_if<TaskCompleted>(&e.body)) {
        result.tasks.push_back({done->taskId, options.config,
                                static_cast<double>(done->ticks) / so.ticksPerSecond,
                                done->agentId});
        if (progress)
          progress(result.tasks.size());
      }
      for (auto& r : robots)
        r->onEvent(e);
    }
    // The department commands idle robots, oldest task first; each robot queues and acknowledges.
    for (auto& r : robots)
      if (r->idle() && !waiting.empty()) {
        expectAccepted(
            dialogue.deliver(departmentAct(nextAct++, r->id(), dialogue::Performative::Command,
                                           transportCommand(waiting.front())),
                             department),
            "task");
        waiting.pop_front();
      }
    const auto perceptions = sim.perceptions();
    for (const auto& p : perceptions) {
      if (p.agentId < 1 || p.agentId > options.robots)
        continue;
      auto& robot = *robots[static_cast<std::size_t>(p.agentId - 1)];
      if (const auto action = robot.step(sim.ticks(), p))
        sim.submit({robot.id(), nextCommand++, *action});
    }
    dialogue.exchange();
    clock.advance(period);
    sim.tick();
  }
  if (result.tasks.size() > options.tasks)
    result.tasks.resize(options.tasks);
  result.ticks = sim.ticks();
  result.speechActs = dialogue.acts();
  result.wallSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  return result;
}

Summary summarise(const std::vector<TaskRecord>& tasks) {
  Summary s;
  s.count = tasks.size();
  if (tasks.empty())
    return s;
  for (const auto& t : tasks)
    s.mean += t.seconds;
  s.mean /= static_cast<double>(tasks.size());
  if (tasks.size() > 1) {
    double sq = 0.0;
    for (const auto& t : tasks)
      sq += (t.seconds - s.mean) * (t.seconds - s.mean);
    s.sd = std::sqrt(sq / static_cast<double>(tasks.size() - 1));
  }
  return s;
}

void writeCsv(std::ostream& out, const std::vector<TaskRecord>& tasks) {
  out << "task,config,seconds,robot\n";
  for (const auto& t : tasks)
    out << t.taskId << ',' << toString(t.config) << ',' << t.seconds << ',' << t.robot << '\n';
}

}  // namespace knowteam::servicerobots::agent

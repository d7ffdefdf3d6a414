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

namespace knowteam::servicerobots::agent {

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
  if (!options.lesson.empty())
    sim.submit({0, 0, Teach{options.lesson}});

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
    for (auto& r : robots)
      if (r->idle() && !waiting.empty()) {
        r->assign(waiting.front());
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
    for (auto& sender : robots)
      for (const auto& act : sender->takeOutbox())
        for (const auto& receiver : act.receivers)
          for (auto& r : robots)
            if (static_cast<std::uint64_t>(r->id()) == receiver.value())
              r->receive(act);
    clock.advance(period);
    sim.tick();
  }
  if (result.tasks.size() > options.tasks)
    result.tasks.resize(options.tasks);
  result.ticks = sim.ticks();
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

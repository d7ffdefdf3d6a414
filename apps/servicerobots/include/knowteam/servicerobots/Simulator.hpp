#pragma once

#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "knowteam/core/Time.hpp"
#include "knowteam/servicerobots/Event.hpp"
#include "knowteam/servicerobots/Perception.hpp"
#include "knowteam/servicerobots/Placement.hpp"
#include "knowteam/servicerobots/Random.hpp"
#include "knowteam/servicerobots/World.hpp"

namespace knowteam::servicerobots {

struct SpawnRobot {
  std::optional<Cell> at;  // nullopt: a random free cell
};
// A human (agentId: the human's id, 0 for the department) asks for a transport.
struct GiveTask {};
// A human teaches the robots.
struct Teach {
  std::string asp;
};

struct Command {
  int agentId = 0;
  std::uint64_t commandId = 0;  // the sender's, echoed in CommandDone
  std::variant<SpawnRobot, Action, GiveTask, Teach> what;
};

struct SimulatorOptions {
  std::uint64_t seed = 1;
  int ticksPerSecond = 30;
  double meanBeamSeconds = 1.5;  // a random free cup is beamed this often on average; 0: never
  AreaWeights areas;             // where beamed cups and task destinations go
  std::size_t openTasks = 0;     // the humans keep this many tasks open; 0: only when asked
  int sightRange = kSightRange;
};

// The service-robot department, stepped one tick at a time (thesis §11.2.2): each tick carries
// out the commands that arrived, in arrival order, then lets the simulated humans act (beam a
// cup, give tasks), then counts the tick. Everything random comes from the seed, so the same
// seed and the same commands in the same ticks give the same events.
// submit() may be called from any thread; everything else from the thread that ticks.
class Simulator {
 public:
  Simulator(World world, SimulatorOptions options = {});

  void submit(Command command);
  void tick();

  std::uint64_t ticks() const { return tick_; }
  Duration elapsed() const;
  Duration tickPeriod() const;
  const World& world() const { return world_; }
  const SimulatorOptions& options() const { return options_; }
  const std::vector<TransportTask>& openTasks() const { return openTasks_; }
  const PlacementDistribution& placements() const { return placements_; }

  // Events since the last call, in the order they happened.
  std::vector<Event> takeEvents();
  // What every robot senses now, by robot id.
  std::vector<Perception> perceptions() const;

 private:
  void execute(const Command& command);
  std::optional<Cell> freeCell();
  void beamOnce();
  void giveTask(int humanId);
  int pickHuman();
  void completeTasks(int agentId, int cupId);
  void emit(EventBody body);

  World world_;
  SimulatorOptions options_;
  PlacementDistribution placements_;
  Random random_;
  std::uint64_t tick_ = 0;
  int nextTaskId_ = 1;
  std::vector<TransportTask> openTasks_;
  std::vector<Event> events_;
  std::mutex queueMutex_;
  std::vector<Command> queue_;
};

}  // namespace knowteam::servicerobots

// knowteam srsim check | serve: the service-robot simulator (apps/servicerobots).
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "Commands.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/core/SimulatedClock.hpp"
#include "knowteam/core/SystemClock.hpp"
#include "knowteam/net/Context.hpp"
#include "knowteam/servicerobots/ObjectsFile.hpp"
#include "knowteam/servicerobots/SimulationLoop.hpp"
#include "knowteam/servicerobots/SimulatorServer.hpp"
#include "knowteam/servicerobots/TmxLoader.hpp"

namespace knowteam::cli {

namespace {

using namespace knowteam::servicerobots;

struct MapOptions {
  std::string map;
  std::string objects;  // empty: Objects.conf beside the map
};

World loadWorld(const MapOptions& o) {
  const std::filesystem::path objects =
      o.objects.empty() ? std::filesystem::path(o.map).parent_path() / "Objects.conf"
                        : std::filesystem::path(o.objects);
  return World(loadTmxMap(o.map), loadObjects(objects), objects.string());
}

void addMapOptions(CLI::App* cmd, MapOptions& o) {
  cmd->add_option("map", o.map, "Tiled map (.tmx)")->required();
  cmd->add_option("--objects", o.objects, "Objects file (default: Objects.conf beside the map)");
}

void runCheck(const MapOptions& o) {
  const World world = loadWorld(o);
  const GridMap& map = world.map();
  std::map<std::string, int> rooms;
  for (const auto& r : map.rooms())
    ++rooms[tileTypeName(r.type)];
  int free = 0;
  for (int y = 0; y < map.height(); ++y)
    for (int x = 0; x < map.width(); ++x)
      free += map.isWall({x, y}) ? 0 : 1;
  std::cout << o.map << ": " << map.width() << " x " << map.height() << " cells, " << free
            << " free, " << map.rooms().size() << " rooms (";
  const char* sep = "";
  for (const auto& [type, n] : rooms) {
    std::cout << sep << n << " " << type;
    sep = ", ";
  }
  int open = 0;
  for (const auto& d : world.doors())
    open += d.open ? 1 : 0;
  std::map<std::string, int> cups;
  for (const auto& c : world.cups())
    ++cups[toString(c.colour)];
  std::cout << ")\n"
            << world.doors().size() << " doors (" << open << " open), " << world.cups().size()
            << " cups (";
  sep = "";
  for (const auto& [colour, n] : cups) {
    std::cout << sep << n << " " << colour;
    sep = ", ";
  }
  std::cout << "), " << world.agents().size()
            << (world.agents().size() == 1 ? " human\n" : " humans\n");
}

struct ServeOptions {
  MapOptions map;
  std::string publish = "tcp://127.0.0.1:5801";
  std::string commands = "tcp://127.0.0.1:5802";
  std::uint64_t seed = 1;
  std::size_t tasks = 0;
  double beam = 1.5;
  double seconds = 60;
  double factor = 1;
  bool quiet = false;
};

std::string speed(double factor) {
  if (factor == 0)
    return "full speed";
  std::ostringstream s;
  s << factor << "x real time";
  return s.str();
}

struct EventCounts {
  std::uint64_t spawned = 0, beamed = 0, given = 0, completed = 0, taught = 0;
  void add(const Event& e) {
    spawned += std::holds_alternative<AgentSpawned>(e.body) ? 1 : 0;
    beamed += std::holds_alternative<CupBeamed>(e.body) ? 1 : 0;
    given += std::holds_alternative<TaskGiven>(e.body) ? 1 : 0;
    completed += std::holds_alternative<TaskCompleted>(e.body) ? 1 : 0;
    taught += std::holds_alternative<Taught>(e.body) ? 1 : 0;
  }
};

void runServe(const ServeOptions& o) {
  if (o.seconds <= 0)
    throw InputError("--seconds must be positive");
  if (o.factor < 0)
    throw InputError("--factor must not be negative");
  SimulatorOptions so;
  so.seed = o.seed;
  so.openTasks = o.tasks;
  so.meanBeamSeconds = o.beam;
  Simulator sim(loadWorld(o.map), so);
  net::Context context;
  SimulatorServerOptions server;
  server.publishAddress = o.publish;
  server.commandAddress = o.commands;
  EventCounts counts;
  server.onEvent = [&](const Event& e) {
    counts.add(e);
    if (!o.quiet)
      std::cout << toString(e) << std::endl;  // flushed: people read task ids from a pipe or file
  };
  SimulatorServer srv(context, sim, server);
  std::cout << "srsim: agents hear it at " << srv.publishEndpoint() << " and send commands to "
            << srv.commandEndpoint() << "; " << o.seconds << " s at " << speed(o.factor)
            << std::endl;
  const Duration length = fromSeconds(o.seconds);
  const auto ticks = static_cast<std::uint64_t>(o.seconds * so.ticksPerSecond);
  if (o.factor == 0) {
    SimulatedClock clock;
    SimulationLoop loop(clock, sim.tickPeriod(), [&] { srv.step(); });
    loop.start();
    while (sim.ticks() < ticks)
      clock.advance(sim.tickPeriod());
  } else if (o.factor == 1) {
    SystemClock clock;
    SimulationLoop loop(clock, sim.tickPeriod(), [&] { srv.step(); });
    loop.start();
    clock.sleepFor(length);
  } else {
    SimulatedClock clock;
    SimulationLoop loop(clock, sim.tickPeriod(), [&] { srv.step(); });
    loop.start();
    clock.runAtFactor(o.factor);
    clock.sleepFor(length);
    clock.pause();
  }
  std::cout << sim.ticks() << " ticks (" << toSeconds(sim.elapsed()) << " s simulated), "
            << srv.commandsReceived() << " commands, " << counts.spawned << " robots spawned, "
            << counts.beamed << " cups beamed, " << counts.given << " tasks given, "
            << counts.completed << " completed, " << counts.taught << " teachings\n";
}

}  // namespace

void addSrsimCommands(CLI::App& app) {
  auto* srsim = app.add_subcommand("srsim", "The service-robot simulator (thesis §11.2)");
  srsim->require_subcommand(1);

  auto check = std::make_shared<MapOptions>();
  auto* c = srsim->add_subcommand("check", "Load a map and its objects and summarise them");
  addMapOptions(c, *check);
  c->callback([check] { runCheck(*check); });

  auto serve = std::make_shared<ServeOptions>();
  auto* s = srsim->add_subcommand(
      "serve", "Run the simulator headless at 30 Hz; agents connect over the middleware");
  addMapOptions(s, serve->map);
  s->add_option("--publish", serve->publish, "Where agents hear the simulator");
  s->add_option("--commands", serve->commands, "Where agents send their commands");
  s->add_option("--seed", serve->seed, "Seed of everything random");
  s->add_option("--tasks", serve->tasks, "Transport tasks the humans keep open (0: none)");
  s->add_option("--beam", serve->beam, "Mean seconds between cup beams (0: none)");
  s->add_option("--seconds", serve->seconds, "Simulated seconds to run");
  s->add_option("--factor", serve->factor,
                "Speed: 1 real time (system clock), N times real time, 0 as fast as possible");
  s->add_flag("--quiet", serve->quiet, "Print only the summary, not every event");
  s->callback([serve] { runServe(*serve); });
}

}  // namespace knowteam::cli

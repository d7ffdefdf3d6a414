// Speed of the service-robot simulator (issue 11) on the department map with 3 robots and 8 cups:
// one tick (commands, beaming, tasks), one tick with every robot's perception (what the server
// computes each tick), and one server step that also encodes and publishes them over libs/net.
// Peer: the 30 Hz real-time budget (33.3 ms per tick), so the ratio is the share of real time a
// tick takes and 1/ratio how many times faster than real time the simulator can run.
//   build/bin/bench/srsim_tick [OUTDIR]
#include <cstdio>
#include <memory>
#include <utility>
#include <vector>

#include "BenchTable.hpp"
#include "knowteam/net/Context.hpp"
#include "knowteam/servicerobots/ObjectsFile.hpp"
#include "knowteam/servicerobots/SimulatorServer.hpp"
#include "knowteam/servicerobots/TmxLoader.hpp"

using namespace knowteam;
using namespace knowteam::servicerobots;

namespace {

constexpr double kRealTimeNs = 1e9 / 30;
constexpr std::size_t kTicks = 3000;  // 100 simulated seconds per repetition

World department() {
  const std::filesystem::path dir = std::filesystem::path(KNOWTEAM_SHARED_DIR) / "maps/department";
  return World(loadTmxMap(dir / "Department.tmx"), loadObjects(dir / "Objects.conf"));
}

// Three robots walking at random (every tick a move each), beaming on, three open tasks.
std::unique_ptr<Simulator> busySimulator() {
  SimulatorOptions o;
  o.seed = 1;
  o.openTasks = 3;
  auto sim = std::make_unique<Simulator>(department(), o);
  for (int r = 1; r <= 3; ++r)
    sim->submit({r, 0, SpawnRobot{}});
  sim->tick();
  sim->takeEvents();
  return sim;
}

void submitMoves(Simulator& sim, Random& moves, std::uint64_t t) {
  for (int r = 1; r <= 3; ++r)
    sim.submit({r, t, Action::move(static_cast<Direction>(moves.below(4)))});
}

}  // namespace

int main(int argc, char** argv) {
  bench::Table table("srsim_tick");
  const std::string peer = "30 Hz real-time budget";
  std::vector<std::pair<std::string, double>> measured;
  auto add = [&](const std::string& name, double ns) {
    table.add({name, peer, ns, kRealTimeNs});
    measured.emplace_back(name, ns);
  };

  {
    auto sim = busySimulator();
    Random moves(2);
    std::uint64_t t = 0;
    const double ns = bench::measure(
        [&] {
          for (std::size_t i = 0; i < kTicks; ++i) {
            submitMoves(*sim, moves, ++t);
            sim->tick();
            sim->takeEvents();
          }
        },
        kTicks);
    add("tick (department, 3 robots, 8 cups)", ns);
  }
  std::size_t visible = 0;
  {
    auto sim = busySimulator();
    Random moves(2);
    std::uint64_t t = 0;
    const double ns = bench::measure(
        [&] {
          for (std::size_t i = 0; i < kTicks; ++i) {
            submitMoves(*sim, moves, ++t);
            sim->tick();
            sim->takeEvents();
            for (const auto& p : sim->perceptions())
              visible += p.visibleCells.size();
          }
        },
        kTicks);
    add("tick + 3 perceptions (ray-cast, 10 cells)", ns);
  }
  {
    net::Context context;
    auto sim = busySimulator();
    SimulatorServer server(context, *sim);
    Random moves(2);
    std::uint64_t t = 0;
    const double ns = bench::measure(
        [&] {
          for (std::size_t i = 0; i < kTicks; ++i) {
            submitMoves(*sim, moves, ++t);
            server.step();
          }
        },
        kTicks);
    add("server step (tick + publish perceptions)", ns);
  }
  table.report(bench::outputDir(argc, argv));
  for (const auto& [name, ns] : measured)
    std::printf("%-44s %12.0f ticks/s %10.0fx real time\n", name.c_str(), 1e9 / ns,
                kRealTimeNs / ns);
  std::printf("(%zu visible cells seen in all)\n", visible);
  return 0;
}

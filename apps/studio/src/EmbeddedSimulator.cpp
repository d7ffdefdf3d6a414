#include "knowteam/studio/EmbeddedSimulator.hpp"

#include "knowteam/core/SystemClock.hpp"
#include "knowteam/net/Context.hpp"
#include "knowteam/servicerobots/ObjectsFile.hpp"
#include "knowteam/servicerobots/SimulationLoop.hpp"
#include "knowteam/servicerobots/SimulatorServer.hpp"
#include "knowteam/servicerobots/TmxLoader.hpp"

namespace knowteam::studio {

namespace sr = servicerobots;

EmbeddedSimulator::EmbeddedSimulator(const EmbeddedSimulatorOptions& o)
    : ticks_(std::make_shared<std::atomic<std::uint64_t>>(0)),
      clock_(std::make_unique<SystemClock>()),
      context_(std::make_unique<net::Context>()) {
  const auto objects = o.objects.empty() ? o.map.parent_path() / "Objects.conf" : o.objects;
  auto map = sr::loadTmxMap(o.map);
  const auto specs = sr::loadObjects(objects);
  sr::SimulatorOptions so;
  so.seed = o.seed;
  so.openTasks = o.tasks;
  sim_ = std::make_unique<sr::Simulator>(sr::World(std::move(map), specs, objects.string()), so);
  server_ = std::make_unique<sr::SimulatorServer>(*context_, *sim_);
  loop_ = std::make_unique<sr::SimulationLoop>(*clock_, sim_->tickPeriod(), [this] {
    server_->step();
    ticks_->store(sim_->ticks());
  });
}

EmbeddedSimulator::~EmbeddedSimulator() {
  if (loop_)
    loop_->stop();
}

const std::string& EmbeddedSimulator::publishEndpoint() const {
  return server_->publishEndpoint();
}

const std::string& EmbeddedSimulator::commandEndpoint() const {
  return server_->commandEndpoint();
}

void EmbeddedSimulator::start() {
  std::lock_guard lock(mutex_);
  if (!loop_->running())
    loop_->start();
}

void EmbeddedSimulator::stop() {
  std::lock_guard lock(mutex_);
  loop_->stop();
}

bool EmbeddedSimulator::running() const {
  std::lock_guard lock(mutex_);
  return loop_->running();
}

}  // namespace knowteam::studio

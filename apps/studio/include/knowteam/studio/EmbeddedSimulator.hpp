#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>

namespace knowteam {
class SystemClock;
namespace net {
class Context;
}
namespace servicerobots {
class Simulator;
class SimulatorServer;
class SimulationLoop;
}  // namespace servicerobots
}  // namespace knowteam

namespace knowteam::studio {

struct EmbeddedSimulatorOptions {
  std::filesystem::path map;
  std::filesystem::path objects;  // default: Objects.conf beside the map
  std::uint64_t seed = 1;
  std::size_t tasks = 0;  // transport tasks the humans keep open
};

// `knowteam studio --srsim-run`: the service-robot simulator in the Studio's process, in real
// time, on loopback ports of its own, so that the control panel can start and stop it (the
// headless `knowteam srsim serve` has no pause). Stopped, no tick runs; started again, the
// simulation goes on where it stopped.
class EmbeddedSimulator {
 public:
  // Throws InputError for a map or objects file the simulator refuses.
  explicit EmbeddedSimulator(const EmbeddedSimulatorOptions& options);
  ~EmbeddedSimulator();
  EmbeddedSimulator(const EmbeddedSimulator&) = delete;
  EmbeddedSimulator& operator=(const EmbeddedSimulator&) = delete;

  const std::string& publishEndpoint() const;
  const std::string& commandEndpoint() const;
  void start();
  void stop();
  bool running() const;
  std::uint64_t ticks() const { return ticks_->load(); }

 private:
  std::shared_ptr<std::atomic<std::uint64_t>> ticks_;
  std::unique_ptr<SystemClock> clock_;
  std::unique_ptr<net::Context> context_;
  std::unique_ptr<servicerobots::Simulator> sim_;
  std::unique_ptr<servicerobots::SimulatorServer> server_;
  std::unique_ptr<servicerobots::SimulationLoop> loop_;
  mutable std::mutex mutex_;  // start and stop from several HTTP threads
};

}  // namespace knowteam::studio

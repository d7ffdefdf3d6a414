// plugin_check PLANS MASTER STEPS PLUGIN...: loads the plugins as an agent does (into the standard
// library's registry), reports every problem and every element of the plans nobody implements
// in one error, then runs STEPS engine iterations on simulated time. The test
// agent.codegen_plugin runs it on the plugin that `knowteam codegen --plugin` made.
#include <iostream>

#include "knowteam/agent/PluginLoader.hpp"
#include "knowteam/core/SimulatedClock.hpp"
#include "knowteam/engine/io/PlanLoader.hpp"
#include "knowteam/engine/runtime/Engine.hpp"

namespace {

int check(int argc, char** argv) {
  using namespace knowteam;
  auto loaded = engine::io::PlanLoader().load({argv[1]});
  if (!loaded.ok()) {
    std::cerr << "the plans in " << argv[1] << " do not load\n";
    return 1;
  }
  std::vector<std::filesystem::path> files(argv + 4, argv + argc);
  auto registry = engine::ImplementationRegistry::withStandardLibrary();
  agent::PluginRegistrar registrar(registry);
  agent::PluginLoader loader;
  engine::EngineOptions options;
  options.masterPlan = argv[2];
  auto problems = loader.load(files, registrar);
  for (auto& m : agent::missingImplementations(*loaded.model, registry, options)) {
    problems.push_back(std::move(m));
  }
  if (!problems.empty()) {
    throw agent::PluginError(problems, files);
  }
  SimulatedClock clock;
  engine::Engine engine(*loaded.model, registry, clock, options);
  const int steps = std::stoi(argv[3]);
  for (int i = 0; i < steps; ++i) {
    engine.step();
    clock.advance(std::chrono::milliseconds(100));
  }
  for (const auto& p : loader.plugins()) {
    std::cout << "loaded " << p.stamp.name << " (KnowTeam " << p.stamp.version << ", "
              << p.stamp.compiler << "): " << p.behaviours.size() << " behaviour(s), "
              << p.conditions.size() << " condition(s)\n";
  }
  std::cout << "world: " << nlohmann::json(engine.world().entries()).dump() << "\n";
  std::cout << "ok: " << steps << " engine steps, " << engine.ruleLog().entries().size()
            << " rule applications\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 5) {
    std::cerr << "usage: plugin_check PLANS MASTER STEPS PLUGIN...\n";
    return 2;
  }
  try {
    return check(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
}

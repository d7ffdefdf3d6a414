// Links the generated code of a plan folder with the engine and checks that every behaviour,
// condition and utility function the engine will look up is registered and can be made.
#include <iostream>

#include "Registration.hpp"
#include "knowteam/engine/io/PlanLoader.hpp"
#include "knowteam/engine/model/Plan.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: codegen-check PLAN_DIR\n";
    return 2;
  }
  auto loaded = knowteam::engine::io::PlanLoader().load({argv[1]});
  if (!loaded.ok()) {
    std::cerr << "the plans do not load\n";
    return 1;
  }
  auto registry = knowteam::engine::ImplementationRegistry::withStandardLibrary();
  generated::registerImplementations(registry);
  int missing = 0;
  std::size_t made = 0;
  for (const auto& b : loaded.model->behaviours()) {
    const auto* f = registry.findBehaviour({b->implementationName, b->name, std::to_string(b->id)});
    if (f == nullptr || !(*f)()) {
      std::cerr << "no implementation of behaviour " << b->name << " (" << b->id << ")\n";
      ++missing;
    } else {
      ++made;
    }
  }
  for (const auto* c : loaded.model->conditions()) {
    const auto* f = registry.findCondition({c->name, std::to_string(c->id)});
    if (f == nullptr || !(*f)()) {
      std::cerr << "no implementation of condition " << c->name << " (" << c->id << ")\n";
      ++missing;
    } else {
      ++made;
    }
  }
  for (const auto& p : loaded.model->plans()) {
    const auto* f = registry.findUtility({p->name, std::to_string(p->id)});
    if (f == nullptr || !(*f)()) {
      std::cerr << "no utility function of plan " << p->name << " (" << p->id << ")\n";
      ++missing;
    } else {
      ++made;
    }
  }
  if (missing > 0)
    return 1;
  std::cout << "ok: " << made << " implementations registered\n";
  return 0;
}

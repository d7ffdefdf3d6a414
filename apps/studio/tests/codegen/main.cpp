// Links the generated code of a plan folder with the engine and checks that every behaviour,
// condition and utility function the engine will look up is registered and can be made. Built
// with KNOWTEAM_CODEGEN_FORMALISMS (the folder has ASP, CSP and C++ constraints) it also links the
// solvers: the ASP condition is evaluated on a knowledge base, the C++ constraint is made.
#include <iostream>

#include "Formalisms.hpp"
#include "Registration.hpp"
#include "knowteam/engine/io/PlanLoader.hpp"
#include "knowteam/engine/model/Plan.hpp"
#ifdef KNOWTEAM_CODEGEN_FORMALISMS
#include "knowteam/kb/KnowledgeBase.hpp"
#include "knowteam/solvers/asp/AspCondition.hpp"
#include "knowteam/solvers/csp/CspConstraint.hpp"
#endif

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
#ifdef KNOWTEAM_CODEGEN_FORMALISMS
  knowteam::kb::KnowledgeBase kb;
  kb.add("base", {}, "cupSeen(c1).");
  kb.ground("base");
  generated::registerFormalisms(registry, *loaded.model, &kb);
  std::size_t constraints = 0;
  for (const auto* c : loaded.model->conditions()) {
    const auto* f = registry.findConstraint({c->name, std::to_string(c->id)});
    if (f == nullptr)
      continue;
    if (std::dynamic_pointer_cast<const knowteam::solvers::csp::CspConstraint>((*f)()) == nullptr) {
      std::cerr << "the C++ constraint of " << c->name << " is no CspConstraint\n";
      return 1;
    }
    ++constraints;
  }
  if (constraints != 1) {
    std::cerr << constraints << " C++ constraints registered, expected 1\n";
    return 1;
  }
  for (const auto* c : loaded.model->conditions()) {
    if (c->pluginName != "ASP")
      continue;
    auto condition = (*registry.findCondition({c->name, std::to_string(c->id)}))();
    kb.solve();  // the ASP condition answers from the next solve on
    const auto* asp = dynamic_cast<const knowteam::solvers::asp::AspCondition*>(condition.get());
    if (asp == nullptr || !asp->holds()) {
      std::cerr << "the ASP condition " << c->name << " does not hold though cupSeen(c1)\n";
      return 1;
    }
  }
#else
  generated::registerFormalisms(registry, *loaded.model, nullptr);
#endif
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

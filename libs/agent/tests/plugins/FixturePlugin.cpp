// The fixture plugins that are refused, one source built several ways (CMakeLists.txt here):
//   FIXTURE_BEHAVIOUR        the name of the behaviour it registers
//   FIXTURE_SHARED           the name of a second one, the same in two plugins
//   FIXTURE_THROWS           its registration throws after registering
//   FIXTURE_UNDEFINED        it calls a function nobody defines (dlopen RTLD_NOW fails)
//   FIXTURE_NO_REGISTRATION  no KNOWTEAM_PLUGIN: no registration symbol
//   KNOWTEAM_PLUGIN_BUILT_AGAINST / KNOWTEAM_PLUGIN_ABI   another KnowTeam
// Each sets the environment variable FIXTURE_BEHAVIOUR_ran from a static initialiser, so a test
// sees whether any of its code ran.
#include <cstdlib>
#include <memory>
#include <stdexcept>

#include "knowteam/agent/Plugin.hpp"
#include "knowteam/engine/runtime/Behaviour.hpp"

#ifdef FIXTURE_UNDEFINED
void fixtureNobodyDefines();
#endif

namespace {

const bool ran = ::setenv(FIXTURE_BEHAVIOUR "_ran", "1", 1) == 0;

class Succeed final : public knowteam::engine::Behaviour {
 public:
  void run(knowteam::engine::BehaviourContext& context) override { context.succeed(); }
};

[[maybe_unused]] void registerFixture(knowteam::agent::PluginRegistrar& plugin) {
  plugin.implementations().addBehaviour(FIXTURE_BEHAVIOUR,
                                        [] { return std::make_unique<Succeed>(); });
#ifdef FIXTURE_SHARED
  plugin.implementations().addBehaviour(FIXTURE_SHARED, [] { return std::make_unique<Succeed>(); });
#endif
#ifdef FIXTURE_UNDEFINED
  fixtureNobodyDefines();
#endif
#ifdef FIXTURE_THROWS
  throw std::runtime_error("the fixture's registration fails on purpose");
#endif
  (void)ran;
}

}  // namespace

#ifndef FIXTURE_NO_REGISTRATION
KNOWTEAM_PLUGIN(registerFixture);
#endif

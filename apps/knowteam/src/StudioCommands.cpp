// knowteam studio / knowteam codegen: the web Studio (apps/studio) and C++ code generation.
#include <csignal>
#include <filesystem>
#include <iostream>
#include <memory>
#include <pthread.h>
#include <sstream>
#include <thread>

#include "Commands.hpp"
#include "KbSession.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/engine/io/PlanLoader.hpp"
#include "knowteam/kb/KnowledgeBase.hpp"
#include "knowteam/studio/CodeGenerator.hpp"
#include "knowteam/studio/StudioServer.hpp"

namespace knowteam::cli {

namespace {

// The console's knowledge base, driven by the same command language as `knowteam kb`.
class SessionBackend final : public studio::KbBackend {
 public:
  SessionBackend() : session_(std::make_unique<KbSession>(kb_, out_)) {}

  std::string execute(const std::string& command) override {
    out_.str("");
    out_.clear();
    session_->run(command);
    return out_.str();
  }

 private:
  kb::KnowledgeBase kb_;
  std::ostringstream out_;
  std::unique_ptr<KbSession> session_;
};

struct StudioCliOptions {
  studio::StudioOptions server;
  std::string plans = ".";
  std::string web;
  std::string codegenDir;
  std::string codegenOut;
  std::string codegenPlugin;  // --plugin NAME: a plugin project (docs/formats/plugins.md)
  bool includeStandard = false;
  std::vector<std::string> kbConnect;  // the agent's inbox and outbox
};

void runStudio(StudioCliOptions& o) {
  o.server.plans = o.plans;
  o.server.web = o.web.empty() ? studio::defaultWebDir() : std::filesystem::path(o.web);
  // SIGINT and SIGTERM are taken by this thread only (sigwait), so every server thread keeps
  // running until the server is stopped in order.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  studio::StudioServer server(o.server, [] { return std::make_unique<SessionBackend>(); });
  const int port = server.bind();
  std::cout << "studio: http://" << o.server.host << ":" << port << "/\n";
  if (!server.monitorEndpoint().empty()) {
    std::cout << "monitor: " << server.monitorEndpoint() << "\n";
  }
  if (!o.server.kbAgent.inbox.empty()) {
    std::cout << "console: agent at " << o.server.kbAgent.inbox << "\n";
  }
  std::cout << "plans: " << std::filesystem::weakly_canonical(o.server.plans).string() << "\n"
            << std::flush;
  std::thread serving([&server] { server.run(); });
  int signal = 0;
  sigwait(&signals, &signal);
  server.stop();
  serving.join();
  std::cout << "studio: stopped\n";
}

// The package folder of the KnowTeam this executable belongs to: its build folder
// (<build>/bin/knowteam beside <build>/KnowTeamConfig.cmake) or its installation
// (<prefix>/bin/knowteam, <prefix>/lib/cmake/KnowTeam). Empty when neither is there.
std::filesystem::path ownPackageDir() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) {
    return {};
  }
  const auto prefix = exe.parent_path().parent_path();
  for (const auto& dir : {prefix, prefix / "lib" / "cmake" / "KnowTeam"}) {
    if (std::filesystem::is_regular_file(dir / "KnowTeamConfig.cmake", ec)) {
      return dir;
    }
  }
  return {};
}

studio::CodeGenerator::PluginProject pluginProject(const StudioCliOptions& o) {
  return {o.codegenPlugin, ownPackageDir(), KNOWTEAM_VERSION};
}

void runCodegen(const StudioCliOptions& o) {
  auto loaded = engine::io::PlanLoader().load({o.codegenDir});
  for (const auto& d : loaded.diagnostics) {
    if (d.isError())
      std::cerr << d.toString() << "\n";
  }
  if (!loaded.ok()) {
    throw InputError(std::to_string(loaded.errors()) + " error(s) in the plans; nothing generated");
  }
  studio::CodeGenerator generator({o.includeStandard, "generated"});
  const auto r = o.codegenPlugin.empty()
                     ? generator.generate(*loaded.model, o.codegenOut)
                     : generator.generatePlugin(*loaded.model, o.codegenOut, pluginProject(o));
  for (const auto& f : r.created)
    std::cout << "created " << f << "\n";
  for (const auto& f : r.renamed)
    std::cout << "renamed " << f << "\n";
  for (const auto& f : r.retired)
    std::cout << "retired " << f << "\n";
  for (const auto& f : r.removed)
    std::cout << "removed " << f << "\n";
  std::cout << "generated " << r.behaviours << " behaviour(s), " << r.conditions
            << " condition(s), " << r.constraints << " C++ constraint(s), " << r.utilities
            << " utility function(s) in " << o.codegenOut << " (" << r.written.size()
            << " generated files)\n";
}

}  // namespace

void addStudioCommands(CLI::App& app) {
  auto o = std::make_shared<StudioCliOptions>();
  auto* studioCmd = app.add_subcommand(
      "studio", "Serve KnowTeam Studio: plan designer, knowledge-base console, live team monitor");
  studioCmd->add_option("--plans", o->plans, "The plan folder to edit")->capture_default_str();
  studioCmd->add_option("--connect", o->server.connect,
                        "Middleware address of a running team's publishers (repeatable)");
  studioCmd->add_option("--listen", o->server.listen,
                        "Middleware address engines publish to, e.g. tcp://127.0.0.1:*");
  studioCmd->add_option("--port", o->server.port, "HTTP port (0: a free one)")
      ->capture_default_str();
  studioCmd->add_option("--host", o->server.host, "HTTP address")->capture_default_str();
  studioCmd->add_option("--web", o->web, "The built web app (default: apps/studio/web/dist)");
  studioCmd->add_option("--cn-db", o->server.conceptNet, "ConceptNet store for the lookup panel");
  studioCmd->add_option("--codegen-out", o->server.codegenOut,
                        "Where the designer's 'Generate code' writes (default: beside the plans)");
  studioCmd->add_option("--srsim-map", o->server.srsimMap,
                        "Service-robot control panel: the map the simulator runs (.tmx)");
  studioCmd->add_option("--srsim-objects", o->server.srsimObjects,
                        "Its objects file (default: Objects.conf beside the map)");
  studioCmd->add_option("--srsim-connect", o->server.srsimConnect,
                        "The simulator's publish address (srsim serve --publish)");
  studioCmd->add_option("--srsim-commands", o->server.srsimCommands,
                        "The simulator's command address (srsim serve --commands)");
  studioCmd->add_option("--srsim-identity", o->server.srsimIdentity,
                        "Your identity (NAME.id) for speech acts to robot agents (say ...)");
  studioCmd->add_option(
      "--srsim-robot", o->server.srsimRobots,
      "A robot agent to talk to: NAME.pub=INBOX,OUTBOX (srsim agent's addresses)");
  studioCmd->add_flag("--srsim-run", o->server.srsimRun,
                      "Run the simulator of --srsim-map in the Studio, started and stopped there");
  studioCmd->add_option("--srsim-seed", o->server.srsimSeed, "Its seed (with --srsim-run)");
  studioCmd->add_option("--srsim-tasks", o->server.srsimTasks,
                        "Transport tasks its humans keep open (with --srsim-run)");
  studioCmd->add_option("--wumpus-connect", o->server.wumpusConnect,
                        "Wumpus live view: the server's publish address (wumpus serve --publish)");
  studioCmd->add_option("--wumpus-world", o->server.wumpusWorld,
                        "Its world file, to show traps, wumpi and gold");
  auto* kbConnect =
      studioCmd
          ->add_option("--kb-connect", o->kbConnect,
                       "Knowledge-base console on a running agent (knowteam agent): its inbox "
                       "and outbox addresses")
          ->expected(2);
  auto* kbAgent =
      studioCmd->add_option("--kb-agent", o->server.kbAgent.agent,
                            "With --kb-connect: the agent's public identity (NAME.pub)");
  auto* kbIdentity = studioCmd->add_option(
      "--kb-identity", o->server.kbAgent.identity,
      "With --kb-connect: your identity (NAME.id), one of the agent's teachers");
  studioCmd->add_option("--kb-team", o->server.kbAgent.team,
                        "With --kb-connect: team key to encrypt the transport with");
  studioCmd
      ->add_option("--kb-timeout", o->server.kbAgent.timeoutSeconds,
                   "With --kb-connect: seconds to wait for each reply of the agent")
      ->capture_default_str();
  kbConnect->needs(kbAgent)->needs(kbIdentity);
  kbAgent->needs(kbConnect);
  kbIdentity->needs(kbConnect);
  studioCmd->callback([o] {
    if (o->kbConnect.size() == 2) {
      o->server.kbAgent.inbox = o->kbConnect[0];
      o->server.kbAgent.outbox = o->kbConnect[1];
    }
    runStudio(*o);
  });

  auto* codegen = app.add_subcommand(
      "codegen",
      "Generate C++ for the behaviours, conditions, constraints (C++, ASP, CSP) and utility "
      "functions of plans");
  codegen->add_option("dir", o->codegenDir, "Plan folder")->required();
  codegen->add_option("--out", o->codegenOut, "Output folder")->required();
  codegen->add_flag("--include-standard", o->includeStandard,
                    "Also generate what the engine's standard library implements");
  codegen->add_option("--plugin", o->codegenPlugin,
                      "Also write a CMake project that builds the code as the agent plugin "
                      "lib<NAME>.so (CMakeLists.txt, Plugin.cpp)");
  codegen->callback([o] { runCodegen(*o); });
}

}  // namespace knowteam::cli

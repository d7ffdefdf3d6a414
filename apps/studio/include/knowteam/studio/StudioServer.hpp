#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "knowteam/studio/AgentConsoleOptions.hpp"
#include "knowteam/studio/KbConsole.hpp"

namespace knowteam::studio {

struct StudioOptions {
  std::filesystem::path plans;       // the plan folder the designer edits
  std::filesystem::path web;         // the built front end (apps/studio/web/dist)
  std::string host = "127.0.0.1";    // loopback only, unless the user says otherwise
  int port = 0;                      // 0: a free port
  std::vector<std::string> connect;  // middleware addresses of a running team (live monitor)
  std::string listen;                // a middleware address engines connect to (optional)
  std::filesystem::path conceptNet;  // a ConceptNet store for the lookup panel (optional)
  std::filesystem::path codegenOut;  // where "Generate code" writes (default: <plans>/../codegen)
  // The service-robot control panel (optional): the simulator's map, its publish and command
  // addresses (`knowteam srsim serve MAP --publish A --commands B`).
  std::filesystem::path srsimMap;
  std::filesystem::path srsimObjects;  // default: Objects.conf beside the map
  std::string srsimConnect;
  std::string srsimCommands;
  // Speech acts from the panel (`say`): the person's identity and the robot agents.
  std::filesystem::path srsimIdentity;
  std::vector<std::string> srsimRobots;  // NAME.pub=INBOX,OUTBOX
  // Or run the simulator in the Studio (on loopback ports of its own), started and stopped from
  // the panel; stopped at first.
  bool srsimRun = false;
  std::uint64_t srsimSeed = 1;
  std::size_t srsimTasks = 0;
  // The Wumpus live view (optional): the server's publish address and, to show what the agents
  // cannot see, its world file.
  std::string wumpusConnect;
  std::filesystem::path wumpusWorld;
  // The knowledge-base console on a running agent (`knowteam agent`) instead of a knowledge base
  // in the Studio's process: when kbAgent.inbox is set.
  AgentConsoleOptions kbAgent;
};

// The web app this build serves by default (apps/studio/web/dist in the source tree).
std::filesystem::path defaultWebDir();

// `knowteam studio`: the static web app and its JSON API (docs/USER_GUIDE.md, "Studio"), and the
// live monitor's event stream (server-sent events: the browser only listens; everything it
// changes goes through plain POST/PUT requests).
class StudioServer {
 public:
  StudioServer(StudioOptions options, KbBackendFactory kb);
  ~StudioServer();
  StudioServer(const StudioServer&) = delete;
  StudioServer& operator=(const StudioServer&) = delete;

  // Binds the HTTP port (a free one for port 0) and starts the monitor; returns the port.
  int bind();
  // The middleware endpoint the monitor listens on (when options.listen was given).
  const std::string& monitorEndpoint() const;
  // Serves until stop(); call after bind().
  void run();
  void stop();

  struct State;  // the server's parts; defined in StudioServer.cpp

 private:
  std::unique_ptr<State> state_;
};

}  // namespace knowteam::studio

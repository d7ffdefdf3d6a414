// A stand-in team for the Studio's browser test: two agents' EngineInfo and PlanTreeInfo on the
// middleware, as engines publish them. It publishes in rounds (ZeroMQ drops what is sent before
// a subscriber has joined), at most `rounds` times, and stops when its standard input closes.
#include <capnp/message.h>

#include <atomic>
#include <chrono>
#include <iostream>
#include <string>
#include <thread>

#include "knowteam/net/Context.hpp"
#include "knowteam/net/Publisher.hpp"
#include "knowteam/net/schemas/EngineMessages.capnp.h"

namespace schema = knowteam::net::schema;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: studio_team_publisher ADDRESS [ROUNDS]\n";
    return 2;
  }
  const int rounds = argc > 2 ? std::stoi(argv[2]) : 600;
  std::atomic<bool> done{false};
  std::thread watcher([&done] {
    std::string line;
    while (std::getline(std::cin, line)) {
    }
    done = true;
  });
  watcher.detach();

  knowteam::net::Context context;
  knowteam::net::Publisher publisher(context);
  publisher.connect(argv[1]);
  struct Agent {
    std::uint64_t id;
    const char* state;
    std::int64_t stateId;
    const char* task;
  };
  const Agent agents[] = {{1001, "Search", 110, "Serve"}, {1002, "Deliver", 112, "Serve"}};
  for (int round = 0; round < rounds && !done; ++round) {
    for (const auto& a : agents) {
      capnp::MallocMessageBuilder info;
      auto e = info.initRoot<schema::EngineInfo>();
      e.setSenderId(a.id);
      e.setMasterPlan("Coffee");
      e.setCurrentPlan("Coffee");
      e.setCurrentState(a.state);
      e.setCurrentRole("Robot");
      e.setCurrentTask(a.task);
      auto with = e.initAgentIdsWithMe(2);
      with.set(0, 1001);
      with.set(1, 1002);
      publisher.publish<schema::EngineInfo>("team/info", info);
      capnp::MallocMessageBuilder tree;
      auto t = tree.initRoot<schema::PlanTreeInfo>();
      t.setSenderId(a.id);
      t.initStateIds(1).set(0, a.stateId);
      publisher.publish<schema::PlanTreeInfo>("team/plantree", tree);
    }
    // The publishing period of an engine's monitor messages, not a wait for anything.
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return 0;
}

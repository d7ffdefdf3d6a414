// Writes the decoder fuzzer's seed corpus: valid envelopes of every engine message and of
// NetStats, with a few edge cases. Run: net_make_seed_corpus libs/net/fuzz/corpus
#include <capnp/message.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "DecoderFuzzBody.hpp"
#include "knowteam/net/Envelope.hpp"
#include "knowteam/net/schemas/EngineMessages.capnp.h"
#include "knowteam/net/schemas/NetStats.capnp.h"

namespace s = knowteam::net::schema;
using knowteam::net::Envelope;

namespace {

template <typename T>
void write(const std::filesystem::path& dir, const std::string& name, std::string_view topic,
           capnp::MallocMessageBuilder& message) {
  std::vector<std::byte> frame(knowteam::net::encodedSize(topic, message));
  knowteam::net::encodeEnvelope(Envelope{topic, capnp::typeId<T>(), 1, 1}, message, frame);
  std::ofstream(dir / name, std::ios::binary)
      .write(reinterpret_cast<const char*>(frame.data()),
             static_cast<std::streamsize>(frame.size()));
}

// A segmented (version 2) message: the header frame and each segment, joined by the fuzz body's
// frame separator.
template <typename T>
void writeSegmented(const std::filesystem::path& dir, const std::string& name,
                    std::string_view topic, capnp::MessageBuilder& message) {
  const auto segments = message.getSegmentsForOutput();
  std::vector<std::byte> head(knowteam::net::segmentedHeadSize(topic, segments.size()));
  knowteam::net::encodeSegmentedHead(Envelope{topic, capnp::typeId<T>(), 1, 1}, segments, head);
  std::ofstream out(dir / name, std::ios::binary);
  out.write(reinterpret_cast<const char*>(head.data()), static_cast<std::streamsize>(head.size()));
  for (const auto& segment : segments) {
    const auto& separator = knowteam::net::fuzz::kFrameSeparator;
    out.write(separator.data(), static_cast<std::streamsize>(separator.size()));
    out.write(reinterpret_cast<const char*>(segment.begin()),
              static_cast<std::streamsize>(segment.size() * sizeof(capnp::word)));
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s <corpus directory>\n", argv[0]);
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir);
  {
    capnp::MallocMessageBuilder m;
    auto p = m.initRoot<s::PlanTreeInfo>();
    p.setSenderId(1);
    auto ids = p.initStateIds(5);
    for (unsigned i = 0; i < 5; ++i)
      ids.set(i, 1000 + i);
    p.initSucceededEps(1).set(0, 77);
    write<s::PlanTreeInfo>(dir, "plantreeinfo", "team/plantree", m);
  }
  {
    capnp::MallocMessageBuilder m;
    auto a = m.initRoot<s::AllocationAuthorityInfo>();
    a.setSenderId(2);
    a.setPlanId(10);
    a.setAuthority(2);
    auto eps = a.initEntryPointAgents(2);
    eps[0].setEntryPoint(11);
    eps[0].initAgents(2).set(1, 5);
    eps[1].setEntryPoint(12);
    write<s::AllocationAuthorityInfo>(dir, "authority", "team/authority", m);
  }
  {
    capnp::MallocMessageBuilder m;
    auto t = m.initRoot<s::SyncTalk>();
    t.setSenderId(3);
    auto d = t.initSyncData(2);
    d[0].setTransitionId(4);
    d[0].setTransitionHolds(true);
    d[1].setAck(true);
    write<s::SyncTalk>(dir, "synctalk", "team/sync", m);
  }
  {
    capnp::MallocMessageBuilder m;
    m.initRoot<s::SyncReady>().setSynchronisationId(9);
    write<s::SyncReady>(dir, "syncready", "team/sync", m);
  }
  {
    capnp::MallocMessageBuilder m;
    auto r = m.initRoot<s::SolverResult>();
    auto v = r.initVars(1);
    v[0].setId(3);
    v[0].initValue(8);
    write<s::SolverResult>(dir, "solverresult", "team/solver", m);
  }
  {
    capnp::MallocMessageBuilder m;
    m.initRoot<s::RoleSwitch>().setRoleId(4);
    write<s::RoleSwitch>(dir, "roleswitch", "", m);
  }
  {
    capnp::MallocMessageBuilder m;
    auto e = m.initRoot<s::EngineInfo>();
    e.setMasterPlan("Serve");
    e.setCurrentState("Fetch");
    e.initAgentIdsWithMe(3);
    write<s::EngineInfo>(dir, "engineinfo", "team/info", m);
  }
  {
    capnp::MallocMessageBuilder m;
    m.initRoot<s::AgentQuery>().setSenderSdk("knowteam");
    write<s::AgentQuery>(dir, "agentquery", "team/discovery", m);
  }
  {
    capnp::MallocMessageBuilder m;
    auto a = m.initRoot<s::AgentAnnouncement>();
    a.setSenderName("leonardo");
    auto c = a.initCapabilities(1);
    c[0].setKey("arm");
    c[0].setValue("yes");
    write<s::AgentAnnouncement>(dir, "announcement", "team/discovery", m);
  }
  {
    capnp::MallocMessageBuilder m;
    auto n = m.initRoot<s::NetStats>();
    n.setAgent("leonardo");
    auto e = n.initEndpoints(1);
    e[0].setName("engine");
    e[0].initAddresses(1).set(0, "tcp://127.0.0.1:5555");
    write<s::NetStats>(dir, "netstats", "knowteam/stats", m);
  }
  {
    capnp::MallocMessageBuilder m;
    m.initRoot<s::PlanTreeInfo>();
    write<s::PlanTreeInfo>(dir, "long-topic", std::string(255, 't'), m);
  }
  {
    // Small first segments, so that the lists land in segments of their own (far pointers).
    capnp::MallocMessageBuilder m(4, capnp::AllocationStrategy::FIXED_SIZE);
    auto p = m.initRoot<s::PlanTreeInfo>();
    p.setSenderId(5);
    auto ids = p.initStateIds(12);
    for (unsigned i = 0; i < 12; ++i)
      ids.set(i, 2000 + i);
    p.initSucceededEps(3).set(2, 78);
    writeSegmented<s::PlanTreeInfo>(dir, "segmented-plantreeinfo", "team/plantree", m);
  }
  {
    capnp::MallocMessageBuilder m(2, capnp::AllocationStrategy::GROW_HEURISTICALLY);
    auto a = m.initRoot<s::AgentAnnouncement>();
    a.setSenderName("michelangelo");
    auto c = a.initCapabilities(2);
    c[0].setKey("gripper");
    c[1].setValue("two fingers");
    writeSegmented<s::AgentAnnouncement>(dir, "segmented-announcement", "team/discovery", m);
  }
  return 0;
}

#include "knowteam/net/EngineMessageCodec.hpp"

#include "knowteam/net/schemas/EngineMessages.capnp.h"

namespace knowteam::net {

namespace s = knowteam::net::schema;
using namespace knowteam::engine;

namespace {

template <typename List, typename Values>
void fill(List list, const Values& values) {
  for (unsigned i = 0; i < values.size(); ++i) {
    list.set(i, static_cast<std::int64_t>(values[i]));
  }
}

std::vector<model::ElementId> ids(capnp::List<std::int64_t>::Reader list) {
  std::vector<model::ElementId> out;
  out.reserve(list.size());
  for (const auto v : list) {
    out.push_back(static_cast<model::ElementId>(v));
  }
  return out;
}

struct Encoder {
  capnp::MessageBuilder& b;
  std::uint64_t operator()(const PlanTreeInfo& m) const {
    auto r = b.initRoot<s::PlanTreeInfo>();
    r.setSenderId(m.sender.value());
    fill(r.initStateIds(static_cast<unsigned>(m.stateIds.size())), m.stateIds);
    fill(r.initEntryPointIds(static_cast<unsigned>(m.entryPointIds.size())), m.entryPointIds);
    fill(r.initSucceededEps(static_cast<unsigned>(m.succeededEntryPoints.size())),
         m.succeededEntryPoints);
    return capnp::typeId<s::PlanTreeInfo>();
  }
  std::uint64_t operator()(const AllocationAuthorityInfo& m) const {
    auto r = b.initRoot<s::AllocationAuthorityInfo>();
    r.setSenderId(m.sender.value());
    r.setPlanId(m.planId);
    r.setParentState(m.parentState);
    r.setPlanType(m.planType);
    r.setAuthority(m.authority.value());
    auto eps = r.initEntryPointAgents(static_cast<unsigned>(m.entryPointAgents.size()));
    for (unsigned i = 0; i < eps.size(); ++i) {
      const auto& e = m.entryPointAgents[i];
      eps[i].setEntryPoint(e.entryPoint);
      auto agents = eps[i].initAgents(static_cast<unsigned>(e.agents.size()));
      for (unsigned k = 0; k < agents.size(); ++k) {
        agents.set(k, e.agents[k].value());
      }
    }
    return capnp::typeId<s::AllocationAuthorityInfo>();
  }
  std::uint64_t operator()(const SyncTalk& m) const {
    auto r = b.initRoot<s::SyncTalk>();
    r.setSenderId(m.sender.value());
    r.setSynchronisationId(m.synchronisationId);
    auto rows = r.initSyncData(static_cast<unsigned>(m.syncData.size()));
    for (unsigned i = 0; i < rows.size(); ++i) {
      rows[i].setAgentId(m.syncData[i].agent.value());
      rows[i].setTransitionId(m.syncData[i].transitionId);
      rows[i].setTransitionHolds(m.syncData[i].conditionHolds);
      rows[i].setAck(m.syncData[i].ack);
    }
    return capnp::typeId<s::SyncTalk>();
  }
  std::uint64_t operator()(const SyncReady& m) const {
    auto r = b.initRoot<s::SyncReady>();
    r.setSenderId(m.sender.value());
    r.setSynchronisationId(m.synchronisationId);
    return capnp::typeId<s::SyncReady>();
  }
  std::uint64_t operator()(const RoleSwitch& m) const {
    auto r = b.initRoot<s::RoleSwitch>();
    r.setSenderId(m.sender.value());
    r.setRoleId(m.roleId);
    return capnp::typeId<s::RoleSwitch>();
  }
  std::uint64_t operator()(const EngineInfo& m) const {
    auto r = b.initRoot<s::EngineInfo>();
    r.setSenderId(m.sender.value());
    r.setMasterPlan(m.masterPlan);
    r.setCurrentPlan(m.currentPlan);
    r.setCurrentState(m.currentState);
    r.setCurrentRole(m.currentRole);
    r.setCurrentTask(m.currentTask);
    auto with = r.initAgentIdsWithMe(static_cast<unsigned>(m.agentsWithMe.size()));
    for (unsigned i = 0; i < with.size(); ++i) {
      with.set(i, m.agentsWithMe[i].value());
    }
    return capnp::typeId<s::EngineInfo>();
  }
  std::uint64_t operator()(const AgentQuery& m) const {
    auto r = b.initRoot<s::AgentQuery>();
    r.setSenderId(m.sender.value());
    r.setSenderSdk("knowteam");
    r.setPlanHash(m.planHash);
    return capnp::typeId<s::AgentQuery>();
  }
  std::uint64_t operator()(const AgentAnnouncement& m) const {
    auto r = b.initRoot<s::AgentAnnouncement>();
    r.setSenderId(m.sender.value());
    r.setSenderName(m.name);
    r.setSenderSdk("knowteam");
    r.setPlanHash(m.planHash);
    r.setRoleId(m.roleId);
    auto caps = r.initCapabilities(static_cast<unsigned>(m.capabilities.size()));
    unsigned i = 0;
    for (const auto& [k, v] : m.capabilities) {
      caps[i].setKey(k);
      caps[i].setValue(v);
      ++i;
    }
    return capnp::typeId<s::AgentAnnouncement>();
  }
  // The wire's value is the solver's own bytes: here the sort's index, then SolverValue's form.
  std::uint64_t operator()(const SolverResult& m) const {
    auto r = b.initRoot<s::SolverResult>();
    r.setSenderId(m.sender.value());
    auto vars = r.initVars(static_cast<unsigned>(m.vars.size()));
    for (unsigned i = 0; i < m.vars.size(); ++i) {
      std::vector<std::uint8_t> bytes{m.vars[i].sort};
      bytes.insert(bytes.end(), m.vars[i].value.begin(), m.vars[i].value.end());
      vars[i].setId(m.vars[i].id);
      vars[i].setValue(kj::arrayPtr(bytes.data(), bytes.size()));
    }
    return capnp::typeId<s::SolverResult>();
  }
};

template <typename T>
bool is(std::uint64_t id) {
  return id == capnp::typeId<T>();
}

}  // namespace

// In the order of the TeamMessage alternatives.
const std::vector<std::string_view>& engineTopics() {
  static const std::vector<std::string_view> kTopics = {
      "team/plantree", "team/authority", "team/sync",     "team/ready", "team/role",
      "team/info",     "team/query",     "team/announce", "team/solver"};
  static_assert(std::variant_size_v<TeamMessage> == 9);
  return kTopics;
}

std::string_view topicOf(const TeamMessage& message) {
  return engineTopics()[message.index()];
}

const std::vector<std::uint64_t>& engineSchemaIds() {
  static const std::vector<std::uint64_t> kIds = {
      capnp::typeId<s::PlanTreeInfo>(), capnp::typeId<s::AllocationAuthorityInfo>(),
      capnp::typeId<s::SyncTalk>(),     capnp::typeId<s::SyncReady>(),
      capnp::typeId<s::RoleSwitch>(),   capnp::typeId<s::EngineInfo>(),
      capnp::typeId<s::AgentQuery>(),   capnp::typeId<s::AgentAnnouncement>(),
      capnp::typeId<s::SolverResult>()};
  return kIds;
}

std::uint64_t encode(const TeamMessage& message, capnp::MessageBuilder& builder) {
  return std::visit(Encoder{builder}, message);
}

std::optional<TeamMessage> decode(std::uint64_t id, capnp::MessageReader& reader) {
  if (is<s::PlanTreeInfo>(id)) {
    const auto r = reader.getRoot<s::PlanTreeInfo>();
    return PlanTreeInfo{AgentId(r.getSenderId()), ids(r.getStateIds()), ids(r.getEntryPointIds()),
                        ids(r.getSucceededEps())};
  }
  if (is<s::AllocationAuthorityInfo>(id)) {
    const auto r = reader.getRoot<s::AllocationAuthorityInfo>();
    AllocationAuthorityInfo m;
    m.sender = AgentId(r.getSenderId());
    m.planId = r.getPlanId();
    m.parentState = r.getParentState();
    m.planType = r.getPlanType();
    m.authority = AgentId(r.getAuthority());
    for (const auto e : r.getEntryPointAgents()) {
      EntryPointAgents out{e.getEntryPoint(), {}};
      for (const auto a : e.getAgents()) {
        out.agents.push_back(AgentId(a));
      }
      m.entryPointAgents.push_back(std::move(out));
    }
    return m;
  }
  if (is<s::SyncTalk>(id)) {
    const auto r = reader.getRoot<s::SyncTalk>();
    SyncTalk m{AgentId(r.getSenderId()), r.getSynchronisationId(), {}};
    for (const auto row : r.getSyncData()) {
      m.syncData.push_back({AgentId(row.getAgentId()), row.getTransitionId(),
                            row.getTransitionHolds(), row.getAck()});
    }
    return m;
  }
  if (is<s::SyncReady>(id)) {
    const auto r = reader.getRoot<s::SyncReady>();
    return SyncReady{AgentId(r.getSenderId()), r.getSynchronisationId()};
  }
  if (is<s::RoleSwitch>(id)) {
    const auto r = reader.getRoot<s::RoleSwitch>();
    return RoleSwitch{AgentId(r.getSenderId()), r.getRoleId()};
  }
  if (is<s::EngineInfo>(id)) {
    const auto r = reader.getRoot<s::EngineInfo>();
    EngineInfo m{AgentId(r.getSenderId()),
                 r.getMasterPlan(),
                 r.getCurrentPlan(),
                 r.getCurrentState(),
                 r.getCurrentRole(),
                 r.getCurrentTask(),
                 {}};
    for (const auto a : r.getAgentIdsWithMe()) {
      m.agentsWithMe.push_back(AgentId(a));
    }
    return m;
  }
  if (is<s::AgentQuery>(id)) {
    const auto r = reader.getRoot<s::AgentQuery>();
    return AgentQuery{AgentId(r.getSenderId()), r.getPlanHash()};
  }
  if (is<s::AgentAnnouncement>(id)) {
    const auto r = reader.getRoot<s::AgentAnnouncement>();
    AgentAnnouncement m{
        AgentId(r.getSenderId()), r.getSenderName(), r.getPlanHash(), r.getRoleId(), {}};
    for (const auto c : r.getCapabilities()) {
      m.capabilities[c.getKey()] = c.getValue();
    }
    return m;
  }
  if (is<s::SolverResult>(id)) {
    const auto r = reader.getRoot<s::SolverResult>();
    SolverResult m{AgentId(r.getSenderId()), {}};
    for (const auto v : r.getVars()) {
      const auto bytes = v.getValue();
      if (bytes.size() == 0) {
        return std::nullopt;  // no sort byte: not ours
      }
      m.vars.push_back(SolverVar{v.getId(), bytes[0], {bytes.begin() + 1, bytes.end()}});
    }
    return m;
  }
  return std::nullopt;
}

}  // namespace knowteam::net

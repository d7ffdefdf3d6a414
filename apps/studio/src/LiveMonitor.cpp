#include "knowteam/studio/LiveMonitor.hpp"

#include "knowteam/net/Context.hpp"
#include "knowteam/net/Subscriber.hpp"
#include "knowteam/net/schemas/EngineMessages.capnp.h"

namespace knowteam::studio {

namespace schema = net::schema;
using nlohmann::json;

namespace {

net::SubscriberOptions monitorOptions() {
  net::SubscriberOptions options;
  options.name = "studio";
  return options;
}

}  // namespace

LiveMonitor::LiveMonitor()
    : context_(std::make_unique<net::Context>()),
      subscriber_(std::make_unique<net::Subscriber>(*context_, monitorOptions())) {
  subscriber_->subscribeAll();
  subscriber_->on<schema::EngineInfo>(
      [this](const net::MessageInfo&, schema::EngineInfo::Reader m) {
        std::lock_guard lock(mutex_);
        auto& a = agent(m.getSenderId());
        a["masterPlan"] = std::string(m.getMasterPlan().cStr());
        a["plan"] = std::string(m.getCurrentPlan().cStr());
        a["state"] = std::string(m.getCurrentState().cStr());
        a["role"] = std::string(m.getCurrentRole().cStr());
        a["task"] = std::string(m.getCurrentTask().cStr());
        json team = json::array();
        for (auto id : m.getAgentIdsWithMe())
          team.push_back(id);
        a["team"] = std::move(team);
        changes_.changed();
      });
  subscriber_->on<schema::PlanTreeInfo>(
      [this](const net::MessageInfo&, schema::PlanTreeInfo::Reader m) {
        std::lock_guard lock(mutex_);
        auto& a = agent(m.getSenderId());
        json states = json::array();
        for (auto id : m.getStateIds())
          states.push_back(id);
        json eps = json::array();
        for (auto id : m.getSucceededEps())
          eps.push_back(id);
        a["stateIds"] = std::move(states);
        a["succeededEntryPoints"] = std::move(eps);
        changes_.changed();
      });
  subscriber_->on<schema::AgentAnnouncement>(
      [this](const net::MessageInfo&, schema::AgentAnnouncement::Reader m) {
        std::lock_guard lock(mutex_);
        auto& a = agent(m.getSenderId());
        a["name"] = std::string(m.getSenderName().cStr());
        a["roleId"] = m.getRoleId();
        changes_.changed();
      });
  subscriber_->on<schema::RoleSwitch>(
      [this](const net::MessageInfo&, schema::RoleSwitch::Reader m) {
        std::lock_guard lock(mutex_);
        agent(m.getSenderId())["roleId"] = m.getRoleId();
        changes_.changed();
      });
}

LiveMonitor::~LiveMonitor() {
  close();
}

void LiveMonitor::connect(const std::vector<std::string>& addresses) {
  for (const auto& address : addresses) {
    subscriber_->connect(address);
    std::lock_guard lock(mutex_);
    addresses_.push_back(address);
  }
}

std::string LiveMonitor::bind(const std::string& address) {
  auto bound = subscriber_->bind(address);
  std::lock_guard lock(mutex_);
  addresses_.push_back(bound);
  return bound;
}

void LiveMonitor::start() {
  if (!subscriber_->running())
    subscriber_->start();
}

json& LiveMonitor::agent(std::uint64_t id) {
  auto [it, inserted] = agents_.try_emplace(id);
  if (inserted) {
    it->second = {{"id", std::to_string(id)}, {"name", ""}, {"messages", 0}};
  }
  it->second["messages"] = it->second["messages"].get<std::uint64_t>() + 1;
  return it->second;
}

json LiveMonitor::snapshot() const {
  std::lock_guard lock(mutex_);
  json agents = json::array();
  for (const auto& [id, a] : agents_) {
    (void)id;
    agents.push_back(a);
  }
  return {
      {"version", changes_.version()}, {"addresses", addresses_}, {"agents", std::move(agents)}};
}

std::uint64_t LiveMonitor::version() const {
  std::lock_guard lock(mutex_);
  return changes_.version();
}

std::uint64_t LiveMonitor::waitNewer(std::uint64_t seen, std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  return changes_.waitNewer(lock, seen, timeout);
}

void LiveMonitor::close() {
  {
    std::lock_guard lock(mutex_);
    if (!changes_.close())
      return;
  }
  if (subscriber_ && subscriber_->running())
    subscriber_->stop();
}

}  // namespace knowteam::studio

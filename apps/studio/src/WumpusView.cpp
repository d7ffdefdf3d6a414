#include "knowteam/studio/WumpusView.hpp"

#include "knowteam/net/Context.hpp"
#include "knowteam/net/Subscriber.hpp"
#include "knowteam/wumpus/WorldFile.hpp"
#include "knowteam/wumpus/schemas/Wumpus.capnp.h"

namespace knowteam::studio {

namespace ws = wumpus::schema;
using nlohmann::json;

namespace {

constexpr std::size_t kKeptActions = 30;

const char* headingName(ws::Heading h) {
  switch (h) {
    case ws::Heading::UP:
      return "up";
    case ws::Heading::RIGHT:
      return "right";
    case ws::Heading::DOWN:
      return "down";
    case ws::Heading::LEFT:
      return "left";
  }
  return "?";
}

const char* actionName(ws::Action a) {
  switch (a) {
    case ws::Action::TURN_LEFT:
      return "turn left";
    case ws::Action::TURN_RIGHT:
      return "turn right";
    case ws::Action::MOVE:
      return "move";
    case ws::Action::SHOOT:
      return "shoot";
    case ws::Action::GRAB:
      return "grab";
    case ws::Action::CLIMB:
      return "climb";
  }
  return "?";
}

WumpusView::Status statusOf(ws::AgentStatus::Reader r) {
  WumpusView::Status s;
  s.x = r.getX();
  s.y = r.getY();
  s.heading = headingName(r.getHeading());
  s.hasArrow = r.getHasArrow();
  s.hasGold = r.getHasGold();
  s.alive = r.getAlive();
  s.exited = r.getExited();
  s.exhausted = r.getExhausted();
  s.actions = r.getActions();
  return s;
}

WumpusView::Sensed sensedOf(ws::Perceptions::Reader r) {
  return {r.getBreeze(), r.getStench(), r.getGlitter(), r.getScream(), r.getBump()};
}

json cells(const std::set<wumpus::Cell>& set) {
  json list = json::array();
  for (const auto& c : set)
    list.push_back({c.x, c.y});
  return list;
}

net::SubscriberOptions viewSubscriber() {
  net::SubscriberOptions o;
  o.name = "studio-wumpus";
  return o;
}

}  // namespace

WumpusView::WumpusView(WumpusViewOptions options)
    : options_(std::move(options)), context_(std::make_unique<net::Context>()) {
  if (!options_.world.empty()) {
    const auto w = wumpus::loadWorldFile(options_.world);
    size_ = w.size;
    json spawns = json::array();
    for (const auto& s : w.spawns)
      spawns.push_back({{"agent", s.agentId}, {"x", s.cell.x}, {"y", s.cell.y}});
    world_ = {{"file", options_.world.string()}, {"size", w.size},
              {"traps", cells(w.traps)},         {"wumpi", cells(w.wumpi)},
              {"gold", {w.gold.x, w.gold.y}},    {"ladders", spawns}};
  }
  subscriber_ = std::make_unique<net::Subscriber>(*context_, viewSubscriber());
  subscriber_->subscribeAll();  // only the Wumpus server publishes on this socket
  subscriber_->on<ws::SpawnResponse>([this](const net::MessageInfo&, ws::SpawnResponse::Reader r) {
    if (!r.getAccepted())
      return;
    {
      std::lock_guard lock(mutex_);
      size_ = static_cast<int>(r.getWorldSize());
    }
    agentSeen(static_cast<int>(r.getAgentId()), statusOf(r.getStatus()),
              sensedOf(r.getPerceptions()), std::nullopt, 0);
  });
  subscriber_->on<ws::ActionResponse>([this](const net::MessageInfo&,
                                             ws::ActionResponse::Reader r) {
    if (!r.getAccepted())
      return;
    agentSeen(static_cast<int>(r.getAgentId()), statusOf(r.getStatus()),
              sensedOf(r.getPerceptions()), std::string(actionName(r.getAction())), r.getTurn());
  });
  subscriber_->on<ws::YourTurn>([this](const net::MessageInfo&, ws::YourTurn::Reader r) {
    turnOf(static_cast<int>(r.getAgentId()), r.getTurn());
  });
  subscriber_->on<ws::GameOver>([this](const net::MessageInfo&, ws::GameOver::Reader r) {
    over(r.getSolved(), r.getTurns(), r.getLeftWithGold());
  });
  if (!options_.connect.empty())
    subscriber_->connect(options_.connect);
}

WumpusView::~WumpusView() {
  close();
}

void WumpusView::start() {
  if (!subscriber_->running())
    subscriber_->start();
}

void WumpusView::close() {
  {
    std::lock_guard lock(mutex_);
    if (!changes_.close())
      return;
  }
  if (subscriber_ && subscriber_->running())
    subscriber_->stop();
}

void WumpusView::agentSeen(int agentId, const Status& status, const Sensed& sensed,
                           std::optional<std::string> action, std::uint64_t turn) {
  std::lock_guard lock(mutex_);
  agents_[agentId] = status;
  if (!status.exited && status.alive)
    visited_[{status.x, status.y}] = sensed;
  if (action) {
    actions_.push_back({{"turn", turn}, {"agent", agentId}, {"action", *action}});
    while (actions_.size() > kKeptActions)
      actions_.pop_front();
  }
  changes_.changed();
}

void WumpusView::turnOf(int agentId, std::uint64_t turn) {
  std::lock_guard lock(mutex_);
  whoseTurn_ = agentId;
  turn_ = turn;
  changes_.changed();
}

void WumpusView::over(bool solved, std::uint64_t turns, std::uint32_t leftWithGold) {
  std::lock_guard lock(mutex_);
  over_ = {{"solved", solved}, {"turns", turns}, {"leftWithGold", leftWithGold}};
  whoseTurn_ = 0;
  changes_.changed();
}

json WumpusView::snapshot() const {
  std::lock_guard lock(mutex_);
  json agents = json::array(), visited = json::array();
  for (const auto& [id, s] : agents_) {
    agents.push_back({{"id", id},
                      {"x", s.x},
                      {"y", s.y},
                      {"heading", s.heading},
                      {"hasArrow", s.hasArrow},
                      {"hasGold", s.hasGold},
                      {"alive", s.alive},
                      {"exited", s.exited},
                      {"exhausted", s.exhausted},
                      {"actions", s.actions}});
  }
  for (const auto& [cell, p] : visited_) {
    visited.push_back({{"x", cell.first},
                       {"y", cell.second},
                       {"breeze", p.breeze},
                       {"stench", p.stench},
                       {"glitter", p.glitter}});
  }
  return {{"version", changes_.version()},
          {"connect", options_.connect},
          {"size", size_},
          {"turn", turn_},
          {"whoseTurn", whoseTurn_},
          {"agents", agents},
          {"visited", visited},
          {"actions", json(actions_)},
          {"over", over_},
          {"world", world_}};
}

std::uint64_t WumpusView::waitNewer(std::uint64_t seen, std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  return changes_.waitNewer(lock, seen, timeout);
}

}  // namespace knowteam::studio

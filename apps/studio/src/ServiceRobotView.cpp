#include "knowteam/studio/ServiceRobotView.hpp"

#include <capnp/message.h>

#include <sstream>
#include <vector>

#include "knowteam/core/Error.hpp"
#include "knowteam/core/SystemClock.hpp"
#include "knowteam/dialogue/DialogueAgent.hpp"
#include "knowteam/dialogue/IdentityFile.hpp"
#include "knowteam/dialogue/OpenDialogues.hpp"
#include "knowteam/net/Context.hpp"
#include "knowteam/net/Publisher.hpp"
#include "knowteam/net/Subscriber.hpp"
#include "knowteam/servicerobots/ObjectsFile.hpp"
#include "knowteam/servicerobots/Protocol.hpp"
#include "knowteam/servicerobots/TmxLoader.hpp"

namespace knowteam::studio {

namespace sr = servicerobots;
using nlohmann::json;

namespace {

constexpr std::size_t kKept = 20;  // completed tasks, teachings and command results shown

sr::World loadWorld(const ServiceRobotViewOptions& o) {
  const auto objects = o.objects.empty() ? o.map.parent_path() / "Objects.conf" : o.objects;
  auto map = sr::loadTmxMap(o.map);  // the map's problems first, then the objects'
  const auto specs = sr::loadObjects(objects);
  return sr::World(std::move(map), specs, objects.string());
}

json cellJson(sr::Cell c) {
  return {{"x", c.x}, {"y", c.y}};
}

void keep(std::deque<json>& list, json item) {
  list.push_back(std::move(item));
  while (list.size() > kKept)
    list.pop_front();
}

json taskJson(const sr::TransportTask& t) {
  return {{"id", t.id},
          {"human", t.humanId},
          {"colour", sr::toString(t.colour)},
          {"destination", cellJson(t.destination)},
          {"area", sr::toString(t.area)},
          {"givenAtTick", t.givenAtTick}};
}

int number(const std::vector<std::string>& words, std::size_t i, const std::string& line,
           const char* what) {
  if (i >= words.size())
    throw InputError("command '" + line + "': " + what + " missing");
  try {
    std::size_t used = 0;
    const int n = std::stoi(words[i], &used);
    if (used == words[i].size())
      return n;
  } catch (const std::exception&) {
  }
  throw InputError("command '" + line + "': " + what + " '" + words[i] + "' is not a number");
}

sr::Command parseCommand(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> words;
  for (std::string w; in >> w;)
    words.push_back(w);
  if (words.empty())
    throw InputError("empty command; use task, teach, spawn, move, open, close, pickup, putdown");
  const std::string& verb = words[0];
  sr::Command c;
  if (verb == "task") {
    c.agentId = words.size() > 1 ? number(words, 1, line, "human id") : 0;
    c.what = sr::GiveTask{};
  } else if (verb == "teach") {
    const auto at = line.find("teach") + 5;
    const auto text = line.substr(line.find_first_not_of(" \t", at) == std::string::npos
                                      ? line.size()
                                      : line.find_first_not_of(" \t", at));
    if (text.empty())
      throw InputError("command '" + line + "': teach needs ASP text");
    c.what = sr::Teach{text};
  } else if (verb == "spawn") {
    c.agentId = number(words, 1, line, "robot id");
    sr::SpawnRobot spawn;
    if (words.size() > 2)
      spawn.at = sr::Cell{number(words, 2, line, "x"), number(words, 3, line, "y")};
    c.what = spawn;
  } else if (verb == "move") {
    c.agentId = number(words, 1, line, "robot id");
    const std::string d = words.size() > 2 ? words[2] : "";
    if (d == "up")
      c.what = sr::Action::move(sr::Direction::Up);
    else if (d == "down")
      c.what = sr::Action::move(sr::Direction::Down);
    else if (d == "left")
      c.what = sr::Action::move(sr::Direction::Left);
    else if (d == "right")
      c.what = sr::Action::move(sr::Direction::Right);
    else
      throw InputError("command '" + line + "': the direction must be up, down, left or right");
  } else if (verb == "open" || verb == "close") {
    c.agentId = number(words, 1, line, "robot id");
    const int door = number(words, 2, line, "door id");
    c.what = verb == "open" ? sr::Action::open(door) : sr::Action::close(door);
  } else if (verb == "pickup") {
    c.agentId = number(words, 1, line, "robot id");
    c.what = sr::Action::pickUp(number(words, 2, line, "cup id"));
  } else if (verb == "putdown") {
    c.agentId = number(words, 1, line, "robot id");
    c.what = sr::Action::putDown({number(words, 2, line, "x"), number(words, 3, line, "y")});
  } else {
    throw InputError("command '" + line + "': unknown verb '" + verb +
                     "'; use task, teach, spawn, move, open, close, pickup, putdown");
  }
  return c;
}

net::SubscriberOptions viewSubscriber() {
  net::SubscriberOptions o;
  o.name = "studio-srsim";
  return o;
}
net::PublisherOptions viewPublisher() {
  net::PublisherOptions o;
  o.name = "studio-srsim";
  return o;
}

}  // namespace

ServiceRobotView::ServiceRobotView(ServiceRobotViewOptions options)
    : options_(std::move(options)),
      initial_(loadWorld(options_)),
      context_(std::make_unique<net::Context>()) {
  for (const auto& a : initial_.agents())
    agents_[a.id] = a;
  for (const auto& c : initial_.cups())
    cups_[c.id] = c;
  for (const auto& d : initial_.doors())
    doors_[d.id] = d;
  subscriber_ = std::make_unique<net::Subscriber>(*context_, viewSubscriber());
  subscriber_->subscribeAll();  // only the simulator publishes on this socket
  subscriber_->on<sr::schema::Perception>(
      [this](const net::MessageInfo&, sr::schema::Perception::Reader r) {
        apply(sr::fromWire(r), r.getTick());
      });
  subscriber_->on<sr::schema::WorldEvent>(
      [this](const net::MessageInfo&, sr::schema::WorldEvent::Reader r) {
        apply(sr::fromWire(r));
      });
  subscriber_->on<sr::schema::WorldSnapshot>(
      [this](const net::MessageInfo&, sr::schema::WorldSnapshot::Reader r) {
        apply(sr::fromWire(r));
      });
  subscriber_->on<sr::schema::CommandResult>(
      [this](const net::MessageInfo&, sr::schema::CommandResult::Reader r) {
        apply(sr::Event{r.getTick(), sr::fromWire(r)});
      });
  if (!options_.connect.empty())
    subscriber_->connect(options_.connect);
  if (!options_.commands.empty()) {
    publisher_ = std::make_unique<net::Publisher>(*context_, viewPublisher());
    publisher_->connect(options_.commands);
  }
  if (!options_.identity.empty()) {
    dialogue::Directory peers;
    std::vector<std::pair<std::string, std::string>> links;  // inbox, outbox
    for (const auto& spec : options_.robots) {
      const auto eq = spec.find('=');
      const auto comma = spec.find(',', eq == std::string::npos ? 0 : eq);
      if (eq == std::string::npos || comma == std::string::npos)
        throw InputError("robot '" + spec + "': expected NAME.pub=INBOX,OUTBOX");
      auto peer = dialogue::loadPeer(spec.substr(0, eq), dialogue::PeerRole::Teammate);
      robotIds_[peer.name] = peer.id.value();
      links.emplace_back(spec.substr(eq + 1, comma - eq - 1), spec.substr(comma + 1));
      peers.add(std::move(peer));
    }
    clock_ = std::make_unique<SystemClock>();
    dialogue_ = std::make_unique<dialogue::DialogueAgent>(
        *context_, dialogue::loadIdentity(options_.identity), std::move(peers), *clock_);
    for (const auto& [inbox, outbox] : links) {
      dialogue_->connectToInbox(inbox);
      dialogue_->connect(outbox);
    }
    dialogue_->start();
  }
}

ServiceRobotView::~ServiceRobotView() {
  close();
}

void ServiceRobotView::start() {
  if (!subscriber_->running())
    subscriber_->start();
}

void ServiceRobotView::close() {
  {
    std::lock_guard lock(mutex_);
    if (!changes_.close())
      return;
  }
  if (subscriber_ && subscriber_->running())
    subscriber_->stop();
  if (dialogue_)
    dialogue_->stop();
}

void ServiceRobotView::apply(const sr::Perception& p, std::uint64_t tick) {
  std::lock_guard lock(mutex_);
  bool change = tick_ / 30 != tick / 30;  // the clock shown moves once a simulated second
  tick_ = std::max(tick_, tick);
  auto& a = agents_[p.agentId];
  if (a.id != p.agentId || a.cell != p.position || a.carrying != p.carrying ||
      a.kind != sr::AgentKind::Robot) {
    if (a.carrying && a.carrying != p.carrying) {
      // Put down where nobody saw it yet: on the robot's cell until a perception says more.
      auto& dropped = cups_[*a.carrying];
      if (dropped.carrier == p.agentId) {
        dropped.carrier.reset();
        dropped.cell = p.position;
      }
    }
    a = {p.agentId, sr::AgentKind::Robot, p.position, p.carrying};
    change = true;
  }
  if (p.carrying) {
    auto& cup = cups_[*p.carrying];
    if (cup.carrier != p.agentId) {
      cup.id = *p.carrying;
      cup.carrier = p.agentId;
      cup.cell.reset();
      change = true;
    }
  }
  for (const auto& seen : p.cups) {
    auto& cup = cups_[seen.id];
    if (cup.cell != seen.cell || cup.carrier) {
      cup = {seen.id, seen.colour, seen.cell, std::nullopt};
      change = true;
    }
  }
  for (const auto& seen : p.doors) {
    auto& door = doors_[seen.id];
    if (door.open != seen.open || door.cell != seen.cell) {
      door = {seen.id, seen.cell, seen.open};
      change = true;
    }
  }
  for (const auto& seen : p.agents) {
    auto& other = agents_[seen.id];
    if (other.cell != seen.cell || other.id != seen.id) {
      other.id = seen.id;
      other.kind = seen.kind;
      other.cell = seen.cell;
      change = true;
    }
  }
  if (change)
    changes_.changed();
}

void ServiceRobotView::apply(const sr::Event& e) {
  std::lock_guard lock(mutex_);
  tick_ = std::max(tick_, e.tick);
  std::visit(
      [&](const auto& b) {
        using T = std::decay_t<decltype(b)>;
        if constexpr (std::is_same_v<T, sr::CommandDone>) {
          keep(results_, {{"tick", e.tick},
                          {"agent", b.agentId},
                          {"command", b.command},
                          {"accepted", b.accepted},
                          {"reason", b.reason}});
        } else if constexpr (std::is_same_v<T, sr::AgentSpawned>) {
          agents_[b.agentId] = {b.agentId, b.kind, b.cell, std::nullopt};
        } else if constexpr (std::is_same_v<T, sr::CupBeamed>) {
          auto& cup = cups_[b.cupId];
          cup.id = b.cupId;
          cup.cell = b.to;
          cup.carrier.reset();
        } else if constexpr (std::is_same_v<T, sr::TaskGiven>) {
          tasks_[b.task.id] = b.task;
        } else if constexpr (std::is_same_v<T, sr::TaskCompleted>) {
          tasks_.erase(b.taskId);
          keep(completed_, {{"tick", e.tick},
                            {"task", b.taskId},
                            {"agent", b.agentId},
                            {"cup", b.cupId},
                            {"seconds", static_cast<double>(b.ticks) / 30.0}});
        } else if constexpr (std::is_same_v<T, sr::Taught>) {
          keep(taught_, {{"tick", e.tick}, {"human", b.humanId}, {"asp", b.asp}});
        }
      },
      e.body);
  changes_.changed();
}

void ServiceRobotView::apply(const sr::WorldState& s) {
  std::lock_guard lock(mutex_);
  if (s.tick < tick_)
    return;  // older than what the panel has seen since
  tick_ = s.tick;
  agents_.clear();
  for (const auto& a : s.agents)
    agents_[a.id] = a;
  cups_.clear();
  for (const auto& c : s.cups)
    cups_[c.id] = c;
  doors_.clear();
  for (const auto& d : s.doors)
    doors_[d.id] = d;
  tasks_.clear();
  for (const auto& t : s.tasks)
    tasks_[t.id] = t;
  changes_.changed();
}

json ServiceRobotView::map() const {
  const auto& m = initial_.map();
  json rows = json::array();
  for (int y = 0; y < m.height(); ++y) {
    std::string row;
    for (int x = 0; x < m.width(); ++x)
      row += m.isWall({x, y}) ? '#' : '.';
    rows.push_back(std::move(row));
  }
  json rooms = json::array();
  for (const auto& r : m.rooms()) {
    json cells = json::array();
    for (const auto& c : r.cells)
      cells.push_back({c.x, c.y});
    rooms.push_back({{"name", r.name}, {"type", sr::tileTypeName(r.type)}, {"cells", cells}});
  }
  return {{"width", m.width()},
          {"height", m.height()},
          {"rows", rows},
          {"rooms", rooms},
          {"file", options_.map.string()}};
}

json ServiceRobotView::snapshot() const {
  std::lock_guard lock(mutex_);
  json agents = json::array(), cups = json::array(), doors = json::array(), tasks = json::array();
  for (const auto& [id, a] : agents_) {
    agents.push_back({{"id", id},
                      {"kind", sr::toString(a.kind)},
                      {"x", a.cell.x},
                      {"y", a.cell.y},
                      {"carrying", a.carrying ? json(*a.carrying) : json()}});
  }
  for (const auto& [id, c] : cups_) {
    json cup = {{"id", id}, {"colour", sr::toString(c.colour)}};
    if (c.cell) {
      cup["x"] = c.cell->x;
      cup["y"] = c.cell->y;
    }
    if (c.carrier)
      cup["carrier"] = *c.carrier;
    cups.push_back(std::move(cup));
  }
  for (const auto& [id, d] : doors_)
    doors.push_back({{"id", id}, {"x", d.cell.x}, {"y", d.cell.y}, {"open", d.open}});
  for (const auto& [id, t] : tasks_)
    tasks.push_back(taskJson(t));
  return {{"version", changes_.version()},
          {"tick", tick_},
          {"connect", options_.connect},
          {"commands", options_.commands},
          {"agents", agents},
          {"cups", cups},
          {"doors", doors},
          {"tasks", tasks},
          {"completed", json(completed_)},
          {"taught", json(taught_)},
          {"results", json(results_)}};
}

std::uint64_t ServiceRobotView::waitNewer(std::uint64_t seen,
                                          std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  return changes_.waitNewer(lock, seen, timeout);
}

json ServiceRobotView::say(const std::string& line) {
  std::istringstream in(line);
  std::string verb, name, kind;
  in >> verb >> name >> kind;
  if (!dialogue_)
    throw InputError(
        "no speech acts: start the Studio with --srsim-identity NAME.id and "
        "--srsim-robot NAME.pub=INBOX,OUTBOX");
  const auto robot = robotIds_.find(name);
  if (robot == robotIds_.end()) {
    std::string known;
    for (const auto& [n, id] : robotIds_)
      known += (known.empty() ? "" : ", ") + n;
    throw InputError("say: no robot '" + name + "' (known: " + known + ")");
  }
  std::string rest;
  std::getline(in, rest);
  const auto start = rest.find_first_not_of(" \t");
  rest = start == std::string::npos ? "" : rest.substr(start);
  dialogue::Performative performative = dialogue::Performative::Inform;
  dialogue::Content content;
  if (kind == "command") {
    std::istringstream words(rest);
    dialogue::Task task;
    words >> task.name;
    for (std::string w; words >> w;) {
      const auto eq = w.find('=');
      if (eq == std::string::npos)
        throw InputError("say: command parameter '" + w + "' is no key=value");
      task.parameters.emplace_back(w.substr(0, eq), w.substr(eq + 1));
    }
    if (task.name.empty())
      throw InputError("say: command needs a task name, e.g. transport task=1 colour=red x=3 y=4");
    performative = dialogue::Performative::Command;
    content = task;
  } else if (kind == "inform" && !rest.empty()) {
    content = dialogue::Program{rest, false};
  } else if (kind == "query" && !rest.empty()) {
    performative = dialogue::Performative::Query;
    content = dialogue::FilterRequest{rest};
  } else {
    throw InputError("say NAME command TASK [key=value...] | inform ASP | query TEMPLATES");
  }
  dialogue::SpeechAct reply;
  try {
    reply = dialogue_->requestReliably(AgentId(robot->second), performative, content,
                                       std::chrono::seconds(3), std::chrono::milliseconds(200));
  } catch (const dialogue::DialogueTimeout&) {
    throw InputError("say: " + name + " did not answer within 3 s");
  }
  json out = {{"sent", line}, {"to", name}};
  if (const auto* s = std::get_if<dialogue::Status>(&reply.content)) {
    out["accepted"] = s->accepted;
    out["reason"] = s->reason;
  } else if (const auto* a = std::get_if<dialogue::Answer>(&reply.content)) {
    out["accepted"] = true;
    out["inAll"] = a->inAll;
    out["inSome"] = a->inSome;
  }
  {
    std::lock_guard lock(mutex_);
    keep(results_, {{"tick", tick_},
                    {"agent", name},
                    {"command", line},
                    {"accepted", out.value("accepted", false)},
                    {"reason", out.value("reason", std::string())}});
    changes_.changed();
  }
  return out;
}

json ServiceRobotView::send(const std::string& line) {
  if (line.rfind("say", 0) == 0 && (line.size() == 3 || line[3] == ' '))
    return say(line);
  auto command = parseCommand(line);
  if (!publisher_)
    throw InputError("no simulator command address; start the Studio with --srsim-commands ADDR");
  {
    std::lock_guard lock(mutex_);
    command.commandId = nextCommandId_++;
  }
  capnp::MallocMessageBuilder message;
  sr::toWire(command, message.initRoot<sr::schema::Command>());
  publisher_->publish<sr::schema::Command>(sr::kCommandTopic, message);
  return {{"sent", line}, {"agent", command.agentId}, {"commandId", command.commandId}};
}

}  // namespace knowteam::studio

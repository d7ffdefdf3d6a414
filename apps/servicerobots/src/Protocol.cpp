#include "knowteam/servicerobots/Protocol.hpp"

#include "knowteam/core/Error.hpp"

namespace knowteam::servicerobots {

namespace {

template <typename Enum>
Enum checked(Enum value, unsigned count, const char* what) {
  if (static_cast<unsigned>(value) >= count)
    throw InputError(std::string("unknown ") + what + " " +
                     std::to_string(static_cast<unsigned>(value)));
  return value;
}

void cellTo(Cell c, schema::Cell::Builder out) {
  out.setX(c.x);
  out.setY(c.y);
}
Cell cellFrom(schema::Cell::Reader in) {
  return {in.getX(), in.getY()};
}

schema::Direction directionTo(Direction d) {
  return static_cast<schema::Direction>(static_cast<unsigned>(d));
}
Direction directionFrom(schema::Direction d) {
  return static_cast<Direction>(checked(d, 4, "direction"));
}
schema::Colour colourTo(CupColour c) {
  return static_cast<schema::Colour>(static_cast<unsigned>(c));
}
CupColour colourFrom(schema::Colour c) {
  return static_cast<CupColour>(checked(c, 3, "colour"));
}
schema::AgentKind kindTo(AgentKind k) {
  return static_cast<schema::AgentKind>(static_cast<unsigned>(k));
}
AgentKind kindFrom(schema::AgentKind k) {
  return static_cast<AgentKind>(checked(k, 2, "agent kind"));
}
schema::Area areaTo(Area a) {
  return static_cast<schema::Area>(static_cast<unsigned>(a));
}
Area areaFrom(schema::Area a) {
  return static_cast<Area>(checked(a, 3, "area"));
}

}  // namespace

std::string agentTopic(int agentId) {
  return "srsim/agent/" + std::to_string(agentId);
}

void toWire(const Command& command, schema::Command::Builder out) {
  out.setAgentId(command.agentId);
  out.setCommandId(command.commandId);
  if (const auto* s = std::get_if<SpawnRobot>(&command.what)) {
    if (s->at)
      cellTo(*s->at, out.initSpawnAt());
    else
      out.setSpawn();
  } else if (const auto* a = std::get_if<Action>(&command.what)) {
    switch (a->type) {
      case ActionType::Move:
        out.setMove(directionTo(a->direction));
        break;
      case ActionType::Open:
        out.setOpen(a->objectId);
        break;
      case ActionType::Close:
        out.setClose(a->objectId);
        break;
      case ActionType::PickUp:
        out.setPickUp(a->objectId);
        break;
      case ActionType::PutDown:
        cellTo(a->target, out.initPutDown());
        break;
    }
  } else if (std::holds_alternative<GiveTask>(command.what)) {
    out.setGiveTask();
  } else {
    out.setTeach(std::get<Teach>(command.what).asp);
  }
}

Command fromWire(schema::Command::Reader in) {
  Command c{in.getAgentId(), in.getCommandId(), SpawnRobot{}};
  switch (in.which()) {
    case schema::Command::SPAWN:
      break;
    case schema::Command::SPAWN_AT:
      c.what = SpawnRobot{cellFrom(in.getSpawnAt())};
      break;
    case schema::Command::MOVE:
      c.what = Action::move(directionFrom(in.getMove()));
      break;
    case schema::Command::OPEN:
      c.what = Action::open(in.getOpen());
      break;
    case schema::Command::CLOSE:
      c.what = Action::close(in.getClose());
      break;
    case schema::Command::PICK_UP:
      c.what = Action::pickUp(in.getPickUp());
      break;
    case schema::Command::PUT_DOWN:
      c.what = Action::putDown(cellFrom(in.getPutDown()));
      break;
    case schema::Command::GIVE_TASK:
      c.what = GiveTask{};
      break;
    case schema::Command::TEACH:
      c.what = Teach{in.getTeach().cStr()};
      break;
    default:
      throw InputError("unknown command kind " + std::to_string(static_cast<unsigned>(in.which())));
  }
  return c;
}

void toWire(const Perception& p, std::uint64_t tick, schema::Perception::Builder out) {
  out.setTick(tick);
  out.setAgentId(p.agentId);
  cellTo(p.position, out.initPosition());
  out.setCarrying(p.carrying ? *p.carrying : -1);
  auto cells = out.initVisibleCells(static_cast<unsigned>(p.visibleCells.size()));
  for (unsigned i = 0; i < p.visibleCells.size(); ++i)
    cellTo(p.visibleCells[i], cells[i]);
  auto cups = out.initCups(static_cast<unsigned>(p.cups.size()));
  for (unsigned i = 0; i < p.cups.size(); ++i) {
    cups[i].setId(p.cups[i].id);
    cups[i].setColour(colourTo(p.cups[i].colour));
    cellTo(p.cups[i].cell, cups[i].initCell());
  }
  auto doors = out.initDoors(static_cast<unsigned>(p.doors.size()));
  for (unsigned i = 0; i < p.doors.size(); ++i) {
    doors[i].setId(p.doors[i].id);
    doors[i].setOpen(p.doors[i].open);
    cellTo(p.doors[i].cell, doors[i].initCell());
  }
  auto agents = out.initAgents(static_cast<unsigned>(p.agents.size()));
  for (unsigned i = 0; i < p.agents.size(); ++i) {
    agents[i].setId(p.agents[i].id);
    agents[i].setKind(kindTo(p.agents[i].kind));
    cellTo(p.agents[i].cell, agents[i].initCell());
  }
}

Perception fromWire(schema::Perception::Reader in) {
  Perception p;
  p.agentId = in.getAgentId();
  p.position = cellFrom(in.getPosition());
  if (in.getCarrying() >= 0)
    p.carrying = in.getCarrying();
  for (auto c : in.getVisibleCells())
    p.visibleCells.push_back(cellFrom(c));
  for (auto c : in.getCups())
    p.cups.push_back({c.getId(), colourFrom(c.getColour()), cellFrom(c.getCell())});
  for (auto d : in.getDoors())
    p.doors.push_back({d.getId(), cellFrom(d.getCell()), d.getOpen()});
  for (auto a : in.getAgents())
    p.agents.push_back({a.getId(), kindFrom(a.getKind()), cellFrom(a.getCell())});
  return p;
}

void toWire(const CommandDone& done, std::uint64_t tick, schema::CommandResult::Builder out) {
  out.setTick(tick);
  out.setAgentId(done.agentId);
  out.setCommandId(done.commandId);
  out.setCommand(done.command);
  out.setAccepted(done.accepted);
  out.setReason(done.reason);
}

CommandDone fromWire(schema::CommandResult::Reader in) {
  return {in.getAgentId(), in.getCommandId(), in.getCommand().cStr(), in.getAccepted(),
          in.getReason().cStr()};
}

namespace {
struct EventTo {
  schema::WorldEvent::Builder out;
  void operator()(const CommandDone&) {
    throw StateError("a CommandDone goes to its agent as a CommandResult, not as a WorldEvent");
  }
  void operator()(const AgentSpawned& e) {
    auto g = out.initSpawned();
    g.setAgentId(e.agentId);
    g.setKind(kindTo(e.kind));
    cellTo(e.cell, g.initCell());
  }
  void operator()(const CupBeamed& e) {
    auto g = out.initBeamed();
    g.setCupId(e.cupId);
    cellTo(e.from, g.initFrom());
    cellTo(e.to, g.initTo());
    g.setArea(areaTo(e.area));
  }
  void operator()(const TaskGiven& e) {
    auto t = out.initTaskGiven();
    t.setId(e.task.id);
    t.setHumanId(e.task.humanId);
    t.setColour(colourTo(e.task.colour));
    cellTo(e.task.destination, t.initDestination());
    t.setArea(areaTo(e.task.area));
    t.setGivenAtTick(e.task.givenAtTick);
  }
  void operator()(const TaskCompleted& e) {
    auto g = out.initTaskCompleted();
    g.setTaskId(e.taskId);
    g.setAgentId(e.agentId);
    g.setCupId(e.cupId);
    g.setTicks(e.ticks);
  }
  void operator()(const Taught& e) {
    auto g = out.initTaught();
    g.setHumanId(e.humanId);
    g.setAsp(e.asp);
  }
};
}  // namespace

void toWire(const Event& event, schema::WorldEvent::Builder out) {
  out.setTick(event.tick);
  EventTo to{out};
  std::visit(to, event.body);
}

Event fromWire(schema::WorldEvent::Reader in) {
  Event e{in.getTick(), Taught{}};
  switch (in.which()) {
    case schema::WorldEvent::SPAWNED: {
      auto g = in.getSpawned();
      e.body = AgentSpawned{g.getAgentId(), kindFrom(g.getKind()), cellFrom(g.getCell())};
      break;
    }
    case schema::WorldEvent::BEAMED: {
      auto g = in.getBeamed();
      e.body = CupBeamed{g.getCupId(), cellFrom(g.getFrom()), cellFrom(g.getTo()),
                         areaFrom(g.getArea())};
      break;
    }
    case schema::WorldEvent::TASK_GIVEN: {
      auto t = in.getTaskGiven();
      e.body = TaskGiven{{t.getId(), t.getHumanId(), colourFrom(t.getColour()),
                          cellFrom(t.getDestination()), areaFrom(t.getArea()), t.getGivenAtTick()}};
      break;
    }
    case schema::WorldEvent::TASK_COMPLETED: {
      auto g = in.getTaskCompleted();
      e.body = TaskCompleted{g.getTaskId(), g.getAgentId(), g.getCupId(), g.getTicks()};
      break;
    }
    case schema::WorldEvent::TAUGHT: {
      auto g = in.getTaught();
      e.body = Taught{g.getHumanId(), g.getAsp().cStr()};
      break;
    }
    default:
      throw InputError("unknown world event " + std::to_string(static_cast<unsigned>(in.which())));
  }
  return e;
}

namespace {
void taskTo(const TransportTask& task, schema::TransportTask::Builder t) {
  t.setId(task.id);
  t.setHumanId(task.humanId);
  t.setColour(colourTo(task.colour));
  cellTo(task.destination, t.initDestination());
  t.setArea(areaTo(task.area));
  t.setGivenAtTick(task.givenAtTick);
}
TransportTask taskFrom(schema::TransportTask::Reader t) {
  return {t.getId(),
          t.getHumanId(),
          colourFrom(t.getColour()),
          cellFrom(t.getDestination()),
          areaFrom(t.getArea()),
          t.getGivenAtTick()};
}
}  // namespace

WorldState worldState(const Simulator& simulator) {
  const World& w = simulator.world();
  return {simulator.ticks(), w.agents(), w.cups(), w.doors(), simulator.openTasks()};
}

void toWire(const WorldState& state, schema::WorldSnapshot::Builder out) {
  out.setTick(state.tick);
  auto agents = out.initAgents(static_cast<unsigned>(state.agents.size()));
  for (unsigned i = 0; i < state.agents.size(); ++i) {
    const Agent& a = state.agents[i];
    agents[i].setId(a.id);
    agents[i].setKind(kindTo(a.kind));
    cellTo(a.cell, agents[i].initCell());
    agents[i].setCarrying(a.carrying.value_or(-1));
  }
  auto cups = out.initCups(static_cast<unsigned>(state.cups.size()));
  for (unsigned i = 0; i < state.cups.size(); ++i) {
    const Cup& c = state.cups[i];
    cups[i].setId(c.id);
    cups[i].setColour(colourTo(c.colour));
    cellTo(c.cell.value_or(Cell{}), cups[i].initCell());
    cups[i].setCarrier(c.carrier.value_or(-1));
  }
  auto doors = out.initDoors(static_cast<unsigned>(state.doors.size()));
  for (unsigned i = 0; i < state.doors.size(); ++i) {
    doors[i].setId(state.doors[i].id);
    cellTo(state.doors[i].cell, doors[i].initCell());
    doors[i].setOpen(state.doors[i].open);
  }
  auto tasks = out.initTasks(static_cast<unsigned>(state.tasks.size()));
  for (unsigned i = 0; i < state.tasks.size(); ++i)
    taskTo(state.tasks[i], tasks[i]);
}

WorldState fromWire(schema::WorldSnapshot::Reader in) {
  WorldState s;
  s.tick = in.getTick();
  for (auto a : in.getAgents())
    s.agents.push_back({a.getId(), kindFrom(a.getKind()), cellFrom(a.getCell()),
                        a.getCarrying() < 0 ? std::nullopt : std::optional<int>(a.getCarrying())});
  for (auto c : in.getCups()) {
    Cup cup{c.getId(), colourFrom(c.getColour()), std::nullopt, std::nullopt};
    if (c.getCarrier() < 0)
      cup.cell = cellFrom(c.getCell());
    else
      cup.carrier = c.getCarrier();
    s.cups.push_back(cup);
  }
  for (auto d : in.getDoors())
    s.doors.push_back({d.getId(), cellFrom(d.getCell()), d.getOpen()});
  for (auto t : in.getTasks())
    s.tasks.push_back(taskFrom(t));
  return s;
}

}  // namespace knowteam::servicerobots

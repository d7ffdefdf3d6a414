#include "knowteam/servicerobots/agent/RobotSpeechActs.hpp"

#include <charconv>

#include "knowteam/core/Error.hpp"
#include "knowteam/kb/FilterQuery.hpp"

namespace knowteam::servicerobots::agent {

namespace {

const std::string* parameter(const dialogue::Task& task, const std::string& name) {
  for (const auto& [key, value] : task.parameters)
    if (key == name)
      return &value;
  return nullptr;
}

long long number(const dialogue::Task& task, const std::string& name, bool required = true) {
  const std::string* text = parameter(task, name);
  if (!text) {
    if (required)
      throw InputError("transport task: parameter '" + name + "' missing");
    return 0;
  }
  long long value = 0;
  const auto [end, error] = std::from_chars(text->data(), text->data() + text->size(), value);
  if (error != std::errc() || end != text->data() + text->size())
    throw InputError("transport task: parameter '" + name + "' is '" + *text + "', not a number");
  return value;
}

int intNumber(const dialogue::Task& task, const std::string& name, bool required = true) {
  const long long v = number(task, name, required);
  if (v < -1000000000LL || v > 1000000000LL)
    throw InputError("transport task: parameter '" + name + "' is out of range");
  return static_cast<int>(v);
}

}  // namespace

AgentId humanAgentId(int humanId) {
  return AgentId::fromName("human" + std::to_string(humanId));
}

std::vector<std::string> sharedSightingPredicates() {
  return {"cupAt/4", "gone/1"};
}

dialogue::Task transportCommand(const TransportTask& task) {
  dialogue::Task t;
  t.name = "transport";
  t.parameters = {
      {"task", std::to_string(task.id)},          {"human", std::to_string(task.humanId)},
      {"colour", toString(task.colour)},          {"x", std::to_string(task.destination.x)},
      {"y", std::to_string(task.destination.y)},  {"area", toString(task.area)},
      {"given", std::to_string(task.givenAtTick)}};
  return t;
}

TransportTask parseTransportCommand(const dialogue::Task& task) {
  if (task.name != "transport")
    throw InputError("task '" + task.name + "': a service robot does only 'transport' tasks");
  TransportTask t;
  t.id = intNumber(task, "task");
  t.humanId = intNumber(task, "human", false);
  const std::string* colour = parameter(task, "colour");
  if (!colour)
    throw InputError("transport task: parameter 'colour' missing");
  const auto c = parseCupColour(*colour);
  if (!c)
    throw InputError("transport task: colour '" + *colour + "' is not blue, red or yellow");
  t.colour = *c;
  t.destination = Cell{intNumber(task, "x"), intNumber(task, "y")};
  if (const std::string* area = parameter(task, "area")) {
    if (*area == "kitchen")
      t.area = Area::Kitchen;
    else if (*area == "office")
      t.area = Area::Office;
    else if (*area == "elsewhere")
      t.area = Area::Elsewhere;
    else
      throw InputError("transport task: area '" + *area + "' is not kitchen, office or elsewhere");
  }
  const long long given = number(task, "given", false);
  if (given < 0)
    throw InputError("transport task: parameter 'given' is negative");
  t.givenAtTick = static_cast<std::uint64_t>(given);
  return t;
}

std::string sightingQuery(CupColour colour) {
  return std::string("seen(wildcard,") + toString(colour) + ",wildcard,wildcard,wildcard)";
}

bool isSightingQuery(const std::string& templates) {
  try {
    const auto q = kb::FilterQuery::parse(templates);
    if (q.templates().empty())
      return false;
    for (const auto& t : q.templates())
      if (t.type() != Clingo::SymbolType::Function || std::string_view(t.name()) != "seen" ||
          t.arguments().size() != 5 || !t.is_positive())
        return false;
    return true;
  } catch (const InputError&) {
    return false;
  }
}

Clingo::Symbol seenLiteral(int cupId, CupColour colour, Cell cell, std::uint64_t tick) {
  return Clingo::Function(
      "seen", {Clingo::Number(cupId), Clingo::Id(toString(colour)), Clingo::Number(cell.x),
               Clingo::Number(cell.y), Clingo::Number(static_cast<int>(tick))});
}

Clingo::Symbol goneLiteral(int cupId) {
  return Clingo::Function("gone", {Clingo::Number(cupId)});
}

std::optional<SeenCup> parseSeen(Clingo::Symbol literal) {
  if (literal.type() != Clingo::SymbolType::Function || std::string_view(literal.name()) != "seen")
    return std::nullopt;
  const auto args = literal.arguments();
  if (args.size() != 5 || args[1].type() != Clingo::SymbolType::Function)
    return std::nullopt;
  for (std::size_t i : {0u, 2u, 3u, 4u})
    if (args[i].type() != Clingo::SymbolType::Number)
      return std::nullopt;
  const auto colour = parseCupColour(args[1].name());
  if (!colour || args[4].number() < 0)
    return std::nullopt;
  return SeenCup{args[0].number(), *colour, Cell{args[2].number(), args[3].number()},
                 static_cast<std::uint64_t>(args[4].number())};
}

dialogue::Peer robotPeer(int robotId) {
  return dialogue::Peer{robotAgentId(robotId), "robot" + std::to_string(robotId), "",
                        dialogue::PeerRole::Teammate};
}

dialogue::Peer humanPeer(int humanId) {
  return dialogue::Peer{
      humanAgentId(humanId),
      humanId == 0 ? std::string("department") : "human" + std::to_string(humanId), "",
      dialogue::PeerRole::Human};
}

}  // namespace knowteam::servicerobots::agent

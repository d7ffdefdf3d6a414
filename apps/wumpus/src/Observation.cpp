#include "knowteam/wumpus/Observation.hpp"

#include <clingo.hh>

#include "knowteam/core/Error.hpp"

namespace knowteam::wumpus {

std::string toFacts(const std::vector<Observation>& observations) {
  std::string out;
  for (const auto& o : observations) {
    const std::string xy = std::to_string(o.cell.x) + "," + std::to_string(o.cell.y);
    switch (o.kind) {
      case Observation::Kind::Perceived:
        out += "perceived(" + xy + "," + std::to_string(int(o.stench)) + "," +
               std::to_string(int(o.breeze)) + "," + std::to_string(int(o.glitter)) + "," +
               std::to_string(o.turn) + ").\n";
        break;
      case Observation::Kind::ArrowPassed:
        out += "arrow_passed(" + xy + ").\n";
        break;
      case Observation::Kind::Died:
        out += "died(" + xy + ").\n";
        break;
    }
  }
  return out;
}

std::vector<Observation> parseFacts(std::string_view text) {
  std::vector<Observation> out;
  std::size_t line = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos)
      end = text.size();
    std::string fact(text.substr(start, end - start));
    start = end + 1;
    ++line;
    while (!fact.empty() && (fact.back() == ' ' || fact.back() == '\r'))
      fact.pop_back();
    if (fact.empty())
      continue;
    auto fail = [&](const std::string& why) {
      throw InputError(why + ": '" + fact + "'", Location("<inform>", line));
    };
    if (fact.back() != '.')
      fail("a fact must end with '.'");
    fact.pop_back();
    Clingo::Symbol s;
    try {
      s = Clingo::parse_term(fact.c_str());
    } catch (const std::exception& e) {
      fail(std::string("not a term (") + e.what() + ")");
    }
    if (s.type() != Clingo::SymbolType::Function)
      fail("not an observation");
    auto args = s.arguments();
    std::vector<int> n;
    for (auto a : args) {
      if (a.type() != Clingo::SymbolType::Number)
        fail("arguments must be numbers");
      n.push_back(a.number());
    }
    const std::string name = s.name();
    Observation o;
    if (name == "perceived" && n.size() == 6) {
      o.kind = Observation::Kind::Perceived;
      o.stench = n[2] != 0;
      o.breeze = n[3] != 0;
      o.glitter = n[4] != 0;
      if (n[5] < 0)
        fail("the turn must not be negative");
      o.turn = static_cast<std::uint64_t>(n[5]);
    } else if (name == "arrow_passed" && n.size() == 2) {
      o.kind = Observation::Kind::ArrowPassed;
    } else if (name == "died" && n.size() == 2) {
      o.kind = Observation::Kind::Died;
    } else {
      fail("unknown observation (expected perceived/6, arrow_passed/2 or died/2)");
    }
    o.cell = {n[0], n[1]};
    out.push_back(o);
  }
  return out;
}

dialogue::SpeechAct makeInform(AgentId sender, const std::vector<AgentId>& receivers,
                               const std::vector<Observation>& observations, std::uint64_t id,
                               std::int64_t timeNs) {
  dialogue::SpeechAct act;
  act.id = id;
  act.sender = sender;
  act.receivers = receivers;
  act.performative = dialogue::Performative::Inform;
  act.timeNs = timeNs;
  act.content = dialogue::Program{toFacts(observations), false};
  return act;
}

std::vector<Observation> observationsOf(const dialogue::SpeechAct& act) {
  const auto* program = std::get_if<dialogue::Program>(&act.content);
  if (act.performative != dialogue::Performative::Inform || !program)
    throw InputError("a teammate's act is no Inform with a program of observations");
  return parseFacts(program->text);
}

}  // namespace knowteam::wumpus

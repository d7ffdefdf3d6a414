#include "knowteam/wumpus/Geometry.hpp"

#include <cctype>
#include <deque>
#include <map>

#include "knowteam/wumpus/Action.hpp"

namespace knowteam::wumpus {

namespace {
bool equalsIgnoringCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size())
    return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  }
  return true;
}
}  // namespace

const char* toString(Heading heading) {
  switch (heading) {
    case Heading::Up:
      return "UP";
    case Heading::Right:
      return "RIGHT";
    case Heading::Down:
      return "DOWN";
    case Heading::Left:
      return "LEFT";
  }
  return "?";
}

const char* aspName(Heading heading) {
  switch (heading) {
    case Heading::Up:
      return "up";
    case Heading::Right:
      return "right";
    case Heading::Down:
      return "down";
    case Heading::Left:
      return "left";
  }
  return "?";
}

std::optional<Heading> parseHeading(std::string_view text) {
  for (Heading h : kHeadings) {
    if (equalsIgnoringCase(text, toString(h)))
      return h;
  }
  return std::nullopt;
}

std::vector<Cell> neighbours(Cell c, int size) {
  std::vector<Cell> out;
  for (Heading h : kHeadings) {
    Cell n = step(c, h);
    if (inside(n, size))
      out.push_back(n);
  }
  return out;
}

std::vector<Cell> lineOfFire(Cell from, Heading h, int size) {
  std::vector<Cell> out;
  for (Cell c = step(from, h); inside(c, size); c = step(c, h))
    out.push_back(c);
  return out;
}

std::string toString(Cell c) {
  return "(" + std::to_string(c.x) + "," + std::to_string(c.y) + ")";
}

const char* toString(Action action) {
  switch (action) {
    case Action::TurnLeft:
      return "turnLeft";
    case Action::TurnRight:
      return "turnRight";
    case Action::Move:
      return "move";
    case Action::Shoot:
      return "shoot";
    case Action::Grab:
      return "grab";
    case Action::Climb:
      return "climb";
  }
  return "?";
}

const char* aspName(Action action) {
  switch (action) {
    case Action::TurnLeft:
      return "turn_left";
    case Action::TurnRight:
      return "turn_right";
    case Action::Move:
      return "move";
    case Action::Shoot:
      return "shoot";
    case Action::Grab:
      return "grab";
    case Action::Climb:
      return "climb";
  }
  return "?";
}

std::optional<Action> parseAction(std::string_view text) {
  for (Action a : {Action::TurnLeft, Action::TurnRight, Action::Move, Action::Shoot, Action::Grab,
                   Action::Climb}) {
    if (equalsIgnoringCase(text, toString(a)) || equalsIgnoringCase(text, aspName(a)))
      return a;
  }
  return std::nullopt;
}

std::string toString(const Perceptions& p) {
  std::string out;
  auto add = [&](bool on, const char* name) {
    if (!on)
      return;
    if (!out.empty())
      out += ' ';
    out += name;
  };
  add(p.breeze, "breeze");
  add(p.stench, "stench");
  add(p.glitter, "glitter");
  add(p.scream, "scream");
  add(p.bump, "bump");
  return out.empty() ? "none" : out;
}

int fewestActions(Cell from, Heading heading, Cell to, const std::set<Cell>& open) {
  // Breadth-first over (cave, heading): every action costs one.
  std::map<std::pair<Cell, Heading>, int> dist{{{from, heading}, 0}};
  std::deque<std::pair<Cell, Heading>> queue{{from, heading}};
  while (!queue.empty()) {
    const auto [c, h] = queue.front();
    queue.pop_front();
    const int d = dist.at({c, h});
    if (c == to)
      return d;
    std::vector<std::pair<Cell, Heading>> next{{c, turnedLeft(h)}, {c, turnedRight(h)}};
    if (open.count(step(c, h)))
      next.push_back({step(c, h), h});
    for (const auto& s : next) {
      if (dist.emplace(s, d + 1).second)
        queue.push_back(s);
    }
  }
  return -1;
}

}  // namespace knowteam::wumpus

#include "knowteam/wumpus/WorldFile.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <map>
#include <sstream>

#include "knowteam/core/Error.hpp"

namespace knowteam::wumpus {

using nlohmann::json;

namespace {

Location lineOf(std::string_view text, std::size_t byte, const std::string& origin) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return Location(origin, line, column);
}

struct Reader {
  const std::string& origin;
  std::string element;

  [[noreturn]] void fail(const std::string& message) const {
    throw InputError(message, Location(origin, 0, 0, element));
  }
  const json* field(const json& object, const char* name, bool required) const {
    auto it = object.find(name);
    if (it == object.end()) {
      if (required)
        fail(std::string("missing field '") + name + "'");
      return nullptr;
    }
    return &*it;
  }
  int integer(const json& object, const char* name, bool required, int fallback = 0) const {
    const json* v = field(object, name, required);
    if (!v)
      return fallback;
    if (!v->is_number_integer())
      fail(std::string("field '") + name + "' must be an integer, not " + v->dump());
    auto n = v->get<long long>();
    if (n < -1000000 || n > 1000000)
      fail(std::string("field '") + name + "' is out of range: " + v->dump());
    return static_cast<int>(n);
  }
  bool boolean(const json& object, const char* name, bool fallback = false) const {
    const json* v = field(object, name, false);
    if (!v)
      return fallback;
    if (!v->is_boolean())
      fail(std::string("field '") + name + "' must be true or false, not " + v->dump());
    return v->get<bool>();
  }
  std::string text(const json& object, const char* name, const std::string& fallback) const {
    const json* v = field(object, name, false);
    if (!v || v->is_null())
      return fallback;
    if (v->is_number_integer())
      return std::to_string(v->get<long long>());
    if (!v->is_string())
      fail(std::string("field '") + name + "' must be a string, not " + v->dump());
    return v->get<std::string>();
  }
};

Heading headingFrom(const Reader& r, const std::string& text) {
  if (auto h = parseHeading(text))
    return *h;
  // Numeric headings in the order of the enum: 0 up, 1 right, 2 down, 3 left.
  if (text.size() == 1 && text[0] >= '0' && text[0] <= '3')
    return kHeadings[static_cast<std::size_t>(text[0] - '0')];
  r.fail("agentHeading '" + text + "' is none of UP, RIGHT, DOWN, LEFT");
}

}  // namespace

World parseWorldFile(std::string_view text, const std::string& origin) {
  json doc;
  try {
    doc = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    std::string msg = e.what();
    auto pos = msg.find("] ");
    throw InputError("not JSON: " + (pos == std::string::npos ? msg : msg.substr(pos + 2)),
                     lineOf(text, e.byte > 0 ? e.byte - 1 : 0, origin));
  }
  Reader r{origin, {}};
  if (!doc.is_object())
    r.fail("the world file must hold a JSON object");
  World w;
  w.size = r.integer(doc, "playGroundSize", true);
  if (w.size < 2 || w.size > 64)
    r.fail("playGroundSize " + std::to_string(w.size) + " is not between 2 and 64");
  w.agentHasArrow = r.boolean(doc, "agentHasArrow", true);
  const int wumpusCount = r.integer(doc, "wumpusCount", false, -1);
  const int trapCount = r.integer(doc, "trapCount", false, -1);
  const json* tiles = r.field(doc, "playground", true);
  if (!tiles->is_array())
    r.fail("field 'playground' must be an array of tiles");

  std::set<Cell> seen;
  int golds = 0;
  std::map<int, Heading> headingOfAgent;
  for (std::size_t i = 0; i < tiles->size(); ++i) {
    const json& t = (*tiles)[i];
    r.element = "playground[" + std::to_string(i) + "]";
    if (!t.is_object())
      r.fail("a tile must be a JSON object");
    Cell c{r.integer(t, "x", true), r.integer(t, "y", true)};
    r.element += " " + toString(c);
    if (!inside(c, w.size))
      r.fail("tile is outside the " + std::to_string(w.size) + "x" + std::to_string(w.size) +
             " world");
    if (!seen.insert(c).second)
      r.fail("a second tile for the same cave");
    if (r.boolean(t, "hasTrap"))
      w.traps.insert(c);
    if (r.boolean(t, "hasGold")) {
      w.gold = c;
      ++golds;
    }
    (void)r.boolean(t, "hasStench");
    (void)r.boolean(t, "hasBreeze");
    const std::string movable = r.text(t, "movableType", "NONE");
    const std::string heading = r.text(t, "agentHeading", "RIGHT");
    if (movable == "WUMPUS" || movable == "wumpus" || movable == "1") {
      w.wumpi.insert(c);
    } else if (movable == "AGENT" || movable == "agent" || movable == "2") {
      headingOfAgent[r.integer(t, "agentId", true)] = headingFrom(r, heading);
    } else if (!(movable == "NONE" || movable == "none" || movable == "0" || movable.empty())) {
      r.fail("movableType '" + movable + "' is none of NONE, WUMPUS, AGENT");
    }
    if (r.boolean(t, "isStartpoint")) {
      Spawn s;
      s.agentId = r.integer(t, "startAgentID", true);
      s.cell = c;
      s.heading = headingFrom(r, heading);
      w.spawns.push_back(s);
    }
  }
  r.element.clear();
  // An agent standing on its ladder when the file was saved: its heading is the start heading.
  for (auto& s : w.spawns) {
    auto it = headingOfAgent.find(s.agentId);
    if (it != headingOfAgent.end())
      s.heading = it->second;
  }
  std::sort(w.spawns.begin(), w.spawns.end(),
            [](const Spawn& a, const Spawn& b) { return a.agentId < b.agentId; });
  if (golds != 1)
    r.fail("the world needs exactly one tile with hasGold, found " + std::to_string(golds));
  if (wumpusCount >= 0 && wumpusCount != static_cast<int>(w.wumpi.size()))
    r.fail("wumpusCount is " + std::to_string(wumpusCount) + " but " +
           std::to_string(w.wumpi.size()) + " tiles hold a wumpus");
  if (trapCount >= 0 && trapCount != static_cast<int>(w.traps.size()))
    r.fail("trapCount is " + std::to_string(trapCount) + " but " + std::to_string(w.traps.size()) +
           " tiles have a trap");
  checkWorld(w, origin);
  return w;
}

World loadWorldFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError("cannot open the world file", Location(path.string()));
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parseWorldFile(buffer.str(), path.string());
}

std::string worldFileText(const World& w) {
  json doc;
  doc["playGroundSize"] = w.size;
  doc["wumpusCount"] = w.wumpi.size();
  doc["trapCount"] = w.traps.size();
  doc["agentHasArrow"] = w.agentHasArrow;
  json tiles = json::array();
  for (int y = 0; y < w.size; ++y) {
    for (int x = 0; x < w.size; ++x) {
      Cell c{x, y};
      const Spawn* spawn = nullptr;
      for (const auto& s : w.spawns)
        if (s.cell == c)
          spawn = &s;
      json t;
      t["x"] = x;
      t["y"] = y;
      t["hasTrap"] = w.traps.count(c) > 0;
      t["hasGold"] = w.gold == c;
      t["hasStench"] = stenchAt(w, c);
      t["hasBreeze"] = breezeAt(w, c);
      t["isStartpoint"] = spawn != nullptr;
      t["startAgentID"] = spawn ? spawn->agentId : -1;
      t["movableType"] = w.wumpi.count(c) ? "WUMPUS" : spawn ? "AGENT" : "NONE";
      t["agentHeading"] = spawn ? toString(spawn->heading) : "UP";
      t["agentId"] = spawn ? spawn->agentId : -1;
      tiles.push_back(t);
    }
  }
  doc["playground"] = tiles;
  return doc.dump(2) + "\n";
}

void saveWorldFile(const World& w, const std::filesystem::path& path) {
  checkWorld(w, path.string());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out)
    throw SystemError("cannot write the world file", Location(path.string()));
  out << worldFileText(w);
  if (!out)
    throw SystemError("writing the world file failed", Location(path.string()));
}

}  // namespace knowteam::wumpus

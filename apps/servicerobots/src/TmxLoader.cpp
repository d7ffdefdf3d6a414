#include "knowteam/servicerobots/TmxLoader.hpp"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <map>
#include <string>
#include <tinyxml2.h>
#include <vector>

#include "knowteam/core/Error.hpp"

namespace knowteam::servicerobots {

namespace {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

constexpr std::uint32_t kGidMask = 0x1FFFFFFFu;  // the top bits are Tiled's flip flags
constexpr int kMaxSide = 10000;

struct Tile {
  std::string type;
};

struct Tileset {
  std::uint32_t firstGid = 1;
  std::string name;
  std::uint32_t tileCount = 0;
  std::map<std::uint32_t, Tile> tiles;
};

[[noreturn]] void fail(const std::filesystem::path& file, int line, const std::string& element,
                       const std::string& message) {
  throw InputError(
      message, Location(file.string(), line > 0 ? static_cast<std::size_t>(line) : 0, 0, element));
}

void loadDocument(XMLDocument& doc, const std::filesystem::path& file) {
  if (doc.LoadFile(file.c_str()) != tinyxml2::XML_SUCCESS) {
    if (doc.ErrorID() == tinyxml2::XML_ERROR_FILE_NOT_FOUND ||
        doc.ErrorID() == tinyxml2::XML_ERROR_FILE_COULD_NOT_BE_OPENED)
      fail(file, 0, "", "cannot read the file");
    fail(file, doc.ErrorLineNum(), "", std::string("not well-formed XML: ") + doc.ErrorName());
  }
}

int intAttribute(const XMLElement& e, const char* name, const std::filesystem::path& file,
                 const std::string& element) {
  int value = 0;
  if (e.QueryIntAttribute(name, &value) != tinyxml2::XML_SUCCESS)
    fail(file, e.GetLineNum(), element,
         std::string("attribute '") + name + "' is missing or not an integer");
  return value;
}

std::string tileType(const XMLElement& tile) {
  // Tiled 1.9 renamed "type" to "class".
  if (const char* t = tile.Attribute("type"))
    return t;
  if (const char* c = tile.Attribute("class"))
    return c;
  return {};
}

void readTiles(const XMLElement& root, Tileset& set, const std::filesystem::path& file) {
  const std::string element = "tileset " + set.name;
  std::uint32_t maxId = 0;
  bool any = false;
  for (const XMLElement* t = root.FirstChildElement("tile"); t; t = t->NextSiblingElement("tile")) {
    const int id = intAttribute(*t, "id", file, element);
    if (id < 0)
      fail(file, t->GetLineNum(), element, "tile id " + std::to_string(id) + " is negative");
    set.tiles[static_cast<std::uint32_t>(id)] = Tile{tileType(*t)};
    maxId = std::max(maxId, static_cast<std::uint32_t>(id));
    any = true;
  }
  int count = 0;
  if (root.QueryIntAttribute("tilecount", &count) == tinyxml2::XML_SUCCESS) {
    if (count < 0 || (any && static_cast<std::uint32_t>(count) <= maxId))
      fail(file, root.GetLineNum(), element,
           "tilecount " + std::to_string(count) + " does not cover tile id " +
               std::to_string(maxId));
    set.tileCount = static_cast<std::uint32_t>(count);
  } else {
    set.tileCount = any ? maxId + 1 : 0;
  }
}

Tileset readTileset(const XMLElement& ref, const std::filesystem::path& file) {
  Tileset set;
  const int firstGid = intAttribute(ref, "firstgid", file, "tileset");
  if (firstGid < 1)
    fail(file, ref.GetLineNum(), "tileset", "firstgid must be at least 1");
  set.firstGid = static_cast<std::uint32_t>(firstGid);
  if (const char* source = ref.Attribute("source")) {
    const auto tsx = file.parent_path() / source;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(tsx, ec))
      fail(file, ref.GetLineNum(), std::string("tileset ") + source, "cannot read " + tsx.string());
    XMLDocument doc;
    loadDocument(doc, tsx);
    const XMLElement* root = doc.FirstChildElement("tileset");
    if (!root)
      fail(tsx, doc.RootElement() ? doc.RootElement()->GetLineNum() : 0, source,
           "the root element is not <tileset>");
    set.name = root->Attribute("name") ? root->Attribute("name") : source;
    readTiles(*root, set, tsx);
  } else {
    set.name = ref.Attribute("name") ? ref.Attribute("name") : "inline";
    readTiles(ref, set, file);
  }
  return set;
}

struct Layer {
  std::string name;
  int id = 0;
  int line = 0;
  std::vector<std::uint32_t> gids;
  std::vector<int> lines;  // source line of each gid
};

int layerId(const XMLElement& layer, const std::filesystem::path& file,
            const std::string& element) {
  const XMLElement* props = layer.FirstChildElement("properties");
  for (const XMLElement* p = props ? props->FirstChildElement("property") : nullptr; p;
       p = p->NextSiblingElement("property")) {
    const char* name = p->Attribute("name");
    if (name && std::string_view(name) == "ID")
      return intAttribute(*p, "value", file, element + " property ID");
  }
  return 0;
}

Layer readLayer(const XMLElement& e, int width, int height, const std::filesystem::path& file) {
  Layer layer;
  layer.name = e.Attribute("name") ? e.Attribute("name") : "";
  layer.line = e.GetLineNum();
  const std::string element = "layer " + layer.name;
  if (layer.name.empty())
    fail(file, layer.line, "layer", "a layer without a name");
  if (intAttribute(e, "width", file, element) != width ||
      intAttribute(e, "height", file, element) != height)
    fail(file, layer.line, element, "the layer's size differs from the map's");
  layer.id = layerId(e, file, element);
  const XMLElement* data = e.FirstChildElement("data");
  if (!data)
    fail(file, layer.line, element, "no <data>");
  const char* encoding = data->Attribute("encoding");
  if (!encoding || std::string_view(encoding) != "csv")
    fail(file, data->GetLineNum(), element, "only CSV-encoded layers are supported");
  if (data->Attribute("compression"))
    fail(file, data->GetLineNum(), element, "compressed layers are not supported");
  const std::string_view text = data->GetText() ? data->GetText() : "";
  int line = data->GetLineNum();
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t' || text[i] == '\r' ||
                               text[i] == '\n' || text[i] == ',')) {
      line += text[i] == '\n' ? 1 : 0;
      ++i;
    }
    if (i == text.size())
      break;
    std::size_t j = i;
    while (j < text.size() && text[j] != ',' && text[j] != '\n' && text[j] != ' ' &&
           text[j] != '\r' && text[j] != '\t')
      ++j;
    std::uint32_t gid = 0;
    const auto [end, ec] = std::from_chars(text.data() + i, text.data() + j, gid);
    if (ec != std::errc{} || end != text.data() + j)
      fail(file, line, element, "'" + std::string(text.substr(i, j - i)) + "' is not a tile id");
    layer.gids.push_back(gid & kGidMask);
    layer.lines.push_back(line);
    i = j;
  }
  const auto cells = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (layer.gids.size() != cells)
    fail(file, data->GetLineNum(), element,
         "the data holds " + std::to_string(layer.gids.size()) + " tiles, not " +
             std::to_string(width) + " x " + std::to_string(height));
  return layer;
}

const Tile* resolve(const std::vector<Tileset>& sets, std::uint32_t gid) {
  const Tileset* best = nullptr;
  for (const auto& s : sets)
    if (s.firstGid <= gid && (!best || s.firstGid > best->firstGid))
      best = &s;
  if (!best || gid - best->firstGid >= best->tileCount)
    return nullptr;
  static const Tile kUntyped{};
  const auto it = best->tiles.find(gid - best->firstGid);
  return it == best->tiles.end() ? &kUntyped : &it->second;
}

Cell cellOf(std::size_t index, int width) {
  return {static_cast<int>(index % static_cast<std::size_t>(width)),
          static_cast<int>(index / static_cast<std::size_t>(width))};
}

}  // namespace

GridMap loadTmxMap(const std::filesystem::path& file) {
  XMLDocument doc;
  loadDocument(doc, file);
  const XMLElement* root = doc.FirstChildElement("map");
  if (!root)
    fail(file, doc.RootElement() ? doc.RootElement()->GetLineNum() : 0, "",
         "the root element is not <map>");
  if (const char* o = root->Attribute("orientation"); o && std::string_view(o) != "orthogonal")
    fail(file, root->GetLineNum(), "map", std::string("orientation '") + o + "' is not orthogonal");
  const int width = intAttribute(*root, "width", file, "map");
  const int height = intAttribute(*root, "height", file, "map");
  if (width < 1 || height < 1 || width > kMaxSide || height > kMaxSide)
    fail(file, root->GetLineNum(), "map",
         "size " + std::to_string(width) + " x " + std::to_string(height) + " is out of range");

  std::vector<Tileset> tilesets;
  for (const XMLElement* t = root->FirstChildElement("tileset"); t;
       t = t->NextSiblingElement("tileset"))
    tilesets.push_back(readTileset(*t, file));

  GridMap map(width, height);
  bool haveWalls = false;
  for (const XMLElement* e = root->FirstChildElement("layer"); e;
       e = e->NextSiblingElement("layer")) {
    const Layer layer = readLayer(*e, width, height, file);
    const std::string element = "layer " + layer.name;
    if (layer.name == "map") {
      if (haveWalls)
        fail(file, layer.line, element, "a second layer named 'map'");
      haveWalls = true;
    }
    Room room{layer.name, layer.id, RoomType::Floor, {}};
    std::string roomTileType;
    for (std::size_t i = 0; i < layer.gids.size(); ++i) {
      const std::uint32_t gid = layer.gids[i];
      if (gid == 0)
        continue;
      const Cell cell = cellOf(i, width);
      const Tile* tile = resolve(tilesets, gid);
      if (!tile)
        fail(file, layer.lines[i], element + " " + toString(cell),
             "tile " + std::to_string(gid) + " is in no tileset");
      if (layer.name == "map") {
        const bool door = tile->type == "dooropen" || tile->type == "doorclosed";
        if (door)
          map.addDoor({cell, tile->type == "dooropen"});
        map.setWall(cell, !door);
        continue;
      }
      if (room.cells.empty()) {
        roomTileType = tile->type;
        const auto type = parseRoomType(tile->type);
        if (!type)
          fail(file, layer.lines[i], element + " " + toString(cell),
               "tile type '" + tile->type + "' is not a room type");
        room.type = *type;
      } else if (tile->type != roomTileType) {
        fail(file, layer.lines[i], element + " " + toString(cell),
             "the room mixes tile types '" + roomTileType + "' and '" + tile->type + "'");
      }
      room.cells.push_back(cell);
    }
    if (layer.name == "map" || room.cells.empty())
      continue;
    if (auto error = map.addRoom(std::move(room)))
      fail(file, layer.line, element, *error);
  }
  if (!haveWalls)
    fail(file, root->GetLineNum(), "map", "no layer named 'map' (the walls)");
  return map;
}

}  // namespace knowteam::servicerobots

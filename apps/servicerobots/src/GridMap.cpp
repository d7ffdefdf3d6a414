#include "knowteam/servicerobots/GridMap.hpp"

#include <array>
#include <utility>

namespace knowteam::servicerobots {

namespace {
constexpr std::array<std::pair<RoomType, const char*>, 10> kTileTypes{{
    {RoomType::Floor, "floor"},
    {RoomType::Office, "workroom"},
    {RoomType::Bathroom, "bathroom"},
    {RoomType::UtilityRoom, "utility_room"},
    {RoomType::Kitchen, "kitchen"},
    {RoomType::Reception, "reception_room"},
    {RoomType::Conference, "conference_room"},
    {RoomType::ServerRoom, "server_room"},
    {RoomType::Storeroom, "storeroom"},
    {RoomType::Workshop, "workshop_room"},
}};
}  // namespace

const char* tileTypeName(RoomType type) {
  for (const auto& [t, name] : kTileTypes)
    if (t == type)
      return name;
  return "?";
}

std::optional<RoomType> parseRoomType(std::string_view tileType) {
  for (const auto& [t, name] : kTileTypes)
    if (tileType == name)
      return t;
  return std::nullopt;
}

GridMap::GridMap(int width, int height)
    : width_(width),
      height_(height),
      walls_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), false),
      roomOf_(walls_.size(), -1) {}

const Room* GridMap::roomAt(Cell c) const {
  if (!inside(c))
    return nullptr;
  const int r = roomOf_[index(c)];
  return r < 0 ? nullptr : &rooms_[static_cast<std::size_t>(r)];
}

const Room* GridMap::room(std::string_view name) const {
  for (const auto& r : rooms_)
    if (r.name == name)
      return &r;
  return nullptr;
}

std::optional<std::string> GridMap::addRoom(Room room) {
  for (Cell c : room.cells) {
    if (!inside(c))
      return "cell " + toString(c) + " is outside the map";
    if (const Room* other = roomAt(c))
      return "cell " + toString(c) + " is already in room " + other->name;
  }
  const int r = static_cast<int>(rooms_.size());
  for (Cell c : room.cells)
    roomOf_[index(c)] = r;
  rooms_.push_back(std::move(room));
  return std::nullopt;
}

}  // namespace knowteam::servicerobots

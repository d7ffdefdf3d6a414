#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "knowteam/servicerobots/Geometry.hpp"

namespace knowteam::servicerobots {

// The room types of the department map's Rooms.tsx (tile type names there).
enum class RoomType {
  Floor,
  Office,  // "workroom"
  Bathroom,
  UtilityRoom,
  Kitchen,
  Reception,
  Conference,
  ServerRoom,
  Storeroom,
  Workshop,
};

// The Rooms.tsx tile type: "floor", "workroom", "kitchen", ...
const char* tileTypeName(RoomType type);
std::optional<RoomType> parseRoomType(std::string_view tileType);

struct Room {
  std::string name;  // the layer's name, e.g. "1405b"
  int id = 0;        // the layer's ID property
  RoomType type = RoomType::Floor;
  std::vector<Cell> cells;
};

// A door as the map draws it (tile type dooropen/doorclosed); Objects.conf may add more.
struct MapDoor {
  Cell cell;
  bool open = true;
};

// What never changes: walls and rooms. Doors, cups, robots and humans live in the World.
class GridMap {
 public:
  GridMap() = default;
  GridMap(int width, int height);

  int width() const { return width_; }
  int height() const { return height_; }
  bool inside(Cell c) const { return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_; }
  // Outside the map counts as wall.
  bool isWall(Cell c) const { return !inside(c) || walls_[index(c)]; }
  // The room holding the cell, if any.
  const Room* roomAt(Cell c) const;
  const std::vector<Room>& rooms() const { return rooms_; }
  const Room* room(std::string_view name) const;
  const std::vector<MapDoor>& doors() const { return doors_; }

  void setWall(Cell c, bool wall) { walls_[index(c)] = wall; }
  // Adds a room; returns an error text when a cell is outside or already in another room.
  std::optional<std::string> addRoom(Room room);
  void addDoor(MapDoor door) { doors_.push_back(door); }

 private:
  std::size_t index(Cell c) const {
    return static_cast<std::size_t>(c.y) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(c.x);
  }

  int width_ = 0;
  int height_ = 0;
  std::vector<bool> walls_;
  std::vector<int> roomOf_;  // index into rooms_, -1: none
  std::vector<Room> rooms_;
  std::vector<MapDoor> doors_;
};

}  // namespace knowteam::servicerobots

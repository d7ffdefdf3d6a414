#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "knowteam/servicerobots/Geometry.hpp"

namespace knowteam::servicerobots {

enum class CupColour { Blue, Red, Yellow };

const char* toString(CupColour colour);  // "blue", "red", "yellow"
std::optional<CupColour> parseCupColour(std::string_view text);

// What an objects file may place: the service-robot-ai types plus humans.
enum class ObjectType { CupRed, CupBlue, CupYellow, Door, Human };

const char* toString(ObjectType type);  // "cup_red", ..., "door", "human"
std::optional<CupColour> cupColour(ObjectType type);

struct ObjectSpec {
  int id = 0;
  ObjectType type = ObjectType::Door;
  Cell cell;
  bool open = true;      // doors only
  std::size_t line = 0;  // where the block starts, for later errors
};

// The service-robot-ai Objects.conf format:
//   [Objects]
//     [1000]  type = cup_red  x = 72  y = 19  [!1000]      (one key = value per line)
//     [1026]  type = door  open = true  x = 19  y = 20  [!1026]
//   [!Objects]
// '#' starts a comment line. Throws InputError (file, line, object id) for the first problem.
std::vector<ObjectSpec> parseObjects(std::string_view text, const std::string& fileName);
std::vector<ObjectSpec> loadObjects(const std::filesystem::path& file);

}  // namespace knowteam::servicerobots

#pragma once

#include <filesystem>

#include "knowteam/servicerobots/GridMap.hpp"

namespace knowteam::servicerobots {

// Reads a Tiled map (orthogonal, CSV-encoded layers, inline or external .tsx tilesets) the way the
// department map is drawn: the layer named "map" holds walls (every non-zero tile, except tiles
// of type dooropen/doorclosed, which are doors); every other tile layer is one room, named after
// the layer, with an integer property ID, whose tiles' type names the room type (Rooms.tsx).
// Throws InputError naming the file, line and element of the first problem; nothing is returned
// half-loaded.
GridMap loadTmxMap(const std::filesystem::path& file);

}  // namespace knowteam::servicerobots

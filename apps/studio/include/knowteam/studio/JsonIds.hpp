#pragma once

#include <nlohmann/json.hpp>

namespace knowteam::studio {

// Element ids are 64-bit; a browser's JSON.parse reads numbers as doubles, which hold integers
// exactly only up to 2^53. So between the server and the web app every integer beyond that
// travels as a string of its digits (toBrowser), and every such string coming back (an integer
// literal beyond 2^53 that fits 64 bits) becomes the integer again (fromBrowser). Texts under the
// keys "name", "comment", "text" and "conditionString" stay text.
nlohmann::json toBrowser(nlohmann::json value);
nlohmann::json fromBrowser(nlohmann::json value);

}  // namespace knowteam::studio

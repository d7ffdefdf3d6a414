#pragma once

#include <string>
#include <string_view>

namespace knowteam::commonsense {

// Reversible names between ConceptNet text and ASP (clingo) identifiers.
//
// A clingo constant is `_*[a-z]['A-Za-z0-9_]*`. ConceptNet text is lower case UTF-8 with '_'
// between words. The encoding keeps [a-z0-9_] as it is and writes every other byte as 'X' and two
// upper-case hex digits ("café" -> "cafXC3XA9", "o'clock" -> "oX27clock"); since upper case never
// appears otherwise, 'X' always starts an escape. A text that would not start with [a-z], or that
// is the keyword `not`, gets the prefix "nZ" ("7up" -> "nZ7up"), which no other text produces.
// decode(encode(t)) == t for every non-empty t.
std::string toAspConstant(std::string_view text);
// The inverse; throws knowteam::InputError for a name that encode() cannot have produced.
std::string fromAspConstant(std::string_view constant);

// "/r/AtLocation" -> "cs_AtLocation" (commonsense facts, thesis Listing 8.1).
std::string commonsensePredicate(std::string_view relationUri);
// "/r/AtLocation" -> "atLocation" (situational knowledge about individual objects, Listing 8.2).
std::string situationalPredicate(std::string_view relationUri);

}  // namespace knowteam::commonsense

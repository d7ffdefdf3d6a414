#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace knowteam::commonsense {

// The parts of a ConceptNet concept URI: /c/<language>/<text>[/<pos>[/<sense>...]].
// text keeps ConceptNet's spelling: lower case, words joined by '_'.
struct ConceptUri {
  std::string language;  // "en"
  std::string text;      // "coffee_cup"
  std::string pos;       // "n", "v", "a", "r" or empty
  std::string sense;     // what follows the pos, e.g. "wn/artifact"; may be empty

  // nullopt when `uri` is not /c/<language>/<text>...
  static std::optional<ConceptUri> parse(std::string_view uri);

  std::string term() const;  // /c/en/coffee_cup, without pos and sense
  std::string uri() const;   // the full URI again
};

// A concept given by a person: a URI (/c/en/cup/n) is kept; plain text ("coffee cup") becomes
// /c/<language>/coffee_cup (lower case, spaces to '_', as ConceptNet spells its terms).
std::string conceptUri(std::string_view textOrUri, std::string_view language = "en");

// "AtLocation" or "/r/AtLocation" -> "/r/AtLocation".
std::string relationUri(std::string_view nameOrUri);
// "/r/AtLocation" -> "AtLocation"; "/r/dbpedia/genus" -> "dbpedia/genus".
std::string relationName(std::string_view uri);

// The language of a concept URI ("/c/en/cup" -> "en"), empty when it is not a concept URI.
std::string_view languageOf(std::string_view uri);
// "/c/en/coffee_cup/n" -> "coffee cup": the text a person reads.
std::string displayText(std::string_view uri);

}  // namespace knowteam::commonsense

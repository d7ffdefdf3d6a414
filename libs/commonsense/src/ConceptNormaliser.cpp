#include "knowteam/commonsense/ConceptNormaliser.hpp"

#include <array>
#include <utility>
#include <vector>

#include "knowteam/commonsense/ConceptUri.hpp"

namespace knowteam::commonsense {

namespace {

// Word sequences dropped from the front of a term (longest first within each group).
const std::array<std::string_view, 33> kFillers = {
    "my_own_",    "your_own_", "his_own_",   "her_own_",    "its_own_", "our_own_", "their_own_",
    "one's_own_", "ones_own_", "someone's_", "somebody's_", "one's_",   "my_",      "your_",
    "his_",       "her_",      "its_",       "our_",        "their_",   "the_",     "a_",
    "an_",        "some_",     "any_",       "i_be_",       "you_be_",  "it_be_",   "we_be_",
    "they_be_",   "he_be_",    "she_be_",    "be_",         "feel_"};

const std::array<std::pair<std::string_view, std::string_view>, 22> kIrregular = {
    {{"men", "man"},        {"women", "woman"},   {"children", "child"}, {"people", "person"},
     {"feet", "foot"},      {"teeth", "tooth"},   {"mice", "mouse"},     {"geese", "goose"},
     {"knives", "knife"},   {"wives", "wife"},    {"lives", "life"},     {"leaves", "leaf"},
     {"loaves", "loaf"},    {"shelves", "shelf"}, {"halves", "half"},    {"wolves", "wolf"},
     {"thieves", "thief"},  {"calves", "calf"},   {"dice", "die"},       {"oxen", "ox"},
     {"cookies", "cookie"}, {"movies", "movie"}}};

// Words that end in 's' but are singular (or have no singular worth making).
const std::array<std::string_view, 24> kSingularAlready = {
    "news",  "bus",     "gas",     "lens",      "series",    "species", "scissors",    "pants",
    "jeans", "clothes", "glasses", "trousers",  "chess",     "physics", "mathematics", "this",
    "yes",   "always",  "perhaps", "sometimes", "christmas", "dress",   "less",        "across"};

bool endsWith(std::string_view s, std::string_view suffix) {
  return s.ends_with(suffix);
}

}  // namespace

std::string ConceptNormaliser::singular(std::string_view word) {
  for (const auto& [plural, one] : kIrregular) {
    if (word == plural) {
      return std::string(one);
    }
  }
  for (const auto w : kSingularAlready) {
    if (word == w) {
      return std::string(word);
    }
  }
  const std::string s(word);
  if (s.size() <= 3 || !endsWith(s, "s")) {
    return s;
  }
  if (endsWith(s, "ss") || endsWith(s, "us") || endsWith(s, "is") || endsWith(s, "ics") ||
      endsWith(s, "'s")) {
    return s;
  }
  if (endsWith(s, "ies") && s.size() > 4) {
    return s.substr(0, s.size() - 3) + "y";
  }
  if (endsWith(s, "sses") || endsWith(s, "shes") || endsWith(s, "ches") || endsWith(s, "xes") ||
      endsWith(s, "zzes")) {
    return s.substr(0, s.size() - 2);
  }
  return s.substr(0, s.size() - 1);
}

std::string ConceptNormaliser::normaliseText(std::string_view text) const {
  std::string out(text);
  if (options_.dropFillers) {
    // Bounded: every round removes at least one word, and a term has finitely many.
    for (bool again = true; again;) {
      again = false;
      for (const auto filler : kFillers) {
        if (out.size() > filler.size() && out.starts_with(filler)) {
          out.erase(0, filler.size());
          again = true;
          break;
        }
      }
    }
  }
  if (options_.singularise) {
    const auto lastWord = out.rfind('_');
    const auto begin = lastWord == std::string::npos ? 0 : lastWord + 1;
    out = out.substr(0, begin) + singular(std::string_view(out).substr(begin));
  }
  return out;
}

std::string ConceptNormaliser::normaliseUri(std::string_view uri) const {
  auto c = ConceptUri::parse(uri);
  if (!c) {
    return std::string(uri);
  }
  return "/c/" + c->language + "/" + normaliseText(c->text);
}

}  // namespace knowteam::commonsense

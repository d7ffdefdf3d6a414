#pragma once

#include <set>
#include <string>
#include <vector>

#include "knowteam/commonsense/ConceptNormaliser.hpp"
#include "knowteam/commonsense/ConceptStore.hpp"

namespace knowteam::commonsense {

// What to do when a concept has an adjective and its antonym through the same relation
// ("glass HasProperty clear" and "glass HasProperty opaque", with "clear Antonym opaque").
enum class AntonymMode {
  Off,                // translate both, only report the conflict
  KeepHighestWeight,  // translate only the heavier edge; a tie keeps both and is reported
  Externals,          // both become externals: the heavier one true, the other false, so that an
                      // agent or a person can flip them (KnowledgeBase::assignExternal)
};
const char* toString(AntonymMode mode);

struct AntonymConflict {
  Edge heavier;  // on a tie, the first by URI
  Edge lighter;
  bool tie = false;
};

struct TranslationOptions {
  // Integer weights: w = max(1, round(weight * weightScale)). Scale 1 gives the thesis's
  // cs_AtLocation(cup,table,4) for ConceptNet's weight 4.0; scale 100 keeps two decimals.
  double weightScale = 1.0;
  AntonymMode antonyms = AntonymMode::Off;
  // Relations on which antonym conflicts are looked for (ConceptNet attaches adjectives with
  // HasProperty).
  std::set<std::string> antonymRelations = {"/r/HasProperty"};
  // ASP constants from normalised terms (ConceptNormaliser): "forks" and "fork" become `fork`.
  bool normalise = true;
};

struct Translation {
  std::string program;  // ASP text for the commonsenseKnowledge section
  std::size_t facts = 0;
  std::size_t externals = 0;
  std::size_t dropped = 0;  // edges left out by KeepHighestWeight
  std::vector<AntonymConflict> conflicts;
};

// ConceptNet edges as ASP facts (thesis Listing 8.1): "/c/en/cup -AtLocation-> /c/en/table,
// weight 4.0" is `cs_AtLocation(cup,table,4).`. Concepts become constants through
// ConceptNormaliser and toAspConstant (docs/formats/conceptnet.md); edges that meet in one
// (predicate, start, end) keep the highest weight.
class AspTranslator {
 public:
  explicit AspTranslator(ConceptStore& store, TranslationOptions options = {});

  Translation translate(const std::vector<Edge>& edges);
  int weight(double conceptNetWeight) const;
  // The atom an edge becomes: "cs_HasProperty(glass,clear,4)".
  std::string atom(const Edge& edge) const;
  // "/c/en/your_own_kitchen/n" -> "kitchen"; "/c/en/7up" -> "nZ7up".
  std::string constant(const std::string& conceptUri) const;
  // The way back, for display: "kitchen" -> "/c/en/kitchen".
  static std::string conceptOf(const std::string& constant, const std::string& language = "en");
  const TranslationOptions& options() const { return options_; }

 private:
  std::vector<AntonymConflict> findConflicts(const std::vector<Edge>& edges);

  ConceptStore& store_;
  TranslationOptions options_;
  ConceptNormaliser normaliser_;
};

}  // namespace knowteam::commonsense

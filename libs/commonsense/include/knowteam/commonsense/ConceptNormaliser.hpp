#pragma once

#include <string>
#include <string_view>

namespace knowteam::commonsense {

// Unifies ConceptNet terms that name the same thing (thesis §13.3): "your own kitchen" and
// "the kitchen" are "kitchen", "forks" is "fork", "you be thirsty" is "thirsty". It is lossy on
// purpose, so it is applied where concepts are compared (searches, ASP constants), never to what
// the store keeps; the store keeps every original URI beside its normal form.
//
// Steps, on ConceptNet's text (words joined by '_'):
//   1. the sense (/n/wn/...) is dropped: only the term is compared;
//   2. leading fillers are removed while more than one word is left: articles and determiners
//      (a, an, the, some, any), possessives (my, your, his, her, its, our, their, one's,
//      someone's, somebody's, each optionally followed by "own"), and copulas of CN-100K's
//      lemmatised text (be, i be, you be, it be, we be, they be, he be, she be, feel, get);
//   3. the last word is made singular by English rules (irregular nouns first, then -ies,
//      -ves, -sses, -shes, -ches, -xes, -s), leaving words that are singular already
//      (glass, bus, news, series, physics, ...).
class ConceptNormaliser {
 public:
  struct Options {
    bool dropFillers = true;
    bool singularise = true;
  };

  ConceptNormaliser() = default;
  explicit ConceptNormaliser(Options options) : options_(options) {}

  // On ConceptNet text: "your_own_kitchen" -> "kitchen".
  std::string normaliseText(std::string_view text) const;
  // On a concept URI: "/c/en/forks/n" -> "/c/en/fork". A non-concept URI comes back unchanged.
  std::string normaliseUri(std::string_view uri) const;

  static std::string singular(std::string_view word);

 private:
  Options options_;
};

}  // namespace knowteam::commonsense

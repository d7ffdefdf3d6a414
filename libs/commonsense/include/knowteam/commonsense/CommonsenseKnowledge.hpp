#pragma once

#include <set>
#include <string>
#include <vector>

#include "knowteam/commonsense/AspTranslator.hpp"
#include "knowteam/kb/KnowledgeBase.hpp"

namespace knowteam::commonsense {

// The three kinds of knowledge of thesis Listing 8.2 in a knowledge base:
//   #program commonsenseKnowledge.      cs_AtLocation(cup,table,4).      (from the store)
//   #program sensorKnowledge(o,t).      #external is(o,t).               (objects seen)
//   #program situationalKnowledge(n,m). #external -atLocation(n,m).
//     atLocation(n,m,W) :- not -atLocation(n,m), is(n,T1), is(m,T2), cs_AtLocation(T1,T2,W).
// The situational rule is Listing 8.2's rule 10 with the types as variables, one rule per
// relation in `situationalRelations`, so one section serves every pair of objects. Exceptions:
// per pair by setting the external -atLocation(n,m) (exception()), or as rules a person teaches,
// e.g. "-atLocation(X,kitchenTable) :- is(X,cup)." (teachException(), section humanKnowledge).
//
// clingo grounds every statement of a section again when that section is grounded again (and so
// resets the externals declared there), hence: sensor knowledge is one section with parameters,
// grounded once per observation; the second and later batches of commonsense facts go to
// commonsenseKnowledge_<n>.
//
// clingo instantiates rules with the atoms known when they are grounded: lessons are grounded
// again whenever a new object is observed, so a lesson also covers objects seen after it; the
// commonsense facts must be added before the pairs that use them are related.
class CommonsenseKnowledge {
 public:
  CommonsenseKnowledge(kb::KnowledgeBase& kb, ConceptStore& store, TranslationOptions options = {},
                       std::set<std::string> situationalRelations = {"/r/AtLocation"});

  // Adds the edges a query returns as facts of commonsenseKnowledge and grounds them; facts
  // already added are not added again.
  Translation addCommonsense(const EdgeQuery& query);
  Translation addCommonsense(const std::vector<Edge>& edges);

  // Sensor knowledge: object (an ASP term such as blueCup or 17) is of a type (a concept:
  // "cup", "/c/en/cup"). The external is declared on first use and set true or false.
  void observe(const std::string& object, const std::string& type, bool holds = true);
  // Grounds situationalKnowledge(n, m) for two objects (once per pair).
  void relate(const std::string& n, const std::string& m);
  // Sets the exception external -rel(n,m): true means "n is not rel to m" whatever commonsense
  // says. The pair must have been related.
  void exception(const std::string& rel, const std::string& n, const std::string& m,
                 bool holds = true);
  // Rules a person teaches (sections humanKnowledge<N>), e.g. "-atLocation(X,kitchenTable) :-
  // is(X,cup)." Refused with clingo's message when they do not parse; they then change nothing.
  void teachException(const std::string& rules, const std::string& origin = "<human>");

  // The situational program (one rule and external per relation), as added to the KB.
  std::string situationalProgram() const;
  AspTranslator& translator() { return translator_; }

 private:
  Clingo::Symbol term(const std::string& text) const;
  void groundLesson(const std::string& rules, const std::string& origin);

  kb::KnowledgeBase& kb_;
  ConceptStore& store_;
  AspTranslator translator_;
  std::set<std::string> relations_;
  std::set<std::string> factsAdded_;
  std::set<std::string> observed_;
  std::set<std::pair<std::string, std::string>> related_;
  std::vector<std::pair<std::string, std::string>> lessons_;  // rules, origin
  std::size_t humanSections_ = 0;
  std::size_t commonsenseBatches_ = 0;
  bool situationalAdded_ = false;
};

}  // namespace knowteam::commonsense

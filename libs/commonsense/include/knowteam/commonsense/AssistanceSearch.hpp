#pragma once

#include <string>
#include <vector>

#include "knowteam/commonsense/SearchPath.hpp"

namespace knowteam::commonsense {

struct Assistance {
  // The concepts after the first two steps (thesis: `equivalentSearchPaths` after Line 14),
  // i.e. Table 12.3's "Activities" column.
  std::vector<Finding> activities;
  // The algorithm's output: Table 12.3's "Assisting Actions or Objects" column.
  std::vector<Finding> assists;
};

// Thesis Algorithm 3 (§12.3): actions or objects that help a person in a condition ("tired").
//   1. activities: X MotivatedByGoal condition (someone does X because of it) and
//      condition CausesDesire X (it makes someone want X);
//   2. each activity and its equivalents (Synonym, SimilarTo, InstanceOf);
//   3. Y UsedFor activity: what the activity is done with;
//   4. each Y and its equivalents.
// Steps 2 and 4 keep the path itself beside its equivalents, as Algorithm 2 keeps the object type
// itself: otherwise Line 11 would drop every activity that has no synonym.
class AssistanceSearch {
 public:
  explicit AssistanceSearch(ConceptStore& store, SearchOptions options = {});

  Assistance run(const std::string& humanCondition);

 private:
  std::vector<SearchPath> withEquivalents(const std::vector<SearchPath>& paths);

  PathExpander expander_;
};

}  // namespace knowteam::commonsense

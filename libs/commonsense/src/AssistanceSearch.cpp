#include "knowteam/commonsense/AssistanceSearch.hpp"

namespace knowteam::commonsense {

AssistanceSearch::AssistanceSearch(ConceptStore& store, SearchOptions options)
    : expander_(store, options) {}

std::vector<SearchPath> AssistanceSearch::withEquivalents(const std::vector<SearchPath>& paths) {
  std::vector<SearchPath> out;
  for (const auto& p : paths) {
    out.push_back(p);
    for (auto& e : expander_.equivalents(p)) {
      out.push_back(std::move(e));
    }
  }
  return out;
}

Assistance AssistanceSearch::run(const std::string& humanCondition) {
  using Direction = PathExpander::Direction;
  expander_.forget();
  const auto session = expander_.store().readSession();  // one read transaction for the run
  SearchPath condition;
  condition.concepts.push_back(expander_.origin(humanCondition));
  // Lines 1-7: X MotivatedByGoal condition, condition CausesDesire X.
  auto initial = expander_.expand(condition, "/r/MotivatedByGoal", Direction::Backward);
  for (auto& p : expander_.expand(condition, "/r/CausesDesire", Direction::Forward)) {
    initial.push_back(std::move(p));
  }
  // Lines 8-14.
  const auto activities = withEquivalents(initial);
  // Lines 15-21: Y UsedFor activity.
  std::vector<SearchPath> usedFor;
  for (const auto& p : activities) {
    for (auto& next : expander_.expand(p, "/r/UsedFor", Direction::Backward)) {
      usedFor.push_back(std::move(next));
    }
  }
  // Lines 22-32.
  const auto assists = withEquivalents(usedFor);

  Assistance result;
  std::vector<std::pair<std::string, SearchPath>> found;
  for (const auto& p : activities) {
    found.emplace_back(p.last(), p);
  }
  result.activities = rankFindings(std::move(found));
  found.clear();
  for (const auto& p : assists) {
    found.emplace_back(p.last(), p);
  }
  result.assists = rankFindings(std::move(found));
  return result;
}

}  // namespace knowteam::commonsense

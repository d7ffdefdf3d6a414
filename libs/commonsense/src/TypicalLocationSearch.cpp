#include "knowteam/commonsense/TypicalLocationSearch.hpp"

namespace knowteam::commonsense {

TypicalLocationSearch::TypicalLocationSearch(ConceptStore& store, SearchOptions options)
    : expander_(store, options) {}

std::vector<Finding> TypicalLocationSearch::run(const std::string& objectType,
                                                const std::string& locationType,
                                                std::size_t maxAtLocationEdges) {
  expander_.forget();
  const auto session = expander_.store().readSession();  // one read transaction for the run
  const std::string type = expander_.origin(locationType);
  std::vector<SearchPath> searchPaths;
  SearchPath first;
  first.concepts.push_back(expander_.origin(objectType));
  searchPaths.push_back(first);
  for (auto& p : expander_.equivalents(first)) {
    searchPaths.push_back(std::move(p));
  }
  std::vector<std::pair<std::string, SearchPath>> locations;
  // Bounded: paths never revisit a concept and grow by AtLocation edges up to the depth.
  while (!searchPaths.empty()) {
    SearchPath path = std::move(searchPaths.back());
    searchPaths.pop_back();
    if (path.count("/r/AtLocation") > 0 && expander_.isA(path.last(), type)) {
      locations.emplace_back(path.last(), path);
    }
    if (path.count("/r/AtLocation") >= maxAtLocationEdges) {
      continue;
    }
    for (auto& next : expander_.expand(path, "/r/AtLocation", PathExpander::Direction::Forward)) {
      searchPaths.push_back(std::move(next));
    }
  }
  return rankFindings(std::move(locations));
}

}  // namespace knowteam::commonsense

#pragma once

#include <string>
#include <vector>

#include "knowteam/commonsense/SearchPath.hpp"

namespace knowteam::commonsense {

// Thesis Algorithm 2 (§12.2): where objects of a type typically are. Starts from the object type
// and its equivalents (Synonym, SimilarTo, InstanceOf), follows up to `maxAtLocationEdges`
// AtLocation edges, and keeps every concept reached that IsA the location type ("kitchen IsA
// room"). The depth counts AtLocation edges only: the thesis limits "the length of 2 AtLocation
// edges", an equivalence step is not a move to another place.
class TypicalLocationSearch {
 public:
  explicit TypicalLocationSearch(ConceptStore& store, SearchOptions options = {});

  std::vector<Finding> run(const std::string& objectType, const std::string& locationType,
                           std::size_t maxAtLocationEdges = 2);

 private:
  PathExpander expander_;
};

}  // namespace knowteam::commonsense

#pragma once

#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "knowteam/commonsense/ConceptStore.hpp"

namespace knowteam::commonsense {

// A path through the ConceptNet graph (thesis §12.2): a first concept and the edges that lead on
// from it, each traversed forwards or backwards. concepts[i+1] is reached from concepts[i] by
// edges[i]. Concepts are term URIs, or their normal forms when the search normalises.
struct SearchPath {
  std::vector<std::string> concepts;
  std::vector<Edge> edges;
  std::vector<bool> forward;  // edges[i] was followed from its start to its end

  const std::string& last() const { return concepts.back(); }
  bool visits(const std::string& uri) const;
  std::size_t count(const std::string& relUri) const;
  // The weakest link: the smallest edge weight on the path (0 for a path without edges). A path
  // is as trustworthy as its least trusted edge; a product of ConceptNet weights (mostly >= 1)
  // would favour long paths.
  double score() const;
  SearchPath extended(const Edge& edge, std::string reached, bool forwards) const;
  // "cup -[AtLocation 2]-> kitchen <-[IsA 1]- ..." for people.
  std::string toString() const;
};

// A concept a search found, with every path that justifies it (best path first).
struct Finding {
  std::string uri;
  std::vector<SearchPath> paths;
  double score() const { return paths.empty() ? 0.0 : paths.front().score(); }
};

// Paths ordered by score (highest first), then by length (shortest first); findings by their
// best path the same way, then by URI.
std::vector<Finding> rankFindings(std::vector<std::pair<std::string, SearchPath>> found);

struct SearchOptions {
  // Compare concepts by their normal form (thesis §13.3): "forks" meets "fork".
  bool normalised = true;
  // Follow equivalence edges (Synonym, SimilarTo, InstanceOf) only within the first concept's
  // language: ConceptNet's Synonym edges also lead to translations.
  bool sameLanguage = true;
  // At most this many edges per store query (ConceptNet's own API stops at 1000).
  std::size_t edgesPerQuery = 1000;
};

// The steps both searches share, on one store. Store answers are remembered for the expander's
// lifetime (one search run): many paths meet at the same concepts.
class PathExpander {
 public:
  PathExpander(ConceptStore& store, SearchOptions options);

  // The concept a search starts from, in the search's own form (term URI or normal form).
  std::string origin(const std::string& uri) const;
  // Paths extended by one edge of `rel`. forward: edges starting at the last concept lead to
  // their end; backward: edges ending there lead to their start; both: either.
  enum class Direction { Forward, Backward, Both };
  std::vector<SearchPath> expand(const SearchPath& path, const std::string& rel,
                                 Direction direction);
  // Synonym, SimilarTo and InstanceOf edges at the last concept, in either direction.
  std::vector<SearchPath> equivalents(const SearchPath& path);
  bool isA(const std::string& uri, const std::string& type);
  const SearchOptions& options() const { return options_; }
  ConceptStore& store() { return store_; }
  // Forgets remembered answers: each search run starts from the store as it is.
  void forget();

 private:
  std::string reached(const std::string& uri) const;
  // Edges of rel at a concept, forward (starting there) or backward, with the concept reached.
  const std::vector<std::pair<Edge, std::string>>& step(const std::string& at,
                                                        const std::string& rel, bool forward);

  ConceptStore& store_;
  SearchOptions options_;
  std::map<std::tuple<std::string, std::string, bool>, std::vector<std::pair<Edge, std::string>>>
      steps_;
  std::map<std::pair<std::string, std::string>, bool> isA_;
};

}  // namespace knowteam::commonsense

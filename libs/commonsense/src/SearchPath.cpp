#include "knowteam/commonsense/SearchPath.hpp"

#include <algorithm>
#include <cstdio>
#include <map>

#include "knowteam/commonsense/ConceptNormaliser.hpp"
#include "knowteam/commonsense/ConceptUri.hpp"

namespace knowteam::commonsense {

namespace {
const std::vector<std::string> kEquivalences = {"/r/Synonym", "/r/SimilarTo", "/r/InstanceOf"};
}

bool SearchPath::visits(const std::string& uri) const {
  return std::find(concepts.begin(), concepts.end(), uri) != concepts.end();
}

std::size_t SearchPath::count(const std::string& relUri) const {
  return static_cast<std::size_t>(
      std::count_if(edges.begin(), edges.end(), [&](const Edge& e) { return e.rel == relUri; }));
}

double SearchPath::score() const {
  if (edges.empty()) {
    return 0.0;
  }
  double s = edges.front().weight;
  for (const auto& e : edges) {
    s = std::min(s, e.weight);
  }
  return s;
}

namespace {

bool better(const SearchPath& a, const SearchPath& b) {
  if (a.score() != b.score()) {
    return a.score() > b.score();
  }
  return a.edges.size() < b.edges.size();
}

}  // namespace

SearchPath SearchPath::extended(const Edge& edge, std::string reachedConcept, bool forwards) const {
  SearchPath p = *this;
  p.edges.push_back(edge);
  p.forward.push_back(forwards);
  p.concepts.push_back(std::move(reachedConcept));
  return p;
}

std::string SearchPath::toString() const {
  std::string out = displayText(concepts.front());
  for (std::size_t i = 0; i < edges.size(); ++i) {
    char weight[32];
    std::snprintf(weight, sizeof weight, "%g", edges[i].weight);
    const std::string label = relationName(edges[i].rel) + " " + weight;
    out += forward[i] ? " -[" + label + "]-> " : " <-[" + label + "]- ";
    out += displayText(concepts[i + 1]);
  }
  return out;
}

std::vector<Finding> rankFindings(std::vector<std::pair<std::string, SearchPath>> found) {
  std::map<std::string, Finding> byConcept;
  for (auto& [uri, path] : found) {
    auto& f = byConcept[uri];
    f.uri = uri;
    f.paths.push_back(std::move(path));
  }
  std::vector<Finding> out;
  for (auto& [uri, f] : byConcept) {
    std::stable_sort(f.paths.begin(), f.paths.end(), better);
    out.push_back(std::move(f));
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const Finding& a, const Finding& b) { return a.score() > b.score(); });
  return out;
}

PathExpander::PathExpander(ConceptStore& store, SearchOptions options)
    : store_(store), options_(options) {}

std::string PathExpander::reached(const std::string& uri) const {
  if (options_.normalised) {
    return ConceptNormaliser().normaliseUri(uri);
  }
  const auto c = ConceptUri::parse(uri);
  return c ? c->term() : uri;
}

std::string PathExpander::origin(const std::string& uri) const {
  return reached(conceptUri(uri));
}

const std::vector<std::pair<Edge, std::string>>& PathExpander::step(const std::string& at,
                                                                    const std::string& rel,
                                                                    bool forward) {
  const auto key = std::make_tuple(at, rel, forward);
  if (auto it = steps_.find(key); it != steps_.end()) {
    return it->second;
  }
  EdgeQuery q = forward ? EdgeQuery::relFrom(rel, at) : EdgeQuery::relTo(rel, at);
  q.normalised = options_.normalised;
  q.limit = options_.edgesPerQuery;
  std::vector<std::pair<Edge, std::string>> out;
  for (auto& e : store_.query(q)) {
    auto next = reached(forward ? e.end : e.start);
    out.emplace_back(std::move(e), std::move(next));
  }
  return steps_.emplace(key, std::move(out)).first->second;
}

std::vector<SearchPath> PathExpander::expand(const SearchPath& path, const std::string& rel,
                                             Direction direction) {
  std::vector<SearchPath> out;
  auto follow = [&](bool forward) {
    for (const auto& [e, next] : step(path.last(), rel, forward)) {
      if (options_.sameLanguage && languageOf(next) != languageOf(path.concepts.front())) {
        continue;
      }
      if (!path.visits(next)) {
        out.push_back(path.extended(e, next, forward));
      }
    }
  };
  if (direction != Direction::Backward) {
    follow(true);
  }
  if (direction != Direction::Forward) {
    follow(false);
  }
  return out;
}

std::vector<SearchPath> PathExpander::equivalents(const SearchPath& path) {
  std::vector<SearchPath> out;
  for (const auto& rel : kEquivalences) {
    for (auto& p : expand(path, rel, Direction::Both)) {
      out.push_back(std::move(p));
    }
  }
  return out;
}

void PathExpander::forget() {
  steps_.clear();
  isA_.clear();
}

bool PathExpander::isA(const std::string& uri, const std::string& type) {
  const auto key = std::make_pair(uri, type);
  if (auto it = isA_.find(key); it != isA_.end()) {
    return it->second;
  }
  return isA_[key] = store_.contains("/r/IsA", uri, type, options_.normalised);
}

}  // namespace knowteam::commonsense

#include "knowteam/commonsense/ConceptNetJson.hpp"

#include <set>

#include "knowteam/commonsense/ConceptUri.hpp"
#include "knowteam/core/Error.hpp"

namespace knowteam::commonsense {

namespace {

constexpr const char* kContext = "http://api.conceptnet.io/ld/conceptnet5.7/context.ld.json";
constexpr std::size_t kDefaultLimit = 20;
constexpr std::size_t kMaxLimit = 1000;

std::size_t number(const std::multimap<std::string, std::string>& params, const char* key,
                   std::size_t fallback) {
  const auto it = params.find(key);
  if (it == params.end()) {
    return fallback;
  }
  try {
    std::size_t used = 0;
    const long long value = std::stoll(it->second, &used);
    if (used != it->second.size() || value < 0) {
      throw std::invalid_argument("");
    }
    return static_cast<std::size_t>(value);
  } catch (const std::exception&) {
    throw InputError(std::string("'") + key + "' must be a non-negative integer, not '" +
                     it->second + "'");
  }
}

std::string queryUrl(const std::string& path,
                     const std::vector<std::pair<std::string, std::string>>& items) {
  std::string url = path;
  for (std::size_t i = 0; i < items.size(); ++i) {
    url += (i == 0 ? "?" : "&") + items[i].first + "=" + items[i].second;
  }
  return url;
}

nlohmann::json paged(const std::string& path,
                     std::vector<std::pair<std::string, std::string>> items,
                     std::vector<Edge> found, std::size_t offset, std::size_t limit) {
  const bool more = found.size() > limit;
  if (more) {
    found.resize(limit);
  }
  nlohmann::json out;
  out["@context"] = nlohmann::json::array({kContext});
  out["@id"] = queryUrl(path, items);
  out["edges"] = nlohmann::json::array();
  for (const auto& e : found) {
    out["edges"].push_back(edgeJson(e));
  }
  if (more || offset != 0) {
    auto page = [&](std::size_t o) {
      auto withPage = items;
      withPage.emplace_back("offset", std::to_string(o));
      withPage.emplace_back("limit", std::to_string(limit));
      return queryUrl(path, withPage);
    };
    nlohmann::json view = {{"@id", page(offset)},
                           {"@type", "PartialCollectionView"},
                           {"firstPage", page(0)},
                           {"paginatedProperty", "edges"}};
    if (offset > 0) {
      view["previousPage"] = page(offset > limit ? offset - limit : 0);
    }
    if (more) {
      view["nextPage"] = page(offset + limit);
      view["comment"] = "There are more results. Follow the 'nextPage' link for more.";
    }
    out["view"] = view;
  }
  return out;
}

}  // namespace

nlohmann::json nodeJson(const std::string& uri, const std::string& surface) {
  nlohmann::json node = {{"@id", uri}, {"@type", "Node"}};
  const auto c = ConceptUri::parse(uri);
  node["label"] = surface.empty() ? displayText(uri) : surface;
  if (c) {
    node["language"] = c->language;
    node["term"] = c->term();
    if (!c->pos.empty()) {
      std::string sense = c->pos;
      if (!c->sense.empty()) {
        sense += ", " + c->sense.substr(c->sense.rfind('/') + 1);
      }
      node["sense_label"] = sense;
    }
  }
  return node;
}

nlohmann::json edgeJson(const Edge& e) {
  nlohmann::json edge = {
      {"@id", e.uri},
      {"@type", "Edge"},
      {"rel", {{"@id", e.rel}, {"@type", "Relation"}, {"label", relationName(e.rel)}}},
      {"start", nodeJson(e.start, e.surfaceStart)},
      {"end", nodeJson(e.end, e.surfaceEnd)},
      {"weight", e.weight},
      {"surfaceText", e.surfaceText.empty() ? nlohmann::json() : nlohmann::json(e.surfaceText)}};
  if (!e.dataset.empty()) {
    edge["dataset"] = e.dataset;
  }
  if (!e.license.empty()) {
    edge["license"] = e.license;
  }
  nlohmann::json sources = nlohmann::json::array();
  if (!e.sources.empty()) {
    sources = nlohmann::json::parse(e.sources, nullptr, false);
    if (!sources.is_array()) {
      sources = nlohmann::json::array();
    }
    for (auto& s : sources) {
      if (s.is_object()) {
        s["@type"] = "Source";
      }
    }
  }
  edge["sources"] = sources;
  return edge;
}

nlohmann::json queryResponse(ConceptStore& store,
                             const std::multimap<std::string, std::string>& params) {
  static const std::set<std::string> known = {"start", "end",   "rel",   "node",
                                              "other", "limit", "offset"};
  for (const auto& [key, value] : params) {
    if (!known.contains(key)) {
      throw InputError("unknown parameter '" + key +
                       "'; /query takes start, end, rel, node, other, limit and offset");
    }
  }
  EdgeQuery q;
  std::vector<std::pair<std::string, std::string>> items;
  auto take = [&](const char* key, std::string& field) {
    if (const auto it = params.find(key); it != params.end()) {
      field = it->second;
      items.emplace_back(key, it->second);
    }
  };
  take("start", q.start);
  take("end", q.end);
  take("rel", q.rel);
  take("node", q.node);
  take("other", q.other);
  const auto limit = std::min(number(params, "limit", kDefaultLimit), kMaxLimit);
  const auto offset = number(params, "offset", 0);
  q.limit = limit + 1;  // one more tells whether there is a next page
  q.offset = offset;
  return paged("/query", items, store.query(q), offset, limit);
}

nlohmann::json nodeResponse(ConceptStore& store, const std::string& uri,
                            const std::multimap<std::string, std::string>& params) {
  EdgeQuery q = EdgeQuery::connected(uri);
  const auto limit = std::min(number(params, "limit", kDefaultLimit), kMaxLimit);
  const auto offset = number(params, "offset", 0);
  q.limit = limit + 1;
  q.offset = offset;
  auto out = paged(uri, {}, store.query(q), offset, limit);
  return out;
}

nlohmann::json errorResponse(int status, const std::string& details) {
  return {{"error", {{"status", status}, {"details", details}}}};
}

}  // namespace knowteam::commonsense

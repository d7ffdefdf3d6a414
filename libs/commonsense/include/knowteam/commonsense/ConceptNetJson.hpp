#pragma once

#include <nlohmann/json.hpp>

#include <map>
#include <string>

#include "knowteam/commonsense/ConceptStore.hpp"

namespace knowteam::commonsense {

// ConceptNet 5.7's JSON-LD shapes, so that clients written for api.conceptnet.io read ours.
// Node: {"@id", "@type": "Node", "label", "language", "term"[, "sense_label"]}.
nlohmann::json nodeJson(const std::string& uri, const std::string& surface);
// Edge: {"@id", "@type": "Edge", "dataset", "license", "rel", "start", "end", "sources",
// "surfaceText", "weight"}.
nlohmann::json edgeJson(const Edge& edge);

// The answer to GET /query?start=&end=&rel=&node=&other=&limit=&offset= (limit: default 20,
// at most 1000), with ConceptNet's PartialCollectionView paging links. Throws
// knowteam::InputError for a parameter ConceptNet does not know or a bad number.
nlohmann::json queryResponse(ConceptStore& store,
                             const std::multimap<std::string, std::string>& params);
// The answer to GET /c/<lang>/<text>...: the node's edges, paged like /query.
nlohmann::json nodeResponse(ConceptStore& store, const std::string& uri,
                            const std::multimap<std::string, std::string>& params);
// {"error": {"status": 400, "details": "..."}} as ConceptNet reports errors.
nlohmann::json errorResponse(int status, const std::string& details);

}  // namespace knowteam::commonsense

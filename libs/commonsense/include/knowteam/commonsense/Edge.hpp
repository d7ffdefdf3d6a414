#pragma once

#include <string>
#include <string_view>

namespace knowteam::commonsense {

// One ConceptNet assertion, as the dump and the REST API carry it. Optional parts are empty.
struct Edge {
  std::string uri;    // /a/[/r/AtLocation/,/c/en/cup/,/c/en/table/]
  std::string rel;    // /r/AtLocation
  std::string start;  // /c/en/cup (may carry a sense: /c/en/cup/n/wn/artifact)
  std::string end;
  double weight = 1.0;
  std::string dataset;  // /d/conceptnet/4/en
  std::string license;  // cc:by/4.0
  std::string sources;  // the JSON array of sources, as text; empty when the line had none
  std::string surfaceText;
  std::string surfaceStart;
  std::string surfaceEnd;

  bool operator==(const Edge&) const = default;
};

// ConceptNet's rule for an assertion's URI: /a/[REL/,START/,END/].
std::string assertionUri(std::string_view rel, std::string_view start, std::string_view end);

}  // namespace knowteam::commonsense

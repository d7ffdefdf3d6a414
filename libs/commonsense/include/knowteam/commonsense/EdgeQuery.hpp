#pragma once

#include <cstddef>
#include <string>

namespace knowteam::commonsense {

// Which edges to fetch, in the terms of ConceptNet's /query API. Every empty field matches
// anything. Concepts are URIs (/c/en/cup) or text ("coffee cup"); a term URI matches every sense
// of it (/c/en/cup matches /c/en/cup/n/wn/artifact), a URI with a sense matches that sense and
// the senses below it. Results come ordered by weight, highest first, then by edge id.
// Like ConceptNet's API, a query returns one page of 20 edges unless `limit` says otherwise
// (`offset` pages on; `limit = kNoLimit` returns every edge).
struct EdgeQuery {
  static constexpr std::size_t kDefaultLimit = 20;  // ConceptNet's REST default
  static constexpr std::size_t kNoLimit = 0;

  std::string start;
  std::string end;
  std::string node;   // either end
  std::string other;  // with node: the other end
  std::string rel;    // "AtLocation" or "/r/AtLocation"
  // Compare concepts by their normal form (ConceptNormaliser): "forks" finds "fork" edges.
  bool normalised = false;
  std::size_t limit = kDefaultLimit;  // kNoLimit (0): every edge
  std::size_t offset = 0;

  // This query with another limit: EdgeQuery::relFrom("AtLocation", "cup").withLimit(kNoLimit).
  EdgeQuery withLimit(std::size_t n) const;

  // The six query types of the thesis (Table 8.2).
  // Concept: edges connected to c.
  static EdgeQuery connected(std::string c);
  // Wildcard(c1, c2): edges containing both concepts, in either direction.
  static EdgeQuery wildcard(std::string c1, std::string c2);
  // Rel(_, c): edges of rel pointing to c.
  static EdgeQuery relTo(std::string rel, std::string c);
  // Rel(c, _): edges of rel starting from c.
  static EdgeQuery relFrom(std::string rel, std::string c);
  // Rel(c1, c2): the edge c1 -rel-> c2, if it exists.
  static EdgeQuery relBetween(std::string rel, std::string c1, std::string c2);
  // Rel(c): edges of rel with c at either end (the union of Rel(c, _) and Rel(_, c)).
  static EdgeQuery relAny(std::string rel, std::string c);

  // The thesis's notation: "cup" (Concept), "Wildcard(cup, table)" or "*(cup, table)",
  // "AtLocation(_, cup)", "AtLocation(cup, _)", "AtLocation(cup, table)", "AtLocation(cup)".
  // Concepts are text or URIs. Throws knowteam::InputError saying what is wrong.
  static EdgeQuery parse(const std::string& text);
};

}  // namespace knowteam::commonsense

#include "knowteam/commonsense/EdgeQuery.hpp"

#include <utility>

namespace knowteam::commonsense {

EdgeQuery EdgeQuery::connected(std::string c) {
  EdgeQuery q;
  q.node = std::move(c);
  return q;
}

EdgeQuery EdgeQuery::wildcard(std::string c1, std::string c2) {
  EdgeQuery q;
  q.node = std::move(c1);
  q.other = std::move(c2);
  return q;
}

EdgeQuery EdgeQuery::relTo(std::string rel, std::string c) {
  EdgeQuery q;
  q.rel = std::move(rel);
  q.end = std::move(c);
  return q;
}

EdgeQuery EdgeQuery::relFrom(std::string rel, std::string c) {
  EdgeQuery q;
  q.rel = std::move(rel);
  q.start = std::move(c);
  return q;
}

EdgeQuery EdgeQuery::relBetween(std::string rel, std::string c1, std::string c2) {
  EdgeQuery q;
  q.rel = std::move(rel);
  q.start = std::move(c1);
  q.end = std::move(c2);
  return q;
}

EdgeQuery EdgeQuery::relAny(std::string rel, std::string c) {
  EdgeQuery q;
  q.rel = std::move(rel);
  q.node = std::move(c);
  return q;
}

}  // namespace knowteam::commonsense

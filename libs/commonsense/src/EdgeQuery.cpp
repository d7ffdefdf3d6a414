#include "knowteam/commonsense/EdgeQuery.hpp"

#include <utility>
#include <vector>

#include "knowteam/core/Error.hpp"

namespace knowteam::commonsense {

EdgeQuery EdgeQuery::withLimit(std::size_t n) const {
  EdgeQuery q = *this;
  q.limit = n;
  return q;
}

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

namespace {

std::string trim(std::string s) {
  const auto begin = s.find_first_not_of(" \t");
  const auto end = s.find_last_not_of(" \t");
  return begin == std::string::npos ? std::string() : s.substr(begin, end - begin + 1);
}

}  // namespace

EdgeQuery EdgeQuery::parse(const std::string& text) {
  const std::string t = trim(text);
  const auto open = t.find('(');
  if (open == std::string::npos) {
    if (t.empty() || t.find_first_of("),") != std::string::npos) {
      throw InputError("'" + text +
                       "' is not a query; try cup, AtLocation(cup, _) or *(cup, table)");
    }
    return connected(t);
  }
  if (t.back() != ')') {
    throw InputError("'" + text + "': a query with arguments ends with ')'");
  }
  const std::string head = trim(t.substr(0, open));
  std::vector<std::string> args;
  std::string rest = t.substr(open + 1, t.size() - open - 2);
  for (std::size_t begin = 0;;) {
    const auto comma = rest.find(',', begin);
    args.push_back(
        trim(rest.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin)));
    if (comma == std::string::npos) {
      break;
    }
    begin = comma + 1;
  }
  if (head.empty() || args.size() > 2 || args[0].empty() || (args.size() == 2 && args[1].empty())) {
    throw InputError("'" + text +
                     "': expected Rel(c), Rel(c, _), Rel(_, c), Rel(c1, c2) or *(c1, c2)");
  }
  if (head == "*" || head == "Wildcard") {
    if (args.size() != 2 || args[0] == "_" || args[1] == "_") {
      throw InputError("'" + text + "': Wildcard takes two concepts");
    }
    return wildcard(args[0], args[1]);
  }
  if (args.size() == 1) {
    if (args[0] == "_") {
      throw InputError("'" + text + "': Rel(c) needs a concept");
    }
    return relAny(head, args[0]);
  }
  if (args[0] == "_" && args[1] == "_") {
    throw InputError("'" + text + "': at least one concept is needed");
  }
  if (args[0] == "_") {
    return relTo(head, args[1]);
  }
  if (args[1] == "_") {
    return relFrom(head, args[0]);
  }
  return relBetween(head, args[0], args[1]);
}

}  // namespace knowteam::commonsense

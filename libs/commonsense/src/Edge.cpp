#include "knowteam/commonsense/Edge.hpp"

namespace knowteam::commonsense {

std::string assertionUri(std::string_view rel, std::string_view start, std::string_view end) {
  std::string out = "/a/[";
  out.append(rel).append("/,").append(start).append("/,").append(end).append("/]");
  return out;
}

}  // namespace knowteam::commonsense

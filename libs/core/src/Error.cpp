#include "knowteam/core/Error.hpp"

namespace knowteam {

std::string Location::toString() const {
  std::string out = file;
  if (line > 0) {
    out += (out.empty() ? "line " : ":") + std::to_string(line);
    if (column > 0) {
      out += ":" + std::to_string(column);
    }
  }
  if (!element.empty()) {
    out += (out.empty() ? "" : " ") + ("[" + element + "]");
  }
  return out;
}

namespace {
std::string compose(const std::string& message, const Location& where) {
  return where.empty() ? message : where.toString() + ": " + message;
}
}  // namespace

Error::Error(std::string message, Location where)
    : std::runtime_error(compose(message, where)),
      message_(std::move(message)),
      where_(std::move(where)) {}

}  // namespace knowteam

#include "knowteam/engine/constraints/Query.hpp"

namespace knowteam::engine {

std::optional<double> QueryResult::number(const std::string& name) const {
  const auto it = values.find(name);
  return it == values.end() ? std::nullopt : it->second.number();
}

std::optional<std::string> QueryResult::symbol(const std::string& name) const {
  const auto it = values.find(name);
  return it == values.end() ? std::nullopt : it->second.asSymbol();
}

}  // namespace knowteam::engine
